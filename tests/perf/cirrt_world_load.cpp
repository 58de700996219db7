// cirrt_world_load: the load benchmark of large worlds (issue 23), one measurement per process so that the peak
// memory is that of the load alone. scripts/bench_worlds.py runs it (make bench).
//
//   cirrt_world_load load WORLD        World::load() until ready to plan (broad phase built)
//   cirrt_world_load floor WORLD       what reading the file costs anyway: for an OctoMap, OctoMap's own
//                                      readBinary() plus one pass over the occupied leaves; for YAML, libyaml's
//                                      event parser over the whole file
//   cirrt_world_load isolated OUT.bt N an OctoMap of N voxels at 5 cm of which no two touch (every other cell)
//   cirrt_world_load boxes OUT.yaml N  a YAML world of N boxes of 5 cm in a 100 m x 100 m x 10 m box
//   cirrt_world_load kind KIND N       the memory of N obstacles of one kind in a World, in bytes each (the
//                                      growth of the resident set): box (compact), convex-box (a ConvexObstacle
//                                      box: the only kind of box before issue 23), sphere, hull (a cube's hull)
//
// load and floor print one line: "seconds S peak_kb K obstacles N world_bytes B" (floor: obstacles is the
// occupied leaves or the YAML events). Exit status 0, 1 on an error, 2 on bad usage.

#include "cirrt/collision/World.h"

#include <octomap/OcTree.h>
#include <yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>
#include <string>
#include <sys/resource.h>

namespace
{
    long peakKilobytes()
    {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return usage.ru_maxrss;
    }

    bool octomapFile(const std::string &path)
    {
        return path.size() > 3 && (path.compare(path.size() - 3, 3, ".bt") == 0 || path.compare(path.size() - 3, 3, ".ot") == 0);
    }

    /** OctoMap's readBinary() and one pass over the occupied leaves; returns their number. */
    std::size_t octomapFloor(const std::string &path)
    {
        octomap::OcTree tree(0.1);
        if (!tree.readBinary(path))
            throw std::runtime_error(path + ": readBinary failed");
        std::size_t occupied = 0;
        double sum = 0.0;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            if (tree.isNodeOccupied(*it))
            {
                ++occupied;
                sum += it.getX();  // touch the leaf's coordinates as the conversion to boxes must
            }
        if (std::isnan(sum))
            std::printf("nan\n");
        return occupied;
    }

