/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// make_room_map OUT.bt [--resolution M]
//
// Builds the OctoMap of benchmark_configs/room.bt the way a robot would: a simulated depth sensor (rays every
// 0.5 deg in azimuth, 1 deg in elevation from -45 to 45 deg, range 10 m) scans a room from six places, and each
// scan goes into an octomap::OcTree with insertPointCloud() (free space along the rays, occupied at their ends).
// The room is the seed paper's U-turn scene (Sec. V, benchmark_configs/gap.yaml) closed by walls, a floor and
// a ceiling, with two pillars: 5.5 m x 4 m inside, walls 2 m tall (z in [-1, 1]), a central wall from x = 0 to
// 4.5 at y in [1.75, 2.25] leaving a 1 m doorway to the right wall, which a collision-inclusive plan may bounce
// off. Deterministic: the same file every time. Exit status 0, 2 on bad usage.

#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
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
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2 || (argc != 2 && argc != 4) || (argc == 4 && std::string(argv[2]) != "--resolution"))
    {
        std::fprintf(stderr, "usage: make_room_map OUT.bt [--resolution M]\n");
        return 2;
    }
    double resolution = 0.05;
    if (argc == 4)
    {
        char *end = nullptr;
        resolution = std::strtod(argv[3], &end);
        if (*end != '\0' || !(resolution >= 0.01 && resolution <= 1.0))
        {
            std::fprintf(stderr, "make_room_map: --resolution: expected a number in [0.01, 1], got '%s'\n", argv[3]);
            return 2;
        }
    }
    const std::vector<Box> boxes = scene();
    octomap::OcTree tree(resolution);
    const Eigen::Vector3d places[] = {{1.0, 1.0, 0.0}, {3.5, 1.0, 0.0}, {5.0, 1.0, 0.0},
                                      {5.0, 3.0, 0.0}, {3.5, 3.0, 0.0}, {1.0, 3.0, 0.0}};
    std::size_t rays = 0;
    for (const Eigen::Vector3d &o : places)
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
        tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), -1.0, false, true);
    }
    tree.updateInnerOccupancy();
    if (!tree.writeBinary(argv[1]))
    {
        std::fprintf(stderr, "make_room_map: %s: cannot write the map\n", argv[1]);
        return 1;
    }
    std::size_t occupied = 0, leaves = 0;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    {
        ++leaves;
        occupied += tree.isNodeOccupied(*it) ? 1 : 0;
    }
    std::printf("%s: %zu rays from %zu places, resolution %g m, %zu nodes, %zu leaves, %zu occupied\n", argv[1], rays,
                std::size(places), resolution, tree.size(), leaves, occupied);
    return 0;
}
