// Tests of the trajectory files: the JSON "cirrt.trajectory.v1" (keys, coefficients evaluated here, the round
// trip, bad input naming its key), the CSV samples (rows, finite differences, thrust, contact flags), and the
// JSON of planner data and worlds for the plot script.
#include "TestUtilities.h"

#include "cirrt/io/PlanFile.h"
#include "cirrt/io/TrajectoryCsv.h"
#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/planners/TrajectorySampleGrid.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using cirrt::KinematicState;
using cirrt::MinimumJerkPrimitive;
using cirrt::MulticopterTrajectory;
using cirrt::TrajectoryCollision;
using cirrt_test::Vector3;
using Json = nlohmann::json;

namespace
{
    const Vector3 gravity(0.0, 0.0, -9.81);

    ompl::base::SpaceInformationPtr makeSpaceInformation(unsigned int dimension)
    {
        auto space = std::make_shared<cirrt::MulticopterStateSpace>(dimension, 20.0);
        ompl::base::RealVectorBounds bounds(dimension);
        bounds.setLow(-10);
        bounds.setHigh(10);
        space->setPositionBounds(bounds);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        return si;
    }

    KinematicState endOf(const MinimumJerkPrimitive &p)
    {
        const double T = p.getDuration();
        return {p.position(T), p.velocity(T), p.acceleration(T)};
    }

    TrajectoryCollision contactAtEnd(const MinimumJerkPrimitive &p, double t1, const Vector3 &normal,
                                     const Vector3 &velocityAfter, const std::string &obstacle, unsigned int dimension)
    {
        TrajectoryCollision c;
        c.time = t1;
        c.before = endOf(p);
        c.normal = normal;
        c.point = c.before.position - 0.1 * normal;
        c.after.position = c.before.position;
        c.after.velocity = velocityAfter;
        c.after.acceleration = dimension == 3 ? Vector3(0.0, 0.0, 0.5) : Vector3(0.2, 0.0, 0.0);
        c.obstacle = obstacle;
        return c;
    }

    /** Three segments from t = 0 (3D) or in the x-y plane (2D): the first two end in contacts (wall, then
        ceiling in 3D or a second wall in 2D), each followed by a segment from the post-collision state; the
        last one comes to rest. Duration 2.85 s (up to rounding). */
    void buildTrajectory(MulticopterTrajectory &trajectory, unsigned int dimension)
    {
        const double z = dimension == 3 ? 1.0 : 0.0;
        const Vector3 zUp = dimension == 3 ? Vector3(0, 0, 1) : Vector3::Zero();
        const MinimumJerkPrimitive a(Vector3(0, 0, z), Vector3::Zero(), Vector3::Zero(), Vector3(1.5, 0.5, z + 0.2 * z),
                                     Vector3(2, 0.5, 0.3 * z), Vector3::Zero(), 0.9);
        const TrajectoryCollision ca =
            contactAtEnd(a, 0.9, Vector3(-1, 0, 0), Vector3(-0.86, 0.4, 0), "wall", dimension);
        const KinematicState &sb = ca.after;
        const MinimumJerkPrimitive b(sb.position, sb.velocity, sb.acceleration, Vector3(0.5, 1.5, z),
                                     Vector3(0, 1, 0.5 * z), Vector3(0.3, 0, 0), 1.2);
        const double tb = 0.9 + 1.2;
        const Vector3 nb = dimension == 3 ? Vector3(0, 0, -1) : Vector3(0, -1, 0);
        const TrajectoryCollision cb =
            contactAtEnd(b, tb, nb, Vector3(0.2, 0.6, -0.2 * z), dimension == 3 ? "ceiling" : "top", dimension);
        const MinimumJerkPrimitive c(cb.after.position, cb.after.velocity, cb.after.acceleration,
                                     Vector3(1, 2.5, z) + 0.1 * zUp, Vector3::Zero(), Vector3::Zero(), 0.75);
        trajectory.append(0.0, a, ca);
        trajectory.append(trajectory.getEndTime(), b, cb);
        trajectory.append(trajectory.getEndTime(), c);
    }

