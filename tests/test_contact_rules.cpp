// Tests of the contact rules (ContactRules): a touch slower than the minimum normal speed is no contact, and a pass
// within the clearance of an obstacle not struck is invalid, for the motion validator, the trajectory check and the
// refiner, at the boundary (+-1e-6), with closed-form distances of straight-line motions as the truth.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "TestUtilities.h"

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/planners/TrajectoryRefiner.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

using cirrt::ContactRules;
using cirrt::KinematicState;
using cirrt::MinimumJerkPrimitive;
using cirrt_test::Vector3;

namespace
{
    const Vector3 zero = Vector3::Zero();

    /** The planar tunnel of the seed paper (vehicle radius 0.1 m: the inflated faces are the back wall's at
        x = 0.6, the bottom wall's at y = 1.6 and the top wall's at y = 2.4), with a validator of \e rules. */
    struct Tunnel
    {
        std::shared_ptr<cirrt::World> world;
        std::shared_ptr<cirrt::MulticopterStateSpace> space = std::make_shared<cirrt::MulticopterStateSpace>(2, 20.0);
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<const cirrt::RestitutionCollisionModel> model =
            std::make_shared<cirrt::RestitutionCollisionModel>();
        std::shared_ptr<cirrt::MulticopterMotionValidator> validator;

        explicit Tunnel(ContactRules rules, const char *yaml = cirrt_test::tunnelWorld, double low = 0.0,
                        double high = 6.0)
          : world(cirrt::World::parse(yaml, "world"))
        {
            ompl::base::RealVectorBounds b(2);
            b.setLow(low);
            b.setHigh(high);
            space->setPositionBounds(b);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            validator = std::make_shared<cirrt::MulticopterMotionValidator>(
                si, std::make_shared<cirrt::RapidCollisionDetector>(world, 0.1, 1e-3),
                cirrt::InputFeasibilityChecker(5.0, 30.0, 20.0, 0.002), model, rules);
            si->setMotionValidator(validator);
            si->setStateValidityChecker([](const ompl::base::State *) { return true; });
            si->setup();
        }
    };

    /** Straight flight at constant velocity (the minimum-jerk primitive between two states of that motion is
        the motion itself: zero jerk). */
    MinimumJerkPrimitive straight(const Vector3 &from, const Vector3 &velocity, double T)
    {
        return MinimumJerkPrimitive(from, velocity, zero, from + velocity * T, velocity, zero, T);
    }
}  // namespace

TEST(ContactRules, ATouchSlowerThanTheMinimumNormalSpeedIsNoContact)
{
    const Tunnel t(ContactRules{0.5, 0.0});
    const Vector3 normal(1, 0, 0);  // the back wall's face
    for (const double tangential : {0.0, 2.0})
    {
        const KinematicState slow{Vector3(0.6, 2, 0), Vector3(-(0.5 - 1e-6), tangential, 0), zero};
        const KinematicState fast{Vector3(0.6, 2, 0), Vector3(-(0.5 + 1e-6), tangential, 0), zero};
        EXPECT_FALSE(t.validator->postCollisionState(slow, normal).has_value());
        ASSERT_TRUE(t.validator->postCollisionState(fast, normal).has_value());
        // the model's state, unchanged by the rule (a normal of any length)
        const auto post = *t.validator->postCollisionState(fast, 3.0 * normal);
        EXPECT_NEAR(post.velocity.x(), 0.43 * (0.5 + 1e-6), 1e-12);
        EXPECT_TRUE(post.acceleration.isZero());
    }
    // the paper's rule (0): any contact that moves into the surface
    const Tunnel paper(ContactRules{});
    EXPECT_TRUE(paper.validator->postCollisionState({Vector3(0.6, 2, 0), Vector3(-1e-3, 0, 0), zero}, normal));
}

