// MulticopterBenchmark: an ompl::tools::Benchmark log filled with runs made elsewhere.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_BENCHMARK_MULTICOPTER_BENCHMARK_
#define CIRRT_BENCHMARK_MULTICOPTER_BENCHMARK_

#include "cirrt/benchmark/BenchmarkRun.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <cstdint>
#include <ostream>
#include <string>

namespace cirrt
{
    /** \brief OMPL's benchmark log of runs made elsewhere: an ompl::tools::Benchmark whose experiment is filled run
        by run (runs made by runBenchmarkOnce() in other processes) and written by OMPL's own writer
        (saveResultsToFile()), so that ompl_benchmark_statistics and Planner Arena read it. */
    class MulticopterBenchmark : public ompl::tools::Benchmark
    {
    public:
        /** \brief The experiment \e name on \e setup (used for the log's set-up description), with the time and
            memory limit and the run count per planner. */
        MulticopterBenchmark(ompl::geometric::SimpleSetup &setup, const std::string &name, double maxTime,
                             double maxMemory, unsigned int runCount);

        /** \brief Add a run of the planner called run.plannerName (its experiment is created on first use, in
            the order of the calls). */
        void addRun(const BenchmarkRun &run);

        /** \brief The log's description of the set-up (OMPL writes SimpleSetup::print() there). */
        void setSetupInfo(const std::string &info);

        /** \brief Set the experiment's total duration (s) and the seed recorded in the log. */
        void finish(double totalDuration, std::uint_fast32_t seed);

        /** \brief OMPL's log, with OMPL's version on its first line (OMPL 1.5.2 writes it empty, and Planner
            Arena needs one). */
        bool saveResultsToStream(std::ostream &out) const override;

        /** \brief Not supported: runs are added with addRun(). \throws ompl::Exception */
        void benchmark(const Request &request) override;
    };
}  // namespace cirrt

#endif