    /** Throws an ompl::Exception whose message contains \e key? */
    void expectThrowsNaming(const std::function<void()> &f, const std::string &key)
    {
        try
        {
            f();
            ADD_FAILURE() << "no exception, expected one naming '" << key << "'";
        }
        catch (const ompl::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    }

    Vector3 vec(const Json &j)
    {
        return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
    }

    /** p(tau), v(tau) or a(tau) of one axis from the stored coefficients, by Horner's rule. */
    double evaluateAxis(const Json &row, double tau, int derivative)
    {
        double r = 0.0;
        for (int k = 5; k >= derivative; --k)
        {
            double factor = 1.0;
            for (int d = 0; d < derivative; ++d)
                factor *= k - d;
            r = r * tau + factor * row.at(k).get<double>();
        }
        return r;
    }

    Vector3 evaluate(const Json &coefficients, double tau, int derivative)
    {
        return {evaluateAxis(coefficients.at(0), tau, derivative), evaluateAxis(coefficients.at(1), tau, derivative),
                evaluateAxis(coefficients.at(2), tau, derivative)};
    }

    void expectNear(const Vector3 &a, const Vector3 &b, double tolerance, const std::string &what)
    {
        EXPECT_LE((a - b).norm(), tolerance * std::max(1.0, b.norm()))
            << what << ": " << a.transpose() << " vs " << b.transpose();
    }

    /** Same structure, strings and booleans; numbers within 1e-9 relative. */
    void expectSameJson(const Json &a, const Json &b, const std::string &path)
    {
        if (a.is_number() && b.is_number())
        {
            const double x = a.get<double>(), y = b.get<double>();
            EXPECT_LE(std::abs(x - y), 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) << path;
            return;
        }
        ASSERT_EQ(a.type(), b.type()) << path;
        if (a.is_object())
        {
            ASSERT_EQ(a.size(), b.size()) << path;
            for (const auto &item : a.items())
            {
                ASSERT_TRUE(b.contains(item.key())) << path << "." << item.key();
                expectSameJson(item.value(), b[item.key()], path + "." + item.key());
            }
        }
        else if (a.is_array())
        {
            ASSERT_EQ(a.size(), b.size()) << path;
            for (std::size_t i = 0; i < a.size(); ++i)
                expectSameJson(a[i], b[i], path + "[" + std::to_string(i) + "]");
        }
        else
            EXPECT_EQ(a, b) << path;
    }

    struct Csv
    {
        std::vector<std::string> header;
        std::vector<std::vector<double>> rows;

        std::size_t column(const std::string &name) const
        {
            for (std::size_t i = 0; i < header.size(); ++i)
                if (header[i] == name)
                    return i;
            ADD_FAILURE() << "no column " << name;
            return 0;
        }
    };

    std::vector<std::string> split(const std::string &line)
    {
        std::vector<std::string> fields;
        std::stringstream s(line);
        std::string field;
        while (std::getline(s, field, ','))
            fields.push_back(field);
        return fields;
    }

    Csv readCsv(const std::string &text)
    {
        Csv csv;
        std::istringstream in(text);
        std::string line;
        std::getline(in, line);
        csv.header = split(line);
        while (std::getline(in, line))
        {
            std::vector<double> row;
            for (const std::string &f : split(line))
                row.push_back(std::stod(f));
            EXPECT_EQ(row.size(), csv.header.size()) << line;
            csv.rows.push_back(row);
        }
        return csv;
    }

    Csv sampleCsv(const MulticopterTrajectory &trajectory, double step)
    {
        std::ostringstream out;
        cirrt::writeTrajectoryCsv(trajectory, out, step, gravity);
        return readCsv(out.str());
    }

    /** The test trajectory in a planar and a spatial state space, with its JSON. */
    struct Case
    {
        unsigned int dimension;
        ompl::base::SpaceInformationPtr si;
        cirrt::MulticopterTrajectoryPtr trajectory;
        Json json;
    };

    class TrajectoryIO : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            for (unsigned int dimension : {2u, 3u})
            {
                Case c{dimension, makeSpaceInformation(dimension), nullptr, Json()};
                c.trajectory = std::make_shared<MulticopterTrajectory>(c.si);
                buildTrajectory(*c.trajectory, dimension);
                c.json = cirrt::trajectoryToJson(*c.trajectory, "CIRRTstar", true, gravity);
                cases_.push_back(c);
            }
        }

        std::vector<Case> cases_;
    };
}  // namespace

TEST_F(TrajectoryIO, JsonHasExactlyTheDocumentedKeysAndTypes)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const Json &json = testCase.json;
        const Json &j = json;
        ASSERT_TRUE(j.is_object());
        const std::set<std::string> topKeys = {"format",    "planner", "solved",   "duration",
                                               "jerk_cost", "gravity", "segments", "collisions"};
        std::set<std::string> keys;
        for (const auto &item : j.items())
            keys.insert(item.key());
        EXPECT_EQ(keys, topKeys);
        EXPECT_EQ(j["format"], "cirrt.trajectory.v1");
        EXPECT_EQ(j["planner"], "CIRRTstar");
        EXPECT_EQ(j["solved"], true);
        EXPECT_DOUBLE_EQ(j["duration"].get<double>(), trajectory->getDuration());
        EXPECT_DOUBLE_EQ(j["jerk_cost"].get<double>(), trajectory->getJerkCost());
        EXPECT_EQ(vec(j["gravity"]), gravity);

        const std::set<std::string> segmentKeys = {"t0", "t1", "p0", "v0",           "a0",
                                                   "p1", "v1", "a1", "coefficients", "ends_in_collision"};
        ASSERT_TRUE(j["segments"].is_array());
        ASSERT_EQ(j["segments"].size(), 3u);
        for (const Json &s : j["segments"])
        {
            std::set<std::string> k;
            for (const auto &item : s.items())
                k.insert(item.key());
            EXPECT_EQ(k, segmentKeys);
            EXPECT_TRUE(s["t0"].is_number_float());
            EXPECT_TRUE(s["t1"].is_number_float());
            for (const char *v : {"p0", "v0", "a0", "p1", "v1", "a1"})
            {
                ASSERT_TRUE(s[v].is_array());
                ASSERT_EQ(s[v].size(), 3u) << v;
                for (const Json &x : s[v])
                    EXPECT_TRUE(x.is_number());
                if (testCase.dimension == 2)
                {
                    EXPECT_EQ(s[v][2].get<double>(), 0.0) << v;
                }
            }
            ASSERT_EQ(s["coefficients"].size(), 3u);
            for (const Json &row : s["coefficients"])
            {
                ASSERT_EQ(row.size(), 6u);
                for (const Json &x : row)
                    EXPECT_TRUE(x.is_number());
            }
            EXPECT_TRUE(s["ends_in_collision"].is_boolean());
        }
        EXPECT_EQ(j["segments"][0]["ends_in_collision"], true);
        EXPECT_EQ(j["segments"][1]["ends_in_collision"], true);
        EXPECT_EQ(j["segments"][2]["ends_in_collision"], false);

        const std::set<std::string> collisionKeys = {
            "t", "position", "point", "normal", "velocity_before", "velocity_after", "acceleration_after", "obstacle"};
        ASSERT_TRUE(j["collisions"].is_array());
        ASSERT_EQ(j["collisions"].size(), 2u);
        for (std::size_t k = 0; k < 2; ++k)
        {
            const Json &c = j["collisions"][k];
            const TrajectoryCollision &expected = trajectory->getCollisions()[k];
            std::set<std::string> keysHere;
            for (const auto &item : c.items())
                keysHere.insert(item.key());
            EXPECT_EQ(keysHere, collisionKeys);
            EXPECT_EQ(c["t"].get<double>(), expected.time);
            EXPECT_EQ(vec(c["position"]), expected.before.position);
            EXPECT_EQ(vec(c["point"]), expected.point);
            EXPECT_EQ(vec(c["normal"]), expected.normal);
            EXPECT_EQ(vec(c["velocity_before"]), expected.before.velocity);
            EXPECT_EQ(vec(c["velocity_after"]), expected.after.velocity);
            EXPECT_EQ(vec(c["acceleration_after"]), expected.after.acceleration);
            EXPECT_EQ(c["obstacle"], expected.obstacle);
        }
        EXPECT_EQ(j["collisions"][0]["obstacle"], "wall");
    }
}

