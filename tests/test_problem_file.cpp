// Tests of the problem files (INI, read with boost::program_options): the shipped benchmark problems, the
// defaults, the [planner] rules of OMPL.app, and every kind of bad input.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/ProblemSetup.h"

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Exception.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using cirrt::Problem;
using cirrt::ProblemFileError;
using Eigen::Vector3d;

namespace
{
    namespace fs = std::filesystem;

    /** The shipped benchmark configurations, found from this file's directory. */
    std::string benchmarkConfig(const std::string &name)
    {
        return (fs::path(__FILE__).parent_path() / ".." / "benchmark_configs" / name).lexically_normal().string();
    }

    /** A scratch directory with the worlds the test files use. */
    fs::path scratchDirectory()
    {
        // one directory per process and test: CTest runs the tests in parallel, and other builds may too
        const auto *test = ::testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir =
            fs::path(::testing::TempDir()) / ("cirrt_problem_file_test." + std::to_string(getpid()) + "." +
                                              (test != nullptr ? std::string(test->name()) : std::string("global")));
        fs::create_directories(dir);
        std::ofstream(dir / "walls.yaml") << "bounds: {min: [0, 0, -1], max: [6, 6, 1]}\n"
                                             "obstacles:\n"
                                             "  - name: back_wall\n"
                                             "    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0]}\n"
                                             "  - name: bottom_wall\n"
                                             "    box: {center: [2.5, 1.25, 0.0], size: [4.0, 0.5, 2.0]}\n";
        std::ofstream(dir / "nobounds.yaml") << "obstacles:\n  - sphere: {center: [3, 3, 0], radius: 0.5}\n";
        std::ofstream(dir / "broken.yaml") << "obstacles:\n  - box: {center: [0, 0], size: [1, 1, 1]}\n";
        return dir;
    }

    std::string write(const std::string &name, const std::string &text)
    {
        const fs::path path = scratchDirectory() / name;
        std::ofstream(path) << text;
        return path.string();
    }

    using Lines = std::vector<std::pair<std::string, std::string>>;

    /** A valid 3D [problem] section with the keys in \e set changed or added and those in \e remove left out,
        then \e tail (more lines or sections). */
    std::string problemText(const Lines &set, const std::vector<std::string> &remove = {}, const std::string &tail = "")
    {
        Lines lines = {{"world", "walls.yaml"}, {"start.x", "1"}, {"start.y", "2"}, {"start.z", "0"},
                       {"goal.x", "4"},         {"goal.y", "5"},  {"goal.z", "0"}};
        for (const auto &[key, value] : set)
        {
            bool found = false;
            for (auto &line : lines)
                if (line.first == key)
                {
                    line.second = value;
                    found = true;
                }
            if (!found)
                lines.emplace_back(key, value);
        }
        std::string text = "[problem]\n";
        for (const auto &[key, value] : lines)
            if (std::find(remove.begin(), remove.end(), key) == remove.end())
                text += key + " = " + value + "\n";
        return text + tail;
    }

