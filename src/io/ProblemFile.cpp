/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/io/ProblemFile.h"

#include "cirrt/collision/RestitutionCollisionModel.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

namespace po = boost::program_options;

namespace
{
    /** The sections of a problem file. */
    const char *const sections[] = {"problem", "benchmark", "planner"};

    /** The keys of [problem] and [benchmark], registered with program_options; [planner] takes any key. */
    const std::vector<std::pair<const char *, const char *>> &registeredKeys()
    {
        static const std::vector<std::pair<const char *, const char *>> keys = {
            {"problem.name", "name of the problem (default: the file's stem)"},
            {"problem.world", "world YAML file, relative to the problem file"},
            {"problem.dimension", "2 (planar) or 3"},
            {"problem.start.x", "start position x (m)"},
            {"problem.start.y", "start position y (m)"},
            {"problem.start.z", "start position z (m)"},
            {"problem.start.vx", "start velocity x (m/s)"},
            {"problem.start.vy", "start velocity y (m/s)"},
            {"problem.start.vz", "start velocity z (m/s)"},
            {"problem.start.ax", "start acceleration x (m/s^2)"},
            {"problem.start.ay", "start acceleration y (m/s^2)"},
            {"problem.start.az", "start acceleration z (m/s^2)"},
            {"problem.goal.x", "goal position x (m)"},
            {"problem.goal.y", "goal position y (m)"},
            {"problem.goal.z", "goal position z (m)"},
            {"problem.goal.vx", "goal velocity x (m/s)"},
            {"problem.goal.vy", "goal velocity y (m/s)"},
            {"problem.goal.vz", "goal velocity z (m/s)"},
            {"problem.goal.ax", "goal acceleration x (m/s^2)"},
            {"problem.goal.ay", "goal acceleration y (m/s^2)"},
            {"problem.goal.az", "goal acceleration z (m/s^2)"},
            {"problem.volume.min.x", "position lower bound x (m)"},
            {"problem.volume.min.y", "position lower bound y (m)"},
            {"problem.volume.min.z", "position lower bound z (m)"},
            {"problem.volume.max.x", "position upper bound x (m)"},
            {"problem.volume.max.y", "position upper bound y (m)"},
            {"problem.volume.max.z", "position upper bound z (m)"},
            {"problem.velocity.max", "per-axis velocity bound (m/s)"},
            {"problem.acceleration.max", "per-axis acceleration bound (m/s^2)"},
            {"problem.vehicle.radius", "vehicle radius (m)"},
            {"problem.vehicle.thrust.min", "minimum mass-normalised thrust (m/s^2)"},
            {"problem.vehicle.thrust.max", "maximum mass-normalised thrust (m/s^2)"},
            {"problem.vehicle.rate.max", "maximum body rate (rad/s)"},
            {"problem.collision.restitution", "coefficient of restitution"},
            {"problem.collision.kappa", "tangential impulse constant"},
            {"problem.collision.max_normal_speed", "largest survivable normal impact speed (m/s)"},
            {"problem.collision.time_tolerance", "contact time tolerance (s)"},
            {"problem.goal.threshold", "goal region threshold of planners that cannot reach the goal state exactly"},
            {"problem.goal.tolerance", "goal position tolerance (m), 0: exact position"},
            {"problem.goal.velocity", "goal velocity: fixed or free"},
            {"problem.goal.acceleration", "goal acceleration: fixed or free"},
            {"problem.vehicle.jerk.min.x", "lower jerk bound x (m/s^3)"},
            {"problem.vehicle.jerk.min.y", "lower jerk bound y (m/s^3)"},
            {"problem.vehicle.jerk.min.z", "lower jerk bound z (m/s^3)"},
            {"problem.vehicle.jerk.max.x", "upper jerk bound x (m/s^3)"},
            {"problem.vehicle.jerk.max.y", "upper jerk bound y (m/s^3)"},
            {"problem.vehicle.jerk.max.z", "upper jerk bound z (m/s^3)"},
            {"problem.sampling.min.x", "lower bound of sampled positions x (m)"},
            {"problem.sampling.min.y", "lower bound of sampled positions y (m)"},
            {"problem.sampling.min.z", "lower bound of sampled positions z (m)"},
            {"problem.sampling.max.x", "upper bound of sampled positions x (m)"},
            {"problem.sampling.max.y", "upper bound of sampled positions y (m)"},
            {"problem.sampling.max.z", "upper bound of sampled positions z (m)"},
            {"problem.time_horizon", "time bound of the state space (s)"},
            {"problem.gravity", "magnitude of gravity, along -z (m/s^2)"},
            {"benchmark.time_limit", "time per run (s)"},
            {"benchmark.mem_limit", "memory per run (MB)"},
            {"benchmark.run_count", "runs per planner"},
            {"benchmark.output", "directory of the results"},
        };
        return keys;
    }

