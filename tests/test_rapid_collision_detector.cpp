// Tests of the first-contact detector against dense sampling (1e-4 s) with independent distance functions:
// boxes and rotated boxes (distance in box coordinates), spheres, and hulls (exact point-triangle distances).
#include "TestUtilities.h"

#include "cirrt/collision/RapidCollisionDetector.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/util/Exception.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>
#include <unistd.h>

using cirrt::CollisionStatus;
using cirrt::ConvexObstacle;
using cirrt::MinimumJerkPrimitive;
using cirrt::RapidCollisionDetector;
using cirrt::World;
using cirrt_test::Vector3;

namespace cirrt_test
{
    double distanceByTriangles(const ConvexObstacle &o, const Vector3 &x);  // test_world.cpp
}

namespace
{
    /** Signed distance from x to the obstacle (negative inside) by a formula other than the detector's. */
    double truthDistance(const ConvexObstacle &o, const Vector3 &x)
    {
        switch (o.getShape())
        {
            case ConvexObstacle::Shape::Box:
            {
                const Vector3 q = (o.getRotation().transpose() * (x - o.getCenter())).cwiseAbs() - o.getHalfExtents();
                return q.maxCoeff() < 0.0 ? q.maxCoeff() : q.cwiseMax(0.0).norm();
            }
            case ConvexObstacle::Shape::Sphere:
                return (x - o.getCenter()).norm() - o.getHalfExtents()[0];
            default:
                return cirrt_test::distanceByTriangles(o, x);
        }
    }

