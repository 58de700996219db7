// trajectoryToJson(), trajectoryFromJson() with its key-naming checks, and vectorToJson().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/TrajectoryJson.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace
{
    using Json = nlohmann::json;

    std::string describe(const Json &value)
    {
        std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        if (text.size() > 40)
            text = text.substr(0, 37) + "...";
        return text;
    }

    /** Numbers in messages: 17 digits, the double exactly. */
    std::string format(double value)
    {
        return cirrt::formatNumber(value, 17);
    }

    /** Throws the reader's exception for the key \e path. */
    [[noreturn]] void fail(const std::string &path, const std::string &message)
    {
        throw ompl::Exception("trajectoryFromJson: " + path + ": " + message);
    }

    /** \e object[\e key], which must exist; \e path names the object ("" at the top). */
    const Json &member(const Json &object, const char *key, const std::string &path)
    {
        const std::string name = path.empty() ? std::string(key) : path + "." + key;
        const auto it = object.find(key);
        if (it == object.end())
            fail(name, "missing");
        return *it;
    }

    std::string keyPath(const char *key, const std::string &path)
    {
        return path.empty() ? std::string(key) : path + "." + key;
    }

    double readNumber(const Json &value, const std::string &path)
    {
        if (!value.is_number())
            fail(path, "must be a number, got " + describe(value));
        const double x = value.get<double>();
        if (!std::isfinite(x))
            fail(path, "must be finite, got " + describe(value));
        return x;
    }

    double readNumber(const Json &object, const char *key, const std::string &path)
    {
        return readNumber(member(object, key, path), keyPath(key, path));
    }

    Eigen::Vector3d readVector(const Json &value, const std::string &path)
    {
        if (!value.is_array() || value.size() != 3)
            fail(path, "must be an array of 3 numbers, got " + describe(value));
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i)
            v[i] = readNumber(value[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]");
        return v;
    }

    Eigen::Vector3d readVector(const Json &object, const char *key, const std::string &path)
    {
        return readVector(member(object, key, path), keyPath(key, path));
    }

    const Json &readArray(const Json &object, const char *key, const std::string &path)
    {
        const Json &value = member(object, key, path);
        if (!value.is_array())
            fail(keyPath(key, path), "must be an array, got " + describe(value));
        return value;
    }

    void requireObject(const Json &value, const std::string &path)
    {
        if (!value.is_object())
            fail(path.empty() ? std::string("document") : path, "must be an object, got " + describe(value));
    }

    bool readBool(const Json &object, const char *key, const std::string &path)
    {
        const Json &value = member(object, key, path);
        if (!value.is_boolean())
            fail(keyPath(key, path), "must be true or false, got " + describe(value));
        return value.get<bool>();
    }

    std::string readString(const Json &object, const char *key, const std::string &path)
    {
        const Json &value = member(object, key, path);
        if (!value.is_string())
            fail(keyPath(key, path), "must be a string, got " + describe(value));
        return value.get<std::string>();
    }

    bool agree(double a, double b, double tolerance)
    {
        return std::abs(a - b) <= tolerance * std::max({1.0, std::abs(a), std::abs(b)});
    }

    /** Segment data as read, before the primitive is built. */
    struct SegmentRecord
    {
        double t0, t1;
        Eigen::Vector3d p0, v0, a0, p1, v1, a1;
        cirrt::MinimumJerkPrimitive::Coefficients coefficients;
        bool endsInCollision;
    };

    SegmentRecord readSegment(const Json &value, const std::string &path, unsigned int dimension)
    {
        requireObject(value, path);
        SegmentRecord r;
        r.t0 = readNumber(value, "t0", path);
        r.t1 = readNumber(value, "t1", path);
        if (!(r.t1 > r.t0))
            fail(path + ".t1", "must be greater than t0 (" + format(r.t0) + "), got " + format(r.t1));
        const char *keys[6] = {"p0", "v0", "a0", "p1", "v1", "a1"};
        Eigen::Vector3d *targets[6] = {&r.p0, &r.v0, &r.a0, &r.p1, &r.v1, &r.a1};
        for (int k = 0; k < 6; ++k)
        {
            *targets[k] = readVector(value, keys[k], path);
            if (dimension == 2 && (*targets[k])[2] != 0.0)
                fail(keyPath(keys[k], path) + "[2]",
                     "must be 0 in a planar state space, got " + format((*targets[k])[2]));
        }
        const Json &c = member(value, "coefficients", path);
        const std::string cPath = path + ".coefficients";
        if (!c.is_array() || c.size() != 3)
            fail(cPath, "must be an array of 3 arrays of 6 numbers, got " + describe(c));
        for (std::size_t i = 0; i < 3; ++i)
        {
            const std::string rowPath = cPath + "[" + std::to_string(i) + "]";
            if (!c[i].is_array() || c[i].size() != 6)
                fail(rowPath, "must be an array of 6 numbers, got " + describe(c[i]));
            for (std::size_t k = 0; k < 6; ++k)
                r.coefficients(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
                    readNumber(c[i][k], rowPath + "[" + std::to_string(k) + "]");
        }
        r.endsInCollision = readBool(value, "ends_in_collision", path);
        return r;
    }

    /** Throws unless the primitive's position polynomial agrees with the stored coefficients: each term
        c_ik T^k to 1e-6 of the largest term of the segment (or 1 m). */
    void checkCoefficients(const SegmentRecord &r, const cirrt::MinimumJerkPrimitive &p, const std::string &path)
    {
        const cirrt::MinimumJerkPrimitive::Coefficients rebuilt = p.getPositionCoefficients();
        const double T = p.getDuration();
        double scale = 1.0;
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 6; ++k)
            {
                const double Tk = std::pow(T, k);
                scale = std::max({scale, std::abs(r.coefficients(i, k)) * Tk, std::abs(rebuilt(i, k)) * Tk});
            }
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 6; ++k)
                if (std::abs(r.coefficients(i, k) - rebuilt(i, k)) * std::pow(T, k) > 1e-6 * scale)
                    fail(path + ".coefficients[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                         "disagrees with the end states and duration: stored " + format(r.coefficients(i, k)) +
                             ", rebuilt " + format(rebuilt(i, k)));
    }

    const cirrt::MulticopterStateSpace &multicopterSpace(const ompl::base::SpaceInformationPtr &si,
                                                         const char *function)
    {
        const auto *space =
            si ? dynamic_cast<const cirrt::MulticopterStateSpace *>(si->getStateSpace().get()) : nullptr;
        if (space == nullptr)
            throw ompl::Exception(std::string(function) + ": the state space must be a MulticopterStateSpace");
        return *space;
    }
}  // namespace

