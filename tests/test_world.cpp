// Tests of the obstacles and worlds: closest points against a second method, the support function, the FCL
// broad phase against brute force, and the YAML world files with every kind of bad input.
#include "TestUtilities.h"

#include "cirrt/collision/World.h"

#include <gtest/gtest.h>

#include <ompl/util/Exception.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

using cirrt::ConvexObstacle;
using cirrt::World;
using cirrt_test::Vector3;

namespace
{
    /** The exact closest point of a triangle to x (Ericson, Real-Time Collision Detection, 5.1.5). */
    Vector3 closestOnTriangle(const Vector3 &x, const Vector3 &a, const Vector3 &b, const Vector3 &c)
    {
        const Vector3 ab = b - a, ac = c - a, ax = x - a;
        const double d1 = ab.dot(ax), d2 = ac.dot(ax);
        if (d1 <= 0 && d2 <= 0)
            return a;
        const Vector3 bx = x - b;
        const double d3 = ab.dot(bx), d4 = ac.dot(bx);
        if (d3 >= 0 && d4 <= d3)
            return b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
            return a + ab * (d1 / (d1 - d3));
        const Vector3 cx = x - c;
        const double d5 = ab.dot(cx), d6 = ac.dot(cx);
        if (d6 >= 0 && d5 <= d6)
            return c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
            return a + ac * (d2 / (d2 - d6));
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
            return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
        const double denom = 1.0 / (va + vb + vc);
        return a + ab * (vb * denom) + ac * (vc * denom);
    }
}  // namespace

namespace cirrt_test
{
    /** Signed distance from x to a hull by its triangles (outside) and facet planes (inside, negative): a
        second method beside FCL's GJK. */
    double distanceByTriangles(const ConvexObstacle &o, const Vector3 &x)
    {
        double plane = -std::numeric_limits<double>::infinity();
        for (const auto &p : o.getPlanes())
            plane = std::max(plane, p.head<3>().dot(x) - p[3]);
        if (plane <= 0.0)
            return plane;
        double best = std::numeric_limits<double>::infinity();
        const auto &v = o.getVertices();
        for (const auto &t : o.getTriangles())
            best = std::min(best, (x - closestOnTriangle(x, v[t[0]], v[t[1]], v[t[2]])).norm());
        return best;
    }
}  // namespace cirrt_test

TEST(ConvexObstacle, HullOfABoxMatchesTheBox)
{
    // The same rotated box as an analytic box and as the hull of its corners (closest points by FCL's GJK).
    const ConvexObstacle box = ConvexObstacle::box("b", Vector3(1, 2, 3), Vector3(2, 1, 0.5), Vector3(0.3, -0.2, 0.9));
    const ConvexObstacle hull = ConvexObstacle::hull("h", box.getVertices());
    EXPECT_EQ(hull.getVertices().size(), 8u);
    EXPECT_EQ(hull.getTriangles().size(), 12u);
    std::mt19937_64 rng(51);
    for (int i = 0; i < 5000; ++i)
    {
        const Vector3 x = Vector3(1, 2, 3) + cirrt_test::uniformVector(rng, 3);
        const auto a = box.closestPoint(x);
        const auto b = hull.closestPoint(x);
        EXPECT_NEAR(a.distance, b.distance, 1e-6);
        EXPECT_NEAR(a.distance, cirrt_test::distanceByTriangles(hull, x), 1e-12);
        EXPECT_LT((a.point - b.point).norm(), 1e-5);
        EXPECT_LT((a.normal - b.normal).norm(), 1e-5);
        EXPECT_NEAR(a.normal.norm(), 1.0, 1e-12);
        EXPECT_NEAR(cirrt_test::distanceByTriangles(hull, a.point), 0.0, 1e-12);  // on the surface
        if (a.distance > 0)
        {
            EXPECT_LT((x - a.point - a.distance * a.normal).norm(), 1e-12);
        }
        const Vector3 n = cirrt_test::uniformVector(rng, 1).normalized();
        EXPECT_NEAR(box.support(n), hull.support(n), 1e-12);
    }
}

