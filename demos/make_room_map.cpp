// make_room_map: the room and hall OctoMaps, built from simulated depth-sensor scans of each scene.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// make_room_map OUT.bt|OUT.ot [--scene room|hall] [--resolution M] [--noise M] [--tree OcTree|ColorOcTree]
//
// Builds an OctoMap the way a robot would: a simulated depth sensor scans a scene from several places.
// OUT.bt: the binary file (occupancy only, the tree made maximum-likelihood and pruned first, as writeBinary()
// does); OUT.ot: the full file (every node's log-odds and, of a ColorOcTree, colour). --tree ColorOcTree scans into
// a ColorOcTree (as RGB-D mapping does: each occupied voxel coloured by its height), whose occupancy is the same.
//
// --scene room (default): the map of benchmark_configs/room.bt. Rays every 0.5 deg in azimuth, 1 deg in elevation
// from -45 to 45 deg, range 10 m, from six places; each scan goes into an octomap::OcTree with insertPointCloud()
// (free space along the rays, occupied at their ends). The room is the seed paper's U-turn scene (Sec. V,
// benchmark_configs/gap.yaml) closed by walls, a floor and a ceiling, with two pillars: 5.5 m x 4 m inside, walls
// 2 m tall (z in [-1, 1]), a central wall from x = 0 to 4.5 at y in [1.75, 2.25] leaving a 1 m doorway to the
// right wall, which a collision-inclusive plan may bounce off.
//
// --scene hall: the map of benchmark_configs/hall.cfg, as noisy as a real depth sensor makes it (issue 23): a hall
// 20 m x 20 m x 4 m with 100 round pillars (radius 0.25 m, on a 10 x 10 grid 2 m apart, each moved by up to
// 0.3 m), scanned from nine places (rays every 0.2 deg in azimuth, 0.4 deg in elevation from -70 to 70 deg,
// range 15 m). Every range has Gaussian noise (--noise, default 5 cm: one voxel) and 15 % of the rays return
// nothing (dropouts);
// each return is put in with insertRay() from 5 cm before it (one voxel of free space in front of the return,
// where other rays' noisy returns are cleared again; a full ray cast of 15 m per return would take minutes). The
// surfaces become a ragged shell one to three voxels thick that does not merge into few large boxes: about
// 10^6 occupied leaves at 5 cm. --noise 0 scans the same hall without noise or dropouts.
//
// Deterministic: the same file every time (written to OUT.tmp, then renamed). Exit status 0, 1 when the file
// cannot be written, 2 on bad usage.

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <system_error>
#include <vector>

namespace
{
    using Box = Eigen::AlignedBox3d;

