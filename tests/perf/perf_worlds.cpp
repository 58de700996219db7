// Micro benchmarks of large worlds (issue 14): loading a map of about 10^6 voxels (a forest of 450 solid trunks at
// 5 cm, made once by the benchmark) into merged boxes and first-contact checks among them; loading a YAML world of
// 2 x 10^5 boxes.
#include "cirrt/collision/OctomapObstacles.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/World.h"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace
{
    /** A scratch file of the benchmark run, removed at exit: \e write fills it the first time. */
    std::string scratchFile(const std::string &name, void (*write)(const std::string &path))
    {
        const std::string path =
            (std::filesystem::temp_directory_path() / ("cirrt_perf_" + std::to_string(::getpid()) + "_" + name))
                .string();
        write(path);
        return path;
    }

    /** The forest map's file, written on first use: trunks of radius 0.15 m and height 4 m in a 30 m square. */
    const std::string &forestMap()
    {
        static const std::string path = scratchFile("forest.bt", [](const std::string &file)
        {
            octomap::OcTree tree(0.05);
            std::mt19937_64 rng(1);
            std::uniform_real_distribution<double> u(0.0, 30.0);
            for (int t = 0; t < 450; ++t)
            {
                const double cx = u(rng), cy = u(rng);
                for (double x = cx - 0.15; x <= cx + 0.15; x += 0.05)
                    for (double y = cy - 0.15; y <= cy + 0.15; y += 0.05)
                        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= 0.15 * 0.15)
                            for (double z = 0.025; z < 4.0; z += 0.05)
                                tree.updateNode(octomap::point3d(float(x), float(y), float(z)), true, true);
            }
            tree.updateInnerOccupancy();
            tree.writeBinary(file);
        });
        // registered after the path is built: it runs before the path is destroyed
        static const bool removed = std::atexit([] { std::filesystem::remove(forestMap()); }) == 0;
        (void)removed;
        return path;
    }

    void BM_OctomapForestLoad(benchmark::State &state)
    {
        std::size_t boxes = 0;
        for (auto _ : state)
        {
            const auto world = cirrt::World::load(forestMap());
            boxes = world->getObstacleCount();
            benchmark::DoNotOptimize(world);
        }
        const cirrt::OctomapObstacles map = cirrt::readOctomap(forestMap());
        state.counters["voxels"] = static_cast<double>(map.cells);
        state.counters["merged boxes"] = static_cast<double>(boxes);
    }
    BENCHMARK(BM_OctomapForestLoad)->Unit(benchmark::kMillisecond);

    void BM_OctomapForestFirstContact(benchmark::State &state)
    {
        const cirrt::RapidCollisionDetector detector(cirrt::World::load(forestMap()), 0.2, 1e-3);
        std::mt19937_64 rng(2);
        std::uniform_real_distribution<double> u(0.0, 30.0), z(0.5, 3.5), step(-1.5, 1.5);
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        std::vector<cirrt::MinimumJerkPrimitive> primitives;
        for (int i = 0; i < 4096; ++i)
        {
            const Eigen::Vector3d a(u(rng), u(rng), z(rng));
            primitives.emplace_back(a, zero, zero, a + Eigen::Vector3d(step(rng), step(rng), 0.0), zero, zero, 1.0);
        }
        std::size_t i = 0, contacts = 0;
        for (auto _ : state)
        {
            const auto r = detector.firstContact(primitives[i++ & 4095]);
            contacts += r.status == cirrt::CollisionStatus::Contact;
            benchmark::DoNotOptimize(r);
        }
        state.counters["contact fraction"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
    }
    BENCHMARK(BM_OctomapForestFirstContact);

    /** A YAML world of 2 x 10^5 small boxes in a 100 m x 100 m x 10 m box, written on first use. */
    const std::string &yamlBoxes()
    {
        static const std::string path = scratchFile("boxes.yaml", [](const std::string &file)
        {
            std::ofstream out(file);
            out << "bounds: {min: [0, 0, 0], max: [100, 100, 10]}\nobstacles:\n";
            std::mt19937_64 rng(3);
            std::uniform_real_distribution<double> u(0.0, 100.0), z(0.0, 10.0);
            out.precision(6);
            for (int i = 0; i < 200000; ++i)
                out << "  - box: {center: [" << u(rng) << ", " << u(rng) << ", " << z(rng)
                    << "], size: [0.05, 0.05, 0.05]}\n";
        });
        static const bool removed = std::atexit([] { std::filesystem::remove(yamlBoxes()); }) == 0;
        (void)removed;
        return path;
    }

    void BM_YamlWorldOf200000BoxesLoad(benchmark::State &state)
    {
        std::size_t n = 0;
        for (auto _ : state)
        {
            const auto world = cirrt::World::load(yamlBoxes());
            n = world->getObstacleCount();
            benchmark::DoNotOptimize(world);
        }
        state.counters["obstacles"] = static_cast<double>(n);
    }
    BENCHMARK(BM_YamlWorldOf200000BoxesLoad)->Unit(benchmark::kMillisecond);
}  // namespace