    void expectMentions(const std::string &message, const std::vector<std::string> &parts)
    {
        for (const auto &part : parts)
            EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
}  // namespace

TEST(ProblemFile, LoadsTheTunnel)
{
    const std::string path = benchmarkConfig("tunnel.cfg");
    const Problem p = cirrt::loadProblem(path);
    EXPECT_EQ(p.source, path);
    EXPECT_EQ(p.name, "tunnel");
    EXPECT_EQ(p.worldPath, benchmarkConfig("tunnel.yaml"));
    ASSERT_TRUE(p.world);
    ASSERT_EQ(p.world->getObstacleCount(), 3u);
    EXPECT_EQ(p.world->getObstacle(0).getName(), "back_wall");
    EXPECT_EQ(p.world->getObstacle(1).getName(), "bottom_wall");
    EXPECT_EQ(p.world->getObstacle(2).getName(), "top_wall");
    EXPECT_EQ(p.world->getObstacle(2).getCenter(), Vector3d(2.5, 2.75, 0.0));
    EXPECT_EQ(p.dimension, 2u);
    EXPECT_EQ(p.start.position, Vector3d(1, 2, 0));
    EXPECT_EQ(p.goal.position, Vector3d(4, 5, 0));
    EXPECT_EQ(p.start.velocity, Vector3d::Zero());
    EXPECT_EQ(p.start.acceleration, Vector3d::Zero());
    EXPECT_EQ(p.goal.velocity, Vector3d::Zero());
    EXPECT_EQ(p.goal.acceleration, Vector3d::Zero());
    EXPECT_EQ(p.volumeMin, Vector3d(0, 0, 0));
    EXPECT_EQ(p.volumeMax, Vector3d(6, 6, 0));  // z is 0 in 2D
    EXPECT_EQ(p.velocityMax, 3.0);
    EXPECT_EQ(p.accelerationMax, 5.0);
    EXPECT_EQ(p.vehicleRadius, 0.1);
    EXPECT_EQ(p.thrustMin, 5.0);
    EXPECT_EQ(p.thrustMax, 30.0);
    EXPECT_EQ(p.rateMax, 20.0);
    EXPECT_EQ(p.timeHorizon, 10.0);
    EXPECT_EQ(p.restitution, 0.43);
    EXPECT_EQ(p.kappa, 0.2);
    EXPECT_EQ(p.maxNormalSpeed, 6.5);
    EXPECT_EQ(p.gravity, 9.81);
    EXPECT_EQ(p.contactTimeTolerance, 1e-3);
    EXPECT_EQ(p.timeLimit, 1.0);
    EXPECT_EQ(p.memLimit, 1000.0);
    EXPECT_EQ(p.runCount, 50u);
    EXPECT_EQ(p.output, "");
    ASSERT_EQ(p.planners.size(), 13u);
    EXPECT_EQ(p.planners[0].type, "cirrtstar");
    EXPECT_EQ(p.planners[1].type, "cerrtstar");
    for (const auto &planner : p.planners)
    {
        EXPECT_EQ(planner.name, "");
        EXPECT_TRUE(planner.parameters.empty());
        EXPECT_GT(planner.line, 0);
    }

    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(p);
    EXPECT_EQ(setup.space->getSpatialDimension(), 2u);
    EXPECT_EQ(setup.space->getTimeHorizon(), 10.0);
    EXPECT_EQ(setup.space->getPositionBounds().low, std::vector<double>({0, 0}));
    EXPECT_EQ(setup.space->getPositionBounds().high, std::vector<double>({6, 6}));
    EXPECT_EQ(setup.space->getVelocityBounds().high, std::vector<double>({3, 3}));
    EXPECT_EQ(setup.space->getAccelerationBounds().low, std::vector<double>({-5, -5}));
    EXPECT_TRUE(setup.si->isSetup());
    EXPECT_EQ(setup.si->getMotionValidator(), setup.motionValidator);
    EXPECT_EQ(setup.si->getStateValidityChecker(), setup.validityChecker);
    EXPECT_EQ(setup.detector->getVehicleRadius(), 0.1);
    EXPECT_EQ(setup.detector->getTimeTolerance(), 1e-3);
    EXPECT_EQ(setup.inputs.getMinThrust(), 5.0);
    EXPECT_EQ(setup.inputs.getMaxThrust(), 30.0);
    EXPECT_EQ(setup.inputs.getMaxBodyRate(), 20.0);
    EXPECT_EQ(setup.inputs.getMinSectionDuration(), 0.002);
    EXPECT_EQ(setup.inputs.getGravity(), Vector3d(0, 0, -9.81));
    EXPECT_EQ(setup.motionValidator->getInputFeasibilityChecker().getMaxThrust(), 30.0);

    ASSERT_EQ(setup.pdef->getStartStateCount(), 1u);
    const auto *start = setup.pdef->getStartState(0)->as<cirrt::MulticopterStateSpace::StateType>();
    EXPECT_EQ(start->position3(), Vector3d(1, 2, 0));
    EXPECT_EQ(start->getTime(), 0.0);
    EXPECT_TRUE(setup.si->isValid(start));
    const auto goal = setup.pdef->getGoal()->as<ompl::base::GoalState>();
    ASSERT_NE(goal, nullptr);
    const auto *goalState = goal->getState()->as<cirrt::MulticopterStateSpace::StateType>();
    EXPECT_EQ(goalState->position3(), Vector3d(4, 5, 0));
    EXPECT_EQ(goalState->getTime(), 10.0);
    EXPECT_TRUE(setup.si->isValid(goalState));
    EXPECT_TRUE(goal->isSatisfied(goalState));
}

TEST(ProblemFile, LoadsTheGapAndTheGapIsPassable)
{
    const Problem p = cirrt::loadProblem(benchmarkConfig("gap.cfg"));
    EXPECT_EQ(p.name, "gap");
    ASSERT_EQ(p.world->getObstacleCount(), 2u);
    EXPECT_EQ(p.world->getObstacle(0).getName(), "central_wall");
    EXPECT_EQ(p.world->getObstacle(1).getName(), "back_wall");
    EXPECT_EQ(p.dimension, 2u);
    EXPECT_EQ(p.start.position, Vector3d(1, 1, 0));
    EXPECT_EQ(p.goal.position, Vector3d(1, 3, 0));
    EXPECT_EQ(p.volumeMin, Vector3d(0, 0, 0));
    EXPECT_EQ(p.volumeMax, Vector3d(6, 4, 0));
    EXPECT_EQ(p.velocityMax, 3.0);
    EXPECT_EQ(p.accelerationMax, 5.0);
    EXPECT_EQ(p.vehicleRadius, 0.1);
    EXPECT_EQ(p.thrustMin, 5.0);
    EXPECT_EQ(p.thrustMax, 30.0);
    EXPECT_EQ(p.rateMax, 20.0);
    EXPECT_EQ(p.timeHorizon, 10.0);
    EXPECT_EQ(p.restitution, 0.43);
    EXPECT_EQ(p.kappa, 0.2);
    EXPECT_EQ(p.maxNormalSpeed, 6.5);
    EXPECT_EQ(p.runCount, 50u);
    ASSERT_EQ(p.planners.size(), 13u);
    EXPECT_EQ(p.planners[0].type, "cirrtstar");
    EXPECT_EQ(p.planners[1].type, "cerrtstar");

    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(p);
    EXPECT_TRUE(setup.si->isValid(setup.pdef->getStartState(0)));
    EXPECT_EQ(setup.si->getMotionValidator(), setup.motionValidator);

    // Straight through the middle of the gap, from rest below the wall to rest above it in 2 s: valid.
    ompl::base::ScopedState<cirrt::MulticopterStateSpace> below(setup.space), above(setup.space);
    below->setFromVectors(Vector3d(5, 1, 0), Vector3d::Zero(), Vector3d::Zero());
    below->setTime(0.0);
    above->setFromVectors(Vector3d(5, 3, 0), Vector3d::Zero(), Vector3d::Zero());
    above->setTime(2.0);
    EXPECT_TRUE(setup.si->isValid(below.get()));
    EXPECT_TRUE(setup.si->isValid(above.get()));
    EXPECT_TRUE(setup.si->checkMotion(below.get(), above.get()));
    // The same across the central wall is not.
    below->position() << 2, 1;
    above->position() << 2, 3;
    const cirrt::MotionCheck blocked = setup.motionValidator->check(below.get(), above.get());
    EXPECT_FALSE(blocked.valid);
    EXPECT_EQ(blocked.collision.status, cirrt::CollisionStatus::Contact);
    EXPECT_EQ(blocked.collision.contact.obstacle, 0u);
    // Flying into the back wall at 2 m/s along +x: a contact the collision model survives.
    below->setFromVectors(Vector3d(4.5, 1, 0), Vector3d::Zero(), Vector3d::Zero());
    above->setFromVectors(Vector3d(5.9, 1, 0), Vector3d(2, 0, 0), Vector3d::Zero());
    above->setTime(1.2);
    const cirrt::MotionCheck bounce = setup.motionValidator->check(below.get(), above.get());
    EXPECT_EQ(bounce.collision.status, cirrt::CollisionStatus::Contact);
    EXPECT_EQ(bounce.collision.contact.obstacle, 1u);
    EXPECT_TRUE(bounce.survivable);
}

TEST(ProblemFile, DefaultsApplyWhenKeysAreUnset)
{
    // Only the required keys, with CRLF line ends and comments; the volume is the world's bounds.
    const std::string path = write("defaults.cfg",
                                   "# only what is required\r\n[problem]\r\nworld = walls.yaml # the world\r\n"
                                   "start.x=1\r\nstart.y=2\r\nstart.z=0.5\r\ngoal.x=4\r\ngoal.y=5\r\ngoal.z=-0.5\r\n");
    const Problem p = cirrt::loadProblem(path);
    const Problem d;  // the documented defaults
    EXPECT_EQ(p.name, "defaults");
    EXPECT_EQ(p.worldPath, (scratchDirectory() / "walls.yaml").lexically_normal().string());
    EXPECT_EQ(p.dimension, 3u);
    EXPECT_EQ(p.start.position, Vector3d(1, 2, 0.5));
    EXPECT_EQ(p.goal.position, Vector3d(4, 5, -0.5));
    EXPECT_EQ(p.start.velocity, Vector3d::Zero());
    EXPECT_EQ(p.goal.acceleration, Vector3d::Zero());
    EXPECT_EQ(p.volumeMin, Vector3d(0, 0, -1));
    EXPECT_EQ(p.volumeMax, Vector3d(6, 6, 1));
    EXPECT_EQ(p.velocityMax, 10.0);
    EXPECT_EQ(p.accelerationMax, 20.0);
    EXPECT_EQ(p.vehicleRadius, 0.0);
    EXPECT_EQ(p.thrustMin, 5.0);
    EXPECT_EQ(p.thrustMax, 30.0);
    EXPECT_EQ(p.rateMax, 20.0);
    EXPECT_EQ(p.restitution, 0.43);
    EXPECT_EQ(p.kappa, 0.2);
    EXPECT_EQ(p.maxNormalSpeed, 6.5);
    EXPECT_EQ(p.timeHorizon, 10.0);
    EXPECT_EQ(p.gravity, 9.81);
    EXPECT_EQ(p.contactTimeTolerance, 1e-3);
    EXPECT_EQ(p.timeLimit, 1.0);
    EXPECT_EQ(p.memLimit, 1000.0);
    EXPECT_EQ(p.runCount, 10u);
    EXPECT_EQ(p.output, "");
    EXPECT_TRUE(p.planners.empty());
    EXPECT_EQ(p.velocityMax, d.velocityMax);
    EXPECT_EQ(p.runCount, d.runCount);

    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(p);
    EXPECT_EQ(setup.space->getSpatialDimension(), 3u);
    EXPECT_EQ(setup.space->getPositionBounds().low, std::vector<double>({0, 0, -1}));
    EXPECT_EQ(setup.space->getVelocityBounds().high, std::vector<double>({10, 10, 10}));
    EXPECT_EQ(setup.detector->getVehicleRadius(), 0.0);
}

TEST(ProblemFile, ParsesTextAndTakesPartialVolumesAndInfiniteLimits)
{
    // parseProblem resolves the world against the base directory; a partial volume takes the rest from the
    // world's bounds; 2D ignores volume z and accepts zero z components; thrust and rate limits may be inf.
    const std::string text = problemText({{"name", "inline problem"},
                                          {"dimension", "2"},
                                          {"start.z", "0"},
                                          {"goal.vz", "0.0"},
                                          {"volume.min.x", "0.5"},
                                          {"volume.max.y", "5.5"},
                                          {"volume.min.z", "7"},
                                          {"vehicle.thrust.max", "inf"},
                                          {"vehicle.rate.max", "+inf"},
                                          {"collision.max_normal_speed", "inf"},
                                          {"gravity", "+9.8"},
                                          {"time_horizon", "4e1"}},
                                         {"goal.z"}, "[benchmark]\noutput = results/tunnel\n");
    const Problem p = cirrt::parseProblem(text, "inline.cfg", scratchDirectory().string());
    EXPECT_EQ(p.name, "inline problem");
    EXPECT_EQ(p.source, "inline.cfg");
    EXPECT_EQ(p.dimension, 2u);
    EXPECT_EQ(p.volumeMin, Vector3d(0.5, 0, 0));
    EXPECT_EQ(p.volumeMax, Vector3d(6, 5.5, 0));
    EXPECT_EQ(p.thrustMax, std::numeric_limits<double>::infinity());
    EXPECT_EQ(p.rateMax, std::numeric_limits<double>::infinity());
    EXPECT_EQ(p.maxNormalSpeed, std::numeric_limits<double>::infinity());
    EXPECT_EQ(p.gravity, 9.8);
    EXPECT_EQ(p.timeHorizon, 40.0);
    EXPECT_EQ(p.output, "results/tunnel");
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(p);
    EXPECT_EQ(setup.inputs.getMaxThrust(), std::numeric_limits<double>::infinity());
    EXPECT_EQ(setup.inputs.getGravity(), Vector3d(0, 0, -9.8));
    EXPECT_EQ(setup.space->getPositionBounds().low, std::vector<double>({0.5, 0}));
    EXPECT_EQ(setup.space->getTimeHorizon(), 40.0);
}

TEST(ProblemFile, PlannersFollowOmplAppRules)
{
    const std::string text = problemText({}, {},
                                         "[planner]\n"   // line 9
                                         "cirrtstar=\n"  // 10
                                         "cirrtstar.collision_inclusive=0\n"
                                         "cirrtstar.name=CE\n");
    const Problem p = cirrt::parseProblem(text, "planners.cfg", scratchDirectory().string());
    ASSERT_EQ(p.planners.size(), 1u);
    EXPECT_EQ(p.planners[0].type, "cirrtstar");
    EXPECT_EQ(p.planners[0].name, "CE");
    ASSERT_EQ(p.planners[0].parameters.size(), 1u);
    EXPECT_EQ(p.planners[0].parameters[0].name, "collision_inclusive");
    EXPECT_EQ(p.planners[0].parameters[0].value, "0");
    EXPECT_EQ(p.planners[0].line, 10);
    EXPECT_EQ(p.planners[0].parameters[0].line, 11);

    // A type listed twice: parameters go to the latest declaration before them; types are lower-cased.
    const std::string twice = problemText({}, {},
                                          "[planner]\n"
                                          "RRTConnect =\n"                  // 10
                                          "rrtconnect.range = 0.5\n"        // 11
                                          "cirrtstar=\n"                    // 12
                                          "RRTConnect = ignored value\n"    // 13
                                          "RRTconnect.range = 1.5 # far\n"  // 14
                                          "rrtconnect.name = RRTConnect 1.5\n"
                                          "cirrtstar.goal_bias = 0.1\n");  // 16
    const Problem q = cirrt::parseProblem(twice, "twice.cfg", scratchDirectory().string());
    ASSERT_EQ(q.planners.size(), 3u);
    EXPECT_EQ(q.planners[0].type, "rrtconnect");
    EXPECT_EQ(q.planners[0].line, 10);
    EXPECT_EQ(q.planners[0].name, "");
    EXPECT_EQ(q.planners[0].parameters, (std::vector<cirrt::PlannerParameter>{{"range", "0.5", 11}}));
    EXPECT_EQ(q.planners[1].type, "cirrtstar");
    EXPECT_EQ(q.planners[1].parameters, (std::vector<cirrt::PlannerParameter>{{"goal_bias", "0.1", 16}}));
    EXPECT_EQ(q.planners[2].type, "rrtconnect");
    EXPECT_EQ(q.planners[2].line, 13);
    EXPECT_EQ(q.planners[2].name, "RRTConnect 1.5");
    EXPECT_EQ(q.planners[2].parameters, (std::vector<cirrt::PlannerParameter>{{"range", "1.5", 14}}));
}

namespace
{
    struct BadFile
    {
        const char *file;
        std::string text;
        std::vector<std::string> mustMention;
    };
}  // namespace

TEST(ProblemFile, BadFilesNameFileKeyAndValue)
{
    const std::vector<BadFile> cases = {
        {"unknown_key.cfg", problemText({{"start.q", "1.5"}}), {"line 9", "start.q", "1.5", "unknown key"}},
        {"bad_number.cfg", problemText({{"velocity.max", "fast"}}), {"line 9", "velocity.max", "'fast'", "number"}},
        {"trailing.cfg", problemText({{"start.y", "2m"}}), {"line 4", "start.y", "'2m'", "number"}},
        {"nan.cfg", problemText({{"vehicle.radius", "nan"}}), {"vehicle.radius", "'nan'", "finite"}},
        {"inf.cfg", problemText({{"time_horizon", "inf"}}), {"time_horizon", "'inf'", "finite"}},
        {"negative_inf.cfg", problemText({{"vehicle.thrust.max", "-inf"}}), {"vehicle.thrust.max", "'-inf'"}},
        {"dimension.cfg", problemText({{"dimension", "4"}}), {"line 9", "dimension", "'4'", "2 or 3"}},
        {"dimension_real.cfg", problemText({{"dimension", "3.0"}}), {"dimension", "'3.0'", "2 or 3"}},
        {"missing_world.cfg", problemText({{"world", "nowhere.yaml"}}), {"line 2", "world", "nowhere.yaml"}},
        {"directory_world.cfg", problemText({{"world", "."}}), {"world", "directory"}},
        {"no_world.cfg", problemText({}, {"world"}), {"world", "missing"}},
        {"no_start_x.cfg", problemText({}, {"start.x"}), {"start.x", "missing"}},
        {"no_goal_z.cfg", problemText({}, {"goal.z"}), {"goal.z", "missing"}},
        {"start_in_wall.cfg", problemText({{"start.x", "0.25"}}), {"start", "(0.25, 2, 0)", "back_wall"}},
        {"start_near_wall.cfg",
         problemText({{"start.y", "1.55"}, {"vehicle.radius", "0.1"}}),
         {"start", "1.55", "bottom_wall", "radius 0.1"}},
        {"goal_out_of_volume.cfg", problemText({{"goal.x", "7"}}), {"goal", "(7, 5, 0)", "volume"}},
        {"goal_out_of_world.cfg",
         problemText({{"goal.z", "0.95"}, {"vehicle.radius", "0.1"}, {"volume.max.z", "2"}}),
         {"goal", "0.95", "world's bounds", "radius 0.1"}},
        {"start_too_fast.cfg", problemText({{"start.vy", "-12"}}), {"start", "velocity", "-12", "velocity.max"}},
        {"goal_too_much_thrust.cfg",
         problemText({{"goal.az", "25"}, {"acceleration.max", "50"}}),
         {"goal", "thrust", "34.81", "vehicle.thrust.max"}},
        {"start_acceleration.cfg", problemText({{"start.ax", "21"}}), {"start", "acceleration", "21"}},
        {"planar_z.cfg", problemText({{"dimension", "2"}, {"start.z", "1"}}), {"line 5", "start.z", "'1'", "2D"}},
        {"planar_az.cfg", problemText({{"dimension", "2"}, {"goal.az", "-2"}}), {"goal.az", "'-2'", "2D"}},
        {"duplicate.cfg", problemText({}, {}, "start.x = 3\n"), {"line 9", "start.x", "'3'", "twice", "line 3"}},
        {"thrust_order.cfg", problemText({{"vehicle.thrust.min", "40"}}), {"vehicle.thrust.min", "40", "30", "exceed"}},
        {"goal_velocity_word.cfg", problemText({{"goal.velocity", "maybe"}}), {"goal.velocity", "'maybe'", "free"}},
        {"goal_free_with_value.cfg",
         problemText({{"goal.acceleration", "free"}, {"goal.ay", "1"}}),
         {"goal.ay", "'1'", "free", "remove"}},
        {"goal_tolerance.cfg", problemText({{"goal.tolerance", "-0.1"}}), {"goal.tolerance", "'-0.1'", "negative"}},
        {"goal_threshold_zero.cfg", problemText({{"goal.threshold", "0"}}), {"goal.threshold", "'0'", "volume"}},
        {"goal_threshold_zero_fixed.cfg",
         problemText({{"goal.threshold", "0"}, {"goal.tolerance", "0.2"}, {"goal.velocity", "free"}}),
         {"goal.threshold", "goal.acceleration = free"}},
        {"jerk_min_positive.cfg", problemText({{"vehicle.jerk.min.x", "0.5"}}), {"vehicle.jerk.min.x", "'0.5'"}},
        {"jerk_max_negative.cfg", problemText({{"vehicle.jerk.max.y", "-1"}}), {"vehicle.jerk.max.y", "positive"}},
        {"jerk_infinite.cfg", problemText({{"vehicle.jerk.max.x", "inf"}}), {"vehicle.jerk.max.x", "'inf'", "finite"}},
        {"jerk_planar_z.cfg",
         problemText({{"dimension", "2"}, {"vehicle.jerk.max.z", "1"}}),
         {"vehicle.jerk.max.z", "'1'", "2D"}},
        {"sampling_outside.cfg", problemText({{"sampling.min.x", "-1"}}), {"sampling.min.x", "'-1'", "volume"}},
        {"sampling_order.cfg",
         problemText({{"sampling.min.y", "4"}, {"sampling.max.y", "3"}}),
         {"sampling.max.y", "(3)", "below"}},
        {"unknown_section.cfg",
         problemText({}, {}, "[vehicle]\nmass = 1\n"),
         {"line 9", "[vehicle]", "unknown section"}},
        {"empty_unknown_section.cfg", problemText({}, {}, "[Problem]\n"), {"line 9", "[Problem]"}},
        {"outside_section.cfg",
         "world = walls.yaml\n" + problemText({}, {"world"}),
         {"line 1", "world", "walls.yaml", "outside any section"}},
        {"syntax.cfg", problemText({}, {}, "just words\n"), {"line 9", "just words"}},
        {"empty_key.cfg", problemText({}, {}, " = 3\n"), {"line 9", "missing key"}},
        {"gravity.cfg", problemText({{"gravity", "-9.81"}}), {"gravity", "'-9.81'", "positive"}},
        {"horizon.cfg", problemText({{"time_horizon", "0"}}), {"time_horizon", "'0'", "positive"}},
        {"velocity.cfg", problemText({{"velocity.max", "-1"}}), {"velocity.max", "'-1'", "positive"}},
        {"acceleration.cfg", problemText({{"acceleration.max", "0"}}), {"acceleration.max", "'0'", "positive"}},
        {"radius.cfg", problemText({{"vehicle.radius", "-0.1"}}), {"vehicle.radius", "'-0.1'", "negative"}},
        {"thrust_min.cfg", problemText({{"vehicle.thrust.min", "-1"}}), {"vehicle.thrust.min", "'-1'"}},
        {"rate.cfg", problemText({{"vehicle.rate.max", "0"}}), {"vehicle.rate.max", "'0'", "positive"}},
        {"restitution.cfg",
         problemText({{"collision.restitution", "1.5"}}),
         {"collision.restitution", "'1.5'", "[0, 1]"}},
        {"kappa.cfg", problemText({{"collision.kappa", "-0.2"}}), {"collision.kappa", "'-0.2'"}},
        {"clearance.cfg", problemText({{"vehicle.clearance", "-0.05"}}), {"vehicle.clearance", "'-0.05'", "negative"}},
        {"clearance_inf.cfg", problemText({{"vehicle.clearance", "inf"}}), {"vehicle.clearance", "'inf'"}},
        {"min_normal_speed.cfg",
         problemText({{"collision.min_normal_speed", "-0.5"}}),
         {"collision.min_normal_speed", "'-0.5'", "negative"}},
        {"min_above_max.cfg",
         problemText({{"collision.min_normal_speed", "7"}}),
         {"collision.min_normal_speed", "(7)", "must not exceed collision.max_normal_speed (6.5)"}},
        {"tolerance.cfg", problemText({{"collision.time_tolerance", "0"}}), {"collision.time_tolerance", "'0'"}},
        {"volume_order.cfg", problemText({{"volume.min.x", "6"}}), {"line 9", "volume.min.x", "6", "below"}},
        {"volume_no_bounds.cfg", problemText({{"world", "nobounds.yaml"}}), {"volume.min.x", "missing", "bounds"}},
        {"volume_z_no_bounds.cfg",
         problemText({{"world", "nobounds.yaml"},
                      {"volume.min.x", "0"},
                      {"volume.min.y", "0"},
                      {"volume.max.x", "6"},
                      {"volume.max.y", "6"},
                      {"volume.min.z", "-1"}}),
         {"volume.max.z", "missing"}},
        {"empty_name.cfg", problemText({{"name", ""}}), {"line 9", "name", "empty"}},
        {"run_count.cfg", problemText({}, {}, "[benchmark]\nrun_count = 2.5\n"), {"line 10", "run_count", "'2.5'"}},
        {"run_count_zero.cfg", problemText({}, {}, "[benchmark]\nrun_count = 0\n"), {"run_count", "'0'"}},
        {"time_limit.cfg", problemText({}, {}, "[benchmark]\ntime_limit = -1\n"), {"time_limit", "'-1'"}},
        {"benchmark_key.cfg", problemText({}, {}, "[benchmark]\nruns = 5\n"), {"line 10", "runs", "'5'", "unknown"}},
        {"planner_first.cfg",
         problemText({}, {}, "[planner]\nrrt.range = 0.5\n"),
         {"line 10", "rrt.range", "0.5", "before"}},
        {"planner_twice.cfg",
         problemText({}, {}, "[planner]\nrrt=\nrrt.range = 0.5\nrrt.range = 0.7\n"),
         {"line 12", "rrt.range", "0.7", "twice", "line 11"}},
        {"planner_name.cfg",
         problemText({}, {}, "[planner]\nrrt=\nrrt.name = A\nrrt.name = B\n"),
         {"line 12", "rrt.name", "'B'", "twice"}},
        {"planner_dot.cfg", problemText({}, {}, "[planner]\nrrt.=1\n"), {"line 10", "rrt.", "1"}},
    };
    for (const auto &c : cases)
    {
        const std::string path = write(c.file, c.text);
        try
        {
            cirrt::makeProblemSetup(cirrt::loadProblem(path));
            ADD_FAILURE() << c.file << ": no exception";
        }
        catch (const ProblemFileError &e)
        {
            SCOPED_TRACE(c.file);
            expectMentions(e.what(), c.mustMention);
            expectMentions(e.what(), {path});
        }
    }
}

TEST(ProblemFile, MissingFilesAndBadWorlds)
{
    const std::string missing = (scratchDirectory() / "none.cfg").string();
    try
    {
        cirrt::loadProblem(missing);
        FAIL() << "no exception";
    }
    catch (const ProblemFileError &e)
    {
        expectMentions(e.what(), {missing});
    }
    // World errors propagate from World::load and name the world file.
    const std::string path = write("broken_world.cfg", problemText({{"world", "broken.yaml"}}));
    try
    {
        cirrt::loadProblem(path);
        FAIL() << "no exception";
    }
    catch (const ProblemFileError &e)
    {
        FAIL() << "a world error is World's: " << e.what();
    }
    catch (const ompl::Exception &e)
    {
        expectMentions(e.what(), {"broken.yaml", "box.center"});
    }
    // ProblemFileError is an ompl::Exception.
    EXPECT_THROW(cirrt::parseProblem("[problem]\nworld=\n", "x.cfg", ""), ompl::Exception);
}