TEST_F(TrajectoryIO, CoefficientsReproducePositionsAndEndStates)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const Json &json = testCase.json;
        std::mt19937_64 rng(42);
        for (const Json &s : json["segments"])
        {
            const double t0 = s["t0"].get<double>(), t1 = s["t1"].get<double>(), T = t1 - t0;
            const Json &c = s["coefficients"];
            // The end states stored beside them, without any primitive.
            expectNear(evaluate(c, 0.0, 0), vec(s["p0"]), 1e-12, "p0");
            expectNear(evaluate(c, 0.0, 1), vec(s["v0"]), 1e-12, "v0");
            expectNear(evaluate(c, 0.0, 2), vec(s["a0"]), 1e-12, "a0");
            expectNear(evaluate(c, T, 0), vec(s["p1"]), 1e-9, "p1");
            expectNear(evaluate(c, T, 1), vec(s["v1"]), 1e-9, "v1");
            expectNear(evaluate(c, T, 2), vec(s["a1"]), 1e-9, "a1");
            // The trajectory's positions at random times.
            std::uniform_real_distribution<double> u(0.0, T);
            for (int i = 0; i < 50; ++i)
            {
                const double tau = u(rng);
                expectNear(evaluate(c, tau, 0), trajectory->stateAt(t0 + tau).position, 1e-9, "p(tau)");
            }
        }
    }
}

TEST_F(TrajectoryIO, SegmentsFollowEachOtherInTime)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const Json &json = testCase.json;
        const Json &segments = json["segments"];
        EXPECT_EQ(segments[0]["t0"].get<double>(), 0.0);
        for (std::size_t k = 0; k + 1 < segments.size(); ++k)
            EXPECT_EQ(segments[k]["t1"].get<double>(), segments[k + 1]["t0"].get<double>()) << k;
        EXPECT_NEAR(segments.back()["t1"].get<double>(), 2.85, 1e-12);
        // Each contact at the end of its segment; the next segment starts from the post-collision state.
        for (std::size_t k = 0; k < 2; ++k)
        {
            const Json &c = json["collisions"][k];
            EXPECT_EQ(c["t"].get<double>(), segments[k]["t1"].get<double>());
            EXPECT_EQ(vec(c["position"]), vec(segments[k]["p1"]));
            EXPECT_EQ(vec(c["velocity_before"]), vec(segments[k]["v1"]));
            EXPECT_EQ(vec(c["velocity_after"]), vec(segments[k + 1]["v0"]));
            EXPECT_EQ(vec(c["acceleration_after"]), vec(segments[k + 1]["a0"]));
        }
    }
}

TEST_F(TrajectoryIO, RoundTripGivesTheSameTrajectory)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const ompl::base::SpaceInformationPtr &si = testCase.si;
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const Json &json = testCase.json;
        // Through the text, as a file would carry it.
        const Json parsed = Json::parse(json.dump(2));
        const cirrt::TrajectoryFile file = cirrt::trajectoryFromJson(parsed, si);
        // the keys the reader returns as they were written
        EXPECT_EQ(file.planner, json["planner"].get<std::string>());
        EXPECT_EQ(file.solved, json["solved"].get<bool>());
        EXPECT_EQ(file.gravity, gravity);
        const cirrt::MulticopterTrajectoryPtr &back = file.trajectory;
        ASSERT_EQ(back->getSegments().size(), trajectory->getSegments().size());
        ASSERT_EQ(back->getCollisions().size(), trajectory->getCollisions().size());
        EXPECT_NEAR(back->getDuration(), trajectory->getDuration(), 1e-12);
        EXPECT_NEAR(back->getJerkCost(), trajectory->getJerkCost(), 1e-9 * trajectory->getJerkCost());
        EXPECT_TRUE(back->check());
        for (std::size_t k = 0; k < back->getSegments().size(); ++k)
        {
            EXPECT_NEAR(back->getSegments()[k].t0, trajectory->getSegments()[k].t0, 1e-12);
            EXPECT_EQ(back->getSegments()[k].endsInCollision, trajectory->getSegments()[k].endsInCollision);
        }
        for (std::size_t k = 0; k < back->getCollisions().size(); ++k)
        {
            const TrajectoryCollision &a = back->getCollisions()[k], &b = trajectory->getCollisions()[k];
            EXPECT_EQ(a.time, b.time);
            EXPECT_EQ(a.point, b.point);
            EXPECT_EQ(a.normal, b.normal);
            EXPECT_EQ(a.before.position, b.before.position);
            EXPECT_EQ(a.before.velocity, b.before.velocity);
            EXPECT_EQ(a.before.acceleration, b.before.acceleration);
            EXPECT_EQ(a.after.position, b.after.position);
            EXPECT_EQ(a.after.velocity, b.after.velocity);
            EXPECT_EQ(a.after.acceleration, b.after.acceleration);
            EXPECT_EQ(a.obstacle, b.obstacle);
        }
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(0.0, trajectory->getDuration());
        for (int i = 0; i < 200; ++i)
        {
            const double t = u(rng);
            const KinematicState a = back->stateAt(t), b = trajectory->stateAt(t);
            expectNear(a.position, b.position, 1e-9, "position");
            expectNear(a.velocity, b.velocity, 1e-9, "velocity");
            expectNear(a.acceleration, b.acceleration, 1e-9, "acceleration");
            expectNear(back->jerkAt(t), trajectory->jerkAt(t), 1e-9, "jerk");
        }
        // Written again, the same document up to rounding (the end states are evaluated on the rebuilt
        // primitives).
        expectSameJson(cirrt::trajectoryToJson(*back, "CIRRTstar", true, gravity), json, "");
    }
}