    /** Signed distance to the nearest obstacle of a world. */
    double truthDistance(const World &w, const Vector3 &x)
    {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < w.getObstacleCount(); ++i)
            d = std::min(d, truthDistance(w.getObstacle(i), x));
        return d;
    }

    bool truthInside(const World &w, const Vector3 &x, double r)
    {
        return truthDistance(w, x) < r;
    }

    bool truthInside(const ConvexObstacle &o, const Vector3 &x, double r)
    {
        return truthDistance(o, x) < r;
    }

    /** First sampled time in contact (deeper than depth) on the grid t1 + k dt, or -1. Samples that cannot be
        in contact are skipped: from a sample at distance d the vehicle needs (d - r) / vmax to reach the
        obstacle, with vmax a bound of the speed from the coefficients (so no grid point in contact is missed). */
    template <typename Obstacles>
    double sampledFirstContact(const MinimumJerkPrimitive &p, const Obstacles &o, double r, double t1, double t2,
                               double dt, double depth)
    {
        const auto c = p.getPositionCoefficients();
        const double T = p.getDuration();
        double vmax = 0.0;
        for (int k = 1; k <= 5; ++k)
            vmax += k * c.col(k).norm() * std::pow(T, k - 1);
        const long n = static_cast<long>(std::ceil((t2 - t1) / dt));
        for (long k = 0; k <= n;)
        {
            const double t = std::min(t2, t1 + k * dt);
            const Vector3 x = p.position(t);
            if (truthInside(o, x, r - depth))
                return t;
            const double gap = truthDistance(o, x) - r;  // (x is outside the inflated obstacle here)
            k += std::max(1L, static_cast<long>(gap / (vmax * dt + 1e-300)));
        }
        return -1.0;
    }

    /** A conservative box of the curve from its Bernstein control points (not the detector's method). */
    Eigen::AlignedBox3d bernsteinBox(const MinimumJerkPrimitive &p)
    {
        const double T = p.getDuration();
        const auto c = p.getPositionCoefficients();
        Eigen::AlignedBox3d box;
        for (int i = 0; i <= 5; ++i)
        {
            // b_i = sum_{k <= i} C(i, k) / C(5, k) c_k T^k
            static const double binom[6][6] = {{1},          {1, 1},          {1, 2, 1},
                                               {1, 3, 3, 1}, {1, 4, 6, 4, 1}, {1, 5, 10, 10, 5, 1}};
            Vector3 b = Vector3::Zero();
            for (int k = 0; k <= i; ++k)
                b += binom[i][k] / binom[5][k] * std::pow(T, k) * c.col(k);
            box.extend(b);
        }
        return box;
    }

    struct Outcome
    {
        std::atomic<int> free{0}, contact{0}, indeterminate{0};
        std::atomic<int> missed{0}, early{0}, late{0}, phantom{0}, insidePreContact{0}, badNormal{0};
    };

    void checkCase(const MinimumJerkPrimitive &p, const std::shared_ptr<World> &world, double r, double tol,
                   Outcome &out)
    {
        const RapidCollisionDetector detector(world, r, tol);
        const auto result = detector.firstContact(p);
        const World &w = *world;
        Eigen::AlignedBox3d inflated;
        for (std::size_t i = 0; i < w.getObstacleCount(); ++i)
            inflated.extend(w.getObstacle(i).getBoundingBox());
        inflated.min().array() -= r;
        inflated.max().array() += r;
        const bool near = bernsteinBox(p).intersects(inflated);
        const double depth = 1e-9;
        const double sampled = near ? sampledFirstContact(p, w, r, 0.0, p.getDuration(), 1e-4, depth) : -1.0;
        switch (result.status)
        {
            case CollisionStatus::Free:
                ++out.free;
                if (sampled >= 0.0)
                    ++out.missed;
                break;
            case CollisionStatus::Indeterminate:
                ++out.indeterminate;
                break;
            case CollisionStatus::Contact:
            {
                ++out.contact;
                const double tc = result.contact.time;
                if (sampled >= 0.0 && sampled < tc - 1e-12)
                {
                    ++out.early;  // a contact before the reported first one
                    std::cerr << "early: obstacles " << w.getObstacleCount() << " r " << r << " T " << p.getDuration()
                              << " tc " << tc << " sampled " << sampled << " depth at sample "
                              << r - truthDistance(w, p.position(sampled)) << "\n";
                }
                // Near the reported time something must touch: within 1 nm on a 1e-7 s grid (a graze that the
                // detector confirmed may be inside for less than the grid step).
                const bool touches =
                    sampledFirstContact(p, w, r + 1e-9, tc, std::min(p.getDuration(), tc + 2 * tol), 1e-7, 0.0) >= 0.0;
                if (!touches && sampled > tc + tol + 1e-4)
                    ++out.late;
                if (!touches && sampled < 0.0)
                    ++out.phantom;
                if (tc > 0.0 && truthDistance(w, result.contact.preContact.position) < r - 1e-9)
                    ++out.insidePreContact;
                const ConvexObstacle &o = w.getObstacle(result.contact.obstacle);
                const Vector3 x = result.contact.preContact.position;
                if (tc > 0.0)
                {
                    // from the surface point to the vehicle (the vehicle is outside, or within 1 nm of it)
                    const Vector3 expected = truthDistance(o, x) > 1e-9
                                                 ? Vector3((x - result.contact.point).normalized())
                                                 : result.contact.normal;
                    if ((result.contact.normal - expected).norm() > 1e-6 ||
                        std::abs(truthDistance(o, result.contact.point)) > 1e-9)
                    {
                        ++out.badNormal;
                        std::cerr << "normal: shape " << int(o.getShape()) << " r " << r << " tc " << tc << " n "
                                  << result.contact.normal.transpose() << " expected " << expected.transpose()
                                  << " point dist " << truthDistance(o, result.contact.point) << " x dist "
                                  << truthDistance(o, x) << "\n";
                    }
                }
                break;
            }
        }
    }

    ConvexObstacle randomObstacle(std::mt19937_64 &rng, const Vector3 &near, int kind)
    {
        std::uniform_real_distribution<double> size(0.2, 2.5);
        const Vector3 c = near + cirrt_test::uniformVector(rng, 1.5);
        switch (kind)
        {
            case 0:
                return ConvexObstacle::box("box", c, Vector3(size(rng), size(rng), size(rng)));
            case 1:
                return ConvexObstacle::box("rotated", c, Vector3(size(rng), size(rng), size(rng)),
                                           cirrt_test::uniformVector(rng, 3.14));
            case 2:
                return ConvexObstacle::sphere("sphere", c, 0.5 * size(rng));
            default:
            {
                std::vector<Vector3> v;
                for (int i = 0; i < 12; ++i)
                    v.push_back(c + cirrt_test::uniformVector(rng, 1.0));
                return ConvexObstacle::hull("hull", v);
            }
        }
    }
}  // namespace

