// Micro benchmarks of large worlds (issue 14): loading a map of about 10^6 voxels (a forest of 450 solid trunks at
// 5 cm, made once by the benchmark) into merged boxes and first-contact checks among them; loading a YAML world of
// 2 x 10^5 boxes, and refusing a problem on that world whose goal is inside one of them.
#include "cirrt/collision/OctomapObstacles.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/World.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/ProblemSetup.h"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <chrono>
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
        forestMap();  // written before the clock starts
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

    /** First contacts of random primitives in a map of the hall of hall.cfg: 1 s rest-to-rest primitives from
        random places in the hall to up to 1.5 m away on each axis. */
    void hallFirstContact(benchmark::State &state, const std::string &map)
    {
        if (!std::filesystem::exists(map))
        {
            state.SkipWithError((map + " is missing: the build makes it").c_str());
            return;
        }
        const cirrt::RapidCollisionDetector detector(cirrt::World::load(map), 0.1, 1e-3);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(0.5, 19.5), z(0.5, 3.5), step(-1.5, 1.5);
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        std::vector<cirrt::MinimumJerkPrimitive> primitives;
        for (int i = 0; i < 4096; ++i)
        {
            const Eigen::Vector3d a(u(rng), u(rng), z(rng));
            primitives.emplace_back(a, zero, zero, a + Eigen::Vector3d(step(rng), step(rng), step(rng)), zero, zero,
                                    1.0);
        }
        std::size_t i = 0, contacts = 0;
        for (auto _ : state)
        {
            const auto r = detector.firstContact(primitives[i++ & 4095]);
            contacts += r.status == cirrt::CollisionStatus::Contact;
            benchmark::DoNotOptimize(r);
        }
        const auto n = static_cast<double>(detector.getPrimitiveCheckCount());
        state.counters["contact fraction"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
        state.counters["boxes"] = static_cast<double>(detector.getWorld()->getObstacleCount());
        state.counters["obstacles searched"] = static_cast<double>(detector.getObstacleCheckCount()) / n;
        state.counters["sections"] = static_cast<double>(detector.getSectionCount()) / n;
    }

    /** The noisy sensor map of hall.cfg (benchmark_configs/hall.bt, made by the build: about 10^6 occupied leaves
        merged into 3.7 x 10^5 boxes). Issue 23's target: <= 3 us per primitive; issue 34's: at most 1.2x
        BM_CleanHallFirstContact in the same run. */
    void BM_NoisyHallFirstContact(benchmark::State &state)
    {
        hallFirstContact(state, std::string(CIRRT_BENCHMARK_CONFIGS) + "/hall.bt");
    }
    BENCHMARK(BM_NoisyHallFirstContact);

    /** The same hall scanned without noise or dropouts (make_room_map --scene hall --noise 0, made by the build
        into its own tree): its noise-free twin. */
    void BM_CleanHallFirstContact(benchmark::State &state)
    {
#ifdef CIRRT_CLEAN_HALL_MAP
        hallFirstContact(state, CIRRT_CLEAN_HALL_MAP);
#else
        state.SkipWithError("built without the demos: no noise-free hall map (demos/make_room_map)");
#endif
    }
    BENCHMARK(BM_CleanHallFirstContact);

    /** A YAML world of 2 x 10^5 small boxes in a 100 m x 100 m x 10 m box, written on first use; the first box
        is centred at (50, 50, 5). */
    const std::string &yamlBoxes()
    {
        static const std::string path = scratchFile("boxes.yaml", [](const std::string &file)
        {
            std::ofstream out(file);
            out << "bounds: {min: [0, 0, 0], max: [100, 100, 10]}\nobstacles:\n";
            std::mt19937_64 rng(3);
            std::uniform_real_distribution<double> u(0.0, 100.0), z(0.0, 10.0);
            out.precision(6);
            out << "  - box: {center: [50, 50, 5], size: [0.05, 0.05, 0.05]}\n";
            for (int i = 1; i < 200000; ++i)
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
        yamlBoxes();
        for (auto _ : state)
        {
            const auto world = cirrt::World::load(yamlBoxes());
            n = world->getObstacleCount();
            benchmark::DoNotOptimize(world);
        }
        state.counters["obstacles"] = static_cast<double>(n);
    }
    BENCHMARK(BM_YamlWorldOf200000BoxesLoad)->Unit(benchmark::kMillisecond);

    /** A problem on the world of 2 x 10^5 boxes whose goal is at the centre of its first box. */
    const std::string &goalInsideABox()
    {
        static const std::string path = scratchFile("inside.cfg", [](const std::string &file)
        {
            std::ofstream out(file);
            out << "[problem]\nworld = " << yamlBoxes() << "\ndimension = 3\n"
                << "start.x = 10\nstart.y = 10\nstart.z = 5\ngoal.x = 50\ngoal.y = 50\ngoal.z = 5\n"
                << "velocity.max = 3\nacceleration.max = 5\nvehicle.radius = 0.1\nvehicle.thrust.min = 5\n"
                << "vehicle.thrust.max = 30\nvehicle.rate.max = 20\n[planner]\ncirrtstar =\n";
        });
        static const bool removed = std::atexit([] { std::filesystem::remove(goalInsideABox()); }) == 0;
        (void)removed;
        return path;
    }

    /** Problem-file validation on the large world: the time from reading the problem file (the world
        included) to the error that the goal is inside an obstacle; "validation" is the part after the load. */
    void BM_GoalInsideOneOf200000BoxesRefused(benchmark::State &state)
    {
        double validation = 0.0;
        goalInsideABox();
        for (auto _ : state)
        {
            const cirrt::Problem problem = cirrt::loadProblem(goalInsideABox());
            const auto begin = std::chrono::steady_clock::now();
            try
            {
                cirrt::makeProblemSetup(problem);
                state.SkipWithError("the goal inside a box was accepted");
                return;
            }
            catch (const cirrt::ProblemFileError &)
            {
            }
            validation += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        }
        state.counters["validation ms"] = 1e3 * validation / static_cast<double>(state.iterations());
    }
    BENCHMARK(BM_GoalInsideOneOf200000BoxesRefused)->Unit(benchmark::kMillisecond);
}  // namespace