TEST_F(TrajectoryIO, BadJsonThrowsNamingTheKey)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const ompl::base::SpaceInformationPtr &si = testCase.si;
        const Json &json = testCase.json;
        const auto expectBad = [&](const std::function<void(Json &)> &change, const std::string &key)
        {
            Json j = json;
            change(j);
            expectThrowsNaming([&] { cirrt::trajectoryFromJson(j, si); }, key);
        };
        expectBad([](Json &j) { j = Json::array(); }, "document: must be an object");
        expectBad([](Json &j) { j["format"] = "cirrt.trajectory.v0"; }, "format: must be \"cirrt.trajectory.v1\"");
        expectBad([](Json &j) { j.erase("format"); }, "format: missing");
        expectBad([](Json &j) { j["solved"] = "yes"; }, "solved: must be true or false");
        expectBad([](Json &j) { j["planner"] = 3; }, "planner: must be a string");
        expectBad([](Json &j) { j["gravity"] = Json::array({0, -9.81}); }, "gravity: must be an array of 3 numbers");
        expectBad([](Json &j) { j.erase("segments"); }, "segments: missing");
        expectBad([](Json &j) { j["segments"] = Json::object(); }, "segments: must be an array");
        expectBad([](Json &j) { j["segments"][1] = 5; }, "segments[1]: must be an object");
        expectBad([](Json &j) { j["segments"][1].erase("v1"); }, "segments[1].v1: missing");
        expectBad([](Json &j) { j["segments"][0]["t1"] = "soon"; }, "segments[0].t1: must be a number");
        expectBad([](Json &j) { j["segments"][2]["t1"] = j["segments"][2]["t0"].get<double>() - 0.1; },
                  "segments[2].t1: must be greater than t0");
        expectBad([](Json &j) { j["segments"][1]["t0"] = j["segments"][1]["t0"].get<double>() + 0.01; },
                  "segments[1].t0: must be the previous segment's t1");
        expectBad(
            [](Json &j) {
                j["segments"][0]["p0"] = Json::array({1, 2});
            },
            "segments[0].p0: must be an array of 3");
        expectBad([](Json &j) { j["segments"][0]["a1"][1] = nullptr; }, "segments[0].a1[1]: must be a number");
        expectBad([](Json &j) { j["segments"][2]["coefficients"][1].erase(5); },
                  "segments[2].coefficients[1]: must be an array of 6 numbers");
        expectBad(
            [](Json &j)
            {
                const double c = j["segments"][1]["coefficients"][1][3].get<double>();
                j["segments"][1]["coefficients"][1][3] = c + 0.5;
            },
            "segments[1].coefficients[1][3]: disagrees");
        expectBad([](Json &j) { j["segments"][2]["ends_in_collision"] = 0; },
                  "segments[2].ends_in_collision: must be true or false");
        expectBad([](Json &j) { j["collisions"].erase(1); }, "collisions: must have one entry per segment");
        expectBad([](Json &j) { j["collisions"][1].erase("obstacle"); }, "collisions[1].obstacle: missing");
        expectBad([](Json &j) { j["collisions"][0]["normal"] = "up"; }, "collisions[0].normal: must be an array");
        expectBad([](Json &j) { j["collisions"][0]["t"] = 0.5; }, "collisions[0].t: must be the end of segments[0]");
        expectBad([](Json &j) { j["duration"] = 3.0; }, "duration: disagrees");
        expectBad([](Json &j) { j["jerk_cost"] = -1.0; }, "jerk_cost: disagrees");
        if (testCase.dimension == 2)
            expectBad([](Json &j) { j["segments"][0]["p0"][2] = 0.5; }, "segments[0].p0[2]: must be 0 in a planar");

        // Not a multicopter space.
        auto plain =
            std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(3));
        expectThrowsNaming([&] { cirrt::trajectoryFromJson(json, plain); }, "MulticopterStateSpace");
    }
}

TEST_F(TrajectoryIO, CsvHeaderAndRowCount)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const double duration = trajectory->getDuration();
        for (double step : {0.1, 0.05, 0.15, 0.07, 1.0, 5.0})
        {
            std::ostringstream out;
            cirrt::writeTrajectoryCsv(*trajectory, out, step, gravity);
            const std::string text = out.str();
            EXPECT_EQ(text.substr(0, text.find('\n')),
                      "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision");
            const Csv csv = readCsv(text);
            // floor(duration / step) + 1 grid rows, and the end unless it is on the grid.
            const double ratio = duration / step;
            const double nearest = std::round(ratio);
            const bool onGrid = std::abs(nearest - ratio) * step < 1e-9;
            const std::size_t expected =
                onGrid ? static_cast<std::size_t>(nearest) + 1 : static_cast<std::size_t>(std::floor(ratio)) + 2;
            EXPECT_EQ(csv.rows.size(), expected) << "step " << step;
            EXPECT_EQ(csv.rows.front()[0], 0.0);
            EXPECT_EQ(csv.rows.back()[0], trajectory->getEndTime()) << "step " << step;
            for (std::size_t i = 1; i + 1 < csv.rows.size(); ++i)
                EXPECT_NEAR(csv.rows[i][0], static_cast<double>(i) * step, 1e-9);
        }
        // Known counts for this trajectory (duration 2.85 s).
        EXPECT_EQ(sampleCsv(*trajectory, 0.1).rows.size(), 30u);
        EXPECT_EQ(sampleCsv(*trajectory, 0.05).rows.size(), 58u);
        EXPECT_EQ(sampleCsv(*trajectory, 0.15).rows.size(), 20u);
        EXPECT_EQ(sampleCsv(*trajectory, 1.0).rows.size(), 4u);
        EXPECT_EQ(sampleCsv(*trajectory, 5.0).rows.size(), 2u);
    }
}

