// Tests of MulticopterTrajectory: segments joined in time, state lookup, check() on continuity and validity,
// conversion to a PathGeometric, the cost under an OMPL objective.
#include "TestUtilities.h"

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Exception.h>

#include <memory>

using cirrt::MinimumJerkPrimitive;
using cirrt::MulticopterTrajectory;
using cirrt_test::Vector3;

namespace
{
    ompl::base::SpaceInformationPtr planarSpace()
    {
        auto space = std::make_shared<cirrt::MulticopterStateSpace>(2, 10.0);
        ompl::base::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        space->setPositionBounds(b);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        return si;
    }
}  // namespace

TEST(MulticopterTrajectory, SegmentsStatesAndLookup)
{
    const auto si = planarSpace();
    MulticopterTrajectory traj(si);
    EXPECT_FALSE(traj.check());  // empty
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive a(z, z, z, Vector3(1, 0, 0), Vector3(1, 0, 0), z, 1.0);
    const MinimumJerkPrimitive b(Vector3(1, 0, 0), Vector3(1, 0, 0), z, Vector3(2, 1, 0), z, z, 2.0);
    traj.append(0.0, a);
    EXPECT_THROW(traj.append(0.5, b), ompl::Exception);  // must start where the last ends
    traj.append(1.0, b);
    EXPECT_EQ(traj.getSegments().size(), 2u);
    EXPECT_DOUBLE_EQ(traj.getDuration(), 3.0);
    EXPECT_DOUBLE_EQ(traj.length(), 3.0);
    EXPECT_DOUBLE_EQ(traj.getJerkCost(), a.getCost() + b.getCost());
    EXPECT_EQ(traj.segmentAt(0.5), 0u);
    EXPECT_EQ(traj.segmentAt(1.0), 1u);  // the later one at a joint
    EXPECT_EQ(traj.segmentAt(99.0), 1u);
    EXPECT_LT((traj.stateAt(2.0).position - b.position(1.0)).norm(), 1e-12);
    EXPECT_LT((traj.stateAt(0.25).velocity - a.velocity(0.25)).norm(), 1e-12);
    EXPECT_LT((traj.jerkAt(2.5) - b.jerk(1.5)).norm(), 1e-12);
    EXPECT_TRUE(traj.check());  // no multicopter validator: continuity only

    const auto geometric = traj.toPathGeometric(0.1);
    EXPECT_EQ(geometric.getStateCount(), 11u + 21u);
    const auto *last = geometric.getState(geometric.getStateCount() - 1)->as<cirrt::MulticopterStateSpace::StateType>();
    EXPECT_LT((last->position3() - Vector3(2, 1, 0)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(last->getTime(), 3.0);
    EXPECT_THROW(traj.toPathGeometric(0.0), ompl::Exception);

    // cost under an OMPL objective: its motion costs between the segments' end states, combined
    const auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
    const auto *space = si->getStateSpace()->as<cirrt::MulticopterStateSpace>();
    ompl::base::State *s0 = si->allocState(), *s1 = si->allocState(), *s2 = si->allocState();
    s0->as<cirrt::MulticopterStateSpace::StateType>()->setFromVectors(z, z, z);
    s0->as<cirrt::MulticopterStateSpace::StateType>()->setTime(0.0);
    s1->as<cirrt::MulticopterStateSpace::StateType>()->setFromVectors(Vector3(1, 0, 0), Vector3(1, 0, 0), z);
    s1->as<cirrt::MulticopterStateSpace::StateType>()->setTime(1.0);
    s2->as<cirrt::MulticopterStateSpace::StateType>()->setFromVectors(Vector3(2, 1, 0), z, z);
    s2->as<cirrt::MulticopterStateSpace::StateType>()->setTime(3.0);
    EXPECT_NEAR(traj.cost(objective).value(), space->distance(s0, s1) + space->distance(s1, s2), 1e-9);
    si->freeState(s0);
    si->freeState(s1);
    si->freeState(s2);
}

TEST(MulticopterTrajectory, CheckFindsABrokenJoint)
{
    const auto si = planarSpace();
    const Vector3 z = Vector3::Zero();
    MulticopterTrajectory traj(si);
    traj.append(0.0, MinimumJerkPrimitive(z, z, z, Vector3(1, 0, 0), Vector3(1, 0, 0), z, 1.0));
    // starts at the right time but from another velocity, and it does not end in a collision
    traj.append(1.0, MinimumJerkPrimitive(Vector3(1, 0, 0), Vector3(-1, 0, 0), z, Vector3(2, 1, 0), z, z, 2.0));
    EXPECT_FALSE(traj.check());
    // the same jump is allowed after a contact whose post-collision state it starts from
    MulticopterTrajectory bounce(si);
    cirrt::TrajectoryCollision c;
    c.time = 1.0;
    c.before = {Vector3(1, 0, 0), Vector3(1, 0, 0), z};
    c.after = {Vector3(1, 0, 0), Vector3(-1, 0, 0), z};
    c.normal = Vector3(-1, 0, 0);
    c.obstacle = "wall";
    bounce.append(0.0, MinimumJerkPrimitive(z, z, z, Vector3(1, 0, 0), Vector3(1, 0, 0), z, 1.0), c);
    bounce.append(1.0, MinimumJerkPrimitive(Vector3(1, 0, 0), Vector3(-1, 0, 0), z, Vector3(2, 1, 0), z, z, 2.0));
    EXPECT_TRUE(bounce.check());
    ASSERT_EQ(bounce.getCollisions().size(), 1u);
    EXPECT_TRUE(bounce.getSegments()[0].endsInCollision);
    EXPECT_FALSE(bounce.getSegments()[1].endsInCollision);
}

TEST(MulticopterTrajectory, CheckRejectsAContactInMidAir)
{
    // with the multicopter validator, a contact must touch the named obstacle, move into it, and leave with the
    // collision model's state
    auto space = std::make_shared<cirrt::MulticopterStateSpace>(2, 10.0);
    ompl::base::RealVectorBounds b(2);
    b.setLow(-10);
    b.setHigh(10);
    space->setPositionBounds(b);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto world = cirrt::World::parse("obstacles: [{name: wall, box: {center: [2, 0, 0], size: [1, 4, 2]}}]", "w");
    const cirrt::InputFeasibilityChecker inputs(5.0, 30.0, 20.0, 0.002);
    const auto model = std::make_shared<cirrt::RestitutionCollisionModel>();
    si->setMotionValidator(std::make_shared<cirrt::MulticopterMotionValidator>(
        si, std::make_shared<cirrt::RapidCollisionDetector>(world, 0.1, 1e-3), inputs, model));
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    const Vector3 z = Vector3::Zero();
    // the wall's face is at x = 1.5, inflated to 1.4: arriving at x = 1.4 at 1 m/s is a contact
    const auto bounce = [&](double x, const std::string &obstacle, bool modelAfter)
    {
        auto traj = std::make_shared<MulticopterTrajectory>(si);
        cirrt::TrajectoryCollision c;
        c.time = 1.0;
        c.before = {Vector3(x, 0, 0), Vector3(1, 0, 0), z};
        c.normal = Vector3(-1, 0, 0);
        c.after = modelAfter ? *model->postCollisionState(c.before, c.normal)
                             : cirrt::KinematicState{c.before.position, Vector3(-1, 0, 0), z};
        c.obstacle = obstacle;
        traj->append(0.0,
                     MinimumJerkPrimitive(Vector3(x - 1, 0, 0), Vector3(1, 0, 0), z, c.before.position,
                                          c.before.velocity, z, 1.0),
                     c);
        traj->append(1.0, MinimumJerkPrimitive(c.after.position, c.after.velocity, c.after.acceleration,
                                               Vector3(x - 1, 0, 0), z, z, 2.0));
        return traj->check();
    };
    EXPECT_TRUE(bounce(1.4 - 1e-4, "wall", true));
    EXPECT_FALSE(bounce(0.5, "wall", true));            // in mid-air, 0.9 m from the wall
    EXPECT_FALSE(bounce(1.4 - 1e-4, "nowhere", true));  // no such obstacle
    EXPECT_FALSE(bounce(1.4 - 1e-4, "wall", false));    // not the collision model's state
}
