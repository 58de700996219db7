// Micro benchmarks of the first-contact detector: the published forest and single-sphere benchmarks of Bucki and
// Mueller (IROS 2019, Sec. IV-B), and the growth with the number of obstacles next to dense sampling.
#include "../TestUtilities.h"

#include "cirrt/collision/RapidCollisionDetector.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace
{
    using cirrt::ConvexObstacle;
    using cirrt::MinimumJerkPrimitive;
    using cirrt::RapidCollisionDetector;
    using cirrt::World;
    using Vector3 = Eigen::Vector3d;

    double minimum(const std::vector<double> &v)
    {
        return *std::min_element(v.begin(), v.end());
    }

    double uniform(std::mt19937_64 &rng, double lo, double hi)
    {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    }

    /** The forest: five 0.5 x 0.5 x 5 m boxes, two of them rotated about x. */
    std::shared_ptr<World> forest()
    {
        auto world = std::make_shared<World>();
        const Vector3 size(0.5, 0.5, 5.0);
        const double quarter = std::acos(-1.0) / 4;
        world->addObstacle(ConvexObstacle::box("a", Vector3(-1.75, 1.5, 0), size));
        world->addObstacle(ConvexObstacle::box("b", Vector3(0.5, -1.5, 0), size));
        world->addObstacle(ConvexObstacle::box("c", Vector3(1.5, 0.5, 0), size));
        world->addObstacle(ConvexObstacle::box("d", Vector3(-1, -1, 0), size, Vector3(quarter, 0, 0)));
        world->addObstacle(ConvexObstacle::box("e", Vector3(0, 0.8, -0.3), size, Vector3(-quarter, 0, 0)));
        return world;
    }

    std::vector<MinimumJerkPrimitive> forestPrimitives()
    {
        std::mt19937_64 rng(2019);
        std::vector<MinimumJerkPrimitive> v;
        const Vector3 z = Vector3::Zero();
        for (int i = 0; i < 4096; ++i)
            v.emplace_back(Vector3(-2.5, 0, 0), Vector3(uniform(rng, 2, 8), uniform(rng, -2, 2), uniform(rng, -2, 2)),
                           Vector3(uniform(rng, 4, 10), uniform(rng, -2, 2), uniform(rng, -2, 2)),
                           cirrt_test::uniformVector(rng, 2.5), z, z, uniform(rng, 0.5, 2.0));
        return v;
    }

    void BM_ForestFirstContact(benchmark::State &state)
    {
        const RapidCollisionDetector detector(forest(), 0.0, 0.002);
        const auto primitives = forestPrimitives();
        std::size_t i = 0, contacts = 0;
        for (auto _ : state)
        {
            const auto r = detector.firstContact(primitives[i++ & 4095]);
            contacts += r.status == cirrt::CollisionStatus::Contact;
            benchmark::DoNotOptimize(r);
        }
        state.SetItemsProcessed(state.iterations());
        state.counters["contact fraction"] = static_cast<double>(contacts) / state.iterations();
        state.counters["sections"] =
            static_cast<double>(detector.getSectionCount()) / static_cast<double>(detector.getPrimitiveCheckCount());
        state.counters["obstacles searched"] = static_cast<double>(detector.getObstacleCheckCount()) /
                                               static_cast<double>(detector.getPrimitiveCheckCount());
    }
    BENCHMARK(BM_ForestFirstContact)->ComputeStatistics("min", minimum);

    void BM_SingleSphereFirstContact(benchmark::State &state)
    {
        std::mt19937_64 rng(2020);
        std::vector<std::unique_ptr<RapidCollisionDetector>> detectors;
        std::vector<MinimumJerkPrimitive> primitives;
        for (int i = 0; i < 1024; ++i)
        {
            auto world = std::make_shared<World>();
            world->addObstacle(ConvexObstacle::sphere("s", cirrt_test::uniformVector(rng, 4), uniform(rng, 0.1, 1.5)));
            detectors.push_back(std::make_unique<RapidCollisionDetector>(world, 0.0, 0.002));
            primitives.emplace_back(cirrt_test::uniformVector(rng, 4), cirrt_test::uniformVector(rng, 4),
                                    cirrt_test::uniformVector(rng, 4), cirrt_test::uniformVector(rng, 4),
                                    cirrt_test::uniformVector(rng, 4), cirrt_test::uniformVector(rng, 4),
                                    uniform(rng, 0.2, 4.0));
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            const std::size_t k = i++ & 1023;
            benchmark::DoNotOptimize(detectors[k]->firstContact(primitives[k]));
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_SingleSphereFirstContact)->ComputeStatistics("min", minimum);

    /** n random boxes (edges 0.2 to 1 m, random orientation) in a 20 m cube, and primitives of the issue's
        distribution placed in it. */
    struct Scale
    {
        std::shared_ptr<World> world;
        std::vector<MinimumJerkPrimitive> primitives;

        explicit Scale(int n)
        {
            std::mt19937_64 rng(2021 + n);
            world = std::make_shared<World>();
            for (int i = 0; i < n; ++i)
                world->addObstacle(
                    ConvexObstacle::box("b", Vector3::Constant(10.0) + cirrt_test::uniformVector(rng, 10),
                                        Vector3(uniform(rng, 0.2, 1), uniform(rng, 0.2, 1), uniform(rng, 0.2, 1)),
                                        cirrt_test::uniformVector(rng, 3.14)));
            for (int i = 0; i < 1024; ++i)
            {
                auto c = cirrt_test::randomCase(rng);
                c.p0 = Vector3::Constant(10.0) + cirrt_test::uniformVector(rng, 8);
                c.pf += c.p0;
                primitives.push_back(c.primitive());
            }
        }
    };

    void BM_ScaleFirstContact(benchmark::State &state)
    {
        const Scale scale(static_cast<int>(state.range(0)));
        const RapidCollisionDetector detector(scale.world, 0.1, 0.002);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(detector.firstContact(scale.primitives[i++ & 1023]));
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_ScaleFirstContact)
        ->Arg(1)
        ->Arg(10)
        ->Arg(100)
        ->Arg(1000)
        ->Arg(10000)
        ->ComputeStatistics("min", minimum);

    /** Dense sampling at the same time resolution (2 ms): each sample queries the broad phase around it and
        tests the candidates. */
    void BM_ScaleDenseSampling(benchmark::State &state)
    {
        const Scale scale(static_cast<int>(state.range(0)));
        const double r = 0.1, dt = 0.002;
        std::vector<std::size_t> candidates;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const MinimumJerkPrimitive &p = scale.primitives[i++ & 1023];
            double first = -1.0;
            for (double t = 0.0; t <= p.getDuration() && first < 0.0; t += dt)
            {
                const Vector3 x = p.position(t);
                candidates.clear();
                scale.world->queryBox(Eigen::AlignedBox3d(x.array() - r, x.array() + r), candidates);
                for (std::size_t k : candidates)
                    if (scale.world->getObstacle(k).contains(x, r))
                    {
                        first = t;
                        break;
                    }
            }
            benchmark::DoNotOptimize(first);
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_ScaleDenseSampling)
        ->Arg(1)
        ->Arg(10)
        ->Arg(100)
        ->Arg(1000)
        ->Arg(10000)
        ->ComputeStatistics("min", minimum);
}  // namespace

namespace
{
    /** Closest point of a rotated box: the analytic formula against FCL's GJK on the same box as a hull (the
        issue asks to keep the faster for boxes). */
    void closestPointBenchmark(benchmark::State &state, bool analytic)
    {
        const auto box = ConvexObstacle::box("b", Vector3(0.5, -0.2, 0.1), Vector3(1, 2, 0.5), Vector3(0.3, 0.2, 0.9));
        const auto hull = ConvexObstacle::hull("h", box.getVertices());
        const ConvexObstacle &o = analytic ? box : hull;
        std::mt19937_64 rng(2022);
        std::vector<Vector3> points;
        for (int i = 0; i < 1024; ++i)
            points.push_back(cirrt_test::uniformVector(rng, 3));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(o.closestPoint(points[i++ & 1023]));
        state.SetItemsProcessed(state.iterations());
    }

    void BM_BoxClosestPointAnalytic(benchmark::State &state)
    {
        closestPointBenchmark(state, true);
    }
    BENCHMARK(BM_BoxClosestPointAnalytic)->ComputeStatistics("min", minimum);

    void BM_BoxClosestPointFclGjk(benchmark::State &state)
    {
        closestPointBenchmark(state, false);
    }
    BENCHMARK(BM_BoxClosestPointFclGjk)->ComputeStatistics("min", minimum);
}  // namespace