TEST(ContactRules, TheMotionCheckRefusesASlowContact)
{
    // flying into the back wall (inflated face x = 0.6) at constant speed from x = 1.6: the contact at 1 m covered
    const auto contactAt = [](double speed) {
        const Tunnel t(ContactRules{0.5, 0.0});
        return t.validator->check(straight(Vector3(1.6, 2, 0), Vector3(-speed, 0, 0), 2.0 / speed));
    };
    const cirrt::MotionCheck slow = contactAt(0.5 - 1e-6), fast = contactAt(0.5 + 1e-6);
    ASSERT_EQ(slow.collision.status, cirrt::CollisionStatus::Contact);
    ASSERT_EQ(fast.collision.status, cirrt::CollisionStatus::Contact);
    EXPECT_FALSE(slow.survivable);
    EXPECT_TRUE(fast.survivable);
}

TEST(ContactRules, APassWithinTheClearanceIsInvalid)
{
    // along the tunnel 0.2 m -+ 1e-6 below the top wall's inflated face (y = 2.4): the distance is exact
    const double c = 0.2;
    for (const double offset : {-1e-6, 1e-6})
    {
        const Tunnel t(ContactRules{0.0, c});
        const MinimumJerkPrimitive p = straight(Vector3(1.0, 2.4 - c - offset, 0), Vector3(1, 0, 0), 2.0);
        const bool clear = offset > 0.0;
        EXPECT_EQ(t.validator->keepsClearance(p), clear) << offset;
        EXPECT_EQ(t.validator->isValid(p), clear) << offset;
        EXPECT_EQ(t.validator->check(p).valid, clear) << offset;
        EXPECT_EQ(t.validator->check(p).clear, clear) << offset;
        EXPECT_EQ(t.validator->check(p).collision.status, cirrt::CollisionStatus::Free);
    }
    // without a clearance the same pass is valid
    const Tunnel none(ContactRules{});
    EXPECT_TRUE(none.validator->isValid(straight(Vector3(1.0, 2.2 + 1e-6, 0), Vector3(1, 0, 0), 2.0)));
}

TEST(ContactRules, OnlyTheEndsAtContactsMayComeCloser)
{
    // a departure from the back wall (x = 0.6) along the tunnel's axis, and an arrival there: within the clearance
    // of the wall they leave or strike, 0.4 m from the side walls
    const Tunnel t(ContactRules{0.5, 0.3});
    const Vector3 n(1, 0, 0);
    const MinimumJerkPrimitive out = straight(Vector3(0.6, 2, 0), Vector3(1, 0, 0), 2.0);
    EXPECT_FALSE(t.validator->keepsClearance(out));
    EXPECT_TRUE(t.validator->keepsClearance(out, {n, std::nullopt}));
    const MinimumJerkPrimitive in = straight(Vector3(2.6, 2, 0), Vector3(-1, 0, 0), 2.0);
    EXPECT_FALSE(t.validator->keepsClearance(in));
    EXPECT_TRUE(t.validator->keepsClearance(in, {std::nullopt, n}));
    // the same arrival 0.3 -+ 1e-6 m from the top wall: the window near the strike does not excuse the pass
    for (const double offset : {-1e-6, 1e-6})
    {
        const MinimumJerkPrimitive along = straight(Vector3(2.6, 2.1 - offset, 0), Vector3(-1, 0, 0), 2.0);
        EXPECT_EQ(t.validator->keepsClearance(along, {std::nullopt, n}), offset > 0.0) << offset;
    }
}

TEST(ContactRules, NearAContactOnlyItsWallMayComeCloser)
{
    // leaving a wall (x <= 0, its inflated face x = 0.1) at 0.02 m/s and skimming along it at 1 m/s, within the
    // clearance of its plane for the whole segment (0.06 m of 0.1 in 3 s), past a second wall whose face x = xp lies
    // in front of the first, from y = 2 on: the closest pass is at t = 3, 0.1 m -+ 1e-6 from it
    for (const double offset : {-1e-6, 1e-6})
    {
        const double xp = 0.36 + offset;
        const std::string yaml = "bounds: {min: [-2, -6, -1], max: [22, 22, 1]}\nobstacles:\n"
                                 "  - {name: wall, box: {center: [-0.5, 5, 0], size: [1, 20, 2]}}\n"
                                 "  - {name: pillar, box: {center: [" + std::to_string(xp + 0.25) +
                                 ", 11, 0], size: [0.5, 18, 2]}}\n";
        const Tunnel t(ContactRules{0.5, 0.1}, yaml.c_str(), -2.0, 22.0);
        const MinimumJerkPrimitive skim = straight(Vector3(0.1, 0, 0), Vector3(0.02, 1, 0), 3.0);
        EXPECT_EQ(t.validator->keepsClearance(skim, {Vector3(1, 0, 0), std::nullopt}), offset > 0.0) << offset;
    }
}

