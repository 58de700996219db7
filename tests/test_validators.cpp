// Tests of the OMPL validators of the multicopter state space: motions through walls, out of the workspace, with
// infeasible inputs and back in time; lastValid as OMPL documents it; the post-collision state; state validity.
#include "TestUtilities.h"

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/collision/RestitutionCollisionModel.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

using cirrt::ConvexObstacle;
using cirrt::MinimumJerkPrimitive;
using cirrt::MulticopterStateSpace;
using cirrt_test::Vector3;

namespace
{
    /** The planar tunnel world of the seed paper with its three walls, and a 2D space over it. */
    struct Fixture
    {
        std::shared_ptr<cirrt::World> world;
        std::shared_ptr<MulticopterStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<cirrt::MulticopterMotionValidator> motion;
        std::shared_ptr<cirrt::MulticopterStateValidityChecker> validity;

        explicit Fixture(double radius = 0.1)
        {
            world = cirrt::World::parse(cirrt_test::tunnelWorld, "tunnel");
            space = std::make_shared<MulticopterStateSpace>(2, 10.0);
            ompl::base::RealVectorBounds b(2);
            b.setLow(0.0);
            b.setHigh(6.0);
            space->setPositionBounds(b);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            const cirrt::InputFeasibilityChecker inputs(5.0, 30.0, 20.0, 0.002);
            motion = std::make_shared<cirrt::MulticopterMotionValidator>(
                si, std::make_shared<cirrt::RapidCollisionDetector>(world, radius, 1e-3), inputs,
                std::make_shared<cirrt::RestitutionCollisionModel>());
            validity = std::make_shared<cirrt::MulticopterStateValidityChecker>(si, world, radius, inputs);
            si->setMotionValidator(motion);
            si->setStateValidityChecker(validity);
            si->setup();
        }

        ompl::base::ScopedState<MulticopterStateSpace> state(const Vector3 &p, const Vector3 &v, double t) const
        {
            ompl::base::ScopedState<MulticopterStateSpace> s(space);
            s->setFromVectors(p, v, Vector3::Zero());
            s->setTime(t);
            return s;
        }
    };
}  // namespace

TEST(MulticopterMotionValidator, FreeMotionInsideTheTunnel)
{
    const Fixture f;
    const auto a = f.state(Vector3(1.0, 2.0, 0), Vector3::Zero(), 0.0);
    const auto b = f.state(Vector3(3.0, 2.0, 0), Vector3::Zero(), 2.0);
    EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
    const auto check = f.motion->check(a.get(), b.get());
    EXPECT_TRUE(check.valid);
    EXPECT_EQ(check.inputs, cirrt::InputFeasibility::Feasible);
    EXPECT_EQ(check.collision.status, cirrt::CollisionStatus::Free);
    EXPECT_EQ(f.motion->getValidMotionCount(), 1u);
}

TEST(MulticopterMotionValidator, ThroughAWallGivesThePreContactStateAsLastValid)
{
    const Fixture f(0.1);
    // from inside the tunnel straight up through the top wall (its face at y = 2.5, inflated to 2.4)
    const auto a = f.state(Vector3(2.0, 2.0, 0), Vector3(0, 2, 0), 0.0);
    const auto b = f.state(Vector3(2.0, 4.0, 0), Vector3(0, 2, 0), 1.0);
    ompl::base::ScopedState<MulticopterStateSpace> last(f.space);
    std::pair<ompl::base::State *, double> lastValid(last.get(), -1.0);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, 0.2, 1e-3 + 1e-9);  // 0.4 m at 2 m/s of a 1 s motion
    EXPECT_LE(last->position()[1], 2.4);
    EXPECT_NEAR(last->position()[1], 2.4, 2 * 2e-3);
    EXPECT_NEAR(last->getTime(), lastValid.second, 1e-12);
    // the richer call: contact, normal, and the post-collision state of the paper's model
    const auto check = f.motion->check(a.get(), b.get());
    ASSERT_EQ(check.collision.status, cirrt::CollisionStatus::Contact);
    EXPECT_EQ(f.world->getObstacle(check.collision.contact.obstacle).getName(), "top_wall");
    EXPECT_LT((check.collision.contact.normal - Vector3(0, -1, 0)).norm(), 1e-9);
    ASSERT_TRUE(check.survivable);
    EXPECT_NEAR(check.postCollision->velocity.y(), -0.43 * check.collision.contact.preContact.velocity.y(), 1e-12);
    EXPECT_EQ(check.postCollision->acceleration, Vector3::Zero());
}

