// cirrt_benchmark::Config, Job, makeScratchDirectory(), loadConfigs() and planRuns().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// What cirrt_benchmark runs: the configs, read and checked before anything runs, and this shard's runs of them.

#ifndef CIRRT_TOOLS_BENCHMARK_RUN_PLAN_
#define CIRRT_TOOLS_BENCHMARK_RUN_PLAN_

#include "Options.h"

#include "cirrt/io/ProblemFile.h"

#include <filesystem>
#include <string>
#include <vector>

namespace cirrt_benchmark
{
    /** \brief A problem file to benchmark, with what the command line makes of it. */
    struct Config
    {
        cirrt::Problem problem;
        std::vector<std::string> names;  ///< log name of each planner entry
        unsigned int runs;               ///< runs per planner
        double time;                     ///< time per run (s)
        std::string log;                 ///< the log file this shard writes
    };

    /** \brief One run: planner entry \e entry of config \e config, seeded with 1 + \e run. */
    struct Job
    {
        std::size_t config, entry;
        unsigned int run;
        std::string result;  ///< file the worker writes (BenchmarkRun's JSON)
    };

    /** \brief A fresh scratch directory in the temporary directory (the workers' results go there); exits through
        bad() if it cannot be made. It is removed when this process exits, whichever way (an exception that
        leaves main() is caught there). */
    std::filesystem::path makeScratchDirectory();

    /** \brief Read and check every config of \e options before anything runs: its problem file, its planner
        entries (checkPlannerEntries(), in a child process: the parent must not draw a random number before it
        forks the runs, or their seeds would not take), distinct log names of its planners, its output directory
        (made and written to) and a problem name of its own. On bad input, removes \e scratch and exits with
        status 2 (through bad()). */
    std::vector<Config> loadConfigs(const Options &options, const std::filesystem::path &scratch);

    /** \brief The runs of this shard: those whose index over their config, planner by planner
        (entry * runs + run), is the shard's modulo the number of shards. */
    std::vector<Job> planRuns(const std::vector<Config> &configs, const Options &options,
                              const std::filesystem::path &scratch);
}  // namespace cirrt_benchmark

#endif
