// parseProblem() and loadProblem(): the keys of [problem] and [benchmark] read and checked into a Problem.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/ProblemFile.h"

#include "ProblemFileSyntax.h"

#include "cirrt/primitive/Format.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <tuple>

namespace
{
    using cirrt::formatNumber;
    using cirrt::ProblemFileError;
    using cirrt::problem_file::axisNames;
    using cirrt::problem_file::Entry;
    using cirrt::problem_file::Range;
    using cirrt::problem_file::Reader;

    /** A start or goal state ("start" or "goal"). */
    cirrt::KinematicState readState(const Reader &r, const std::string &which, unsigned int dimension)
    {
        cirrt::KinematicState s;
        const std::string prefix = "problem." + which + ".";
        const std::pair<const char *, Eigen::Vector3d *> parts[] = {
            {"", &s.position}, {"v", &s.velocity}, {"a", &s.acceleration}};
        for (const auto &[letter, vector] : parts)
            for (unsigned int i = 0; i < 3; ++i)
            {
                const std::string full = prefix + letter + axisNames[i];
                const Entry *e = r.find(full);
                if (e == nullptr)
                {
                    if (*letter == '\0' && i < dimension)
                        r.missing(full, "the " + which + " position is required");
                    continue;
                }
                const double x = r.real(*e);
                if (i >= dimension && x != 0.0)
                    r.fail(*e, "must be 0 (or absent) in a 2D problem (dimension = 2), got '" + e->value + "'");
                (*vector)[i] = i < dimension ? x : 0.0;
            }
        return s;
    }

    /** Keys name, dimension, start.*, goal.* (position, velocity, acceleration). */
    void readStates(const Reader &r, cirrt::Problem &p)
    {
        p.name = std::filesystem::path(r.source()).stem().string();
        if (const Entry *e = r.find("problem.name"))
        {
            if (e->value.empty())
                r.fail(*e, "must not be empty");
            p.name = e->value;
        }
        if (const Entry *e = r.find("problem.dimension"))
        {
            if (e->value != "2" && e->value != "3")
                r.fail(*e, "must be 2 or 3, got '" + e->value + "'");
            p.dimension = e->value == "2" ? 2 : 3;
        }
        p.start = readState(r, "start", p.dimension);
        p.goal = readState(r, "goal", p.dimension);
    }

    /** Keys velocity.max, acceleration.max and vehicle.* (radius, thrust and rate limits). */
    void readVehicle(const Reader &r, cirrt::Problem &p)
    {
        p.velocityMax = r.real("problem.velocity.max", p.velocityMax, Range::Positive);
        p.accelerationMax = r.real("problem.acceleration.max", p.accelerationMax, Range::Positive);
        p.vehicleRadius = r.real("problem.vehicle.radius", p.vehicleRadius, Range::NonNegative);
        p.clearance = r.real("problem.vehicle.clearance", p.clearance, Range::NonNegative);
        p.thrustMin = r.real("problem.vehicle.thrust.min", p.thrustMin, Range::NonNegative);
        p.thrustMax = r.real("problem.vehicle.thrust.max", p.thrustMax, Range::Positive, true);
        if (!(p.thrustMin <= p.thrustMax))
        {
            const Entry *e = r.find("problem.vehicle.thrust.min");
            if (e == nullptr)
                e = r.find("problem.vehicle.thrust.max");
            r.fail(*e, "vehicle.thrust.min (" + formatNumber(p.thrustMin) + ") must not exceed vehicle.thrust.max (" +
                           formatNumber(p.thrustMax) + ")");
        }
        p.rateMax = r.real("problem.vehicle.rate.max", p.rateMax, Range::Positive, true);
    }

    /** Keys collision.* (the restitution model of Sec. III-C and the contact time tolerance). */
    void readCollisionModel(const Reader &r, cirrt::Problem &p)
    {
        p.restitution = r.real("problem.collision.restitution", p.restitution, Range::UnitInterval);
        p.kappa = r.real("problem.collision.kappa", p.kappa, Range::NonNegative);
        p.maxNormalSpeed = r.real("problem.collision.max_normal_speed", p.maxNormalSpeed, Range::Positive, true);
        p.minNormalSpeed = r.real("problem.collision.min_normal_speed", p.minNormalSpeed, Range::NonNegative);
        if (!(p.minNormalSpeed <= p.maxNormalSpeed))
        {
            const Entry *e = r.find("problem.collision.min_normal_speed");
            if (e == nullptr)
                e = r.find("problem.collision.max_normal_speed");
            r.fail(*e, "collision.min_normal_speed (" + formatNumber(p.minNormalSpeed) +
                           ") must not exceed collision.max_normal_speed (" + formatNumber(p.maxNormalSpeed) + ")");
        }
        p.contactTimeTolerance = r.real("problem.collision.time_tolerance", p.contactTimeTolerance, Range::Positive);
    }