    const po::options_description &optionsDescription()
    {
        static const po::options_description description = []
        {
            po::options_description d("cirrt problem file");
            for (const auto &key : registeredKeys())
                d.add_options()(key.first, po::value<std::string>(), key.second);
            d.add_options()("planner.*", po::value<std::string>(), "planner declaration or parameter");
            return d;
        }();
        return description;
    }

    std::string trim(const std::string &s)
    {
        // The whitespace program_options trims from keys and values.
        const auto first = s.find_first_not_of(" \t\r\n");
        if (first == std::string::npos)
            return {};
        return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
    }

    std::string lower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    std::string format(double x)
    {
        std::ostringstream s;
        s << x;
        return s.str();
    }

    std::string formatVector(const Eigen::Vector3d &v, unsigned int dimension)
    {
        std::string s = "(";
        for (unsigned int i = 0; i < dimension; ++i)
            s += (i > 0 ? ", " : "") + format(v[i]);
        return s + ")";
    }

    const char *const axisNames[] = {"x", "y", "z"};

    /** One key = value line of the file. */
    struct Entry
    {
        std::string section;
        std::string key;  // without the section
        std::string value;
        int line{0};
    };

    /** Where the program_options config parser would put a line: "key=value" lines in file order, with the
        line numbers program_options does not report. The rules are program_options': text from '#' on is a
        comment, lines are trimmed, "[name]" opens a section, any other non-empty line needs a '='. Sections
        are checked here, so that an unknown section is reported even when it is empty. */
    std::vector<Entry> scanLines(const std::string &text, const std::string &source)
    {
        std::vector<Entry> entries;
        std::istringstream in(text);
        std::string raw, section;
        int line = 0;
        while (std::getline(in, raw))
        {
            ++line;
            const std::string where = source + ": line " + std::to_string(line);
            std::string s = raw.substr(0, raw.find('#'));
            s = trim(s);
            if (s.empty())
                continue;
            if (s.front() == '[' && s.back() == ']')
            {
                section = s.substr(1, s.size() - 2);
                if (std::find(std::begin(sections), std::end(sections), section) == std::end(sections))
                    throw cirrt::ProblemFileError(where + ": unknown section '" + s +
                                                  "' (expected [problem], [benchmark] or [planner])");
                continue;
            }
            const auto eq = s.find('=');
            if (eq == std::string::npos)
                throw cirrt::ProblemFileError(where + ": expected 'key = value' or '[section]', got '" + s + "'");
            Entry e{section, trim(s.substr(0, eq)), trim(s.substr(eq + 1)), line};
            if (e.key.empty())
                throw cirrt::ProblemFileError(where + ": missing key before '=' in '" + s + "'");
            entries.push_back(std::move(e));
        }
        return entries;
    }

