// BenchmarkRun and runBenchmarkOnce(): one run of a planner entry, with OMPL's run and progress properties.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_BENCHMARK_BENCHMARK_RUN_
#define CIRRT_BENCHMARK_BENCHMARK_RUN_

#include "cirrt/io/ProblemFile.h"

#include <ompl/tools/benchmark/Benchmark.h>

#include <cstdint>
#include <string>

namespace cirrt
{
    /** \brief One benchmark run: OMPL's run properties (name and type in the key, as ompl::tools::Benchmark
        writes them) and the progress properties sampled during the run. */
    struct BenchmarkRun
    {
        ompl::tools::Benchmark::RunProperties properties;
        ompl::tools::Benchmark::RunProgressData progress;
        /** \brief The planner's parameters (the log's common properties of the planner). */
        ompl::tools::Benchmark::RunProperties parameters;
        /** \brief Name of the planner in the log (OMPL's "geometric_RRTstar", or our "CIRRTstar" or the
            problem file's `type.name`). */
        std::string plannerName;
    };

    /** \brief Interval between two samples of the progress properties (s), as ompl::tools::Benchmark's default. */
    constexpr double progressInterval = 0.05;

    /** \brief Solve \e problem once with the planner of \e entry (its parameters applied) for at most \e time
        seconds and \e memory MB, after seeding OMPL's random number generators with \e seed.

        Every planner gets the same start, goal, obstacles, vehicle limits and minimum-time objective: CIRRTstar
        and CERRTstar reach the goal state exactly, the stock planners get a MulticopterGoalRegion of
        goal.threshold (makeGoalRegionProblemDefinition()); geometric planners run on the space information with
        the MulticopterMotionValidator, control planners on makeControlSpaceInformation().

        Run properties: OMPL's (time, memory, status, solved, approximate solution, solution difference,
        solution length, correct solution, graph states, graph motions) and ours: "trajectory duration REAL",
        "jerk cost REAL", "contacts INTEGER", "nodes INTEGER", "collision nodes INTEGER", "collision checks
        INTEGER", "primitives INTEGER", "time to first solution REAL", "seed INTEGER". Progress properties: the
        planner's own, sampled every progressInterval, with "time REAL" and, for planners that do not report it,
        "best cost REAL" (the best trajectory duration so far; inf before a solution).

        Stock OMPL planners draw their random numbers from OMPL's global seed, which can only be set before the
        first random number of the process: call this in a fresh process (cirrt_benchmark forks one per run) for
        results that depend on \e seed alone. \throws ompl::Exception for a bad planner entry (unknown name or
        parameter, bad value), naming the problem file and line. */
    BenchmarkRun runBenchmarkOnce(const Problem &problem, const PlannerEntry &entry, double time, double memory,
                                  std::uint_fast32_t seed);

}  // namespace cirrt

#endif