TEST(ContactRules, TheTrajectoryCheckRefusesASlowContactAndAPassWithinTheClearance)
{
    // into the back wall at speed u along the tunnel's axis and back out: valid when u is at least the minimum
    const auto bounce = [](double u, double clearance) {
        const Tunnel t(ContactRules{0.5, clearance});
        cirrt::MulticopterTrajectory trajectory(t.si);
        cirrt::TrajectoryCollision c;
        c.before = {Vector3(0.6, 2, 0), Vector3(-u, 0, 0), zero};
        c.normal = Vector3(1, 0, 0);
        c.after = *t.model->postCollisionState(c.before, c.normal);
        c.obstacle = "back_wall";
        c.time = 1.0 / u;
        trajectory.append(0.0, straight(Vector3(1.6, 2, 0), c.before.velocity, c.time), c);
        trajectory.append(c.time, straight(c.after.position, c.after.velocity, 1.0));
        return trajectory.check();
    };
    EXPECT_TRUE(bounce(0.5 + 1e-6, 0.0));
    EXPECT_FALSE(bounce(0.5 - 1e-6, 0.0));
    EXPECT_TRUE(bounce(1.0, 0.4 - 1e-6));   // the side walls 0.4 m away
    EXPECT_FALSE(bounce(1.0, 0.4 + 1e-6));
}

TEST(ContactRules, TheRefinerKeepsTheClearance)
{
    // a rest-to-rest flight along the tunnel's axis, 0.4 m from either side wall: the refiner retimes it only when
    // the faster flight (as straight) keeps the clearance
    const auto retimed = [](double clearance) {
        const Tunnel t(ContactRules{0.5, clearance});
        KinematicState lo, hi;
        lo.position = Vector3(0, 0, 0);
        hi.position = Vector3(6, 6, 0);
        lo.velocity = Vector3(-10, -10, 0);
        hi.velocity = Vector3(10, 10, 0);
        lo.acceleration = Vector3(-20, -20, 0);
        hi.acceleration = Vector3(20, 20, 0);
        const Vector3 inf = Vector3::Constant(std::numeric_limits<double>::infinity());
        const cirrt::ReachabilityTest reach(2, lo, hi, -inf, inf);
        cirrt::TrajectoryRefiner refiner(t.validator.get(), reach, cirrt::TimeBounds(), 2, 1e-6);
        std::vector<cirrt::Waypoint> chain(2);
        chain[0].state.position = Vector3(1, 2, 0);
        chain[1].state.position = Vector3(3, 2, 0);
        chain[1].time = 8.0;
        return refiner.retime(chain);
    };
    EXPECT_TRUE(retimed(0.4 - 1e-6));
    EXPECT_FALSE(retimed(0.4 + 1e-6));
}

TEST(ContactRules, BadRulesAreRefused)
{
    EXPECT_THROW(Tunnel(ContactRules{-1e-9, 0.0}), ompl::Exception);
    EXPECT_THROW(Tunnel(ContactRules{0.0, -1e-9}), ompl::Exception);
    EXPECT_THROW(Tunnel(ContactRules{std::numeric_limits<double>::infinity(), 0.0}), ompl::Exception);
    EXPECT_THROW(Tunnel(ContactRules{0.0, std::numeric_limits<double>::quiet_NaN()}), ompl::Exception);
}