TEST(ConvexObstacle, SphereClosestPointAndSupport)
{
    const ConvexObstacle s = ConvexObstacle::sphere("s", Vector3(1, 0, 0), 0.5);
    auto p = s.closestPoint(Vector3(3, 0, 0));
    EXPECT_DOUBLE_EQ(p.distance, 1.5);
    EXPECT_EQ(p.point, Vector3(1.5, 0, 0));
    EXPECT_EQ(p.normal, Vector3(1, 0, 0));
    p = s.closestPoint(Vector3(1.1, 0.1, 0));
    EXPECT_NEAR(p.distance, std::sqrt(0.02) - 0.5, 1e-15);  // inside: minus the depth
    EXPECT_NEAR((p.point - Vector3(1, 0, 0)).norm(), 0.5, 1e-15);
    EXPECT_LT((p.normal - Vector3(1, 1, 0).normalized()).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(s.support(Vector3(0, 1, 0)), 0.5);
    EXPECT_DOUBLE_EQ(s.support(Vector3(-1, 0, 0)), -0.5);
    EXPECT_TRUE(s.contains(Vector3(1.7, 0, 0), 0.25));
    EXPECT_FALSE(s.contains(Vector3(1.8, 0, 0), 0.25));
}

TEST(ConvexObstacle, RandomHullsAgreeWithTriangles)
{
    std::mt19937_64 rng(52);
    for (int k = 0; k < 50; ++k)
    {
        std::vector<Vector3> vertices;
        const int n = 4 + k % 20;
        for (int i = 0; i < n; ++i)
            vertices.push_back(cirrt_test::uniformVector(rng, 1));
        const ConvexObstacle hull = ConvexObstacle::hull("h", vertices);
        for (int i = 0; i < 200; ++i)
        {
            const Vector3 x = cirrt_test::uniformVector(rng, 2);
            const auto p = hull.closestPoint(x);
            EXPECT_NEAR(p.distance, cirrt_test::distanceByTriangles(hull, x), 1e-6);
            const Vector3 d = cirrt_test::uniformVector(rng, 1);
            double h = -1e300;
            for (const auto &v : vertices)
                h = std::max(h, d.dot(v));
            EXPECT_NEAR(hull.support(d), h, 1e-12);  // interior input points do not change the support
        }
    }
}

TEST(ConvexObstacle, HullClosestPointWhereGjkStopsShort)
{
    // A hull and a point for which FCL's libccd GJK (point as a sphere of radius 0) returns 0.59 m instead of
    // 0.093 m: the support-function check detects it and the exact triangle search answers.
    const std::vector<Vector3> vertices = {Vector3(-1.3643018773403814, -2.0626096930115438, 2.3789914426364018),
                                           Vector3(-1.4665704459453661, -2.0437281061803922, 2.5870118207897672),
                                           Vector3(-1.3333278442809431, -2.3333155355950348, 2.6721862052350112),
                                           Vector3(-1.3882249787810346, -2.7007593527561506, 2.1721101814909769),
                                           Vector3(-1.9272651245369528, -2.6649937283125094, 2.4122212168710271),
                                           Vector3(-1.9076728081367225, -2.3485389162631627, 2.6417371069892779),
                                           Vector3(-1.9303881404414247, -2.5046245791140875, 2.4728469975939493),
                                           Vector3(-1.9276212035382874, -2.2154026014618511, 2.0970204986433738),
                                           Vector3(-1.5318335457609142, -2.3121647340772098, 2.0872353162115016),
                                           Vector3(-1.4490113121229533, -2.2637743243830952, 2.1632102694193436),
                                           Vector3(-1.4527139083099141, -2.4303370441197125, 2.7125326726962196),
                                           Vector3(-1.6685768042990183, -2.2104549878934767, 2.6806598146142808),
                                           Vector3(-1.6083905161319492, -2.7116315579223813, 2.249090021009533),
                                           Vector3(-1.4962202323047937, -2.0444929464031913, 2.6375012661188375),
                                           Vector3(-1.7837561365357111, -2.6248570929384147, 2.2424302313385041),
                                           Vector3(-1.7103702881761618, -2.0623145647871675, 2.4122341761416188),
                                           Vector3(-1.6201902064087927, -2.1386102715282536, 2.1698753957478547),
                                           Vector3(-1.499563180172562, -2.2613752852438576, 2.1044492241610664)};
    const Vector3 x(-1.9194408663403197, -2.2563145080109832, 2.6868778136764302);
    const ConvexObstacle hull = ConvexObstacle::hull("h", vertices);
    const auto p = hull.closestPoint(x);
    EXPECT_NEAR(p.distance, cirrt_test::distanceByTriangles(hull, x), 1e-12);
    EXPECT_NEAR(p.distance, 0.093055, 1e-6);
}

TEST(ConvexObstacle, RejectsBadShapes)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ConvexObstacle::box("b", Vector3::Zero(), Vector3(1, 0, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::box("b", Vector3::Zero(), Vector3(1, -1, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::box("b", Vector3(nan, 0, 0), Vector3(1, 1, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::sphere("s", Vector3::Zero(), 0.0), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::hull("h", {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)}), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::hull("h", {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0)}),
                 ompl::Exception);  // coplanar
}

TEST(World, BroadPhaseFindsExactlyTheOverlappingBoxes)
{
    World world;
    std::mt19937_64 rng(53);
    std::uniform_real_distribution<double> size(0.1, 2.0);
    for (int i = 0; i < 500; ++i)
        world.addObstacle(ConvexObstacle::box("b" + std::to_string(i), cirrt_test::uniformVector(rng, 10),
                                              Vector3(size(rng), size(rng), size(rng)),
                                              cirrt_test::uniformVector(rng, 3)));
    for (int q = 0; q < 500; ++q)
    {
        const Vector3 c = cirrt_test::uniformVector(rng, 10);
        const Eigen::AlignedBox3d query(c, c + Vector3(size(rng), size(rng), size(rng)));
        std::vector<std::size_t> found;
        world.queryBox(query, found);
        std::set<std::size_t> expected;
        for (std::size_t i = 0; i < world.getObstacleCount(); ++i)
            if (world.getObstacle(i).getBoundingBox().intersects(query))
                expected.insert(i);
        const std::set<std::size_t> got(found.begin(), found.end());
        EXPECT_EQ(got, expected);
        EXPECT_EQ(got.size(), found.size());  // each once
    }
}

TEST(World, ParsesTheDocumentedSchema)
{
    const auto world = World::parse(R"(
bounds: {min: [0, 0, -1], max: [6, 6, 1]}
obstacles:
  - name: back_wall
    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0], rpy: [0, 0, 0]}
  - sphere: {center: [3, 4, 0], radius: 0.5}
  - convex: {vertices: [[0,0,0], [1,0,0], [0,1,0], [0,0,1]]}
)",
                                    "inline.yaml");
    ASSERT_EQ(world->getObstacleCount(), 3u);
    EXPECT_EQ(world->getObstacle(0).getName(), "back_wall");
    EXPECT_EQ(world->getObstacle(1).getName(), "obstacle_1");
    EXPECT_EQ(world->getObstacle(2).getName(), "obstacle_2");
    EXPECT_EQ(world->getObstacle(0).getShape(), ConvexObstacle::Shape::Box);
    EXPECT_EQ(world->getObstacle(1).getShape(), ConvexObstacle::Shape::Sphere);
    EXPECT_EQ(world->getObstacle(2).getShape(), ConvexObstacle::Shape::Hull);
    ASSERT_TRUE(world->getBounds().has_value());
    EXPECT_EQ(world->getBounds()->min(), Vector3(0, 0, -1));
    EXPECT_TRUE(world->getObstacle(0).contains(Vector3(0.3, 2.5, 0.9), 0.0));
    EXPECT_FALSE(world->getObstacle(0).contains(Vector3(0.6, 2.5, 0.9), 0.0));
    const auto empty = World::parse("obstacles: []", "empty.yaml");
    EXPECT_EQ(empty->getObstacleCount(), 0u);
    EXPECT_FALSE(empty->getBounds().has_value());
}

