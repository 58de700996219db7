// cirrt_benchmark: configs checked, this shard's runs in worker processes, then the logs and database.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_benchmark CONFIG.cfg... [--output DIR] [--runs N] [--time SEC] [--jobs N] [--shard I/N] [--db FILE]
//
// Benchmarks the planners of each problem file's [planner] section and writes OMPL's benchmark log, one per
// config (per shard): DIR/NAME.log, or DIR/NAME.shard-I-of-N.log. --db builds the SQLite database of Planner
// Arena from the logs with Debian's ompl_benchmark_statistics.
//
// Each run is a fresh process (fork) that seeds OMPL's random numbers with 1 + the run's index before anything
// else, so a run's result depends on its index alone: shards I/N (the runs whose index over the config, planner by
// planner, is I modulo N) partition the benchmark reproducibly, and --jobs N runs N of them at a time.
// Exit status: 0 done, 1 a run or the database failed, 2 bad input.

#include "benchmark/Logs.h"
#include "benchmark/Options.h"
#include "benchmark/RunPlan.h"
#include "benchmark/Workers.h"

#include <ompl/util/Console.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>

using namespace cirrt_benchmark;

namespace
{
    /** The tool: check the configs, plan the runs of the shard, run them, write the logs and the database. */
    int benchmark(int argc, char **argv)
    {
        const Options options = parseOptions(argc, argv);
        if (options.help)
        {
            std::cout << usage;
            return 0;
        }
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        catchInterruptions();

        // Read and check every config before running anything; the runs of this shard.
        const std::filesystem::path scratch = makeScratchDirectory();
        const std::vector<Config> configs = loadConfigs(options, scratch);
        const std::vector<Job> work = planRuns(configs, options, scratch);

        // Run them, --jobs at a time, each in a fresh process.
        const auto started = std::chrono::steady_clock::now();
        const auto exitStatus = runJobs(configs, work, options.jobs, scratch, started);
        if (!exitStatus)
            return 130;

        // The logs, written by OMPL's writer, and the database built from them.
        const LogsWritten written = writeLogs(configs, work, *exitStatus, options, started);
        std::filesystem::remove_all(scratch);
        if (!options.db.empty() && !written.logs.empty() && !buildDatabase(options.db, written.logs))
            return 1;
        return written.failed ? 1 : 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        return benchmark(argc, argv);
    }
    catch (const std::exception &e)  // nothing the checks let through should get here; the scratch directory goes
    {
        std::cerr << "cirrt_benchmark: " << e.what() << "\n";
        return 1;
    }
}
