// Micro benchmark of one short plan of the tunnel as the Python package's Problem.plan() runs it (the planner's
// entry, set-up and 50 CIRRTstar iterations through cirrt::solvePlanner): the C++ side of plan()'s overhead
// (scripts/bench_python.py subtracts it from the Python call's time). And how soon solve() returns once its
// termination condition turns true, with one and two threads (CIRRTstar::setThreads(): every thread must stop within
// 10 ms).
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/PlanningRun.h"

#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>

namespace
{
    void BM_PlanTunnel50Iterations(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const cirrt::Problem problem = cirrt::loadProblem(CIRRT_BENCHMARK_CONFIGS "/tunnel.cfg");
        std::uint64_t k = 0;
        for (auto _ : state)
        {
            const std::uint64_t seed = k++ % 100 + 1;  // seeds 1-100 in turn, as the Python side
            cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, "cirrtstar"));
            const auto budget = cirrt::planningBudget(*setup.planner, 60.0, 50);
            const cirrt::PlanningRun run = cirrt::solvePlanner(std::move(setup), budget, seed);
            benchmark::DoNotOptimize(run.nodes);
        }
    }
    BENCHMARK(BM_PlanTunnel50Iterations)->Unit(benchmark::kMillisecond)->Iterations(1000);

    /** The time from the first evaluation of the termination condition that returns true (at 0.3 s) to the return
        of solve() (the benchmark's time, manual), on problem \e state.range(0) with \e state.range(1) threads; the
        counter "max_ms" is the longest of the runs. */
    void BM_StopLatency(benchmark::State &state)
    {
        using Clock = std::chrono::steady_clock;
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const char *problems[] = {"tunnel", "forest", "hysst_tunnel"};
        const std::string name = problems[state.range(0)];
        const cirrt::Problem problem = cirrt::loadProblem(CIRRT_BENCHMARK_CONFIGS "/" + name + ".cfg");
        cirrt::PlannerEntry entry = cirrt::findPlannerEntry(problem, "cirrtstar");
        cirrt::setPlannerParameter(entry, "threads", std::to_string(state.range(1)));
        double longest = 0.0;
        std::uint64_t k = 0;
        for (auto _ : state)
        {
            cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, entry);
            auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
            planner->setSeed(static_cast<std::uint_fast32_t>(++k));
            const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(300);
            Clock::time_point stopped{};
            planner->solve(ompl::base::PlannerTerminationCondition([&] {
                const Clock::time_point now = Clock::now();
                if (now < deadline)
                    return false;
                if (stopped == Clock::time_point{})
                    stopped = now;
                return true;
            }));
            const double latency = std::chrono::duration<double>(Clock::now() - stopped).count();
            longest = std::max(longest, latency);
            state.SetIterationTime(latency);
        }
        state.SetLabel(name + ", threads " + std::to_string(state.range(1)));
        state.counters["max_ms"] = 1e3 * longest;
    }
    BENCHMARK(BM_StopLatency)
        ->ArgsProduct({{0, 1, 2}, {1, 2}})
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(20);
}  // namespace