TEST(MulticopterMotionValidator, HardImpactsAreNotSurvivable)
{
    const Fixture f(0.0);
    const auto a = f.state(Vector3(2.0, 2.0, 0), Vector3(0, 8, 0), 0.0);
    const auto b = f.state(Vector3(2.0, 6.0, 0), Vector3(0, 8, 0), 0.5);
    const auto check = f.motion->check(a.get(), b.get());
    ASSERT_EQ(check.collision.status, cirrt::CollisionStatus::Contact);
    EXPECT_FALSE(check.survivable);  // 8 m/s into the wall, the vehicle survives 6.5
    EXPECT_FALSE(check.postCollision.has_value());
}

TEST(MulticopterMotionValidator, LeavingTheWorkspace)
{
    const Fixture f(0.0);
    // east along y = 4, above the tunnel, out through x = 6 at t = 0.75
    const auto a = f.state(Vector3(4.5, 4.0, 0), Vector3(2, 0, 0), 0.0);
    const auto b = f.state(Vector3(6.5, 4.0, 0), Vector3(2, 0, 0), 1.0);
    ompl::base::ScopedState<MulticopterStateSpace> last(f.space);
    std::pair<ompl::base::State *, double> lastValid(last.get(), -1.0);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, 0.75, 1e-9);
    EXPECT_NEAR(f.motion->check(a.get(), b.get()).workspaceExitTime, 0.75, 1e-9);
}

TEST(MulticopterMotionValidator, InfeasibleInputsAndTimeOrder)
{
    const Fixture f;
    const auto a = f.state(Vector3(1.0, 4.0, 0), Vector3::Zero(), 0.0);
    const auto far = f.state(Vector3(5.0, 4.0, 0), Vector3::Zero(), 0.3);  // 4 m in 0.3 s
    ompl::base::ScopedState<MulticopterStateSpace> last(f.space);
    std::pair<ompl::base::State *, double> lastValid(last.get(), -1.0);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), far.get(), lastValid));
    EXPECT_EQ(lastValid.second, 0.0);
    EXPECT_TRUE(f.space->equalStates(last.get(), a.get()));
    EXPECT_NE(f.motion->check(a.get(), far.get()).inputs, cirrt::InputFeasibility::Feasible);
    // backwards or zero duration: invalid
    const auto earlier = f.state(Vector3(1.5, 4.0, 0), Vector3::Zero(), 0.0);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), earlier.get()));
    EXPECT_FALSE(f.motion->checkMotion(far.get(), a.get()));
    EXPECT_GE(f.motion->getCheckCount(), 4u);
}

TEST(MulticopterStateValidityChecker, BoundsObstaclesAndThrust)
{
    const Fixture f(0.1);
    EXPECT_TRUE(f.si->isValid(f.state(Vector3(1.0, 2.0, 0), Vector3::Zero(), 0.0).get()));
    EXPECT_FALSE(f.si->isValid(f.state(Vector3(2.0, 2.8, 0), Vector3::Zero(), 0.0).get()));   // in the top wall
    EXPECT_FALSE(f.si->isValid(f.state(Vector3(2.0, 2.45, 0), Vector3::Zero(), 0.0).get()));  // within r of it
    EXPECT_TRUE(f.si->isValid(f.state(Vector3(2.0, 2.35, 0), Vector3::Zero(), 0.0).get()));
    EXPECT_FALSE(f.si->isValid(f.state(Vector3(5.95, 4.0, 0), Vector3::Zero(), 0.0).get()));   // workspace edge
    EXPECT_FALSE(f.si->isValid(f.state(Vector3(1.0, 4.0, 0), Vector3(11, 0, 0), 0.0).get()));  // velocity bound
    auto s = f.state(Vector3(1.0, 4.0, 0), Vector3::Zero(), 0.0);
    s->acceleration()[0] = 29.0;  // sqrt(29^2 + 9.81^2) > 30
    EXPECT_FALSE(f.si->isValid(s.get()));
    s->acceleration()[0] = 5.0;
    EXPECT_TRUE(f.si->isValid(s.get()));
    EXPECT_GE(f.validity->getCheckCount(), 8u);
}

