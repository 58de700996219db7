// Tests of the planner's small value types: Waypoint's Connect() of Alg. 1 against the boundary conditions it must
// meet (evaluated on the primitive, not rebuilt), GoalSpecification against the problem definition's goal types and
// the region test by construction, and PlannerCounters' sum and published copy.
#include "cirrt/planners/GoalSpecification.h"
#include "cirrt/planners/PlannerCounters.h"
#include "cirrt/planners/Waypoint.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

#include <memory>
#include <optional>
#include <vector>

using cirrt::EndStateConstraint;
using cirrt::KinematicState;
using cirrt::Waypoint;
using Vector3 = Eigen::Vector3d;

TEST(Waypoint, ConnectLeavesFromTheDepartureAndMeetsTheFixedEndComponents)
{
    Waypoint a, b;
    a.state = {Vector3(1, 2, 0), Vector3(0.5, 0, 0), Vector3(0, 1, 0)};
    a.time = 0.5;
    b.state = {Vector3(3, 1, 0.5), Vector3(0, -1, 0), Vector3(0, 0, 0)};
    b.time = 2.0;
    const cirrt::MinimumJerkPrimitive p = cirrt::connect(a, b);
    EXPECT_DOUBLE_EQ(p.getDuration(), 1.5);
    EXPECT_LT((p.position(0.0) - a.state.position).norm(), 1e-12);
    EXPECT_LT((p.velocity(0.0) - a.state.velocity).norm(), 1e-12);
    EXPECT_LT((p.acceleration(0.0) - a.state.acceleration).norm(), 1e-12);
    EXPECT_LT((p.position(1.5) - b.state.position).norm(), 1e-9);
    EXPECT_LT((p.velocity(1.5) - b.state.velocity).norm(), 1e-9);
    EXPECT_LT((p.acceleration(1.5) - b.state.acceleration).norm(), 1e-9);
    // a collision waypoint is left from its post-collision state (Alg. 1); a free end only fixes the position
    a.collision = true;
    a.post = {a.state.position, Vector3(-0.3, 0.2, 0), Vector3::Zero()};
    b.constraint = EndStateConstraint::Position;
    const std::vector<Waypoint> chain{a, b};
    const cirrt::MinimumJerkPrimitive q = cirrt::segmentOf(chain, 1);
    EXPECT_LT((q.velocity(0.0) - a.post.velocity).norm(), 1e-12);
    EXPECT_LT((q.acceleration(0.0) - a.post.acceleration).norm(), 1e-12);
    EXPECT_LT((q.position(1.5) - b.state.position).norm(), 1e-9);
    // free end velocity and acceleration: the natural boundary conditions of the minimum-jerk problem (their costates
    // vanish at the end) make the end jerk 0
    EXPECT_LT(q.jerk(1.5).norm(), 1e-9);
}

TEST(GoalSpecification, FromTheProblemDefinitionsGoalAndItsRegion)
{
    auto space = std::make_shared<cirrt::MulticopterStateSpace>(2);
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(10);
    space->setPositionBounds(bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    ompl::base::ScopedState<cirrt::MulticopterStateSpace> s(space);
    s->setFromVectors(Vector3(4, 5, 0), Vector3(1, 0, 0), Vector3::Zero());
    ompl::base::GoalState state(si);
    state.setState(s);
    const std::optional<cirrt::GoalSpecification> g = cirrt::GoalSpecification::of(state);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->tolerance, 0.0);
    EXPECT_EQ(g->constraint, EndStateConstraint::PositionVelocityAcceleration);
    EXPECT_EQ(g->state.position, Vector3(4, 5, 0));
    EXPECT_EQ(g->state.velocity, Vector3(1, 0, 0));
    EXPECT_TRUE(g->contains(g->state, 2));
    KinematicState other = g->state;
    other.velocity.x() = 0.9;
    EXPECT_FALSE(g->contains(other, 2));  // (the whole end state is fixed)

    KinematicState centre;
    centre.position = Vector3(4, 5, 0);
    cirrt::MulticopterGoalRegion region(si, centre, 0.0);
    region.setPositionTolerance(0.5);
    region.setVelocityFree(true);
    region.setAccelerationFree(true);
    const std::optional<cirrt::GoalSpecification> r = cirrt::GoalSpecification::of(region);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->tolerance, 0.5);
    EXPECT_EQ(r->constraint, EndStateConstraint::Position);
    KinematicState inside = centre, outside = centre;
    inside.position += Vector3(0.3, -0.39, 0);    // 0.49 m from the centre
    inside.velocity = Vector3(2, 2, 0);            // (free)
    outside.position += Vector3(0.3, -0.41, 0);   // 0.508 m
    EXPECT_TRUE(r->contains(inside, 2));
    EXPECT_FALSE(r->contains(outside, 2));
    EXPECT_FALSE(*r == *g);
    EXPECT_TRUE(*r == *cirrt::GoalSpecification::of(region));

    ompl::base::GoalStates several(si);  // (another goal type: none)
    EXPECT_FALSE(cirrt::GoalSpecification::of(several));
}

TEST(GoalSpecification, IsApproachedByAStateMovingTowardItsPosition)
{
    cirrt::GoalSpecification g;
    g.state.position = Eigen::Vector3d(4, 5, 0);
    cirrt::KinematicState s;
    s.position = Eigen::Vector3d(1, 2, 0);  // the goal 3 m along x and y away
    const auto moving = [&](double vx, double vy, double vz) {
        s.velocity = Eigen::Vector3d(vx, vy, vz);
        return g.isApproachedBy(s);
    };
    EXPECT_TRUE(moving(1, 1, 0));
    EXPECT_TRUE(moving(-0.9, 1, 0));    // 3 (-0.9 + 1) = 0.3 > 0
    EXPECT_FALSE(moving(1, -1, 5));    // perpendicular: no component toward it
    EXPECT_FALSE(moving(-1, -1e-6, 0));
    EXPECT_FALSE(moving(0, 0, 0));     // at rest
}

TEST(PlannerCounters, SumAndPublishedCopyHoldEveryCount)
{
    cirrt::PlannerCounters a, b;
    std::uint64_t k = 1;
    for (std::uint64_t cirrt::PlannerCounters::*f : cirrt::PlannerCounters::fields)
    {
        a.*f = k;
        b.*f = 100 * k;
        ++k;
    }
    a += b;
    EXPECT_EQ(a.iterations, 101u);
    EXPECT_EQ(a.nodes, 202u);
    EXPECT_EQ(a.collisionNodes, 303u);
    EXPECT_EQ(a.primitives, 404u);
    EXPECT_EQ(a.checks, 505u);
    EXPECT_EQ(a.refinements, 606u);
    EXPECT_EQ(a.restarts, 707u);
    cirrt::PlannerCounters::Published published;
    EXPECT_EQ(published.load().iterations, 0u);  // (zero before the first store)
    published.store(a);
    const cirrt::PlannerCounters c = published.load();
    for (std::uint64_t cirrt::PlannerCounters::*f : cirrt::PlannerCounters::fields)
        EXPECT_EQ(c.*f, a.*f);
}