    /** Keys goal.threshold, goal.tolerance, goal.velocity and goal.acceleration. */
    void readGoalRegion(const Reader &r, cirrt::Problem &p)
    {
        p.goalThreshold = r.real("problem.goal.threshold", p.goalThreshold, Range::NonNegative);
        p.goalTolerance = r.real("problem.goal.tolerance", p.goalTolerance, Range::NonNegative);
        for (const auto &[key, letter, flag] : {std::make_tuple("velocity", "v", &p.goalVelocityFree),
                                                std::make_tuple("acceleration", "a", &p.goalAccelerationFree)})
        {
            const Entry *e = r.find(std::string("problem.goal.") + key);
            if (e == nullptr)
                continue;
            if (e->value != "free" && e->value != "fixed")
                r.fail(*e, "expected 'free' or 'fixed', got '" + e->value + "'");
            *flag = e->value == "free";
            if (*flag)
                for (const char *axis : axisNames)
                    if (const Entry *given = r.find(std::string("problem.goal.") + letter + axis))
                        r.fail(*given, std::string("the goal ") + key + " is free (goal." + key + " = free at line " +
                                           std::to_string(e->line) + "): remove this key, got '" + given->value + "'");
        }
        if (p.goalThreshold == 0.0 && !(p.goalTolerance > 0.0 && p.goalVelocityFree && p.goalAccelerationFree))
            r.fail(*r.find("problem.goal.threshold"),
                   "0 gives the planners that cannot reach a goal exactly a region without volume; it needs "
                   "goal.tolerance > 0, goal.velocity = free and goal.acceleration = free, got '0'");
    }

    /** Keys vehicle.jerk.min.* and vehicle.jerk.max.* (per-axis jerk bounds). */
    void readJerkBounds(const Reader &r, cirrt::Problem &p)
    {
        for (int m = 0; m < 2; ++m)
            for (unsigned int i = 0; i < 3; ++i)
            {
                const std::string side = std::string(m == 0 ? "min." : "max.") + axisNames[i];
                const Entry *e = r.find("problem.vehicle.jerk." + side);
                if (e == nullptr)
                    continue;
                if (i >= p.dimension)
                    r.fail(*e, "must be absent in a 2D problem (dimension = 2), got '" + e->value + "'");
                const double x = r.real(*e);
                if (m == 0 ? !(x < 0.0) : !(x > 0.0))
                    r.fail(*e, std::string("a ") + (m == 0 ? "lower" : "upper") + " jerk bound must be " +
                                   (m == 0 ? "negative" : "positive") + " (a vehicle at rest must be feasible), got '" +
                                   e->value + "'");
                (m == 0 ? p.jerkMin : p.jerkMax)[i] = x;
            }
    }

    /** Keys time_horizon and gravity, and the [benchmark] section. */
    void readHorizonAndBenchmark(const Reader &r, cirrt::Problem &p)
    {
        p.timeHorizon = r.real("problem.time_horizon", p.timeHorizon, Range::Positive);
        p.gravity = r.real("problem.gravity", p.gravity, Range::Positive);

        // [benchmark]
        p.timeLimit = r.real("benchmark.time_limit", p.timeLimit, Range::Positive);
        p.memLimit = r.real("benchmark.mem_limit", p.memLimit, Range::Positive);
        if (const Entry *e = r.find("benchmark.run_count"))
            p.runCount = static_cast<unsigned int>(r.count(*e));
        if (const Entry *e = r.find("benchmark.output"))
            p.output = e->value;
    }

    /** Key world: the world file, resolved against \e baseDirectory, loaded with World::load(). */
    void readWorld(const Reader &r, cirrt::Problem &p, const std::string &baseDirectory)
    {
        const Entry *world = r.find("problem.world");
        if (world == nullptr)
            r.missing("problem.world", "the world file is required");
        if (world->value.empty())
            r.fail(*world, "must not be empty");
        std::filesystem::path worldPath(world->value);
        if (worldPath.is_relative() && !baseDirectory.empty())
            worldPath = std::filesystem::path(baseDirectory) / worldPath;
        p.worldPath = worldPath.lexically_normal().string();
        std::error_code error;
        if (std::filesystem::is_directory(p.worldPath, error))
            r.fail(*world, "the world file '" + world->value + "' (" + p.worldPath + ") is a directory");
        if (!std::filesystem::is_regular_file(p.worldPath, error))
            r.fail(*world, "cannot find the world file '" + world->value + "' (" + p.worldPath + ")");
        p.world = cirrt::World::load(p.worldPath);
    }