TEST(MulticopterStateValidityChecker, ExplainsTheFirstRuleAStateBreaks)
{
    // Random states around the tunnel, each classified here from the documented rules in their order (state space
    // bounds: position [0, 6]^2, velocity [-10, 10], acceleration [-20, 20], time [0, 10]; thrust |a - g| in
    // [11, 25] (narrower than the fixture's, so that both limits are reached); the workspace [0, 6]^2 x [-1, 1]
    // shrunk by r = 0.1; the walls' boxes grown by r, distance to a box <= r).
    const Fixture f(0.1);
    const double r = 0.1;
    const cirrt::MulticopterStateValidityChecker checker(f.si, f.world, r,
                                                         cirrt::InputFeasibilityChecker(11.0, 25.0, 20.0, 0.002));
    using Rule = cirrt::StateViolation::Rule;
    const auto boxDistance = [](const Vector3 &x, const Vector3 &center, const Vector3 &size)
    { return ((x - center).cwiseAbs() - size / 2).cwiseMax(0.0).norm(); };
    const Vector3 centers[] = {{0.25, 2.0, 0.0}, {2.5, 2.75, 0.0}, {2.5, 1.25, 0.0}};
    const Vector3 sizes[] = {{0.5, 2.0, 2.0}, {4.0, 0.5, 2.0}, {4.0, 0.5, 2.0}};
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> position(-0.5, 6.5), velocity(-12.0, 12.0), acceleration(-24.0, 24.0),
        time(-1.0, 11.0), unit(0.0, 1.0);
    int counts[8] = {};
    for (int n = 0; n < 20000; ++n)
    {
        auto s = f.state(Vector3(position(rng), position(rng), 0.0), Vector3::Zero(), unit(rng) < 0.9 ? 1.0 : time(rng));
        for (int i = 0; i < 2; ++i)
        {
            s->velocity()[i] = unit(rng) < 0.9 ? velocity(rng) / 2 : velocity(rng);
            s->acceleration()[i] = unit(rng) < 0.8 ? acceleration(rng) / 3 : acceleration(rng);
        }
        const Vector3 p = s->position3(), v = s->velocity3(), a = s->acceleration3();
        Rule expected = Rule::None;
        unsigned int axis = 0;
        std::size_t obstacle = 0;
        const auto firstAxis = [&](const Vector3 &x, double lo, double hi, Rule rule)
        {
            for (unsigned int i = 0; i < 2 && expected == Rule::None; ++i)
                if (x[i] < lo || x[i] > hi)
                {
                    expected = rule;
                    axis = i;
                }
        };
        firstAxis(p, 0.0, 6.0, Rule::PositionBounds);
        firstAxis(v, -10.0, 10.0, Rule::VelocityBounds);
        firstAxis(a, -20.0, 20.0, Rule::AccelerationBounds);
        if (expected == Rule::None && (s->getTime() < 0.0 || s->getTime() > 10.0))
            expected = Rule::TimeBounds;
        const double thrust = std::hypot(a.x(), a.y(), 9.81);
        if (expected == Rule::None && (thrust < 11.0 || thrust > 25.0))
            expected = Rule::Thrust;
        const Vector3 low(r, r, -1.0 + r), high(6.0 - r, 6.0 - r, 1.0 - r);
        for (unsigned int i = 0; i < 3 && expected == Rule::None; ++i)
            if (p[i] < low[i] || p[i] > high[i])
            {
                expected = Rule::Workspace;
                axis = i;
            }
        for (std::size_t k = 0; k < 3 && expected == Rule::None; ++k)
            if (boxDistance(p, centers[k], sizes[k]) <= r)
            {
                expected = Rule::Obstacle;
                obstacle = k;
            }
        const cirrt::StateViolation violation = checker.explain(s.get());
        ASSERT_EQ(violation.rule, expected) << "state " << n << ": " << violation.message;
        ASSERT_EQ(checker.isValid(s.get()), expected == Rule::None) << "state " << n;
        ASSERT_EQ(violation.message.empty(), expected == Rule::None) << "state " << n;
        if (expected == Rule::Obstacle)
        {
            ASSERT_EQ(violation.obstacle, obstacle) << "state " << n;
            ASSERT_NE(violation.message.find(f.world->getObstacle(obstacle).getName()), std::string::npos);
        }
        if (expected != Rule::None && expected != Rule::Obstacle && expected != Rule::Thrust &&
            expected != Rule::TimeBounds)
        {
            ASSERT_EQ(violation.axis, axis) << "state " << n << ": " << violation.message;
            ASSERT_NE(violation.message.find(std::string("axis ") + "xyz"[axis]), std::string::npos)
                << violation.message;
        }
        ++counts[static_cast<int>(expected)];
    }
    for (int k = 0; k < 8; ++k)
        EXPECT_GT(counts[k], 20) << "rule " << k << " is not exercised";
}