TEST_F(TrajectoryIO, CsvMatchesTheTrajectoryAndFiniteDifferences)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const Csv csv = sampleCsv(*trajectory, 1e-3);
        const std::size_t t = csv.column("t"), x = csv.column("x"), vx = csv.column("vx"), ax = csv.column("ax"),
                          jx = csv.column("jx"), segment = csv.column("segment");
        double maxJerk = 0.0;
        for (const auto &row : csv.rows)
        {
            maxJerk = std::max(maxJerk, Vector3(row[jx], row[jx + 1], row[jx + 2]).norm());
            const KinematicState s = trajectory->stateAt(row[t]);
            EXPECT_EQ(Vector3(row[x], row[x + 1], row[x + 2]), s.position);
            EXPECT_EQ(Vector3(row[vx], row[vx + 1], row[vx + 2]), s.velocity);
            EXPECT_EQ(Vector3(row[ax], row[ax + 1], row[ax + 2]), s.acceleration);
            EXPECT_EQ(Vector3(row[jx], row[jx + 1], row[jx + 2]), trajectory->jerkAt(row[t]));
            EXPECT_EQ(static_cast<std::size_t>(row[segment]), trajectory->segmentAt(row[t]));
        }
        // Central differences within one segment: the error is h^2/6 times the third derivative, the jerk for
        // the velocity (bounded by the largest sampled jerk with a margin) and the constant alpha = 120 c5 of
        // each axis for the jerk.
        double maxAlpha = 0.0;
        for (const Json &s : testCase.json["segments"])
            for (const Json &row : s["coefficients"])
                maxAlpha = std::max(maxAlpha, 120.0 * std::abs(row[5].get<double>()));
        std::size_t checked = 0;
        for (double h : {1e-3, 2e-3})
        {
            const Csv c = h == 1e-3 ? csv : sampleCsv(*trajectory, h);
            for (std::size_t i = 1; i + 1 < c.rows.size(); ++i)
            {
                const auto &a = c.rows[i - 1], &b = c.rows[i], &d = c.rows[i + 1];
                if (a[segment] != b[segment] || d[segment] != b[segment] || std::abs(d[t] - b[t] - h) > 1e-9 ||
                    std::abs(b[t] - a[t] - h) > 1e-9)
                    continue;
                for (int k = 0; k < 3; ++k)
                {
                    const double velocity = (d[x + k] - a[x + k]) / (2 * h);
                    EXPECT_NEAR(velocity, b[vx + k], 1.2 * h * h / 6 * maxJerk + 1e-10) << "t " << b[t];
                    const double jerk = (d[ax + k] - a[ax + k]) / (2 * h);
                    EXPECT_NEAR(jerk, b[jx + k], 1.01 * h * h / 6 * maxAlpha + 1e-7) << "t " << b[t];
                }
                ++checked;
            }
        }
        EXPECT_GT(checked, 4000u);
        EXPECT_GT(maxJerk, 1.0);
    }
}

TEST_F(TrajectoryIO, CsvThrustAndBodyRateFromTheColumns)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const Vector3 g(0.0, 0.0, -9.81);
        const Csv csv = sampleCsv(*trajectory, 0.01);
        const std::size_t ax = csv.column("ax"), jx = csv.column("jx"), thrust = csv.column("thrust"),
                          rate = csv.column("body_rate_bound");
        for (const auto &row : csv.rows)
        {
            const Vector3 a(row[ax], row[ax + 1], row[ax + 2]), j(row[jx], row[jx + 1], row[jx + 2]);
            const double f = (a - g).norm();
            EXPECT_NEAR(row[thrust], f, 1e-12 * f);
            EXPECT_NEAR(row[rate], j.norm() / f, 1e-12 * std::max(1.0, j.norm() / f));
        }
        // Another gravity changes the thrust column.
        std::ostringstream out;
        cirrt::writeTrajectoryCsv(*trajectory, out, 0.01, Vector3(0, 0, -1.62));
        const Csv moon = readCsv(out.str());
        ASSERT_EQ(moon.rows.size(), csv.rows.size());
        for (const auto &row : moon.rows)
            EXPECT_NEAR(row[thrust], (Vector3(row[ax], row[ax + 1], row[ax + 2]) - Vector3(0, 0, -1.62)).norm(), 1e-12);
    }
}

TEST_F(TrajectoryIO, CsvFlagsEachContactOnce)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        const auto &collisions = trajectory->getCollisions();
        for (double step : {0.1, 0.07, 0.05, 0.013, 1.0, 5.0})
        {
            const Csv csv = sampleCsv(*trajectory, step);
            const std::size_t t = csv.column("t"), flag = csv.column("collision"), vx = csv.column("vx");
            std::vector<double> expected(csv.rows.size(), 0.0);
            for (const TrajectoryCollision &c : collisions)
            {
                std::size_t i = 0;
                while (i + 1 < csv.rows.size() && csv.rows[i][t] < c.time - 1e-9)
                    ++i;
                expected[i] += 1.0;
            }
            double total = 0.0;
            for (std::size_t i = 0; i < csv.rows.size(); ++i)
            {
                EXPECT_EQ(csv.rows[i][flag], expected[i]) << "step " << step << " t " << csv.rows[i][t];
                total += csv.rows[i][flag];
            }
            EXPECT_EQ(total, static_cast<double>(collisions.size())) << "step " << step;
            if (step == 0.1 || step == 0.05)
            {
                // Contacts (0.9 s and 2.1 s) are on the grid: those rows carry the post-collision velocity.
                for (const TrajectoryCollision &c : collisions)
                {
                    bool found = false;
                    for (const auto &row : csv.rows)
                        if (row[t] == c.time)
                        {
                            found = true;
                            EXPECT_EQ(row[flag], 1.0);
                            EXPECT_EQ(Vector3(row[vx], row[vx + 1], row[vx + 2]), c.after.velocity);
                        }
                    EXPECT_TRUE(found) << "step " << step << ": no row at the contact " << c.time;
                }
            }
        }
    }
}