    std::vector<Box> scene()
    {
        const auto box = [](double x0, double y0, double z0, double x1, double y1, double z1)
        { return Box(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)); };
        return {
            box(-0.3, -0.3, -1.3, 5.8, 4.3, -1.0),  // floor
            box(-0.3, -0.3, 1.0, 5.8, 4.3, 1.3),    // ceiling
            box(-0.3, -0.3, -1.0, 0.0, 4.3, 1.0),   // left wall
            box(5.5, -0.3, -1.0, 5.8, 4.3, 1.0),    // right wall: the one to bounce off
            box(-0.3, -0.3, -1.0, 5.8, 0.0, 1.0),   // front wall
            box(-0.3, 4.0, -1.0, 5.8, 4.3, 1.0),    // back wall
            box(0.0, 1.75, -1.0, 4.5, 2.25, 1.0),   // central wall, the doorway at x in [4.5, 5.5]
            box(2.6, 0.45, -1.0, 2.9, 0.75, 1.0),   // pillar in the lower half
            box(2.6, 3.25, -1.0, 2.9, 3.55, 1.0),   // pillar in the upper half
        };
    }

    /** Distance along the unit ray from \e o in direction \e d to the first box, or infinity (slab method). */
    double firstHit(const std::vector<Box> &boxes, const Eigen::Vector3d &o, const Eigen::Vector3d &d)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const Box &b : boxes)
        {
            double t0 = 0.0, t1 = best;
            bool hit = true;
            for (int i = 0; i < 3 && hit; ++i)
            {
                if (std::abs(d[i]) < 1e-12)
                {
                    hit = o[i] >= b.min()[i] && o[i] <= b.max()[i];
                    continue;
                }
                double a = (b.min()[i] - o[i]) / d[i], c = (b.max()[i] - o[i]) / d[i];
                if (a > c)
                    std::swap(a, c);
                t0 = std::max(t0, a);
                t1 = std::min(t1, c);
                hit = t0 <= t1;
            }
            if (hit)
                best = t0;
        }
        return best;
    }

    /** A vertical cylinder: axis at (x, y), radius, from z0 to z1. */
    struct Cylinder
    {
        double x, y, radius, z0, z1;
    };

    /** Distance along the unit ray from \e o in direction \e d to the first cylinder's side, or infinity (the
        caps are inside the floor and the ceiling). */
    double firstHit(const std::vector<Cylinder> &cylinders, const Eigen::Vector3d &o, const Eigen::Vector3d &d)
    {
        double best = std::numeric_limits<double>::infinity();
        const double a = d.x() * d.x() + d.y() * d.y();
        if (a < 1e-12)
            return best;
        for (const Cylinder &c : cylinders)
        {
            const double px = o.x() - c.x, py = o.y() - c.y;
            const double b = px * d.x() + py * d.y(), q = px * px + py * py - c.radius * c.radius;
            const double disc = b * b - a * q;
            if (disc < 0.0)
                continue;
            const double t = (-b - std::sqrt(disc)) / a;
            if (t > 0.0 && t < best)
            {
                const double z = o.z() + t * d.z();
                if (z >= c.z0 && z <= c.z1)
                    best = t;
            }
        }
        return best;
    }

    struct Hall
    {
        std::vector<Box> boxes;
        std::vector<Cylinder> pillars;
    };

    Hall hall()
    {
        const auto box = [](double x0, double y0, double z0, double x1, double y1, double z1)
        { return Box(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)); };
        Hall h;
        h.boxes = {
            box(-0.3, -0.3, -0.3, 20.3, 20.3, 0.0),  // floor
            box(-0.3, -0.3, 4.0, 20.3, 20.3, 4.3),   // ceiling
            box(-0.3, -0.3, 0.0, 0.0, 20.3, 4.0),    // walls
            box(20.0, -0.3, 0.0, 20.3, 20.3, 4.0),
            box(-0.3, -0.3, 0.0, 20.3, 0.0, 4.0),
            box(-0.3, 20.0, 0.0, 20.3, 20.3, 4.0),
        };
        std::mt19937_64 rng(23);
        std::uniform_real_distribution<double> shift(-0.3, 0.3);
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j)
                h.pillars.push_back({1.0 + 2.0 * i + shift(rng), 1.0 + 2.0 * j + shift(rng), 0.25, 0.0, 4.0});
        return h;
    }

    /** The room's map: six clean scans with insertPointCloud(). */
    template <class Tree>
    void scanRoom(Tree &tree, std::size_t &rays, std::size_t &places)
    {
        const std::vector<Box> boxes = scene();
        const Eigen::Vector3d origins[] = {{1.0, 1.0, 0.0}, {3.5, 1.0, 0.0}, {5.0, 1.0, 0.0},
                                           {5.0, 3.0, 0.0}, {3.5, 3.0, 0.0}, {1.0, 3.0, 0.0}};
        for (const Eigen::Vector3d &o : origins)
        {
            octomap::Pointcloud cloud;
            for (int e = -45; e <= 45; ++e)
                for (int a = 0; a < 720; ++a)
                {
                    const double el = e * M_PI / 180.0, az = a * 0.5 * M_PI / 180.0;
                    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
                    const double t = firstHit(boxes, o, d);
                    if (t > 10.0)
                        continue;
                    const Eigen::Vector3d p = o + (t + 1e-6) * d;  // just inside the surface hit
                    cloud.push_back(float(p.x()), float(p.y()), float(p.z()));
                    ++rays;
                }
            tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), -1.0, false,
                                  true);
        }
        places = std::size(origins);
    }

    /** The hall's map: nine noisy scans with dropouts, each return put in with a short insertRay(). */
    template <class Tree>
    void scanHall(Tree &tree, double sigma, std::size_t &rays, std::size_t &places)
    {
        const Hall h = hall();
        std::mt19937_64 rng(2023);
        std::normal_distribution<double> noise(0.0, 1.0);
        const double dropout = sigma > 0.0 ? 0.15 : 0.0;
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        places = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
            {
                // between the pillars' rows, at alternating heights
                const Eigen::Vector3d o(4.0 + 6.0 * i, 4.0 + 6.0 * j, (i + j) % 2 == 0 ? 1.5 : 2.5);
                ++places;
                for (int e = -175; e <= 175; ++e)
                    for (int a = 0; a < 1800; ++a)
                    {
                        const double el = e * 0.4 * M_PI / 180.0, az = a * 0.2 * M_PI / 180.0;
                        const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                                std::sin(el));
                        const double t = std::min(firstHit(h.boxes, o, d), firstHit(h.pillars, o, d));
                        const double range = sigma > 0.0 ? t + sigma * noise(rng) : t + 1e-6;
                        if (unit(rng) < dropout || !(t <= 15.0) || range <= 0.35)
                            continue;  // a dropout, or out of range
                        const Eigen::Vector3d end = o + range * d, from = end - 0.05 * d;
                        tree.insertRay(octomap::point3d(float(from.x()), float(from.y()), float(from.z())),
                                       octomap::point3d(float(end.x()), float(end.y()), float(end.z())), -1.0, true);
                        ++rays;
                    }
            }
    }

    bool number(const char *text, double &value)
    {
        char *end = nullptr;
        value = std::strtod(text, &end);
        return end != text && *end == '\0';
    }

    /** Each occupied leaf of a ColorOcTree coloured by its height (blue low, red high); other trees have none. */
    void colour(octomap::OcTree &, double, double)
    {
    }

    void colour(octomap::ColorOcTree &tree, double low, double high)
    {
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            if (tree.isNodeOccupied(*it))
            {
                const double f = std::clamp((it.getZ() - low) / (high - low), 0.0, 1.0);
                it->setColor(static_cast<std::uint8_t>(255 * f), 64, static_cast<std::uint8_t>(255 * (1 - f)));
            }
        tree.updateInnerOccupancy();
    }

    /** Scan \e scene into a \e Tree, write it to \e out (.bt or .ot, through a temporary file) and say what it
        holds; exit status 0, or 1 when the file cannot be written. */
    template <class Tree>
    int makeMap(const std::string &out, const std::string &scene, double resolution, double sigma)
    {
        Tree tree(resolution);
        std::size_t rays = 0, places = 0;
        if (scene == "room")
            scanRoom(tree, rays, places);
        else
            scanHall(tree, sigma, rays, places);
        tree.updateInnerOccupancy();
        colour(tree, scene == "room" ? -1.0 : 0.0, scene == "room" ? 1.0 : 4.0);
        const std::string temporary = out + ".tmp";
        const bool full = out.size() > 3 && out.compare(out.size() - 3, 3, ".ot") == 0;
        std::error_code error;
        if (!(full ? tree.write(temporary) : tree.writeBinary(temporary)) ||
            (std::filesystem::rename(temporary, out, error), error))
        {
            std::filesystem::remove(temporary, error);
            std::fprintf(stderr, "make_room_map: %s: cannot write the map\n", out.c_str());
            return 1;
        }
        std::size_t occupied = 0, leaves = 0;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            ++leaves;
            occupied += tree.isNodeOccupied(*it) ? 1 : 0;
        }
        std::printf("%s: %s, %zu rays from %zu places, resolution %g m, %zu nodes, %zu leaves, %zu occupied\n",
                    out.c_str(), tree.getTreeType().c_str(), rays, places, resolution, tree.size(), leaves,
                    occupied);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    const char *usage = "usage: make_room_map OUT.bt|OUT.ot [--scene room|hall] [--resolution M] [--noise M]\n"
                        "                     [--tree OcTree|ColorOcTree]\n";
    if (argc < 2 || argv[1][0] == '-')
    {
        std::fprintf(stderr, "%s", usage);
        return 2;
    }
    double resolution = 0.05, sigma = 0.05;
    std::string scene = "room", type = "OcTree";
    for (int i = 2; i < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option != "--resolution" && option != "--scene" && option != "--noise" && option != "--tree")
        {
            std::fprintf(stderr, "make_room_map: %s: unknown option\n%s", argv[i], usage);
            return 2;
        }
        if (i + 1 >= argc)
        {
            std::fprintf(stderr, "make_room_map: %s: missing value\n", argv[i]);
            return 2;
        }
        if (option == "--scene")
        {
            scene = argv[i + 1];
            if (scene != "room" && scene != "hall")
            {
                std::fprintf(stderr, "make_room_map: --scene: expected room or hall, got '%s'\n", argv[i + 1]);
                return 2;
            }
        }
        else if (option == "--tree")
        {
            type = argv[i + 1];
            if (type != "OcTree" && type != "ColorOcTree")
            {
                std::fprintf(stderr, "make_room_map: --tree: expected OcTree or ColorOcTree, got '%s'\n", argv[i + 1]);
                return 2;
            }
        }
        else if (option == "--noise")
        {
            if (!number(argv[i + 1], sigma) || !(sigma >= 0.0 && sigma <= 1.0))
            {
                std::fprintf(stderr, "make_room_map: --noise: expected a number in [0, 1], got '%s'\n", argv[i + 1]);
                return 2;
            }
        }
        else if (!number(argv[i + 1], resolution) || !(resolution >= 0.01 && resolution <= 1.0))
        {
            std::fprintf(stderr, "make_room_map: --resolution: expected a number in [0.01, 1], got '%s'\n",
                         argv[i + 1]);
            return 2;
        }
    }
    const std::string out = argv[1];
    if (!(out.size() > 3 && (out.compare(out.size() - 3, 3, ".bt") == 0 || out.compare(out.size() - 3, 3, ".ot") == 0)))
    {
        std::fprintf(stderr, "make_room_map: %s: expected a file name ending in .bt or .ot\n", argv[1]);
        return 2;
    }
    return type == "OcTree" ? makeMap<octomap::OcTree>(out, scene, resolution, sigma)
                            : makeMap<octomap::ColorOcTree>(out, scene, resolution, sigma);
}