    /** Keys volume.* (unset values from the world's bounds) and sampling.* (inside the volume, by default the
        volume). */
    void readVolumeAndSampling(const Reader &r, cirrt::Problem &p,
                               std::optional<double> (&v)[2][3], const std::optional<double> (&sampling)[2][3])
    {
        const Entry *world = r.find("problem.world");
        const auto &bounds = p.world->getBounds();
        for (unsigned int i = 0; i < p.dimension; ++i)
        {
            for (int m = 0; m < 2; ++m)
            {
                const std::string full = std::string("problem.volume.") + (m == 0 ? "min." : "max.") + axisNames[i];
                if (!v[m][i])
                {
                    if (!bounds)
                        r.missing(full, "required: the world file '" + world->value + "' has no bounds");
                    v[m][i] = m == 0 ? bounds->min()[i] : bounds->max()[i];
                }
            }
            if (!(*v[0][i] < *v[1][i]))
            {
                const std::string axis = axisNames[i];
                const std::string what = "volume.min." + axis + " (" + formatNumber(*v[0][i]) +
                                         ") must be below volume.max." + axis + " (" + formatNumber(*v[1][i]) + ")";
                if (const Entry *e = r.find("problem.volume.max." + axis))
                    r.fail(*e, what);
                if (const Entry *e = r.find("problem.volume.min." + axis))
                    r.fail(*e, what);
                throw ProblemFileError(r.source() + ": [problem]: " + what);
            }
            p.volumeMin[i] = *v[0][i];
            p.volumeMax[i] = *v[1][i];

            // the sampling box: inside the volume, by default the volume
            const std::string axis = axisNames[i];
            p.samplingMin[i] = sampling[0][i].value_or(p.volumeMin[i]);
            p.samplingMax[i] = sampling[1][i].value_or(p.volumeMax[i]);
            for (int m = 0; m < 2; ++m)
            {
                const Entry *e = r.find(std::string("problem.sampling.") + (m == 0 ? "min." : "max.") + axis);
                const double x = m == 0 ? p.samplingMin[i] : p.samplingMax[i];
                if (e != nullptr && !(x >= p.volumeMin[i] && x <= p.volumeMax[i]))
                    r.fail(*e, "must lie in the volume [" + formatNumber(p.volumeMin[i]) + ", " +
                                   formatNumber(p.volumeMax[i]) + "] on axis " + axis + ", got '" + e->value + "'");
            }
            if (!(p.samplingMin[i] < p.samplingMax[i]))
            {
                const Entry *e = r.find("problem.sampling.max." + axis);
                if (e == nullptr)
                    e = r.find("problem.sampling.min." + axis);
                r.fail(*e, "sampling.min." + axis + " (" + formatNumber(p.samplingMin[i]) +
                               ") must be below sampling.max." + axis + " (" + formatNumber(p.samplingMax[i]) + ")");
            }
        }
    }
}  // namespace

cirrt::Problem cirrt::parseProblem(const std::string &text, const std::string &source, const std::string &baseDirectory)
{
    const std::vector<Entry> entries = problem_file::readEntries(text, source);
    const Reader r(source, entries);
    Problem p;
    p.source = source;
    readStates(r, p);
    readVehicle(r, p);
    readCollisionModel(r, p);
    readGoalRegion(r, p);
    readJerkBounds(r, p);
    readHorizonAndBenchmark(r, p);
    problem_file::readPlanners(source, entries, p);

    // every given value of the volume and the sampling box must be a number before the world is read
    std::optional<double> volume[2][3], sampling[2][3];
    for (int m = 0; m < 2; ++m)
        for (int i = 0; i < 3; ++i)
        {
            const std::string side = std::string(m == 0 ? "min." : "max.") + axisNames[i];
            if (const Entry *e = r.find("problem.volume." + side))
                volume[m][i] = r.real(*e);
            if (const Entry *e = r.find("problem.sampling." + side))
            {
                if (i >= static_cast<int>(p.dimension))
                    r.fail(*e, "must be absent in a 2D problem (dimension = 2), got '" + e->value + "'");
                sampling[m][i] = r.real(*e);
            }
        }

    readWorld(r, p, baseDirectory);
    readVolumeAndSampling(r, p, volume, sampling);
    return p;
}

cirrt::Problem cirrt::loadProblem(const std::string &path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw ProblemFileError(path + ": is a directory, not a problem file");
    std::ifstream in(path);
    if (!in)
        throw ProblemFileError(path + ": cannot open the problem file");
    std::stringstream text;
    text << in.rdbuf();
    return parseProblem(text.str(), path, std::filesystem::path(path).parent_path().string());
}