TEST_F(TrajectoryIO, CsvRejectsBadSteps)
{
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const cirrt::MulticopterTrajectoryPtr &trajectory = testCase.trajectory;
        std::ostringstream out;
        for (double step :
             {0.0, -0.1, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
            expectThrowsNaming([&] { cirrt::writeTrajectoryCsv(*trajectory, out, step, gravity); },
                               "step must be positive");
    }
}

TEST_F(TrajectoryIO, SampleGridCountsWhatItVisits)
{
    // the reference grid, written out plainly: start + i step while before the end (less 1e-9 s), then the end
    const auto referenceTimes = [](double start, double end, double step)
    {
        std::vector<double> times;
        for (std::size_t i = 0;; ++i)
        {
            const double t = start + static_cast<double>(i) * step;
            if (t > end - 1e-9)
                break;
            times.push_back(t);
        }
        times.push_back(end);
        return times;
    };
    for (const Case &testCase : cases_)
    {
        SCOPED_TRACE(testCase.dimension == 2 ? "planar" : "spatial");
        const MulticopterTrajectory &trajectory = *testCase.trajectory;
        const double start = trajectory.getStartTime(), end = trajectory.getEndTime(), span = end - start;
        // steps that divide the duration, land within the snap of the end, or just outside it, and coarse ones
        for (double step : {0.01, 0.1, span / 7.0, span / 3.0 + 2e-10, span / 3.0 - 2e-9, span, 2.0 * span, 0.0137})
        {
            SCOPED_TRACE("step " + std::to_string(step));
            const cirrt::TrajectorySampleGrid grid(trajectory, step, gravity);
            const std::vector<double> times = referenceTimes(start, end, step);
            ASSERT_EQ(grid.size(), times.size());
            std::size_t visited = 0;
            int contacts = 0;
            double previous = -std::numeric_limits<double>::infinity();
            for (const cirrt::TrajectorySample &sample : grid)
            {
                ASSERT_LT(visited, times.size());
                EXPECT_NEAR(sample.t, times[visited], 1e-9);
                EXPECT_GT(sample.t, previous);
                const KinematicState state = trajectory.stateAt(sample.t);
                EXPECT_LT((sample.state.position - state.position).norm(), 1e-9);
                previous = sample.t;
                contacts += sample.contacts;
                ++visited;
            }
            EXPECT_EQ(visited, grid.size());
            EXPECT_EQ(static_cast<std::size_t>(contacts), trajectory.getCollisions().size());
        }
    }
    const MulticopterTrajectory empty(makeSpaceInformation(3));
    const cirrt::TrajectorySampleGrid none(empty, 0.1, gravity);
    EXPECT_EQ(none.size(), 0u);
    EXPECT_TRUE(none.begin() == none.end());
}

TEST_F(TrajectoryIO, UnsolvedTrajectoryHasNoSegments)
{
    const auto si = makeSpaceInformation(3);
    const MulticopterTrajectory empty(si);
    const Json j = cirrt::trajectoryToJson(empty, "RRTstar", false, gravity);
    EXPECT_EQ(j["format"], "cirrt.trajectory.v1");
    EXPECT_EQ(j["planner"], "RRTstar");
    EXPECT_EQ(j["solved"], false);
    EXPECT_EQ(j["duration"].get<double>(), 0.0);
    EXPECT_EQ(j["jerk_cost"].get<double>(), 0.0);
    EXPECT_EQ(j["segments"], Json::array());
    EXPECT_EQ(j["collisions"], Json::array());
    const cirrt::TrajectoryFile back = cirrt::trajectoryFromJson(j, si);
    EXPECT_TRUE(back.trajectory->getSegments().empty());
    EXPECT_EQ(back.planner, "RRTstar");
    EXPECT_FALSE(back.solved);
    std::ostringstream out;
    cirrt::writeTrajectoryCsv(empty, out, 0.1, gravity);
    EXPECT_EQ(out.str(), "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision\n");
}

TEST_F(TrajectoryIO, WriteJsonFileAndReadItBack)
{
    const auto si = makeSpaceInformation(3);
    MulticopterTrajectory trajectory(si);
    buildTrajectory(trajectory, 3);
    const Json j = cirrt::trajectoryToJson(trajectory, "CIRRTstar", true, gravity);
    const std::string path = ::testing::TempDir() + "cirrt_trajectory_io_test." + std::to_string(getpid()) + ".json";
    cirrt::writeJsonFile(j, path);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), j.dump(2) + "\n");
    EXPECT_NE(text.str().find("\n  \"collisions\": ["), std::string::npos);  // 2-space indent
    EXPECT_EQ(Json::parse(text.str()), j);
    std::remove(path.c_str());

    const std::string bad = "/nonexistent-directory-of-cirrt/plan.json";
    expectThrowsNaming([&] { cirrt::writeJsonFile(j, bad); }, bad);
}