    /** The entries of a file, read with program_options and matched with their lines. */
    std::vector<Entry> readEntries(const std::string &text, const std::string &source)
    {
        const std::vector<Entry> scanned = scanLines(text, source);
        std::istringstream in(text);
        std::vector<po::option> options;
        try
        {
            options = po::parse_config_file(in, optionsDescription(), true).options;
        }
        catch (const po::error &e)
        {
            throw cirrt::ProblemFileError(source + ": " + e.what());
        }
        // program_options returns the options in file order: the scan gives each its section and line.
        const bool matched = options.size() == scanned.size() &&
                             std::equal(options.begin(), options.end(), scanned.begin(),
                                        [](const po::option &o, const Entry &e)
                                        {
                                            const std::string full =
                                                e.section.empty() ? e.key : e.section + "." + e.key;
                                            return o.string_key == full && o.value.size() == 1 && o.value[0] == e.value;
                                        });
        std::vector<Entry> entries;
        for (std::size_t i = 0; i < options.size(); ++i)
        {
            const po::option &o = options[i];
            Entry e;
            if (matched)
                e = scanned[i];
            else
            {
                const auto dot = o.string_key.find('.');
                e.section = dot == std::string::npos ? "" : o.string_key.substr(0, dot);
                e.key = dot == std::string::npos ? o.string_key : o.string_key.substr(dot + 1);
                e.value = o.value.empty() ? "" : o.value[0];
            }
            const std::string where = source + (e.line > 0 ? ": line " + std::to_string(e.line) : std::string());
            if (e.section.empty())
                throw cirrt::ProblemFileError(where + ": key '" + e.key + "' = '" + e.value +
                                              "' outside any section (expected [problem], [benchmark] or [planner] "
                                              "before it)");
            if (o.unregistered)
                throw cirrt::ProblemFileError(where + ": unknown key '" + e.key + "' in [" + e.section + "] (value '" +
                                              e.value + "'; benchmark_configs/README.md lists the keys)");
            entries.push_back(std::move(e));
        }
        return entries;
    }

    /** What a number must be. */
    enum class Range
    {
        Any,
        Positive,
        NonNegative,
        UnitInterval
    };

    /** The keys of [problem] and [benchmark] and the checks of their values. */
    class Reader
    {
    public:
        Reader(std::string source, const std::vector<Entry> &entries) : source_(std::move(source))
        {
            for (const Entry &e : entries)
            {
                if (e.section == "planner")
                    continue;
                const std::string full = e.section + "." + e.key;
                const auto [it, inserted] = entries_.emplace(full, e);
                if (!inserted)
                    fail(e, "given twice (first at line " + std::to_string(it->second.line) + " with '" +
                                it->second.value + "'), got '" + e.value + "' again");
            }
        }

        const std::string &source() const
        {
            return source_;
        }

        /** The entry of \e full ("problem.start.x"), or null. */
        const Entry *find(const std::string &full) const
        {
            const auto it = entries_.find(full);
            return it == entries_.end() ? nullptr : &it->second;
        }

        [[noreturn]] void fail(const Entry &e, const std::string &what) const
        {
            throw cirrt::ProblemFileError(source_ + (e.line > 0 ? ": line " + std::to_string(e.line) : std::string()) +
                                          ": key '" + e.key + "' in [" + e.section + "]: " + what);
        }

        [[noreturn]] void missing(const std::string &full, const std::string &why) const
        {
            const auto dot = full.find('.');
            throw cirrt::ProblemFileError(source_ + ": [" + full.substr(0, dot) + "]: key '" + full.substr(dot + 1) +
                                          "' missing (" + why + ")");
        }

        /** The number of an entry. */
        double real(const Entry &e, Range range = Range::Any, bool allowInfinity = false) const
        {
            const char *begin = e.value.data();
            const char *end = begin + e.value.size();
            if (end - begin > 1 && *begin == '+' && begin[1] != '-' && begin[1] != '+')
                ++begin;
            double x = 0.0;
            const auto result = std::from_chars(begin, end, x);
            if (e.value.empty() || result.ec != std::errc() || result.ptr != end)
                fail(e, "expected a number, got '" + e.value + "'");
            if (std::isnan(x) || (std::isinf(x) && !(allowInfinity && x > 0.0)))
                fail(e, std::string(allowInfinity ? "expected a number (or inf)" : "expected a finite number") +
                            ", got '" + e.value + "'");
            // larger magnitudes are no vehicle's or room's, and overflow the primitives' coefficients
            if (std::isfinite(x) && std::abs(x) > 1e6)
                fail(e, "out of range: the magnitude must be at most 1e6, got '" + e.value + "'");
            switch (range)
            {
                case Range::Any:
                    break;
                case Range::Positive:
                    if (!(x > 0.0))
                        fail(e, "must be positive, got '" + e.value + "'");
                    break;
                case Range::NonNegative:
                    if (!(x >= 0.0))
                        fail(e, "must not be negative, got '" + e.value + "'");
                    break;
                case Range::UnitInterval:
                    if (!(x >= 0.0 && x <= 1.0))
                        fail(e, "must be in [0, 1], got '" + e.value + "'");
                    break;
            }
            return x;
        }

