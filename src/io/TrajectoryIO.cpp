/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/io/TrajectoryIO.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace
{
    using Json = nlohmann::json;

    Json toJson(const Eigen::Vector3d &v)
    {
        return Json::array({v.x(), v.y(), v.z()});
    }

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

    cirrt::KinematicState endState(const cirrt::MinimumJerkPrimitive &p)
    {
        const double T = p.getDuration();
        return {p.position(T), p.velocity(T), p.acceleration(T)};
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

nlohmann::json cirrt::trajectoryToJson(const MulticopterTrajectory &trajectory, const std::string &planner, bool solved,
                                       const Eigen::Vector3d &gravity)
{
    Json segments = Json::array();
    for (const TrajectorySegment &s : trajectory.getSegments())
    {
        const MinimumJerkPrimitive &p = s.primitive;
        const KinematicState end = endState(p);
        const MinimumJerkPrimitive::Coefficients c = p.getPositionCoefficients();
        Json coefficients = Json::array();
        for (int i = 0; i < 3; ++i)
            coefficients.push_back(Json::array({c(i, 0), c(i, 1), c(i, 2), c(i, 3), c(i, 4), c(i, 5)}));
        segments.push_back({{"t0", s.t0},
                            {"t1", s.t1()},
                            {"p0", toJson(p.getInitialPosition())},
                            {"v0", toJson(p.getInitialVelocity())},
                            {"a0", toJson(p.getInitialAcceleration())},
                            {"p1", toJson(end.position)},
                            {"v1", toJson(end.velocity)},
                            {"a1", toJson(end.acceleration)},
                            {"coefficients", coefficients},
                            {"ends_in_collision", s.endsInCollision}});
    }
    Json collisions = Json::array();
    for (const TrajectoryCollision &c : trajectory.getCollisions())
        collisions.push_back({{"t", c.time},
                              {"position", toJson(c.before.position)},
                              {"point", toJson(c.point)},
                              {"normal", toJson(c.normal)},
                              {"velocity_before", toJson(c.before.velocity)},
                              {"velocity_after", toJson(c.after.velocity)},
                              {"acceleration_after", toJson(c.after.acceleration)},
                              {"obstacle", c.obstacle}});
    return {{"format", TRAJECTORY_JSON_FORMAT},
            {"planner", planner},
            {"solved", solved},
            {"duration", trajectory.getDuration()},
            {"jerk_cost", trajectory.getJerkCost()},
            {"gravity", toJson(gravity)},
            {"segments", segments},
            {"collisions", collisions}};
}

cirrt::MulticopterTrajectoryPtr cirrt::trajectoryFromJson(const nlohmann::json &json,
                                                          const ompl::base::SpaceInformationPtr &si)
{
    const unsigned int dimension = multicopterSpace(si, "trajectoryFromJson").getSpatialDimension();
    requireObject(json, "");
    const std::string formatName = readString(json, "format", "");
    if (formatName != TRAJECTORY_JSON_FORMAT)
        fail("format", std::string("must be \"") + TRAJECTORY_JSON_FORMAT + "\", got \"" + formatName + "\"");
    readString(json, "planner", "");
    readBool(json, "solved", "");
    const double duration = readNumber(json, "duration", "");
    const double jerkCost = readNumber(json, "jerk_cost", "");
    readVector(json, "gravity", "");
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
    return result;
}

nlohmann::json cirrt::worldToJson(const World &world)
{
    Json bounds = nullptr;
    if (world.getBounds())
        bounds = {{"min", toJson(world.getBounds()->min())}, {"max", toJson(world.getBounds()->max())}};
    Json obstacles = Json::array();
    for (std::size_t k = 0; k < world.getObstacleCount(); ++k)
    {
        const ConvexObstacle &o = world.getObstacle(k);
        switch (o.getShape())
        {
            case ConvexObstacle::Shape::Box:
            {
                const Eigen::Matrix3d &R = o.getRotation();
                Json rotation = Json::array();
                for (int i = 0; i < 3; ++i)
                    rotation.push_back(Json::array({R(i, 0), R(i, 1), R(i, 2)}));
                obstacles.push_back({{"name", o.getName()},
                                     {"type", "box"},
                                     {"center", toJson(o.getCenter())},
                                     {"size", toJson(2.0 * o.getHalfExtents())},
                                     {"rotation", rotation}});
                break;
            }
            case ConvexObstacle::Shape::Sphere:
                obstacles.push_back({{"name", o.getName()},
                                     {"type", "sphere"},
                                     {"center", toJson(o.getCenter())},
                                     {"radius", o.getHalfExtents().x()}});
                break;
            case ConvexObstacle::Shape::Hull:
            {
                Json vertices = Json::array();
                for (const Eigen::Vector3d &v : o.getVertices())
                    vertices.push_back(toJson(v));
                Json triangles = Json::array();
                for (const Eigen::Vector3i &t : o.getTriangles())
                    triangles.push_back(Json::array({t.x(), t.y(), t.z()}));
                obstacles.push_back(
                    {{"name", o.getName()}, {"type", "convex"}, {"vertices", vertices}, {"triangles", triangles}});
                break;
            }
        }
    }
    return {{"bounds", bounds}, {"obstacles", obstacles}};
}

nlohmann::json cirrt::plannerDataToJson(const ompl::base::PlannerData &data)
{
    multicopterSpace(data.getSpaceInformation(), "plannerDataToJson");
    Json vertices = Json::array();
    Json edges = Json::array();
    std::vector<unsigned int> targets;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const ompl::base::PlannerDataVertex &v = data.getVertex(i);
        const auto *state = v.getState()->as<MulticopterStateSpace::StateType>();
        vertices.push_back({{"position", toJson(state->position3())}, {"time", state->getTime()}, {"tag", v.getTag()}});
        targets.clear();
        data.getEdges(i, targets);
        for (unsigned int j : targets)
        {
            ompl::base::Cost weight(std::numeric_limits<double>::quiet_NaN());
            data.getEdgeWeight(i, j, &weight);
            // nlohmann writes a non-finite double as null
            edges.push_back(Json::array({i, j, weight.value()}));
        }
    }
    Json start = Json::array(), goal = Json::array();
    for (unsigned int k = 0; k < data.numStartVertices(); ++k)
        start.push_back(data.getStartIndex(k));
    for (unsigned int k = 0; k < data.numGoalVertices(); ++k)
        goal.push_back(data.getGoalIndex(k));
    return {{"vertices", vertices}, {"edges", edges}, {"start", start}, {"goal", goal}};
}

namespace
{
    constexpr double sampleSnap = 1e-9;

    void checkStep(double step, const char *who)
    {
        if (!(step > 0.0) || !std::isfinite(step))
            throw ompl::Exception(std::string(who) + ": the step must be positive and finite, got " + format(step));
    }
}  // namespace

std::size_t cirrt::countTrajectorySamples(const MulticopterTrajectory &trajectory, double step)
{
    checkStep(step, "countTrajectorySamples");
    if (trajectory.getSegments().empty())
        return 0;
    const double span = trajectory.getEndTime() - trajectory.getStartTime();
    if (span / step > 1e15)
        throw ompl::Exception("countTrajectorySamples: a step of " + format(step) + " s of " + format(span) +
                              " s gives more than 10^15 samples");
    // the grid times at or before the end less the snap, then the end: the first grid index beyond it is found
    // with visitTrajectorySamples' own test (the same rounding), from an estimate
    const double start = trajectory.getStartTime(), end = trajectory.getEndTime();
    const auto beyond = [&](std::size_t i) { return start + static_cast<double>(i) * step > end - sampleSnap; };
    const double estimate = std::floor((end - sampleSnap - start) / step) + 1.0;
    std::size_t first = estimate > 0.0 ? static_cast<std::size_t>(estimate) : 0;
    while (first > 0 && beyond(first - 1))
        --first;
    while (!beyond(first))
        ++first;
    return first + 1;
}

void cirrt::visitTrajectorySamples(const MulticopterTrajectory &trajectory, double step, const Eigen::Vector3d &gravity,
                                   const std::function<void(const TrajectorySample &)> &visit)
{
    checkStep(step, "visitTrajectorySamples");
    const auto &segments = trajectory.getSegments();
    if (segments.empty())
        return;
    const auto &collisions = trajectory.getCollisions();
    const double start = trajectory.getStartTime(), end = trajectory.getEndTime();
    std::size_t nextCollision = 0;
    for (std::size_t i = 0;; ++i)
    {
        // grid times, the end snapped to (or appended)
        double t = start + static_cast<double>(i) * step;
        const bool last = t > end - sampleSnap;
        if (last)
            t = end;
        std::size_t k = trajectory.segmentAt(t);
        // Samples next to a segment boundary are taken at it (the later segment's start at a joint).
        if (std::abs(t - segments[k].t0) <= sampleSnap)
            t = segments[k].t0;
        else if (std::abs(t - segments[k].t1()) <= sampleSnap)
        {
            t = segments[k].t1();
            k = trajectory.segmentAt(t);
        }
        const TrajectorySegment &s = segments[k];
        const double tau = std::clamp(t - s.t0, 0.0, s.primitive.getDuration());
        TrajectorySample sample;
        sample.t = t;
        sample.state = {s.primitive.position(tau), s.primitive.velocity(tau), s.primitive.acceleration(tau)};
        sample.jerk = s.primitive.jerk(tau);
        sample.thrust = (sample.state.acceleration - gravity).norm();
        sample.bodyRateBound = s.primitive.bodyRateBound(tau, gravity);
        sample.segment = k;
        while (nextCollision < collisions.size() && (last || collisions[nextCollision].time <= t + sampleSnap))
        {
            ++sample.contacts;
            ++nextCollision;
        }
        visit(sample);
        if (last)
            break;
    }
}

void cirrt::writeTrajectoryCsv(const MulticopterTrajectory &trajectory, std::ostream &out, double step,
                               const Eigen::Vector3d &gravity)
{
    checkStep(step, "writeTrajectoryCsv");
    out << "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision\n";
    const std::ios_base::fmtflags flags = out.flags();
    const std::streamsize precision = out.precision();
    out << std::setprecision(17);
    visitTrajectorySamples(trajectory, step, gravity,
                           [&out](const TrajectorySample &s)
                           {
                               out << s.t;
                               for (const Eigen::Vector3d *x :
                                    {&s.state.position, &s.state.velocity, &s.state.acceleration, &s.jerk})
                                   out << ',' << x->x() << ',' << x->y() << ',' << x->z();
                               out << ',' << s.thrust << ',' << s.bodyRateBound << ',' << s.segment << ','
                                   << s.contacts << '\n';
                           });
    out.flags(flags);
    out.precision(precision);
}

void cirrt::writeJsonFile(const nlohmann::json &json, const std::string &path)
{
    std::ofstream file(path);
    if (!file)
        throw ompl::Exception("writeJsonFile: cannot open '" + path + "' for writing: " + std::strerror(errno));
    file << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    file.close();
    if (!file)
        throw ompl::Exception("writeJsonFile: cannot write '" + path + "'");
}

nlohmann::json cirrt::planToJson(const Problem &problem, const ompl::base::SpaceInformationPtr &si,
                                 const MulticopterTrajectory *trajectory, const std::string &planner, bool solved,
                                 const ompl::base::PlannerData &tree)
{
    const MulticopterTrajectory empty(si);
    nlohmann::json plan = trajectoryToJson(trajectory != nullptr ? *trajectory : empty, planner, solved,
                                           Eigen::Vector3d(0, 0, -problem.gravity));
    plan["world"] = worldToJson(*problem.world);
    plan["tree"] = plannerDataToJson(tree);
    const auto vec = [](const Eigen::Vector3d &v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    plan["problem"] = {{"name", problem.name},
                       {"dimension", problem.dimension},
                       {"start", vec(problem.start.position)},
                       {"goal", vec(problem.goal.position)},
                       {"goal_tolerance", problem.goalTolerance},
                       {"vehicle_radius", problem.vehicleRadius}};
    return plan;
}
