// problem_file::readEntries(), trim() and lower(): a problem file's lines as entries.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The lines of a problem file as entries: boost::program_options reads the keys, a scan of the lines gives them
// their sections and line numbers.

#include "ProblemFileSyntax.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <sstream>
#include <utility>

namespace po = boost::program_options;

namespace
{
    using cirrt::ProblemFileError;
    using cirrt::problem_file::Entry;
    using cirrt::problem_file::trim;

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
            {"problem.vehicle.clearance", "closest pass to an obstacle not struck (m)"},
            {"problem.vehicle.thrust.min", "minimum mass-normalised thrust (m/s^2)"},
            {"problem.vehicle.thrust.max", "maximum mass-normalised thrust (m/s^2)"},
            {"problem.vehicle.rate.max", "maximum body rate (rad/s)"},
            {"problem.collision.restitution", "coefficient of restitution"},
            {"problem.collision.kappa", "tangential impulse constant"},
            {"problem.collision.max_normal_speed", "largest survivable normal impact speed (m/s)"},
            {"problem.collision.min_normal_speed", "slowest normal speed of a planned contact (m/s)"},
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
                    throw ProblemFileError(where + ": unknown section '" + s +
                                                  "' (expected [problem], [benchmark] or [planner])");
                continue;
            }
            const auto eq = s.find('=');
            if (eq == std::string::npos)
                throw ProblemFileError(where + ": expected 'key = value' or '[section]', got '" + s + "'");
            Entry e{section, trim(s.substr(0, eq)), trim(s.substr(eq + 1)), line};
            if (e.key.empty())
                throw ProblemFileError(where + ": missing key before '=' in '" + s + "'");
            entries.push_back(std::move(e));
        }
        return entries;
    }

}  // namespace

std::string cirrt::problem_file::trim(const std::string &s)
{
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string cirrt::problem_file::lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::vector<cirrt::problem_file::Entry> cirrt::problem_file::readEntries(const std::string &text,
                                                                         const std::string &source)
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
        throw ProblemFileError(source + ": " + e.what());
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
            throw ProblemFileError(where + ": key '" + e.key + "' = '" + e.value +
                                          "' outside any section (expected [problem], [benchmark] or [planner] "
                                          "before it)");
        if (o.unregistered)
            throw ProblemFileError(where + ": unknown key '" + e.key + "' in [" + e.section + "] (value '" +
                                          e.value + "'; benchmark_configs/README.md lists the keys)");
        entries.push_back(std::move(e));
    }
    return entries;
}