        /** The number of \e full, or \e fallback when it is not given. */
        double real(const std::string &full, double fallback, Range range = Range::Any,
                    bool allowInfinity = false) const
        {
            const Entry *e = find(full);
            return e ? real(*e, range, allowInfinity) : fallback;
        }

        /** A positive integer. */
        unsigned long count(const Entry &e) const
        {
            unsigned long n = 0;
            const char *end = e.value.data() + e.value.size();
            const auto result = std::from_chars(e.value.data(), end, n);
            if (e.value.empty() || result.ec != std::errc() || result.ptr != end || n == 0 ||
                n > std::numeric_limits<unsigned int>::max())
                fail(e, "expected a positive integer, got '" + e.value + "'");
            return n;
        }

    private:
        std::string source_;
        std::map<std::string, Entry> entries_;
    };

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

    /** Add the [planner] entries to \e problem, as OMPL.app reads them. */
    void readPlanners(const std::string &source, const std::vector<Entry> &entries, cirrt::Problem &problem)
    {
        for (const Entry &e : entries)
        {
            if (e.section != "planner")
                continue;
            const std::string where = source + (e.line > 0 ? ": line " + std::to_string(e.line) : std::string()) +
                                      ": key '" + e.key + "' in [planner]: ";
            const auto dot = e.key.find('.');
            if (dot == std::string::npos)
            {
                cirrt::PlannerEntry planner;
                planner.type = lower(e.key);
                planner.line = e.line;
                problem.planners.push_back(std::move(planner));
                continue;
            }
            const std::string type = lower(e.key.substr(0, dot));
            const std::string parameter = e.key.substr(dot + 1);
            if (type.empty() || parameter.empty())
                throw cirrt::ProblemFileError(where +
                                              "expected 'type =' (a planner) or 'type.parameter = value', got '" +
                                              e.key + " = " + e.value + "'");
            const auto planner = std::find_if(problem.planners.rbegin(), problem.planners.rend(),
                                              [&type](const cirrt::PlannerEntry &p) { return p.type == type; });
            if (planner == problem.planners.rend())
                throw cirrt::ProblemFileError(where + "parameter of planner '" + type + "' (value '" + e.value +
                                              "') before any '" + type + " =' line declares that planner");
            if (lower(parameter) == "name")
            {
                if (e.value.empty())
                    throw cirrt::ProblemFileError(where + "the display name must not be empty");
                if (!planner->name.empty())
                    throw cirrt::ProblemFileError(where + "given twice for the planner of line " +
                                                  std::to_string(planner->line) + " (first '" + planner->name +
                                                  "'), got '" + e.value + "' again");
                planner->name = e.value;
                continue;
            }
            for (std::size_t i = 0; i < planner->parameters.size(); ++i)
                if (planner->parameters[i].first == parameter)
                    throw cirrt::ProblemFileError(where + "given twice for the planner of line " +
                                                  std::to_string(planner->line) + " (first at line " +
                                                  std::to_string(planner->parameterLines[i]) + " with '" +
                                                  planner->parameters[i].second + "'), got '" + e.value + "' again");
            planner->parameters.emplace_back(parameter, e.value);
            planner->parameterLines.push_back(e.line);
        }
    }
}  // namespace