TEST(RapidCollisionDetector, AgreesWithDenseSamplingOnRandomPrimitives)
{
#ifdef CIRRT_SANITIZED_BUILD
    const int cases = 2500;
#else
    const int cases = 100000;
#endif
    std::mt19937_64 rng(61);
    struct Case
    {
        cirrt_test::RandomCase c;
        std::shared_ptr<World> world;
        double r;
    };
    std::vector<Case> all;
    for (int i = 0; i < cases; ++i)
    {
        Case k;
        k.c = cirrt_test::randomCase(rng);
        k.c.p0 = cirrt_test::uniformVector(rng, 2);
        if (i % 50 == 0)
            k.c.T = 1e-3;  // very short
        else if (i % 50 == 1)
            k.c.T = 20.0;  // very long
        const MinimumJerkPrimitive p = k.c.primitive();
        k.world = std::make_shared<World>();
        // near the trajectory, so that contacts, near misses and grazes are common; every tenth a hull
        const double s = std::uniform_real_distribution<double>(0, 1)(rng) * k.c.T;
        k.r = (i % 4 == 0) ? 0.0 : std::uniform_real_distribution<double>(0, 0.3)(rng);
        if (i % 10 == 4)
        {
            // grazing: a sphere whose inflated surface touches the curve at p(s), to first order
            const Vector3 v = p.velocity(s);
            Vector3 n = v.cross(cirrt_test::uniformVector(rng, 1));
            n = n.norm() > 0 ? n.normalized() : Vector3::UnitZ();
            const double R = std::uniform_real_distribution<double>(0.2, 1.5)(rng);
            k.world->addObstacle(ConvexObstacle::sphere("graze", p.position(s) + n * (R + k.r), R));
        }
        else if (i % 10 == 7)
        {
            // several obstacles along the path: the first contact over all of them
            for (int j = 0; j < 6; ++j)
            {
                const double sj = std::uniform_real_distribution<double>(0, 1)(rng) * k.c.T;
                k.world->addObstacle(randomObstacle(rng, p.position(sj), j % 4));
            }
        }
        else
            k.world->addObstacle(randomObstacle(rng, p.position(s), i % 10 == 9 ? 3 : i % 3));
        all.push_back(std::move(k));
    }
    Outcome out;
    auto run = [&](int first)
    {
        for (int i = first; i < cases; i += 2)
            checkCase(all[i].c.primitive(), all[i].world, all[i].r, 1e-3, out);
    };
    std::thread worker(run, 1);
    run(0);
    worker.join();

    std::cout << "[ stats    ] " << cases << " primitives: free " << out.free << ", contact " << out.contact
              << ", indeterminate " << out.indeterminate << " (" << 100.0 * out.indeterminate / cases << " %)"
              << std::endl;
    EXPECT_EQ(out.missed.load(), 0) << "collisions that sampling finds but the detector does not";
    EXPECT_EQ(out.early.load(), 0) << "sampled contacts before the reported first contact";
    EXPECT_EQ(out.late.load(), 0) << "first contact later than tolerance + sampling step";
    EXPECT_EQ(out.phantom.load(), 0) << "contacts where nothing is in contact";
    EXPECT_EQ(out.insidePreContact.load(), 0) << "pre-contact states inside the inflated obstacle";
    EXPECT_EQ(out.badNormal.load(), 0) << "normals not from the surface point to the vehicle";
    EXPECT_GT(out.contact.load(), cases / 10);
    EXPECT_GT(out.free.load(), cases / 10);
    EXPECT_LT(out.indeterminate.load(), cases / 100);
}