nlohmann::json cirrt::vectorToJson(const Eigen::Vector3d &v)
{
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json cirrt::trajectoryToJson(const MulticopterTrajectory &trajectory, const std::string &planner, bool solved,
                                       const Eigen::Vector3d &gravity)
{
    Json segments = Json::array();
    for (const TrajectorySegment &s : trajectory.getSegments())
    {
        const MinimumJerkPrimitive &p = s.primitive;
        const KinematicState end = p.endState();
        const MinimumJerkPrimitive::Coefficients c = p.getPositionCoefficients();
        Json coefficients = Json::array();
        for (int i = 0; i < 3; ++i)
            coefficients.push_back(Json::array({c(i, 0), c(i, 1), c(i, 2), c(i, 3), c(i, 4), c(i, 5)}));
        segments.push_back({{"t0", s.t0},
                            {"t1", s.t1()},
                            {"p0", cirrt::vectorToJson(p.getInitialPosition())},
                            {"v0", cirrt::vectorToJson(p.getInitialVelocity())},
                            {"a0", cirrt::vectorToJson(p.getInitialAcceleration())},
                            {"p1", cirrt::vectorToJson(end.position)},
                            {"v1", cirrt::vectorToJson(end.velocity)},
                            {"a1", cirrt::vectorToJson(end.acceleration)},
                            {"coefficients", coefficients},
                            {"ends_in_collision", s.endsInCollision}});
    }
    Json collisions = Json::array();
    for (const TrajectoryCollision &c : trajectory.getCollisions())
        collisions.push_back({{"t", c.time},
                              {"position", cirrt::vectorToJson(c.before.position)},
                              {"point", cirrt::vectorToJson(c.point)},
                              {"normal", cirrt::vectorToJson(c.normal)},
                              {"velocity_before", cirrt::vectorToJson(c.before.velocity)},
                              {"velocity_after", cirrt::vectorToJson(c.after.velocity)},
                              {"acceleration_after", cirrt::vectorToJson(c.after.acceleration)},
                              {"obstacle", c.obstacle}});
    return {{"format", TRAJECTORY_JSON_FORMAT},
            {"planner", planner},
            {"solved", solved},
            {"duration", trajectory.getDuration()},
            {"jerk_cost", trajectory.getJerkCost()},
            {"gravity", cirrt::vectorToJson(gravity)},
            {"segments", segments},
            {"collisions", collisions}};
}

cirrt::TrajectoryFile cirrt::trajectoryFromJson(const nlohmann::json &json,
                                                const ompl::base::SpaceInformationPtr &si)
{
    const unsigned int dimension = multicopterSpace(si, "trajectoryFromJson").getSpatialDimension();
    requireObject(json, "");
    const std::string formatName = readString(json, "format", "");
    if (formatName != TRAJECTORY_JSON_FORMAT)
        fail("format", std::string("must be \"") + TRAJECTORY_JSON_FORMAT + "\", got \"" + formatName + "\"");
    TrajectoryFile file;
    file.planner = readString(json, "planner", "");
    file.solved = readBool(json, "solved", "");
    const double duration = readNumber(json, "duration", "");
    const double jerkCost = readNumber(json, "jerk_cost", "");
    file.gravity = readVector(json, "gravity", "");
    const Json &segments = readArray(json, "segments", "");
    const Json &collisions = readArray(json, "collisions", "");

    std::vector<SegmentRecord> records;
    std::size_t collisionCount = 0;
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const std::string path = "segments[" + std::to_string(k) + "]";
        records.push_back(readSegment(segments[k], path, dimension));
        if (k > 0 && !agree(records[k].t0, records[k - 1].t1, 1e-9))
            fail(path + ".t0",
                 "must be the previous segment's t1 (" + format(records[k - 1].t1) + "), got " + format(records[k].t0));
        collisionCount += records[k].endsInCollision ? 1 : 0;
    }
    if (collisions.size() != collisionCount)
        fail("collisions", "must have one entry per segment that ends in collision (" + std::to_string(collisionCount) +
                               "), got " + std::to_string(collisions.size()));

    auto result = std::make_shared<MulticopterTrajectory>(si);
    MulticopterTrajectory &trajectory = *result;
    std::size_t nextCollision = 0;
    for (std::size_t k = 0; k < records.size(); ++k)
    {
        const SegmentRecord &r = records[k];
        const std::string path = "segments[" + std::to_string(k) + "]";
        // Continue from the previous end exactly, so that the trajectory's own continuity check holds.
        const double t0 = k == 0 ? r.t0 : trajectory.getEndTime();
        std::optional<MinimumJerkPrimitive> primitive;
        try
        {
            primitive.emplace(r.p0, r.v0, r.a0, r.p1, r.v1, r.a1, r.t1 - t0);
        }
        catch (const ompl::Exception &e)
        {
            fail(path, std::string("cannot build the primitive: ") + e.what());
        }
        checkCoefficients(r, *primitive, path);

        std::optional<TrajectoryCollision> collision;
        if (r.endsInCollision)
        {
            const std::string cPath = "collisions[" + std::to_string(nextCollision) + "]";
            const Json &c = collisions[nextCollision++];
            requireObject(c, cPath);
            collision.emplace();
            collision->time = readNumber(c, "t", cPath);
            if (!agree(collision->time, r.t1, 1e-9))
                fail(cPath + ".t",
                     "must be the end of " + path + " (" + format(r.t1) + "), got " + format(collision->time));
            collision->before.position = readVector(c, "position", cPath);
            collision->point = readVector(c, "point", cPath);
            collision->normal = readVector(c, "normal", cPath);
            collision->before.velocity = readVector(c, "velocity_before", cPath);
            collision->before.acceleration = r.a1;
            collision->after.position = collision->before.position;
            collision->after.velocity = readVector(c, "velocity_after", cPath);
            collision->after.acceleration = readVector(c, "acceleration_after", cPath);
            collision->obstacle = readString(c, "obstacle", cPath);
        }
        trajectory.append(t0, *primitive, collision);
    }
    if (!agree(duration, trajectory.getDuration(), 1e-6))
        fail("duration",
             "disagrees with the segments (" + format(trajectory.getDuration()) + "), got " + format(duration));
    if (!agree(jerkCost, trajectory.getJerkCost(), 1e-6))
        fail("jerk_cost",
             "disagrees with the segments (" + format(trajectory.getJerkCost()) + "), got " + format(jerkCost));
    file.trajectory = std::move(result);
    return file;
}
