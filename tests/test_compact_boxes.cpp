// Tests of the compact axis-aligned boxes (issue 23): AxisAlignedBox against ConvexObstacle::box() (a second
// method: the rotated box's code with no rotation), first contacts through the compact path against the
// ConvexObstacle path on random box sets (touching, nested, thin, grazed at edges and corners), the BoxTree against
// brute force, and the names computed on demand.
#include "TestUtilities.h"

#include "cirrt/collision/BoxTree.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/World.h"

#include <gtest/gtest.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

using cirrt::AxisAlignedBox;
using cirrt::ConvexObstacle;
using cirrt::World;
using cirrt_test::Vector3;

namespace
{
    using cirrt_test::errorOf;

    /** Points around a box: uniform in twice its size, on its faces, edges and corners, and just off them. */
    std::vector<Vector3> pointsAround(const Vector3 &c, const Vector3 &h, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<Vector3> points;
        for (int i = 0; i < 40; ++i)
            points.push_back(c + 2.0 * h.cwiseProduct(Vector3(u(rng), u(rng), u(rng))));
        for (int corner = 0; corner < 8; ++corner)
        {
            const Vector3 s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
            for (const double scale : {1.0, 1.0 + 1e-9, 1.0 - 1e-9, 1.3})
                points.push_back(c + scale * s.cwiseProduct(h));
            for (int axis = 0; axis < 3; ++axis)  // on an edge, at a random place along it
            {
                Vector3 p = c + s.cwiseProduct(h);
                p[axis] = c[axis] + h[axis] * u(rng);
                points.push_back(p);
            }
        }
        return points;
    }

    /** A random set of boxes of the kinds voxel maps and YAML worlds hold, as (centre, half extents). */
    std::vector<std::pair<Vector3, Vector3>> boxSet(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.02, 0.6);
        std::vector<std::pair<Vector3, Vector3>> boxes;
        // a wall of touching voxels (5 cm), with holes
        const double r = 0.05;
        for (int y = -8; y < 8; ++y)
            for (int z = -8; z < 8; ++z)
                if (u(rng) > -0.6)
                    boxes.push_back({Vector3(1.0 + r / 2, (y + 0.5) * r, (z + 0.5) * r), Vector3::Constant(r / 2)});
        // random boxes, some thin (one voxel thick), some nested in others, some touching others
        for (int i = 0; i < 30; ++i)
        {
            Vector3 h(size(rng), size(rng), size(rng));
            if (i % 5 == 0)
                h[i % 3] = r / 2;
            boxes.push_back({cirrt_test::uniformVector(rng, 2.5), h});
            if (i % 7 == 0)  // nested
                boxes.push_back({boxes.back().first, 0.5 * h});
            if (i % 6 == 0)  // touching on +x
                boxes.push_back({boxes.back().first + Vector3(2.0 * h.x(), 0.0, 0.0), h});
        }
        return boxes;
    }
}  // namespace

