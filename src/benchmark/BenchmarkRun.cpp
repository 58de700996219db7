// runBenchmarkOnce(): the planner solved with a progress-sampling thread, its properties as OMPL logs them.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/benchmark/BenchmarkRun.h"

#include "cirrt/benchmark/PathFigures.h"
#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerRegistry.h"
#include "cirrt/setup/PlannerSetup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

namespace
{
    /** Numbers of the log: 12 significant digits, as OMPL's benchmark writes them. */
    std::string format(double value)
    {
        return cirrt::formatNumber(value, 12);
    }
}  // namespace

cirrt::BenchmarkRun cirrt::runBenchmarkOnce(const Problem &problem, const PlannerEntry &entry, double time,
                                            double memory, std::uint_fast32_t seed)
{
    static std::atomic<bool> seeded{false};
    if (!seeded.exchange(true))
        ompl::RNG::setSeed(seed);  // effective in a fresh process only (before the first random number)
    PlannerSetup r = makePlannerSetup(problem, entry);
    auto *ours = dynamic_cast<CIRRTstar *>(r.planner.get());
    if (ours != nullptr)
        ours->setSeed(seed);

    BenchmarkRun run;
    run.plannerName = r.logName;
    r.planner->params().getParams(run.parameters);

    // time to first solution: the first intermediate solution reported, or the first one seen
    const ompl::time::point start = ompl::time::now();
    std::atomic<double> firstSolution{std::numeric_limits<double>::infinity()};
    const auto noteSolution = [&]
    {
        double expected = std::numeric_limits<double>::infinity();
        firstSolution.compare_exchange_strong(expected, ompl::time::seconds(ompl::time::now() - start));
    };
    r.pdef->setIntermediateSolutionCallback(
        [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &, const ompl::base::Cost &)
        { noteSolution(); });

    // progress properties, sampled by a second thread as ompl::tools::Benchmark does; the memory limit too
    const auto properties = r.planner->getPlannerProgressProperties();
    const bool reportsBestCost = properties.count("best cost REAL") > 0;
    const auto sample = [&]
    {
        std::map<std::string, std::string> s;
        for (const auto &[name, value] : properties)
            s[name] = value();
        if (!reportsBestCost)
        {
            // only exact solutions: an approximate path does not reach the goal, its duration is no result
            const ompl::base::PathPtr path = r.pdef->hasExactSolution() ? r.pdef->getSolutionPath() : nullptr;
            s["best cost REAL"] = format(path ? pathFigures(path).duration : std::numeric_limits<double>::infinity());
        }
        s["time REAL"] = format(ompl::time::seconds(ompl::time::now() - start));
        return s;
    };
    const ompl::machine::MemUsage_t memoryStart = ompl::machine::getProcessMemoryUsage();
    const auto memoryLimit = static_cast<ompl::machine::MemUsage_t>(memory * 1024.0 * 1024.0);
    std::atomic<bool> outOfMemory{false}, finished{false};
    std::mutex mutex;
    std::condition_variable wake;
    run.progress.push_back(sample());
    std::thread sampler(
        [&]
        {
            std::unique_lock<std::mutex> lock(mutex);
            while (
                !wake.wait_for(lock, std::chrono::duration<double>(progressInterval), [&] { return finished.load(); }))
            {
                run.progress.push_back(sample());
                if (r.pdef->hasExactSolution())
                    noteSolution();
                if (ompl::machine::getProcessMemoryUsage() > memoryStart + memoryLimit)
                    outOfMemory = true;
            }
        });
    ompl::base::PlannerStatus status;
    try
    {
        status = r.planner->solve(ompl::base::plannerOrTerminationCondition(
            ompl::base::timedPlannerTerminationCondition(time),
            ompl::base::PlannerTerminationCondition([&outOfMemory] { return outOfMemory.load(); })));
    }
    catch (const std::exception &)
    {
        status = ompl::base::PlannerStatus::CRASH;
    }
    const double used = ompl::time::seconds(ompl::time::now() - start);
    {
        std::lock_guard<std::mutex> lock(mutex);
        finished = true;
    }
    wake.notify_all();
    sampler.join();
    run.progress.push_back(sample());
    const ompl::machine::MemUsage_t memoryEnd = ompl::machine::getProcessMemoryUsage();

    auto &p = run.properties;
    p["time REAL"] = format(used);
    p["memory REAL"] =
        format(static_cast<double>(memoryEnd > memoryStart ? memoryEnd - memoryStart : 0) / (1024.0 * 1024.0));
    p["status ENUM"] = std::to_string(static_cast<int>(static_cast<ompl::base::PlannerStatus::StatusType>(status)));
    p["seed INTEGER"] = std::to_string(seed);
    const bool solved = r.pdef->hasSolution();
    p["solved BOOLEAN"] = r.pdef->hasExactSolution() ? "1" : "0";
    if (r.si->getMotionValidator())
        p["valid segment fraction REAL"] = format(r.si->getMotionValidator()->getValidMotionFraction());
    PathFigures f;
    if (solved)
    {
        const ompl::base::PathPtr path = r.pdef->getSolutionPath();
        p["approximate solution BOOLEAN"] = r.pdef->hasApproximateSolution() ? "1" : "0";
        p["solution difference REAL"] = format(r.pdef->getSolutionDifference());
        p["solution length REAL"] = format(path->length());
        p["correct solution BOOLEAN"] = path->check() ? "1" : "0";
        if (r.pdef->hasExactSolution())
        {
            // the trajectory figures are those of a trajectory that reaches the goal
            noteSolution();
            f = pathFigures(path);
            p["trajectory duration REAL"] = format(f.duration);
            p["jerk cost REAL"] = format(f.jerkCost);
            p["time to first solution REAL"] = format(firstSolution.load());
        }
    }
    p["contacts INTEGER"] = std::to_string(f.contacts);
    ompl::base::PlannerData data(r.si);
    r.planner->getPlannerData(data);
    p["graph states INTEGER"] = std::to_string(data.numVertices());
    p["graph motions INTEGER"] = std::to_string(data.numEdges());
    if (ours != nullptr)
    {
        p["nodes INTEGER"] = std::to_string(ours->getNodeCount());
        p["collision nodes INTEGER"] = std::to_string(ours->getCollisionNodeCount());
        p["collision checks INTEGER"] = std::to_string(ours->getCollisionCheckCount());
        p["primitives INTEGER"] = std::to_string(ours->getPrimitiveCount());
    }
    else
    {
        p["nodes INTEGER"] = std::to_string(data.numVertices());
        p["collision nodes INTEGER"] = "0";
        if (isControlPlanner(r.type))
        {
            // control planners check states: every propagation step
            const auto *checker =
                dynamic_cast<const MulticopterStateValidityChecker *>(r.si->getStateValidityChecker().get());
            p["collision checks INTEGER"] = std::to_string(checker ? checker->getCheckCount() : 0);
            p["primitives INTEGER"] = "0";
        }
        else
        {
            // every motion the geometric planners check is one primitive
            p["collision checks INTEGER"] = std::to_string(r.setup.motionValidator->getCheckCount());
            p["primitives INTEGER"] = std::to_string(r.setup.motionValidator->getCheckCount());
        }
    }
    return run;
}
