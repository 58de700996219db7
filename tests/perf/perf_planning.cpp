// Micro benchmark of one short plan of the tunnel as the Python package's Problem.plan() runs it (the planner's
// entry, set-up and 50 CIRRTstar iterations through cirrt::solvePlanner): the C++ side of plan()'s overhead
// (scripts/bench_python.py subtracts it from the Python call's time).
#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/PlanningRun.h"

#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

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
}  // namespace
