// cirrt_benchmark::LogsWritten, writeLogs() and buildDatabase().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_benchmark's outputs: OMPL's benchmark log of each config (MulticopterBenchmark) and Planner Arena's
// database built from them (Debian's ompl_benchmark_statistics).

#ifndef CIRRT_TOOLS_BENCHMARK_LOGS_
#define CIRRT_TOOLS_BENCHMARK_LOGS_

#include "RunPlan.h"

#include <chrono>
#include <string>
#include <vector>

namespace cirrt_benchmark
{
    /** \brief What writeLogs() did. */
    struct LogsWritten
    {
        std::vector<std::string> logs;  ///< the logs written
        bool failed = false;            ///< a run failed (it is in its log as a crash) or a log was not written
    };

    /** \brief Write each config's log with OMPL's writer from the runs' results (\e exitStatus, as runJobs()
        returns it): a run whose process failed is in it with OMPL's crash status, so the database keeps it. A
        config without runs in this shard gets no log (and a line saying so). */
    LogsWritten writeLogs(const std::vector<Config> &configs, const std::vector<Job> &work,
                          const std::vector<int> &exitStatus, const Options &options,
                          std::chrono::steady_clock::time_point started);

    /** \brief Build Planner Arena's database \e db from \e logs with ompl_benchmark_statistics.
        \return whether it was built (a message on stderr otherwise). */
    bool buildDatabase(const std::string &db, const std::vector<std::string> &logs);
}  // namespace cirrt_benchmark

#endif
