// cirrt_benchmark::catchInterruptions(), spawn(), inChild() and runJobs().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_benchmark's processes: each run is a fresh child process (fork) that writes its BenchmarkRun as JSON to a
// file of the scratch directory; the parent runs --jobs of them at a time, stops the hung ones, and stops them all
// on SIGINT or SIGTERM.

#ifndef CIRRT_TOOLS_BENCHMARK_WORKERS_
#define CIRRT_TOOLS_BENCHMARK_WORKERS_

#include "RunPlan.h"

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace cirrt_benchmark
{
    /** \brief From now on, SIGINT and SIGTERM only set a flag, which runJobs() looks at. */
    void catchInterruptions();

    /** \brief fork() with the streams flushed (or they are written twice); the child ends on SIGINT and SIGTERM.
        Exits through bad() if it cannot fork. */
    pid_t spawn();

    /** \brief Run \e body in a child process; its exit status (or 128 + signal). */
    int inChild(const std::function<int()> &body);

    /** \brief Run \e work, \e jobs at a time, each in a fresh process that seeds OMPL with 1 + the run's index,
        with a progress bar on stderr. A run still going long after its time limit (2 * time + 30 s) is killed.
        \return each run's exit status (0: its result file is written; else 128 + signal, or 3), or nothing if
        interrupted: then the runs in flight are stopped, \e scratch is removed and the interruption reported. */
    std::optional<std::vector<int>> runJobs(const std::vector<Config> &configs, const std::vector<Job> &work,
                                            unsigned long jobs, const std::filesystem::path &scratch,
                                            std::chrono::steady_clock::time_point started);
}  // namespace cirrt_benchmark

#endif
