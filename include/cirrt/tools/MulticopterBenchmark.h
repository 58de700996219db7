/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_TOOLS_MULTICOPTER_BENCHMARK_
#define CIRRT_TOOLS_MULTICOPTER_BENCHMARK_

#include "cirrt/io/ProblemFile.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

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

    /** \brief A planner of a problem file with everything it runs on. */
    struct PlannerSetup
    {
        /** \brief The planner's registry name ("cirrtstar", "geometric_rrtstar", "control_sst", ...). */
        std::string type;
        ProblemSetup setup;
        /** \brief setup.si for CIRRTstar and the geometric planners, makeControlSpaceInformation() for the
            control planners. */
        ompl::base::SpaceInformationPtr si;
        /** \brief makeGoalRegionProblemDefinition() with the problem's goal.threshold: the same start, goal and
            minimum-time objective for every planner (CIRRTstar reaches the goal state exactly). */
        ompl::base::ProblemDefinitionPtr pdef;
        /** \brief The planner with the entry's parameters and name applied, its problem definition set, set up. */
        ompl::base::PlannerPtr planner;
        /** \brief Its name in benchmark logs: OMPL's ("geometric_RRTstar", "control_SST"), or CIRRTstar's
            name, or the entry's `type.name`. */
        std::string logName;
    };

    /** \brief Build the planner of \e entry (of \e problem's [planner] section, or made up with just a type) and
        everything it runs on. \throws ompl::Exception naming the problem file and line for an unknown or
        ambiguous planner name, an unknown parameter or a bad value. */
    PlannerSetup makePlannerSetup(const Problem &problem, const PlannerEntry &entry);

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

    /** \brief Check the planner entries of \e problem (names and parameters) without running them; returns the
        name each gets in the log. \throws ompl::Exception naming the file and line of the first bad entry. */
    std::vector<std::string> checkPlannerEntries(const Problem &problem);

    /** \brief A run as JSON, and back (how cirrt_benchmark's worker processes report). */
    nlohmann::json toJson(const BenchmarkRun &run);
    BenchmarkRun benchmarkRunFromJson(const nlohmann::json &json);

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