TEST_F(TrajectoryIO, PlannerDataKeepsTagsPositionsAndEdges)
{
    for (unsigned int dimension : {2u, 3u})
    {
        const auto si = makeSpaceInformation(dimension);
        ompl::base::PlannerData data(si);
        const std::vector<Vector3> positions = {{0, 0, 1}, {1, 0.5, 1.5}, {2, 1, 1},
                                                {2, 1, 1}, {3, 3, 0.5},   {-1, 2, 2}};
        const std::vector<int> tags = {0, 0, 1, 2, 0, 0};
        std::vector<ompl::base::State *> states;
        for (std::size_t k = 0; k < positions.size(); ++k)
        {
            ompl::base::State *s = si->allocState();
            s->as<cirrt::MulticopterStateSpace::StateType>()->setFromVectors(positions[k], Vector3(1, 0, 0),
                                                                             Vector3::Zero());
            s->as<cirrt::MulticopterStateSpace::StateType>()->setTime(0.5 * static_cast<double>(k));
            states.push_back(s);
        }
        EXPECT_EQ(data.addStartVertex(ompl::base::PlannerDataVertex(states[0], tags[0])), 0u);
        for (std::size_t k = 1; k < 4; ++k)
            data.addVertex(ompl::base::PlannerDataVertex(states[k], tags[k]));
        EXPECT_EQ(data.addGoalVertex(ompl::base::PlannerDataVertex(states[4], tags[4])), 4u);
        data.addVertex(ompl::base::PlannerDataVertex(states[5], tags[5]));
        data.addEdge(0, 1, ompl::base::PlannerDataEdge(), ompl::base::Cost(0.5));
        data.addEdge(1, 2, ompl::base::PlannerDataEdge(), ompl::base::Cost(0.5));
        data.addEdge(2, 3, ompl::base::PlannerDataEdge(), ompl::base::Cost(0.0));
        data.addEdge(3, 4, ompl::base::PlannerDataEdge(), ompl::base::Cost(1.25));
        data.addEdge(0, 5, ompl::base::PlannerDataEdge(), ompl::base::Cost(2.0));

        const Json j = cirrt::plannerDataToJson(data);
        std::set<std::string> keys;
        for (const auto &item : j.items())
            keys.insert(item.key());
        EXPECT_EQ(keys, (std::set<std::string>{"vertices", "edges", "start", "goal"}));
        ASSERT_EQ(j["vertices"].size(), positions.size());
        for (std::size_t k = 0; k < positions.size(); ++k)
        {
            const Json &v = j["vertices"][k];
            Vector3 expected = positions[k];
            if (dimension == 2)
                expected.z() = 0.0;
            EXPECT_EQ(vec(v["position"]), expected) << k;
            EXPECT_EQ(v["time"].get<double>(), 0.5 * static_cast<double>(k));
            EXPECT_EQ(v["tag"].get<int>(), tags[k]) << k;
        }
        ASSERT_EQ(j["edges"].size(), 5u);
        std::set<std::tuple<unsigned int, unsigned int, double>> edges;
        for (const Json &e : j["edges"])
        {
            ASSERT_EQ(e.size(), 3u);
            edges.insert({e[0].get<unsigned int>(), e[1].get<unsigned int>(), e[2].get<double>()});
        }
        EXPECT_EQ(edges, (std::set<std::tuple<unsigned int, unsigned int, double>>{
                             {0, 1, 0.5}, {1, 2, 0.5}, {2, 3, 0.0}, {3, 4, 1.25}, {0, 5, 2.0}}));
        EXPECT_EQ(j["start"], Json::array({0}));
        EXPECT_EQ(j["goal"], Json::array({4}));
        for (ompl::base::State *s : states)
            si->freeState(s);
    }
    // Not a multicopter space.
    auto plain = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(3));
    expectThrowsNaming([&] { cirrt::plannerDataToJson(ompl::base::PlannerData(plain)); }, "MulticopterStateSpace");
}

TEST_F(TrajectoryIO, BoxSphereAndHullWithTheirFields)
{
    cirrt::World world;
    world.setBounds(Eigen::AlignedBox3d(Vector3(0, 0, -1), Vector3(6, 6, 1)));
    const double yaw = 0.3;
    world.addObstacle(cirrt::ConvexObstacle::box("wall", Vector3(1, 2, 0), Vector3(0.5, 2, 1), Vector3(0, 0, yaw)));
    world.addObstacle(cirrt::ConvexObstacle::sphere("ball", Vector3(3, 4, 0.5), 0.4));
    const std::vector<Vector3> tetrahedron = {{4, 1, 0}, {5, 1, 0}, {4, 2, 0}, {4, 1, 1}};
    world.addObstacle(cirrt::ConvexObstacle::hull("rock", tetrahedron));

    const Json j = cirrt::worldToJson(world);
    EXPECT_EQ(vec(j["bounds"]["min"]), Vector3(0, 0, -1));
    EXPECT_EQ(vec(j["bounds"]["max"]), Vector3(6, 6, 1));
    ASSERT_EQ(j["obstacles"].size(), 3u);

    const Json &box = j["obstacles"][0];
    EXPECT_EQ(box["name"], "wall");
    EXPECT_EQ(box["type"], "box");
    expectNear(vec(box["center"]), Vector3(1, 2, 0), 1e-15, "center");
    expectNear(vec(box["size"]), Vector3(0.5, 2, 1), 1e-15, "size");
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    ASSERT_EQ(box["rotation"].size(), 3u);
    for (int r = 0; r < 3; ++r)
        expectNear(vec(box["rotation"][static_cast<std::size_t>(r)]), R.row(r).transpose(), 1e-12, "rotation row");
    // The rows turn the box frame into the world frame: a corner from them is a corner of the obstacle.
    const Vector3 corner = vec(box["center"]) + R * (0.5 * vec(box["size"]));
    EXPECT_NEAR(world.getObstacle(0).closestPoint(corner).distance, 0.0, 1e-12);

    const Json &ball = j["obstacles"][1];
    EXPECT_EQ(ball["name"], "ball");
    EXPECT_EQ(ball["type"], "sphere");
    EXPECT_EQ(vec(ball["center"]), Vector3(3, 4, 0.5));
    EXPECT_EQ(ball["radius"].get<double>(), 0.4);

    const Json &rock = j["obstacles"][2];
    EXPECT_EQ(rock["name"], "rock");
    EXPECT_EQ(rock["type"], "convex");
    ASSERT_EQ(rock["vertices"].size(), 4u);
    std::set<std::vector<double>> expectedVertices, vertices;
    for (const Vector3 &v : tetrahedron)
        expectedVertices.insert({v.x(), v.y(), v.z()});
    for (const Json &v : rock["vertices"])
        vertices.insert(v.get<std::vector<double>>());
    EXPECT_EQ(vertices, expectedVertices);
    ASSERT_EQ(rock["triangles"].size(), 4u);
    for (const Json &t : rock["triangles"])
    {
        ASSERT_EQ(t.size(), 3u);
        for (const Json &i : t)
        {
            EXPECT_GE(i.get<int>(), 0);
            EXPECT_LT(i.get<int>(), 4);
        }
    }

    cirrt::World unbounded;
    EXPECT_TRUE(cirrt::worldToJson(unbounded)["bounds"].is_null());
    EXPECT_EQ(cirrt::worldToJson(unbounded)["obstacles"], Json::array());
}