TEST(RapidCollisionDetector, NormalsOfBoxesAndSpheres)
{
    // Flying straight at the +x face of an axis-aligned box and at a sphere: the normal is the face normal,
    // the radial direction of the sphere.
    auto world = std::make_shared<World>();
    world->addObstacle(ConvexObstacle::box("wall", Vector3(3, 0, 0), Vector3(1, 4, 4)));
    const RapidCollisionDetector detector(world, 0.2, 1e-4);
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive towardsWall(Vector3(6, 0.5, 0), Vector3(-2, 0, 0), z, Vector3(1, 0.5, 0),
                                           Vector3(-2, 0, 0), z, 2.5);
    auto result = detector.firstContact(towardsWall);
    ASSERT_EQ(result.status, CollisionStatus::Contact);
    EXPECT_LT((result.contact.normal - Vector3(1, 0, 0)).norm(), 1e-9);
    EXPECT_NEAR(result.contact.preContact.position.x(), 3.5 + 0.2, 2 * 1e-4 + 1e-9);  // moving at 2 m/s
    EXPECT_GE(result.contact.preContact.position.x(), 3.7);
    EXPECT_NEAR(result.contact.time, (6.0 - 3.7) / 2.0, 1e-4 + 1e-9);
    EXPECT_NEAR(result.contact.point.x(), 3.5, 1e-12);

    auto sphereWorld = std::make_shared<World>();
    sphereWorld->addObstacle(ConvexObstacle::sphere("ball", Vector3(0, 0, 0), 1.0));
    const RapidCollisionDetector sphereDetector(sphereWorld, 0.0, 1e-4);
    const Vector3 v = Vector3(-1, -1, -0.5).normalized() * 2;
    const Vector3 start = -v * 2;  // aimed at the centre from (distance 4)
    const MinimumJerkPrimitive towardsBall(start, v, z, start + 3 * v, v, z, 3.0);
    result = sphereDetector.firstContact(towardsBall);
    ASSERT_EQ(result.status, CollisionStatus::Contact);
    EXPECT_LT((result.contact.normal - start.normalized()).norm(), 1e-9);
    EXPECT_NEAR(result.contact.time, 1.5, 1e-4 + 1e-9);  // 3 m at 2 m/s
}

TEST(RapidCollisionDetector, EarliestOfSeveralObstaclesAndStartingInContact)
{
    auto world = std::make_shared<World>();
    world->addObstacle(ConvexObstacle::box("far", Vector3(8, 0, 0), Vector3(1, 2, 2)));
    world->addObstacle(ConvexObstacle::box("near", Vector3(4, 0, 0), Vector3(1, 2, 2)));
    world->addObstacle(ConvexObstacle::sphere("aside", Vector3(4, 10, 0), 1.0));
    const RapidCollisionDetector detector(world, 0.0, 1e-3);
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive line(z, Vector3(2, 0, 0), z, Vector3(10, 0, 0), Vector3(2, 0, 0), z, 5.0);
    auto result = detector.firstContact(line);
    ASSERT_EQ(result.status, CollisionStatus::Contact);
    EXPECT_EQ(world->getObstacle(result.contact.obstacle).getName(), "near");
    EXPECT_NEAR(result.contact.time, 1.75, 1e-3);
    EXPECT_EQ(detector.getPrimitiveCheckCount(), 1u);
    EXPECT_GT(detector.getSectionCount(), 2u);
    // the sphere aside never passes the broad phase: at most the two boxes are tested per section
    EXPECT_LE(detector.getObstacleCheckCount(), 2 * detector.getSectionCount());
    EXPECT_GE(detector.getObstacleCheckCount(), detector.getSectionCount());

    // starting inside the near box: contact at once
    const MinimumJerkPrimitive inside(Vector3(4, 0, 0), Vector3(2, 0, 0), z, Vector3(6, 0, 0), Vector3(2, 0, 0), z,
                                      1.0);
    result = detector.firstContact(inside);
    ASSERT_EQ(result.status, CollisionStatus::Contact);
    EXPECT_EQ(result.contact.time, 0.0);
    // a primitive far from everything
    const MinimumJerkPrimitive away(Vector3(0, -5, 0), Vector3(1, 0, 0), z, Vector3(2, -5, 0), Vector3(1, 0, 0), z,
                                    2.0);
    EXPECT_EQ(detector.firstContact(away).status, CollisionStatus::Free);
}