TEST(World, LoadsAFile)
{
    const std::string path = ::testing::TempDir() + "/cirrt_world_test." + std::to_string(getpid()) + ".yaml";
    {
        std::ofstream out(path);
        out << "obstacles:\n  - sphere: {center: [0, 0, 0], radius: 1}\n";
    }
    EXPECT_EQ(World::load(path)->getObstacleCount(), 1u);
    try
    {
        World::load(path + ".missing");
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find(".missing"), std::string::npos) << e.what();
    }
}

namespace
{
    struct BadWorld
    {
        const char *yaml;
        std::vector<std::string> mustMention;
    };
}  // namespace

TEST(World, BadFilesNameFileObstacleAndKey)
{
    const std::vector<BadWorld> cases = {
        {"obstacles:\n  - box: {size: [1, 1, 1]}\n", {"bad.yaml", "obstacle 0", "box.center", "missing"}},
        {"obstacles:\n  - sphere: {center: [0, 0, 0], radius: 1}\n  - box: {center: [0, 0, 0], size: [1, x, 1]}\n",
         {"bad.yaml", "obstacle 1", "box.size[1]", "'x'"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 0, 1]}\n", {"obstacle 0", "box.size[1]", "positive"}},
        {"obstacles:\n  - box: {center: [0, 0], size: [1, 1, 1]}\n", {"obstacle 0", "box.center", "3 numbers"}},
        {"obstacles:\n  - sphere: {center: [0, 0, 0], radius: -2}\n", {"obstacle 0", "sphere.radius", "positive"}},
        {"obstacles:\n  - sphere: {center: [0, .nan, 0], radius: 1}\n", {"obstacle 0", "sphere.center[1]", "finite"}},
        {"obstacles:\n  - name: tri\n    convex: {vertices: [[0,0,0], [1,0,0], [0,1,0]]}\n",
         {"obstacle 0 (tri)", "convex.vertices", "at least 4"}},
        {"obstacles:\n  - convex: {vertices: [[0,0,0], [1,0,0], [0,1,0], [1,1,0]]}\n",
         {"obstacle 0", "convex.vertices", "coplanar"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1], colour: red}\n",
         {"obstacle 0", "box.colour", "unknown"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    sphere: {center: [0, 0, 0], radius: 1}\n",
         {"obstacle 0", "more than one shape"}},
        {"obstacles:\n  - name: nothing\n", {"obstacle 0 (nothing)", "missing"}},
        {"obstacles: {box: 1}\n", {"bad.yaml", "obstacles", "list"}},
        {"bounds: {min: [0, 0, 0], max: [1, 0, 1]}\n", {"bad.yaml", "bounds", "axis 1"}},
        {"bounds: {min: [0, 0, 0]}\n", {"bad.yaml", "bounds.max", "missing"}},
        {"obstacles: [\n", {"bad.yaml", "line", "YAML"}},
        {"- 1\n- 2\n", {"bad.yaml", "map"}},
        // keys that are not plain names, and keys given twice
        {"[1]: 2\n", {"bad.yaml", "key", "a list"}},
        {"bounds: {? [x] : 1}\n", {"bad.yaml", "bounds.", "key", "a list"}},
        {"obstacles:\n  - box: {? {a: 1} : 1, center: [0, 0, 0], size: [1, 1, 1]}\n",
         {"bad.yaml", "obstacle 0", "box.", "a map"}},
        {"obstacles:\n  - {? [a] : 1, box: {center: [0, 0, 0], size: [1, 1, 1]}}\n",
         {"bad.yaml", "obstacle 0", "key", "a list"}},
        {"obstacles:\n  - {name: a, name: b, box: {center: [0, 0, 0], size: [1, 1, 1]}}\n",
         {"bad.yaml", "obstacle 0", "name", "twice"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1], center: [1, 1, 1]}\n",
         {"bad.yaml", "obstacle 0", "box.center", "twice"}},
        {"bounds: {min: [0, 0, 0], max: [1, 1, 1]}\nbounds: {min: [0, 0, 0], max: [2, 2, 2]}\n",
         {"bad.yaml", "bounds", "twice"}},
    };
    for (const auto &c : cases)
    {
        try
        {
            World::parse(c.yaml, "bad.yaml");
            ADD_FAILURE() << "accepted:\n" << c.yaml;
        }
        catch (const ompl::Exception &e)
        {
            for (const auto &word : c.mustMention)
                EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
                    << "'" << word << "' not in: " << e.what() << "\nfor:\n"
                    << c.yaml;
        }
    }
}