TEST(MulticopterValidators, RejectBadConstruction)
{
    auto plain = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    plain->setBounds(0, 1);
    auto si = std::make_shared<ompl::base::SpaceInformation>(plain);
    auto world = std::make_shared<cirrt::World>();
    const cirrt::InputFeasibilityChecker inputs(5.0, 30.0, 20.0, 0.002);
    auto detector = std::make_shared<cirrt::RapidCollisionDetector>(world);
    EXPECT_THROW(cirrt::MulticopterMotionValidator(si, detector, inputs), ompl::Exception);
    EXPECT_THROW(cirrt::MulticopterStateValidityChecker(si, world, 0.1, inputs), ompl::Exception);
    const Fixture f;
    EXPECT_THROW(cirrt::MulticopterMotionValidator(f.si, nullptr, inputs), ompl::Exception);
    EXPECT_THROW(cirrt::MulticopterStateValidityChecker(f.si, nullptr, 0.1, inputs), ompl::Exception);
    EXPECT_THROW(cirrt::MulticopterStateValidityChecker(f.si, world, -1.0, inputs), ompl::Exception);
}

TEST(MulticopterMotionValidator, LeavingTheWorkspaceFromItsBoundary)
{
    const Fixture f(0.0);
    // starting on the face x = 6 and moving out: x reaches 6.35 before coming back
    const auto a = f.state(Vector3(6.0, 3.5, 0), Vector3(1, 0, 0), 0.0);
    const auto b = f.state(Vector3(5.0, 3.5, 0), Vector3(-1, 0, 0), 2.0);
    const auto out = f.motion->check(a.get(), b.get());
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.workspaceExitTime, 0.0);
    // starting on the face and moving in is fine
    const auto c = f.state(Vector3(6.0, 3.5, 0), Vector3(-1, 0, 0), 0.0);
    const auto d = f.state(Vector3(5.0, 3.5, 0), Vector3(-1, 0, 0), 1.0);
    EXPECT_TRUE(std::isinf(f.motion->check(c.get(), d.get()).workspaceExitTime));
    EXPECT_TRUE(f.motion->checkMotion(c.get(), d.get()));
}