cirrt::Problem cirrt::parseProblem(const std::string &text, const std::string &source, const std::string &baseDirectory)
{
    const std::vector<Entry> entries = readEntries(text, source);
    const Reader r(source, entries);
    Problem p;
    p.source = source;

    // [problem]
    p.name = std::filesystem::path(source).stem().string();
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

    p.velocityMax = r.real("problem.velocity.max", p.velocityMax, Range::Positive);
    p.accelerationMax = r.real("problem.acceleration.max", p.accelerationMax, Range::Positive);
    p.vehicleRadius = r.real("problem.vehicle.radius", p.vehicleRadius, Range::NonNegative);
    p.thrustMin = r.real("problem.vehicle.thrust.min", p.thrustMin, Range::NonNegative);
    p.thrustMax = r.real("problem.vehicle.thrust.max", p.thrustMax, Range::Positive, true);
    if (!(p.thrustMin <= p.thrustMax))
    {
        const Entry *e = r.find("problem.vehicle.thrust.min");
        if (e == nullptr)
            e = r.find("problem.vehicle.thrust.max");
        r.fail(*e, "vehicle.thrust.min (" + format(p.thrustMin) + ") must not exceed vehicle.thrust.max (" +
                       format(p.thrustMax) + ")");
    }
    p.rateMax = r.real("problem.vehicle.rate.max", p.rateMax, Range::Positive, true);
    p.restitution = r.real("problem.collision.restitution", p.restitution, Range::UnitInterval);
    p.kappa = r.real("problem.collision.kappa", p.kappa, Range::NonNegative);
    p.maxNormalSpeed = r.real("problem.collision.max_normal_speed", p.maxNormalSpeed, Range::Positive, true);
    p.contactTimeTolerance = r.real("problem.collision.time_tolerance", p.contactTimeTolerance, Range::Positive);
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
    for (int m = 0; m < 2; ++m)
        for (unsigned int i = 0; i < 3; ++i)
        {
            const Entry *e = r.find(std::string("problem.vehicle.jerk.") + (m == 0 ? "min." : "max.") + axisNames[i]);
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
    p.timeHorizon = r.real("problem.time_horizon", p.timeHorizon, Range::Positive);
    p.gravity = r.real("problem.gravity", p.gravity, Range::Positive);

    // [benchmark]
    p.timeLimit = r.real("benchmark.time_limit", p.timeLimit, Range::Positive);
    p.memLimit = r.real("benchmark.mem_limit", p.memLimit, Range::Positive);
    if (const Entry *e = r.find("benchmark.run_count"))
        p.runCount = static_cast<unsigned int>(r.count(*e));
    if (const Entry *e = r.find("benchmark.output"))
        p.output = e->value;

    // [planner]
    readPlanners(source, entries, p);

    // The volume and the sampling box: every given value must be a number before the world is read.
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

    // The world.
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
    p.world = World::load(p.worldPath);

    // The volume: unset values from the world's bounds.
    const auto &bounds = p.world->getBounds();
    for (unsigned int i = 0; i < p.dimension; ++i)
    {
        for (int m = 0; m < 2; ++m)
        {
            const std::string full = std::string("problem.volume.") + (m == 0 ? "min." : "max.") + axisNames[i];
            if (!volume[m][i])
            {
                if (!bounds)
                    r.missing(full, "required: the world file '" + world->value + "' has no bounds");
                volume[m][i] = m == 0 ? bounds->min()[i] : bounds->max()[i];
            }
        }
        if (!(*volume[0][i] < *volume[1][i]))
        {
            const std::string axis = axisNames[i];
            const std::string what = "volume.min." + axis + " (" + format(*volume[0][i]) +
                                     ") must be below volume.max." + axis + " (" + format(*volume[1][i]) + ")";
            if (const Entry *e = r.find("problem.volume.max." + axis))
                r.fail(*e, what);
            if (const Entry *e = r.find("problem.volume.min." + axis))
                r.fail(*e, what);
            throw ProblemFileError(source + ": [problem]: " + what);
        }
        p.volumeMin[i] = *volume[0][i];
        p.volumeMax[i] = *volume[1][i];

        // the sampling box: inside the volume, by default the volume
        const std::string axis = axisNames[i];
        p.samplingMin[i] = sampling[0][i].value_or(p.volumeMin[i]);
        p.samplingMax[i] = sampling[1][i].value_or(p.volumeMax[i]);
        for (int m = 0; m < 2; ++m)
        {
            const Entry *e = r.find(std::string("problem.sampling.") + (m == 0 ? "min." : "max.") + axis);
            const double x = m == 0 ? p.samplingMin[i] : p.samplingMax[i];
            if (e != nullptr && !(x >= p.volumeMin[i] && x <= p.volumeMax[i]))
                r.fail(*e, "must lie in the volume [" + format(p.volumeMin[i]) + ", " + format(p.volumeMax[i]) +
                               "] on axis " + axis + ", got '" + e->value + "'");
        }
        if (!(p.samplingMin[i] < p.samplingMax[i]))
        {
            const Entry *e = r.find("problem.sampling.max." + axis);
            if (e == nullptr)
                e = r.find("problem.sampling.min." + axis);
            r.fail(*e, "sampling.min." + axis + " (" + format(p.samplingMin[i]) + ") must be below sampling.max." +
                           axis + " (" + format(p.samplingMax[i]) + ")");
        }
    }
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

namespace
{
    /** Throw a ProblemFileError naming \e which ("start" or "goal") unless \e state is valid, with the reason. */
    void requireValid(const cirrt::Problem &p, const cirrt::ProblemSetup &setup, const std::string &which,
                      const ompl::base::ScopedState<cirrt::MulticopterStateSpace> &state)
    {
        const cirrt::KinematicState &s = which == "start" ? p.start : p.goal;
        const unsigned int d = p.dimension;
        const std::string where = p.source + ": " + which + " (position " + formatVector(s.position, d) + "): ";
        const auto fail = [&where](const std::string &what) { throw cirrt::ProblemFileError(where + what); };
        for (unsigned int i = 0; i < d; ++i)
            if (!(s.position[i] >= p.volumeMin[i] && s.position[i] <= p.volumeMax[i]))
                fail("outside the volume, min " + formatVector(p.volumeMin, d) + " max " +
                     formatVector(p.volumeMax, d) + " (keys volume.min.*, volume.max.*)");
        for (unsigned int i = 0; i < d; ++i)
            if (!(std::abs(s.velocity[i]) <= p.velocityMax))
                fail("velocity " + formatVector(s.velocity, d) + " above velocity.max = " + format(p.velocityMax) +
                     " on axis " + axisNames[i]);
        for (unsigned int i = 0; i < d; ++i)
            if (!(std::abs(s.acceleration[i]) <= p.accelerationMax))
                fail("acceleration " + formatVector(s.acceleration, d) +
                     " above acceleration.max = " + format(p.accelerationMax) + " on axis " + axisNames[i]);
        if (const auto &bounds = p.world->getBounds())
            for (int i = 0; i < 3; ++i)
                if (s.position[i] - p.vehicleRadius < bounds->min()[i] ||
                    s.position[i] + p.vehicleRadius > bounds->max()[i])
                    fail("outside the world's bounds, min " + formatVector(bounds->min(), 3) + " max " +
                         formatVector(bounds->max(), 3) + ", shrunk by the vehicle radius " + format(p.vehicleRadius) +
                         " (on axis " + axisNames[i] + ")");
        const double thrust = (s.acceleration - setup.inputs.getGravity()).norm();
        if (!(thrust >= p.thrustMin && thrust <= p.thrustMax))
            fail("acceleration " + formatVector(s.acceleration, d) + " needs the thrust " + format(thrust) +
                 " m/s^2, outside [vehicle.thrust.min, vehicle.thrust.max] = [" + format(p.thrustMin) + ", " +
                 format(p.thrustMax) + "]");
        for (std::size_t i = 0; i < p.world->getObstacleCount(); ++i)
            if (p.world->getObstacle(i).contains(s.position, p.vehicleRadius))
                fail("in collision with obstacle " + std::to_string(i) + " (" + p.world->getObstacle(i).getName() +
                     ") inflated by the vehicle radius " + format(p.vehicleRadius));
        if (!setup.si->isValid(state.get()))
            fail("not a valid state of the state validity checker");
    }
}  // namespace

std::shared_ptr<cirrt::MulticopterGoalRegion> cirrt::makeGoalRegion(const ompl::base::SpaceInformationPtr &si,
                                                                    const Problem &problem, double threshold)
{
    auto region = std::make_shared<MulticopterGoalRegion>(si, problem.goal, threshold);
    region->setPositionTolerance(problem.goalTolerance);
    region->setVelocityFree(problem.goalVelocityFree);
    region->setAccelerationFree(problem.goalAccelerationFree);
    return region;
}

cirrt::ProblemSetup cirrt::makeProblemSetup(const Problem &problem)
{
    if (!problem.world)
        throw ProblemFileError(problem.source + ": the problem has no world");
    const unsigned int d = problem.dimension;
    auto space = std::make_shared<MulticopterStateSpace>(d, problem.timeHorizon);
    ompl::base::RealVectorBounds bounds(d);
    for (unsigned int i = 0; i < d; ++i)
    {
        bounds.setLow(i, problem.volumeMin[i]);
        bounds.setHigh(i, problem.volumeMax[i]);
    }
    space->setPositionBounds(bounds);
    space->setVelocityBounds(-problem.velocityMax, problem.velocityMax);
    space->setAccelerationBounds(-problem.accelerationMax, problem.accelerationMax);

    const bool samplingSet = problem.samplingMin.head(d) != problem.samplingMax.head(d);  // else the volume
    if (samplingSet && (problem.samplingMin.head(d) != problem.volumeMin.head(d) ||
                        problem.samplingMax.head(d) != problem.volumeMax.head(d)))
    {
        ompl::base::RealVectorBounds sampling(d);
        for (unsigned int i = 0; i < d; ++i)
        {
            sampling.setLow(i, problem.samplingMin[i]);
            sampling.setHigh(i, problem.samplingMax[i]);
        }
        space->setPositionSamplingBounds(sampling);
    }

    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    InputFeasibilityChecker inputs(problem.thrustMin, problem.thrustMax, problem.rateMax, 0.002,
                                   Eigen::Vector3d(0.0, 0.0, -problem.gravity));
    inputs.setJerkBounds(problem.jerkMin, problem.jerkMax);
    auto detector = std::make_shared<const RapidCollisionDetector>(problem.world, problem.vehicleRadius,
                                                                   problem.contactTimeTolerance);
    auto model =
        std::make_shared<const RestitutionCollisionModel>(problem.restitution, problem.kappa, problem.maxNormalSpeed);
    auto validityChecker =
        std::make_shared<MulticopterStateValidityChecker>(si, problem.world, problem.vehicleRadius, inputs);
    auto motionValidator = std::make_shared<MulticopterMotionValidator>(si, detector, inputs, model);
    si->setStateValidityChecker(validityChecker);
    si->setMotionValidator(motionValidator);
    si->setup();

    ProblemSetup setup{
        space,  si,   std::make_shared<ompl::base::ProblemDefinition>(si), detector, motionValidator, validityChecker,
        inputs, model};

    ompl::base::ScopedState<MulticopterStateSpace> start(space), goal(space);
    start->setFromVectors(problem.start.position, problem.start.velocity, problem.start.acceleration);
    start->setTime(0.0);
    goal->setFromVectors(problem.goal.position, problem.goal.velocity, problem.goal.acceleration);
    goal->setTime(problem.timeHorizon);
    requireValid(problem, setup, "start", start);
    requireValid(problem, setup, "goal", goal);

    setup.pdef->addStartState(start);
    if (problem.goalTolerance == 0.0 && !problem.goalVelocityFree && !problem.goalAccelerationFree)
    {
        auto goalState = std::make_shared<ompl::base::GoalState>(si);
        goalState->setState(goal);
        setup.pdef->setGoal(goalState);
    }
    else
        setup.pdef->setGoal(makeGoalRegion(si, problem, 0.0));
    return setup;
}