TEST(CompactBoxes, AnswerAsTheConvexObstacleBox)
{
    std::mt19937_64 rng(231);
    std::uniform_real_distribution<double> size(0.01, 3.0);
    int inside = 0, outside = 0;
    for (int b = 0; b < 200; ++b)
    {
        const Vector3 c = cirrt_test::uniformVector(rng, 20), h(size(rng), size(rng), size(rng));
        const AxisAlignedBox box(c, h);
        const ConvexObstacle reference = ConvexObstacle::box("b", c, 2.0 * h);
        EXPECT_TRUE(box.getBoundingBox().min().isApprox(reference.getBoundingBox().min(), 1e-15));
        EXPECT_TRUE(box.getBoundingBox().max().isApprox(reference.getBoundingBox().max(), 1e-15));
        for (const Vector3 &x : pointsAround(c, h, rng))
        {
            const cirrt::Proximity a = box.closestPoint(x), e = reference.closestPoint(x);
            EXPECT_NEAR(a.distance, e.distance, 1e-12);
            EXPECT_LT((a.point - e.point).norm(), 1e-12);
            EXPECT_LT((a.normal - e.normal).norm(), 1e-12);
            EXPECT_EQ(box.contains(x, 0.1), reference.contains(x, 0.1));
            (a.distance < 0.0 ? inside : outside) += 1;
            const Vector3 n = cirrt_test::uniformVector(rng, 1.0);
            EXPECT_NEAR(box.support(n), reference.support(n), 1e-12 * (1.0 + c.norm()));
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
}

TEST(CompactBoxes, FirstContactsEqualTheConvexObstaclePath)
{
    std::mt19937_64 rng(232);
    std::uniform_real_distribution<double> u(-1.0, 1.0), duration(0.3, 2.0);
    int contacts = 0, free = 0, grazes = 0;
    for (int set = 0; set < 6; ++set)
    {
        auto compact = std::make_shared<World>(), convex = std::make_shared<World>();
        const auto boxes = boxSet(rng);
        for (std::size_t i = 0; i < boxes.size(); ++i)
        {
            compact->addBox(AxisAlignedBox(boxes[i].first, boxes[i].second));
            convex->addObstacle(ConvexObstacle::box("obstacle_" + std::to_string(i), boxes[i].first,
                                                    2.0 * boxes[i].second));
            EXPECT_TRUE(compact->isAxisAlignedBox(i));
            EXPECT_FALSE(convex->isAxisAlignedBox(i));
        }
        const double radius = 0.1;
        const cirrt::RapidCollisionDetector a(compact, radius, 1e-4), b(convex, radius, 1e-4);
        for (int k = 0; k < 300; ++k)
        {
            const Vector3 p0 = cirrt_test::uniformVector(rng, 3.0), v0 = cirrt_test::uniformVector(rng, 2.0);
            Vector3 pf = cirrt_test::uniformVector(rng, 3.0);
            if (k % 3 == 0)
            {
                // towards a corner or an edge of a box, at the vehicle radius from it, give or take 1 um
                const auto &box = boxes[static_cast<std::size_t>(k) % boxes.size()];
                const Vector3 s(u(rng) > 0 ? 1 : -1, u(rng) > 0 ? 1 : -1, u(rng) > 0 ? 1 : -1);
                pf = box.first + s.cwiseProduct(box.second) + (radius + 1e-6 * u(rng)) * s.normalized();
                if (k % 2 == 0)
                    pf[k % 3] = box.first[k % 3];  // at an edge's middle instead
                ++grazes;
            }
            const cirrt::MinimumJerkPrimitive primitive(p0, v0, Vector3::Zero(), pf, Vector3::Zero(), Vector3::Zero(),
                                                        duration(rng));
            const cirrt::CollisionResult ra = a.firstContact(primitive), rb = b.firstContact(primitive);
            ASSERT_EQ(ra.status, rb.status) << "set " << set << " primitive " << k;
            if (ra.status != cirrt::CollisionStatus::Contact)
            {
                free += ra.status == cirrt::CollisionStatus::Free;
                continue;
            }
            ++contacts;
            EXPECT_NEAR(ra.contact.time, rb.contact.time, 1e-12);
            EXPECT_EQ(ra.contact.obstacle, rb.contact.obstacle);
            EXPECT_LT((ra.contact.point - rb.contact.point).norm(), 1e-12);
            EXPECT_LT((ra.contact.normal - rb.contact.normal).norm(), 1e-12);
            EXPECT_EQ(compact->getObstacleName(ra.contact.obstacle), convex->getObstacleName(rb.contact.obstacle));
        }
    }
    EXPECT_GT(contacts, 400);
    EXPECT_GT(free, 200);
    EXPECT_EQ(grazes, 600);
}

TEST(BoxTree, QueriesMatchBruteForce)
{
    std::mt19937_64 rng(233);
    // coordinates on a grid of 1/64 m, exact in single precision: the tree reports exactly the boxes that meet
    const auto grid = [&rng](int range) { return std::uniform_int_distribution<int>(-range, range)(rng) / 64.0; };
    for (const std::size_t n : {0, 1, 8, 9, 100, 5000})
    {
        std::vector<Eigen::AlignedBox3d> boxes;
        std::vector<cirrt::BoxTree::Item> items;
        for (std::size_t i = 0; i < n; ++i)
        {
            Vector3 lo(grid(640), grid(640), grid(640));
            if (i % 10 == 0)
                lo = Vector3::Zero();  // many boxes with the same centre: the median split
            const Eigen::AlignedBox3d box(lo, lo + Vector3(grid(64) + 1.0 / 64, 1.0 / 64, std::abs(grid(64)) + 1.0 / 64));
            boxes.push_back(box);
            items.push_back(cirrt::BoxTree::makeItem(box, static_cast<std::uint32_t>(i)));
        }
        const cirrt::BoxTree tree(items);
        EXPECT_EQ(tree.size(), n);
        for (int q = 0; q < 400; ++q)
        {
            const Vector3 lo(grid(700), grid(700), grid(700));
            const Eigen::AlignedBox3d query(lo, lo + Vector3(std::abs(grid(200)), std::abs(grid(200)), std::abs(grid(200))));
            std::set<std::size_t> expected;
            for (std::size_t i = 0; i < n; ++i)
                if (boxes[i].intersects(query))
                    expected.insert(i);
            std::vector<std::size_t> found;
            EXPECT_TRUE(tree.visit(query, [&found](std::size_t i) { return found.push_back(i), true; }));
            EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected);
            EXPECT_EQ(found.size(), expected.size());  // each once
            for (const std::size_t most : {0, 3, 16})
            {
                std::vector<std::size_t> some;
                const bool all = tree.collect(query, most, [&some](std::size_t i) { return some.push_back(i), true; });
                EXPECT_EQ(all, expected.size() <= most);
                if (all)
                {
                    EXPECT_EQ(std::set<std::size_t>(some.begin(), some.end()), expected);
                }
                EXPECT_LE(some.size(), most);
            }
            // a visitor that stops at the first
            std::size_t calls = 0;
            EXPECT_EQ(tree.visit(query, [&calls](std::size_t) { return ++calls, false; }), expected.empty());
            EXPECT_EQ(calls, expected.empty() ? 0u : 1u);
        }
    }
}

TEST(World, NamesAreComputedForCompactBoxes)
{
    World world;
    world.addBox(AxisAlignedBox(Vector3(0, 0, 0), Vector3(1, 1, 1)));                 // obstacle_0
    world.addBox(AxisAlignedBox(Vector3(5, 0, 0), Vector3(1, 1, 1)), "back_wall");    // 1
    world.addBoxes({Eigen::AlignedBox3d(Vector3(0, 5, 0), Vector3(1, 6, 1)),          // room_0 .. room_2
                    Eigen::AlignedBox3d(Vector3(1, 5, 0), Vector3(2, 6, 1)),
                    Eigen::AlignedBox3d(Vector3(2, 5, 0), Vector3(3, 6, 1))},
                   "room");
    world.addObstacle(ConvexObstacle::sphere("ball", Vector3(9, 9, 9), 1.0));          // 5
    world.addBoxes({Eigen::AlignedBox3d(Vector3(0, 9, 0), Vector3(1, 10, 1))}, "");    // obstacle_6
    world.addBox(AxisAlignedBox(Vector3(0, 20, 0), Vector3(1, 1, 1)), "obstacle_0");  // a second obstacle_0
    const std::vector<std::string> names = {"obstacle_0", "back_wall", "room_0", "room_1",
                                            "room_2",     "ball",      "obstacle_6", "obstacle_0"};
    ASSERT_EQ(world.getObstacleCount(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        EXPECT_EQ(world.getObstacleName(i), names[i]);
        EXPECT_EQ(world.getObstacle(i).getName(), names[i]);
        EXPECT_EQ(world.findObstacle(names[i]), i == 7 ? 0u : i) << names[i];  // the lowest index of a name
    }
    EXPECT_EQ(world.getObstacle(2).getShape(), ConvexObstacle::Shape::Box);
    EXPECT_EQ(world.getObstacle(2).getCenter(), Vector3(0.5, 5.5, 0.5));
    EXPECT_EQ(world.getObstacle(5).getShape(), ConvexObstacle::Shape::Sphere);
    for (const char *absent : {"room_3", "room_01", "room_", "room", "obstacle_1", "obstacle_5", "ball_0",
                                      "obstacle_-1", "obstacle_99999999999999999999", ""})
        EXPECT_FALSE(world.findObstacle(absent).has_value()) << absent;
}

TEST(World, CompactBoxesAreCheckedAndSmall)
{
    World world;
    const double nan = std::nan("");
    EXPECT_NE(errorOf([&] { world.addBox(AxisAlignedBox(Vector3(nan, 0, 0), Vector3(1, 1, 1))); })
                  .find("obstacle 'obstacle_0': a box needs a finite centre and positive, finite half extents"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { world.addBox(AxisAlignedBox(Vector3(0, 0, 0), Vector3(1, 0, 1)), "flat"); })
                  .find("obstacle 'flat'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { world.addBoxes({Eigen::AlignedBox3d(Vector3(0, 0, 0), Vector3(1, 1, 1)),
                                            Eigen::AlignedBox3d(Vector3(1, 0, 0), Vector3(0, 1, 1))},
                                           "map"); })
                  .find("obstacle 'map_1': a box needs finite corners with min < max"),
              std::string::npos);
    EXPECT_EQ(world.getObstacleCount(), 0u);  // nothing of a refused call is added
    std::mt19937_64 rng(234);
    std::vector<Eigen::AlignedBox3d> boxes;
    for (int i = 0; i < 20000; ++i)
    {
        const Vector3 c = cirrt_test::uniformVector(rng, 50);
        boxes.emplace_back(c, c + Vector3::Constant(0.05));
    }
    world.addBoxes(boxes, "voxels");
    std::vector<std::size_t> found;
    world.queryBox(Eigen::AlignedBox3d(Vector3::Constant(-60), Vector3::Constant(60)), found);
    EXPECT_EQ(found.size(), boxes.size());
    // a box, its slot and its share of the broad phase: 48 + 4 + about 40 bytes (ConvexObstacle: about 1 KB)
    EXPECT_LT(static_cast<double>(world.memoryBytes()) / static_cast<double>(boxes.size()), 110.0);
}