TEST(MulticopterMotionValidator, StatesAlongTheMotionRespectTheStateSpaceBounds)
{
    // Rest to rest over 1 m in 1 s: v = 30 s^2 (1 - s)^2 peaks at 1.875 m/s, a = 60 s - 180 s^2 + 120 s^3 peaks at
    // 5.77 m/s^2, both in the middle while the end states are at rest. Inputs are feasible.
    Fixture f(0.0);
    const auto a = f.state(Vector3(1.0, 4.0, 0), Vector3::Zero(), 0.0);
    const auto b = f.state(Vector3(2.0, 4.0, 0), Vector3::Zero(), 1.0);
    ASSERT_TRUE(f.motion->check(a.get(), b.get()).valid);

    f.space->setVelocityBounds(-1.0, 1.0);
    EXPECT_TRUE(f.si->isValid(a.get()) && f.si->isValid(b.get()));
    ompl::base::ScopedState<MulticopterStateSpace> last(f.space);
    std::pair<ompl::base::State *, double> lastValid(last.get(), -1.0);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), b.get(), lastValid));
    const double sv = (1 - std::sqrt(1 - 4 * std::sqrt(1.0 / 30))) / 2;  // 30 s^2 (1 - s)^2 = 1
    EXPECT_NEAR(lastValid.second, sv, 1e-9);
    EXPECT_NEAR(f.motion->check(a.get(), b.get()).boundsExitTime, sv, 1e-9);
    EXPECT_TRUE(f.si->isValid(last.get()));
    EXPECT_NEAR(last->velocity()[0], 1.0, 1e-8);

    f.space->setVelocityBounds(-10.0, 10.0);
    f.space->setAccelerationBounds(-5.0, 5.0);
    double lo = 0.0, hi = 0.5 - std::sqrt(3.0) / 6;  // a rises to its peak at s = 0.2113
    for (int k = 0; k < 100; ++k)
        (60 * (lo + hi) / 2 - 180 * std::pow((lo + hi) / 2, 2) + 120 * std::pow((lo + hi) / 2, 3) < 5 ? lo : hi) =
            (lo + hi) / 2;
    EXPECT_NEAR(f.motion->check(a.get(), b.get()).boundsExitTime, lo, 1e-9);
    EXPECT_FALSE(f.motion->checkMotion(a.get(), b.get()));

    // position bounds of the state space narrower than the world's workspace: overshooting x = 2.1 is invalid
    f.space->setAccelerationBounds(-20.0, 20.0);
    ompl::base::RealVectorBounds narrow(2);
    narrow.setLow(0.0);
    narrow.setHigh(6.0);
    narrow.setHigh(0, 2.1);
    f.space->setPositionBounds(narrow);
    const auto over = f.state(Vector3(2.0, 4.0, 0), Vector3(-1, 0, 0), 1.0);  // arrives moving back
    const auto check = f.motion->check(a.get(), over.get());
    EXPECT_FALSE(check.valid);
    const MinimumJerkPrimitive p = f.space->primitive(a.get(), over.get());
    double first = 1.0;  // dense sampling of x(t) = 2.1
    for (int k = 0; k <= 100000; ++k)
        if (p.position(k * 1e-5).x() > 2.1)
        {
            first = k * 1e-5;
            break;
        }
    EXPECT_LT(first, 1.0);
    EXPECT_NEAR(check.boundsExitTime, first, 1e-5);
    EXPECT_TRUE(std::isinf(check.workspaceExitTime));  // the world's box is larger
}

TEST(MulticopterMotionValidator, StaysInBoundsAgreesWithTheExitTimes)
{
    // the boolean test the planners use against the exit times, on random primitives around the bounds
    Fixture f(0.1);
    f.space->setVelocityBounds(-3.0, 3.0);
    f.space->setAccelerationBounds(-5.0, 5.0);
    std::mt19937_64 rng(65);
    std::uniform_real_distribution<double> u(0, 1);
    int inside = 0, outside = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const Vector3 p0(6 * u(rng), 6 * u(rng), 0), pf(6 * u(rng), 6 * u(rng), 0);
        const Vector3 v0(6 * u(rng) - 3, 6 * u(rng) - 3, 0), vf(6 * u(rng) - 3, 6 * u(rng) - 3, 0);
        const Vector3 a0(10 * u(rng) - 5, 10 * u(rng) - 5, 0), af(10 * u(rng) - 5, 10 * u(rng) - 5, 0);
        const MinimumJerkPrimitive p(p0, v0, a0, pf, vf, af, 0.3 + 3 * u(rng));
        const bool exits = !std::isinf(f.motion->boundsExitTime(p)) || !std::isinf(f.motion->workspaceExitTime(p));
        ASSERT_EQ(f.motion->staysInBounds(p), !exits) << i;
        (exits ? outside : inside)++;
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
}