TEST(RapidCollisionDetector, BoundingBoxesContainTheCurve)
{
    std::mt19937_64 rng(62);
    for (int i = 0; i < 2000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const Eigen::AlignedBox3d box = RapidCollisionDetector::boundingBox(p);
        Eigen::AlignedBox3d sampled;
        for (int k = 0; k <= 20000; ++k)
            sampled.extend(p.position(c.T * k / 20000));
        EXPECT_LT((box.min() - sampled.min()).maxCoeff(), 1e-12);
        EXPECT_LT((sampled.max() - box.max()).maxCoeff(), 1e-12);
        EXPECT_LT((sampled.min() - box.min()).maxCoeff(), 1e-6);  // and not larger than the curve
        EXPECT_LT((box.max() - sampled.max()).maxCoeff(), 1e-6);
        const Eigen::AlignedBox3d enclosing = RapidCollisionDetector::enclosingBox(p);
        EXPECT_LT((enclosing.min() - box.min()).maxCoeff(), 1e-12);  // contains it (up to rounding)
        EXPECT_LT((box.max() - enclosing.max()).maxCoeff(), 1e-12);
    }
}

TEST(RapidCollisionDetector, RejectsBadParameters)
{
    auto world = std::make_shared<World>();
    EXPECT_THROW(RapidCollisionDetector(nullptr), ompl::Exception);
    EXPECT_THROW(RapidCollisionDetector(world, -0.1), ompl::Exception);
    EXPECT_THROW(RapidCollisionDetector(world, 0.1, 0.0), ompl::Exception);
    EXPECT_THROW(RapidCollisionDetector(world, 0.1, 1e-300), ompl::Exception);
    EXPECT_THROW(RapidCollisionDetector(world, 0.1, std::numeric_limits<double>::infinity()), ompl::Exception);
}

TEST(RapidCollisionDetector, ContactIsAttributedToTheObstacleHit)
{
    // A sphere A hit at time tc, and small spheres B beside the path just before tc, 1e-7 to 1e-2 m beyond
    // reach: B may be nearer to the pre-contact state than A, and its separating planes may still be crossed,
    // but it is never touched, so the contact belongs to A.
    std::mt19937_64 rng(63);
    std::uniform_real_distribution<double> u(0, 1);
    int contacts = 0, wrong = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const double r = 0.05 + 0.2 * u(rng);
        const Vector3 dir = cirrt_test::uniformVector(rng, 1).normalized() * (1 + 9 * u(rng));
        const Vector3 acc = cirrt_test::uniformVector(rng, 1.5);
        const MinimumJerkPrimitive p(Vector3::Zero(), dir, acc, dir + acc / 2, dir + acc, acc, 1.0);
        auto world = std::make_shared<World>();
        const double tc = 0.3 + 0.4 * u(rng);
        world->addObstacle(ConvexObstacle::sphere("A", p.position(tc) + p.velocity(tc).normalized() * 0.3, 0.3));
        for (int k = 0; k < 3; ++k)
        {
            const double s = tc - 0.02 * u(rng);
            const Vector3 v = p.velocity(s).normalized();
            Vector3 off = cirrt_test::uniformVector(rng, 1);
            off = (off - off.dot(v) * v).normalized();
            const double R = 0.01 + 0.1 * u(rng);
            world->addObstacle(
                ConvexObstacle::sphere("B", p.position(s) + off * (R + r + std::pow(10.0, -7 + 5 * u(rng))), R));
        }
        bool touched = false;  // keep only worlds where no B is touched (by curvature it may be)
        for (std::size_t k = 1; k < world->getObstacleCount() && !touched; ++k)
            touched = sampledFirstContact(p, world->getObstacle(k), r, 0.0, 1.0, 1e-5, 0.0) >= 0.0;
        if (touched)
            continue;
        const RapidCollisionDetector detector(world, r, 1e-3);
        const auto result = detector.firstContact(p);
        if (result.status != CollisionStatus::Contact)
            continue;
        ++contacts;
        if (world->getObstacle(result.contact.obstacle).getName() != "A")
            ++wrong;
    }
    EXPECT_GT(contacts, 1000);
    EXPECT_EQ(wrong, 0);
}