TEST(World, YamlBoxesWithoutRotationAreCompactAndKeepTheirNames)
{
    const auto world = World::parse(R"(
obstacles:
  - box: {center: [0, 0, 0], size: [1, 1, 1]}
  - box: {center: [3, 0, 0], size: [1, 1, 1], rpy: [0, 0, 0]}
    name: wall
  - box: {center: [6, 0, 0], size: [1, 1, 1], rpy: [0, 0, 0.5]}
  - sphere: {center: [9, 0, 0], radius: 0.5}
  - box: {center: [12, 0, 0], size: [1, 1, 1]}
)",
                                    "boxes.yaml");
    ASSERT_EQ(world->getObstacleCount(), 5u);
    EXPECT_TRUE(world->isAxisAlignedBox(0));
    EXPECT_TRUE(world->isAxisAlignedBox(1));
    EXPECT_FALSE(world->isAxisAlignedBox(2));  // rotated
    EXPECT_FALSE(world->isAxisAlignedBox(3));
    EXPECT_TRUE(world->isAxisAlignedBox(4));
    const std::vector<std::string> names = {"obstacle_0", "wall", "obstacle_2", "obstacle_3", "obstacle_4"};
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(world->getObstacleName(i), names[i]);
    EXPECT_TRUE(world->contains(4, Vector3(12.4, 0.4, -0.4), 0.0));
    EXPECT_FALSE(world->contains(4, Vector3(12.6, 0.0, 0.0), 0.0));
    EXPECT_TRUE(world->contains(4, Vector3(12.6, 0.0, 0.0), 0.11));
}
