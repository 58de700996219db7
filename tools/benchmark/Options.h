// cirrt_benchmark::Options, usage and parseOptions().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_benchmark's command line: its options, their parser and the tool's bad-input exit.

#ifndef CIRRT_TOOLS_BENCHMARK_OPTIONS_
#define CIRRT_TOOLS_BENCHMARK_OPTIONS_

#include <optional>
#include <string>
#include <vector>

namespace cirrt_benchmark
{
    /** \brief The tool's usage text (--help, and after a bad option). */
    extern const char *const usage;

    /** \brief What the command line asks for; an option not given takes each config's [benchmark] value. */
    struct Options
    {
        std::vector<std::string> configPaths;
        std::optional<std::string> output;  ///< --output DIR
        std::optional<unsigned long> runs;  ///< --runs N (per planner)
        std::optional<double> time;         ///< --time SEC (per run)
        unsigned long jobs = 1;             ///< --jobs N: runs at a time
        unsigned long shard = 0;            ///< --shard I/N: I
        unsigned long shards = 1;           ///< --shard I/N: N
        std::string db;                     ///< --db FILE, or empty
        bool help = false;                  ///< --help: print the usage, nothing else
    };

    /** \brief Print "cirrt_benchmark: MESSAGE" (and the usage) on stderr and exit with status 2 (bad input). */
    [[noreturn]] void bad(const std::string &message, bool showUsage = true);

    /** \brief The options of \e argv; exits through bad() on a bad one. Parsing stops at --help. */
    Options parseOptions(int argc, char **argv);
}  // namespace cirrt_benchmark

#endif