TEST(RapidCollisionDetector, ShallowContactsAreContactsNotIndeterminate)
{
    // Straight lines that cut a sphere (inflated by the vehicle radius) by a depth 1e-7 .. 1e-2 m: the closest
    // approach is known in closed form, and every such cut is a contact. With a coarse time tolerance the search
    // meets sections whose midpoint is inside the sphere while the earlier half only grazes it; the contact is
    // proven by the midpoint, so the answer must be Contact, never Indeterminate.
    std::mt19937_64 rng(64);
    std::uniform_real_distribution<double> u(0, 1);
    int indeterminate = 0, free = 0, contacts = 0;
    const int cases = 20000;
    for (int i = 0; i < cases; ++i)
    {
        const double R = 0.1 + u(rng), r = 0.3 * u(rng);
        const double depth = std::pow(10.0, -7 + 5 * u(rng));
        const Vector3 dir = cirrt_test::uniformVector(rng, 1).normalized();
        Vector3 side = cirrt_test::uniformVector(rng, 1);
        side = (side - side.dot(dir) * dir).normalized();
        const Vector3 centre = cirrt_test::uniformVector(rng, 5);
        const double speed = 0.5 + 5 * u(rng), T = 0.5 + u(rng), tc = T * (0.1 + 0.8 * u(rng));
        const double half = std::sqrt(std::pow(R + r, 2) - std::pow(R + r - depth, 2)) / speed;  // chord / 2
        if (tc - half < 0.01)
            continue;  // the line would start inside
        ++contacts;
        const Vector3 start = centre + side * (R + r - depth) - dir * speed * tc;
        const Vector3 z = Vector3::Zero();
        const MinimumJerkPrimitive line(start, dir * speed, z, start + dir * speed * T, dir * speed, z, T);
        auto world = std::make_shared<World>();
        world->addObstacle(ConvexObstacle::sphere("s", centre, R));
        const RapidCollisionDetector detector(world, r, 0.05);
        const auto result = detector.firstContact(line);
        indeterminate += result.status == CollisionStatus::Indeterminate;
        free += result.status == CollisionStatus::Free;
        if (result.status == CollisionStatus::Contact)
        {
            // the pre-contact state is outside, and at most the tolerance before the chord through the sphere
            EXPECT_GE((result.contact.preContact.position - centre).norm(), R + r - 1e-9);
            EXPECT_LE(result.contact.time, tc - half + 1e-9);
            EXPECT_GE(result.contact.time, tc - half - 0.05 - 1e-9);
        }
    }
    EXPECT_GT(contacts, cases / 2);
    EXPECT_EQ(indeterminate, 0);
    EXPECT_EQ(free, 0);
}