TEST_F(TrajectoryIO, PlanFileHoldsTrajectoryWorldTreeAndProblem)
{
    // what plot_plan.py reads: the tunnel problem file, an unsolved plan (no trajectory) and an empty tree
    const std::string cfg = std::string(__FILE__).substr(0, std::string(__FILE__).rfind('/')) +
                            "/../benchmark_configs/tunnel.cfg";
    const cirrt::Problem problem = cirrt::loadProblem(cfg);
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const ompl::base::PlannerData tree(setup.si);
    const nlohmann::json plan = cirrt::planToJson(problem, setup.si, nullptr, "CIRRTstar", false, tree);
    EXPECT_EQ(plan.at("format"), "cirrt.trajectory.v1");
    EXPECT_EQ(plan.at("solved"), false);
    EXPECT_TRUE(plan.at("segments").empty());
    EXPECT_EQ(plan.at("gravity"), nlohmann::json::array({0.0, 0.0, -problem.gravity}));
    EXPECT_EQ(plan.at("world").at("obstacles").size(), problem.world->getObstacleCount());
    EXPECT_TRUE(plan.at("tree").at("vertices").empty());
    EXPECT_EQ(plan.at("problem").at("name"), "tunnel");
    EXPECT_EQ(plan.at("problem").at("start"), nlohmann::json::array({1.0, 2.0, 0.0}));
    EXPECT_EQ(plan.at("problem").at("goal"), nlohmann::json::array({4.0, 5.0, 0.0}));
    EXPECT_EQ(plan.at("problem").at("vehicle_radius"), 0.1);
}

TEST_F(TrajectoryIO, PlanOfALargeWorldNamesItsFileBySizeAndCrc32)
{
    // CRC-32's check value (the IEEE polynomial, as zlib and Python's zlib.crc32): "123456789" -> 0xCBF43926
    const std::string digits = (std::filesystem::temp_directory_path() /
                                ("cirrt_world_crc_" + std::to_string(::getpid()) + ".txt")).string();
    std::ofstream(digits, std::ios::binary) << "123456789";
    const nlohmann::json named = cirrt::worldFileToJson(digits);
    EXPECT_EQ(named.at("bytes"), 9u);
    EXPECT_EQ(named.at("crc32"), 0xCBF43926u);
    EXPECT_EQ(named.at("name"), std::filesystem::path(digits).filename().string());
    EXPECT_THROW(cirrt::worldFileToJson(digits + ".missing"), ompl::Exception);

    // the tunnel's 4 obstacles: written at a limit of 4, named above it (the threshold's boundary)
    const std::string cfg = std::string(__FILE__).substr(0, std::string(__FILE__).rfind('/')) +
                            "/../benchmark_configs/tunnel.cfg";
    const cirrt::Problem problem = cirrt::loadProblem(cfg);
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const ompl::base::PlannerData tree(setup.si);
    const std::size_t n = problem.world->getObstacleCount();
    const nlohmann::json inline_ = cirrt::planToJson(problem, setup.si, nullptr, "CIRRTstar", false, tree, n);
    EXPECT_EQ(inline_.at("world").at("obstacles").size(), n);
    EXPECT_FALSE(inline_.at("world").contains("file"));
    const nlohmann::json plan = cirrt::planToJson(problem, setup.si, nullptr, "CIRRTstar", false, tree, n - 1);
    EXPECT_TRUE(plan.at("world").at("obstacles").is_null());
    EXPECT_EQ(plan.at("world").at("obstacle_count"), n);
    EXPECT_EQ(plan.at("world").at("file"), cirrt::worldFileToJson(problem.worldPath));
    EXPECT_EQ(plan.at("world").at("file").at("name"), "tunnel.yaml");
    // read back against the world file: the same passes, another size or CRC-32 is refused naming the key
    EXPECT_NO_THROW(cirrt::checkPlanWorldFile(plan, problem.worldPath, "plan.json"));
    EXPECT_NO_THROW(cirrt::checkPlanWorldFile(inline_, digits, "plan.json"));  // holds its obstacles
    const auto refusal = [&](const nlohmann::json &p) { return cirrt_test::errorOf([&] { cirrt::checkPlanWorldFile(p, problem.worldPath, "plan.json"); }); };
    nlohmann::json other = plan;
    other["world"]["file"]["crc32"] = plan["world"]["file"]["crc32"].get<std::uint64_t>() ^ 1u;
    EXPECT_NE(refusal(other).find("plan.json: key 'world.file.crc32': the plan was made in a world file of"),
              std::string::npos)
        << refusal(other);
    other = plan;
    other["world"]["file"]["bytes"] = 1;
    EXPECT_NE(refusal(other).find("key 'world.file.bytes'"), std::string::npos);
    other["world"]["file"]["bytes"] = "many";
    EXPECT_NE(refusal(other).find("key 'world.file.bytes': expected a non-negative integer, got \"many\""),
              std::string::npos);
    EXPECT_THROW(cirrt::checkPlanWorldFile(plan, digits, "plan.json"), ompl::Exception);
    // a problem whose world is not a file, even against a malformed "file" key: refused with ompl::Exception
    EXPECT_NE(cirrt_test::errorOf([&] { cirrt::checkPlanWorldFile(plan, "", "plan.json"); })
                  .find("names the world file \"tunnel.yaml\", but the problem's world is not read from a file"),
              std::string::npos);
    other["world"]["file"] = 5;
    EXPECT_THROW(cirrt::checkPlanWorldFile(other, "", "plan.json"), ompl::Exception);
    std::filesystem::remove(digits);
}