    /** libyaml's event parser over the whole file (read into memory first, as World::load() does); returns the
        number of events. */
    std::size_t yamlFloor(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw std::runtime_error(path + ": cannot open");
        std::stringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        yaml_parser_t parser;
        yaml_parser_initialize(&parser);
        yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char *>(s.data()), s.size());
        std::size_t events = 0;
        for (bool done = false; !done;)
        {
            yaml_event_t event;
            if (!yaml_parser_parse(&parser, &event))
            {
                yaml_parser_delete(&parser);
                throw std::runtime_error(path + ": not valid YAML");
            }
            done = event.type == YAML_STREAM_END_EVENT;
            ++events;
            yaml_event_delete(&event);
        }
        yaml_parser_delete(&parser);
        return events;
    }

    long residentKilobytes()
    {
        std::ifstream status("/proc/self/status");
        std::string line;
        while (std::getline(status, line))
            if (line.rfind("VmRSS:", 0) == 0)
                return std::atol(line.c_str() + 6);
        return 0;
    }

    /** Bytes per obstacle of \e n obstacles of \e kind, by the growth of the resident set. */
    double kindBytes(const std::string &kind, long n)
    {
        const long before = residentKilobytes();
        cirrt::World world;
        std::mt19937_64 rng(4);
        std::uniform_real_distribution<double> u(0.0, 100.0);
        for (long i = 0; i < n; ++i)
        {
            const Eigen::Vector3d c(u(rng), u(rng), u(rng)), e(0.05, 0.05, 0.05);
            if (kind == "box")
                world.addBox(cirrt::AxisAlignedBox(c, e / 2));
            else if (kind == "convex-box")
                world.addObstacle(cirrt::ConvexObstacle::box("obstacle_" + std::to_string(i), c, e));
            else if (kind == "sphere")
                world.addObstacle(cirrt::ConvexObstacle::sphere("obstacle_" + std::to_string(i), c, 0.05));
            else if (kind == "hull")
            {
                std::vector<Eigen::Vector3d> corners;
                for (int k = 0; k < 8; ++k)
                    corners.push_back(c + Eigen::Vector3d(k & 1, (k >> 1) & 1, (k >> 2) & 1) * 0.05);
                world.addObstacle(cirrt::ConvexObstacle::hull("obstacle_" + std::to_string(i), corners));
            }
            else
                throw std::invalid_argument("kind: expected box, convex-box, sphere or hull, got '" + kind + "'");
        }
        std::vector<std::size_t> found;
        world.queryBox(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), found);  // index built
        return 1024.0 * static_cast<double>(residentKilobytes() - before) / static_cast<double>(n);
    }

    void writeIsolated(const std::string &path, long n)
    {
        octomap::OcTree tree(0.05);
        const long side = std::lround(std::ceil(std::cbrt(static_cast<double>(n))));
        long written = 0;
        for (long z = 0; z < side && written < n; ++z)
            for (long y = 0; y < side && written < n; ++y)
                for (long x = 0; x < side && written < n; ++x, ++written)
                    tree.updateNode(octomap::point3d(float(0.05 * (2 * x) + 0.025), float(0.05 * (2 * y) + 0.025),
                                                     float(0.05 * (2 * z) + 0.025)),
                                    true, true);
        tree.updateInnerOccupancy();
        if (!tree.writeBinary(path))
            throw std::runtime_error(path + ": cannot write");
    }

    void writeBoxes(const std::string &path, long n)
    {
        std::ofstream out(path);
        out << "bounds: {min: [0, 0, 0], max: [100, 100, 10]}\nobstacles:\n";
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(0.0, 100.0), z(0.0, 10.0);
        out.precision(6);
        for (long i = 0; i < n; ++i)
            out << "  - box: {center: [" << u(rng) << ", " << u(rng) << ", " << z(rng)
                << "], size: [0.05, 0.05, 0.05]}\n";
        if (!out)
            throw std::runtime_error(path + ": cannot write");
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string usage =
        "usage: cirrt_world_load load|floor WORLD | isolated OUT.bt N | boxes OUT.yaml N | kind KIND N\n";
    if (argc < 3)
    {
        std::fprintf(stderr, "%s", usage.c_str());
        return 2;
    }
    const std::string command = argv[1], path = argv[2];
    try
    {
        if ((command == "isolated" || command == "boxes" || command == "kind") && argc == 4)
        {
            const long n = std::atol(argv[3]);
            if (n <= 0)
            {
                std::fprintf(stderr, "cirrt_world_load: N must be a positive count, got '%s'\n", argv[3]);
                return 2;
            }
            if (command == "kind")
                std::printf("bytes_per_obstacle %.1f\n", kindBytes(path, n));
            else
                command == "isolated" ? writeIsolated(path, n) : writeBoxes(path, n);
            return 0;
        }
        if ((command != "load" && command != "floor") || argc != 3)
        {
            std::fprintf(stderr, "%s", usage.c_str());
            return 2;
        }
        const auto begin = std::chrono::steady_clock::now();
        std::size_t count = 0, bytes = 0;
        if (command == "load")
        {
            const auto world = cirrt::World::load(path);
            count = world->getObstacleCount();
            bytes = world->memoryBytes();
        }
        else
            count = octomapFile(path) ? octomapFloor(path) : yamlFloor(path);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        std::printf("seconds %.6f peak_kb %ld obstacles %zu world_bytes %zu\n", seconds, peakKilobytes(), count,
                    bytes);
        return 0;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "cirrt_world_load: %s\n", e.what());
        return 1;
    }
}