TEST(RapidCollisionDetector, ObstaclesWhoseBoxesCoverAFreePathAreClearedWithoutSplitting)
{
    // Four long walls turned 45 degrees about z, 4.9 to 6 m from a straight 10 m path: their bounding boxes cover
    // the whole path, the walls themselves are far. One separating plane per wall clears the whole primitive;
    // splitting because many boxes overlap would cut the path down to the time tolerance (8191 sections).
    auto world = std::make_shared<World>();
    const double quarter = std::acos(-1.0) / 4;
    const Vector3 size(40.0, 0.2, 2.0);
    int k = 0;
    for (const double offset : {4.9, 5.5})
        for (const double side : {1.0, -1.0})
        {
            const double yaw = side * quarter;
            const Vector3 normal(-std::sin(yaw), std::cos(yaw), 0);  // of the wall's long face
            world->addObstacle(ConvexObstacle::box(
                "wall" + std::to_string(k++), Vector3(5, 0, 0) + normal * (offset + 0.1), size, Vector3(0, 0, yaw)));
        }
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive line(z, Vector3(5, 0, 0), z, Vector3(10, 0, 0), Vector3(5, 0, 0), z, 2.0);
    const Eigen::AlignedBox3d path = RapidCollisionDetector::boundingBox(line);
    for (std::size_t i = 0; i < world->getObstacleCount(); ++i)
    {
        ASSERT_TRUE(world->getObstacle(i).getBoundingBox().contains(path));
        EXPECT_GT(world->getObstacle(i).closestPoint(Vector3(5, 0, 0)).distance, 4.89);
    }
    const RapidCollisionDetector detector(world, 0.1, 1e-3);
    EXPECT_EQ(detector.firstContact(line).status, CollisionStatus::Free);
    EXPECT_LE(detector.getSectionCount(), 3u);
    EXPECT_LE(detector.getObstacleCheckCount(), 12u);
}

TEST(RapidCollisionDetector, AgreesWithDenseSamplingOnAnOctomapWorld)
{
    // a voxelised ball (a staircase of merged boxes) and a slab, at 10 cm, written as an OctoMap and loaded
    octomap::OcTree tree(0.1);
    for (double x = -0.95; x < 1.0; x += 0.1)
        for (double y = -0.95; y < 1.0; y += 0.1)
            for (double z = -0.95; z < 1.0; z += 0.1)
            {
                const bool ball = Vector3(x, y, z).norm() < 0.5, slab = x > 0.7 && std::abs(y) < 0.6;
                tree.updateNode(octomap::point3d(float(x), float(y), float(z)), ball || slab);
            }
    const std::string path =
        (std::filesystem::temp_directory_path() / ("cirrt_detector_map_" + std::to_string(::getpid()) + ".bt")).string();
    ASSERT_TRUE(tree.writeBinary(path));
    const std::shared_ptr<World> world = World::load(path);
    std::filesystem::remove(path);
    ASSERT_GT(world->getObstacleCount(), 10u);
#ifdef CIRRT_SANITIZED_BUILD
    const int cases = 100;
#else
    const int cases = 3000;
#endif
    std::mt19937_64 rng(23);
    Outcome out;
    for (int i = 0; i < cases; ++i)
    {
        cirrt_test::RandomCase c = cirrt_test::randomCase(rng);
        c.p0 = cirrt_test::uniformVector(rng, 1.5);
        c.pf = cirrt_test::uniformVector(rng, 1.5);
        c.T = std::uniform_real_distribution<double>(0.2, 1.0)(rng);
        const double r = (i % 3 == 0) ? 0.0 : std::uniform_real_distribution<double>(0.0, 0.2)(rng);
        checkCase(c.primitive(), world, r, 1e-3, out);
    }
    std::cout << "[ stats    ] " << cases << " primitives among " << world->getObstacleCount()
              << " merged voxel boxes: free " << out.free << ", contact " << out.contact << ", indeterminate "
              << out.indeterminate << std::endl;
    EXPECT_EQ(out.missed.load(), 0);
    EXPECT_EQ(out.early.load(), 0);
    EXPECT_EQ(out.late.load(), 0);
    EXPECT_EQ(out.phantom.load(), 0);
    EXPECT_EQ(out.insidePreContact.load(), 0);
    EXPECT_EQ(out.badNormal.load(), 0);
    EXPECT_GT(out.contact.load(), cases / 10);
    EXPECT_GT(out.free.load(), cases / 20);
}
