// Micro benchmarks of the primitive: generation + cost, and the input feasibility test, over the random
// cases (start at the origin; start velocity and acceleration and the whole end state uniform in [-4, 4] per
// axis; T uniform in [0.2, 4] s; thrust in [5, 30] m/s^2, body rate <= 20 rad/s, minimum section 2 ms; 3D).
#include "../TestUtilities.h"

#include "cirrt/primitive/InputFeasibilityChecker.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace
{
    // The machine is shared: besides mean and median, report the fastest repetition, the least disturbed.
    double minimum(const std::vector<double> &v)
    {
        return *std::min_element(v.begin(), v.end());
    }

    const std::vector<cirrt_test::RandomCase> &cases()
    {
        static const std::vector<cirrt_test::RandomCase> c = []
        {
            std::mt19937_64 rng(2015);
            std::vector<cirrt_test::RandomCase> v;
            for (int i = 0; i < 4096; ++i)
                v.push_back(cirrt_test::randomCase(rng));
            return v;
        }();
        return c;
    }

    /** The primitives of cases(), built once. */
    const std::vector<cirrt::MinimumJerkPrimitive> &builtPrimitives()
    {
        static const std::vector<cirrt::MinimumJerkPrimitive> p = []
        {
            std::vector<cirrt::MinimumJerkPrimitive> v;
            for (const auto &k : cases())
                v.push_back(k.primitive());
            return v;
        }();
        return p;
    }

    void BM_GenerationAndCost(benchmark::State &state)
    {
        const auto &c = cases();
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto &k = c[i++ & 4095];
            const cirrt::MinimumJerkPrimitive p(k.p0, k.v0, k.a0, k.pf, k.vf, k.af, k.T);
            benchmark::DoNotOptimize(p.getCost());
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_GenerationAndCost)->ComputeStatistics("min", minimum);

    void BM_InputFeasibility(benchmark::State &state)
    {
        const auto &primitives = builtPrimitives();
        const cirrt::InputFeasibilityChecker checker(5.0, 30.0, 20.0, 0.002);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(checker.check(primitives[i++ & 4095]));
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_InputFeasibility)->ComputeStatistics("min", minimum);

    void BM_GenerationCostAndFeasibility(benchmark::State &state)
    {
        const auto &c = cases();
        const cirrt::InputFeasibilityChecker checker(5.0, 30.0, 20.0, 0.002);
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto &k = c[i++ & 4095];
            const cirrt::MinimumJerkPrimitive p(k.p0, k.v0, k.a0, k.pf, k.vf, k.af, k.T);
            benchmark::DoNotOptimize(p.getCost());
            benchmark::DoNotOptimize(checker.check(p));
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_GenerationCostAndFeasibility)->ComputeStatistics("min", minimum);

    /** Planes of the half-space benchmarks: a point uniform in [-3, 3]^3 and a uniform random direction, one
        per case. */
    struct Plane
    {
        Eigen::Vector3d point, normal;
    };

    const std::vector<Plane> &planes()
    {
        static const std::vector<Plane> p = []
        {
            std::mt19937_64 rng(2019);
            std::vector<Plane> v;
            for (int i = 0; i < 4096; ++i)
                v.push_back({cirrt_test::uniformVector(rng, 3), cirrt_test::uniformVector(rng, 1).normalized()});
            return v;
        }();
        return p;
    }

    void BM_HalfSpaceTest(benchmark::State &state)
    {
        const auto &primitives = builtPrimitives();
        const auto &pl = planes();
        std::size_t i = 0;
        for (auto _ : state)
        {
            const std::size_t k = i++ & 4095;
            benchmark::DoNotOptimize(primitives[k].staysInHalfSpace(pl[k].point, pl[k].normal));
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_HalfSpaceTest)->ComputeStatistics("min", minimum);

    void BM_MinimumPlaneDistance(benchmark::State &state)
    {
        const auto &primitives = builtPrimitives();
        const auto &pl = planes();
        std::size_t i = 0;
        for (auto _ : state)
        {
            const std::size_t k = i++ & 4095;
            benchmark::DoNotOptimize(
                primitives[k].minimumPlaneDistance(pl[k].point, pl[k].normal, 0.0, primitives[k].getDuration()));
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_MinimumPlaneDistance)->ComputeStatistics("min", minimum);

    /** The C++ side of the Python package's benchmark (scripts/bench_python.py): position() of one primitive at
        10^6 times spread over [0, T] into an (N, 3) buffer, as MinimumJerkPrimitive.position(t) does for an
        array t. */
    void BM_PositionAt1e6Times(benchmark::State &state)
    {
        const cirrt::MinimumJerkPrimitive p(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d(2, 1, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            2.0);
        constexpr std::size_t n = 1000000;
        std::vector<double> times(n), out(3 * n);
        for (std::size_t i = 0; i < n; ++i)
            times[i] = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1);
        for (auto _ : state)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                const Eigen::Vector3d x = p.position(times[i]);
                out[3 * i] = x.x();
                out[3 * i + 1] = x.y();
                out[3 * i + 2] = x.z();
            }
            benchmark::DoNotOptimize(out.data());
            benchmark::ClobberMemory();
        }
    }
    BENCHMARK(BM_PositionAt1e6Times)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);
}  // namespace
