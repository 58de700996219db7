// Tests of CIRRTstar (seed paper, Sec. III, Algorithms 1-4) on the tunnel of Sec. IV: solved in both modes, the
// returned trajectory validated independently, determinism, termination, clear(), PlannerData tags, and OMPL's
// contracts: parameters through ParamSet, the optimization objective and its cost threshold, the solutions held by
// the problem definition. Every planner run is bounded by iterations or the solution, never by wall time.
#include "TestUtilities.h"

#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

using cirrt::CIRRTstar;
using cirrt::MulticopterStateSpace;
using cirrt_test::Vector3;

namespace
{
    /** The tunnel of the seed paper (Sec. IV) with the vehicle limits of benchmark_configs/tunnel.cfg. */
    struct Tunnel
    {
        std::shared_ptr<cirrt::World> world;
        std::shared_ptr<MulticopterStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<cirrt::MulticopterMotionValidator> motion;
        cirrt::InputFeasibilityChecker inputs{5.0, 30.0, 20.0, 0.002};
        std::shared_ptr<const cirrt::CollisionModel> model = std::make_shared<cirrt::RestitutionCollisionModel>();
        static constexpr double radius = 0.1;

        Tunnel()
        {
            world = cirrt::World::parse(cirrt_test::tunnelWorld, "tunnel");
            space = std::make_shared<MulticopterStateSpace>(2, 10.0);
            ompl::base::RealVectorBounds b(2);
            b.setLow(0.0);
            b.setHigh(6.0);
            space->setPositionBounds(b);
            space->setVelocityBounds(-3.0, 3.0);
            space->setAccelerationBounds(-5.0, 5.0);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            motion = std::make_shared<cirrt::MulticopterMotionValidator>(
                si, std::make_shared<cirrt::RapidCollisionDetector>(world, radius, 1e-3), inputs, model);
            si->setMotionValidator(motion);
            si->setStateValidityChecker(
                std::make_shared<cirrt::MulticopterStateValidityChecker>(si, world, radius, inputs));
            si->setup();
            pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<MulticopterStateSpace> start(space), goal(space);
            start->setFromVectors(Vector3(1, 2, 0), Vector3::Zero(), Vector3::Zero());
            start->setTime(0.0);
            goal->setFromVectors(Vector3(4, 5, 0), Vector3::Zero(), Vector3::Zero());
            goal->setTime(10.0);
            pdef->addStartState(start);
            pdef->setGoalState(goal);
        }
    };

    /** Distance from x to an axis-aligned box (centre c, half sizes h): independent of ConvexObstacle. */
    double boxDistance(const Vector3 &x, const Vector3 &c, const Vector3 &h)
    {
        const Vector3 d = (x - c).cwiseAbs() - h;
        return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }

    double tunnelDistance(const Vector3 &x)
    {
        return std::min({boxDistance(x, Vector3(0.25, 2, 0), Vector3(0.25, 1, 1)),
                         boxDistance(x, Vector3(2.5, 2.75, 0), Vector3(2, 0.25, 1)),
                         boxDistance(x, Vector3(2.5, 1.25, 0), Vector3(2, 0.25, 1))});
    }

    /** The paper's model (Sec. V-A), written out again: v_n -> -e v_n, v_t reduced by
        kappa (1 + e) atan(|v_t| / |v_n|) |v_n| against its direction, acceleration zero. */
    Vector3 restitution(const Vector3 &v, const Vector3 &n)
    {
        const double e = 0.43, kappa = 0.2;
        const Vector3 vn = v.dot(n) * n, vt = v - vn;
        const double change = kappa * (1 + e) * std::atan(vt.norm() / vn.norm()) * vn.norm();
        return -e * vn + (vt.norm() > 0 ? Vector3(vt - change * vt.normalized()) : Vector3::Zero());
    }

    /** Every check the issue asks of a returned trajectory, by sampling at 1e-3 s and independent formulas. */
    void validate(const cirrt::MulticopterTrajectory &traj)
    {
        const auto &segments = traj.getSegments();
        ASSERT_FALSE(segments.empty());
        EXPECT_TRUE(traj.check());
        EXPECT_EQ(traj.getStartTime(), 0.0);
        // start and goal matched
        const auto &first = segments.front().primitive;
        EXPECT_LT((first.position(0) - Vector3(1, 2, 0)).norm(), 1e-9);
        EXPECT_LT(first.velocity(0).norm() + first.acceleration(0).norm(), 1e-9);
        const auto &last = segments.back().primitive;
        const double T = last.getDuration();
        EXPECT_LT((last.position(T) - Vector3(4, 5, 0)).norm(), 1e-6);
        EXPECT_LT(last.velocity(T).norm() + last.acceleration(T).norm(), 1e-6);
        EXPECT_FALSE(segments.back().endsInCollision);
        std::size_t contacts = 0;
        for (std::size_t k = 0; k < segments.size(); ++k)
        {
            const auto &s = segments[k];
            const auto &p = s.primitive;
            const double D = p.getDuration();
            ASSERT_GT(D, 0.0);
            // re-derived from its end states: the same polynomial
            const cirrt::MinimumJerkPrimitive again(p.position(0), p.velocity(0), p.acceleration(0), p.position(D),
                                                    p.velocity(D), p.acceleration(D), D);
            for (int i = 0; i <= 16; ++i)
                EXPECT_LT((again.position(D * i / 16) - p.position(D * i / 16)).norm(), 1e-6);
            // sampled limits and clearance
            const int n = static_cast<int>(std::ceil(D / 1e-3));
            for (int i = 0; i <= n; ++i)
            {
                const double tau = std::min(D, i * 1e-3);
                const Vector3 a = p.acceleration(tau), g(0, 0, -9.81);
                const double f = (a - g).norm();
                ASSERT_GE(f, 5.0 - 1e-6);
                ASSERT_LE(f, 30.0 + 1e-6);
                ASSERT_LE(p.jerk(tau).cross(a - g).norm() / (f * f), 20.0 + 1e-6);
                ASSERT_LE(p.velocity(tau).cwiseAbs().maxCoeff(), 3.0 + 1e-9);
                ASSERT_LE(a.cwiseAbs().maxCoeff(), 5.0 + 1e-9);
                const Vector3 x = p.position(tau);
                ASSERT_GE(tunnelDistance(x), Tunnel::radius - 1e-9) << "penetration at t = " << s.t0 + tau;
                ASSERT_TRUE(x.x() >= 0.1 - 1e-9 && x.x() <= 5.9 + 1e-9 && x.y() >= 0.1 - 1e-9 && x.y() <= 5.9 + 1e-9);
            }
            if (k + 1 < segments.size())
            {
                const auto &next = segments[k + 1];
                EXPECT_NEAR(next.t0, s.t1(), 1e-9);  // times increase, segments joined
                if (s.endsInCollision)
                {
                    ++contacts;
                    const auto &c = traj.getCollisions()[s.collision];
                    EXPECT_NEAR(c.time, s.t1(), 1e-9);
                    // the contact is real: the pre-contact state is within the tolerance (in time) of the surface
                    const double gap = tunnelDistance(p.position(D)) - Tunnel::radius;
                    EXPECT_GE(gap, -1e-9);
                    EXPECT_LE(gap, p.velocity(D).norm() * 1e-3 + 1e-6);
                    EXPECT_LT(p.velocity(D).dot(c.normal), 0.0);  // moving into the wall
                    // the collision model applied
                    EXPECT_LT((next.primitive.velocity(0) - restitution(p.velocity(D), c.normal)).norm(), 1e-9);
                    EXPECT_LT(next.primitive.acceleration(0).norm(), 1e-9);
                    EXPECT_LT((next.primitive.position(0) - p.position(D)).norm(), 1e-12);
                }
                else
                {
                    EXPECT_LT((next.primitive.position(0) - p.position(D)).norm(), 1e-6);
                    EXPECT_LT((next.primitive.velocity(0) - p.velocity(D)).norm(), 1e-6);
                    EXPECT_LT((next.primitive.acceleration(0) - p.acceleration(D)).norm(), 1e-6);
                }
            }
        }
        EXPECT_EQ(contacts, traj.getCollisions().size());
        EXPECT_NEAR(traj.getDuration(), segments.back().t1(), 1e-12);
    }

    std::shared_ptr<CIRRTstar> planner(const Tunnel &t, bool ci, std::uint_fast32_t seed)
    {
        auto p = std::make_shared<CIRRTstar>(t.si, ci);
        p->setProblemDefinition(t.pdef);
        p->setSeed(seed);
        p->setup();
        return p;
    }

    /** A fixed amount of work rather than of time. */
    ompl::base::PlannerTerminationCondition iterations(const std::shared_ptr<CIRRTstar> &p, std::uint64_t n)
    {
        return ompl::base::PlannerTerminationCondition([p, n] { return p->getIterationCount() >= n; });
    }

    /** Every improvement the planner reports to the problem definition's intermediate solution callback:
        (iteration, cost). */
    using Improvements = std::vector<std::pair<std::uint64_t, double>>;
    void recordImprovements(const Tunnel &t, const std::shared_ptr<CIRRTstar> &p, Improvements &out)
    {
        // the raw pointer: a shared one in the problem definition's callback would keep planner and problem
        // definition alive in a cycle
        const CIRRTstar *planner = p.get();
        t.pdef->setIntermediateSolutionCallback(
            [planner, &out](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                            const ompl::base::Cost cost)
            { out.emplace_back(planner->getIterationCount(), cost.value()); });
    }

    /** The trajectory's time from its segments: the sum of the primitives' durations. */
    double durationFromSegments(const cirrt::MulticopterTrajectory &trajectory)
    {
        double total = 0.0;
        for (const auto &s : trajectory.getSegments())
            total += s.primitive.getDuration();
        return total;
    }
}  // namespace

TEST(CIRRTstar, SolvesTheTunnelInBothModesAndTheTrajectoriesAreValid)
{
    for (const bool ci : {true, false})
        for (std::uint_fast32_t seed = 1; seed <= 5; ++seed)
        {
            SCOPED_TRACE(std::string(ci ? "CI" : "CE") + " seed " + std::to_string(seed));
            const Tunnel t;
            const auto p = planner(t, ci, seed);
            // stop at the first solution (within a generous number of iterations)
            const auto status = p->solve(ompl::base::plannerOrTerminationCondition(
                iterations(p, 20000), ompl::base::exactSolnPlannerTerminationCondition(t.pdef)));
            ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
            EXPECT_LT(p->getIterationCount(), 20000u);
            ASSERT_TRUE(t.pdef->hasExactSolution());
            const auto trajectory = p->getBestTrajectory();
            ASSERT_TRUE(trajectory);
            EXPECT_NEAR(p->getBestTime(), trajectory->getDuration(), 1e-9);
            EXPECT_NEAR(t.pdef->getSolutionPath()->length(), trajectory->getDuration(), 1e-9);
            validate(*trajectory);
            if (!ci)
            {
                EXPECT_TRUE(trajectory->getCollisions().empty());
            }
            // keep optimising for a while: still valid, earlier (on these seeds the first solution, found in 61 to
            // 586 iterations, always improves within 500 more, by 15 % to 61 %), and the best time is the
            // trajectory's (the sum of its segments' durations, from the start at time 0)
            const double first = p->getBestTime();
            p->solve(iterations(p, p->getIterationCount() + 500));
            EXPECT_LT(p->getBestTime(), first);
            validate(*p->getBestTrajectory());
            EXPECT_NEAR(durationFromSegments(*p->getBestTrajectory()), p->getBestTime(), 1e-9);
        }
}

TEST(CIRRTstar, CollisionInclusiveFindsCollisionNodesAndContacts)
{
    const Tunnel t;
    const auto p = planner(t, true, 7);
    ASSERT_EQ(p->solve(iterations(p, 1000)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(p->getCollisionNodeCount(), p->getNodeCount() / 2);  // the tunnel is narrow (Sec. IV, Fig. 5)
    const auto ce = planner(t, false, 7);
    ce->solve(iterations(ce, 1000));
    EXPECT_EQ(ce->getCollisionNodeCount(), 0u);
    EXPECT_EQ(ce->getName(), "CERRTstar");
    EXPECT_EQ(p->getName(), "CIRRTstar");
}

TEST(CIRRTstar, SameSeedSameTrajectory)
{
    const Tunnel t1, t2;
    const auto a = planner(t1, true, 11), b = planner(t2, true, 11);
    a->solve(iterations(a, 1500));
    b->solve(iterations(b, 1500));
    EXPECT_EQ(a->getNodeCount(), b->getNodeCount());
    EXPECT_EQ(a->getCollisionNodeCount(), b->getCollisionNodeCount());
    ASSERT_TRUE(a->getBestTrajectory() && b->getBestTrajectory());
    const auto ta = a->getBestTrajectory(), tb = b->getBestTrajectory();
    ASSERT_EQ(ta->getSegments().size(), tb->getSegments().size());
    EXPECT_EQ(ta->getDuration(), tb->getDuration());
    EXPECT_EQ(ta->getJerkCost(), tb->getJerkCost());
    const auto c = planner(t1, true, 12);
    c->solve(iterations(c, 1500));
    EXPECT_NE(a->getNodeCount() * 100000 + a->getCollisionNodeCount(),
              c->getNodeCount() * 100000 + c->getCollisionNodeCount());
}

TEST(CIRRTstar, HonoursTheTerminationConditionAndClear)
{
    const Tunnel t;
    const auto p = planner(t, true, 3);
    p->solve(iterations(p, 3000));  // a tree of some size
    ASSERT_GT(p->getNodeCount(), 500u);
    // a condition that turns true at its 51st evaluation: looked at often, also inside an iteration
    int calls = 0;
    const std::uint64_t before = p->getIterationCount();
    p->solve(ompl::base::PlannerTerminationCondition([&calls] { return ++calls > 50; }));
    EXPECT_LE(calls, 60);
    EXPECT_LE(p->getIterationCount() - before, 50u);
    p->clear();
    EXPECT_EQ(p->getNodeCount(), 0u);
    EXPECT_EQ(p->getCollisionNodeCount(), 0u);
    EXPECT_TRUE(std::isinf(p->getBestTime()));
    EXPECT_EQ(p->getBestTrajectory(), nullptr);
    t.pdef->clearSolutionPaths();
    ASSERT_EQ(p->solve(iterations(p, 1500)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    validate(*p->getBestTrajectory());
}

TEST(CIRRTstar, HonoursAWallClockBudget)
{
    // The one test of the suite that measures time: solve(0.3 s) returns within a generous margin, also with a
    // tree of thousands of nodes, where one iteration checks many candidates. Sanitizer builds run 3-10x slower
    // and measure memory, not time: skipped there.
#ifdef CIRRT_SANITIZED_BUILD
    GTEST_SKIP() << "a wall-clock test: not run under sanitizers";
#endif
    const Tunnel t;
    const auto p = planner(t, true, 4);
    p->solve(iterations(p, 4000));
    ASSERT_GT(p->getNodeCount(), 1000u);
    const ompl::time::point start = ompl::time::now();
    p->solve(0.3);
    const double elapsed = ompl::time::seconds(ompl::time::now() - start);
    EXPECT_GE(elapsed, 0.3);  // the budget is used: the tunnel's tree keeps growing
    EXPECT_LT(elapsed, 0.3 + 0.5);
}

TEST(CIRRTstar, PlannerDataTagsMatchTheCollisionNodes)
{
    const Tunnel t;
    const auto p = planner(t, true, 5);
    p->solve(iterations(p, 1000));
    ompl::base::PlannerData data(t.si);
    p->getPlannerData(data);
    std::size_t regular = 0, collision = 0, post = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const int tag = data.getVertex(i).getTag();
        regular += tag == CIRRTstar::REGULAR;
        collision += tag == CIRRTstar::COLLISION;
        post += tag == CIRRTstar::POST_COLLISION;
        if (tag != CIRRTstar::COLLISION)
            continue;
        // one edge, to its post-collision vertex at the same time and place, of zero cost
        std::vector<unsigned int> out;
        ASSERT_EQ(data.getEdges(i, out), 1u);
        EXPECT_EQ(data.getVertex(out[0]).getTag(), CIRRTstar::POST_COLLISION);
        const auto *a = data.getVertex(i).getState()->as<MulticopterStateSpace::StateType>();
        const auto *b = data.getVertex(out[0]).getState()->as<MulticopterStateSpace::StateType>();
        EXPECT_EQ(a->getTime(), b->getTime());
        EXPECT_EQ(a->position3(), b->position3());
        ompl::base::Cost cost;
        ASSERT_TRUE(data.getEdgeWeight(i, out[0], &cost));
        EXPECT_EQ(cost.value(), 0.0);
    }
    EXPECT_GT(collision, 0u);
    EXPECT_EQ(collision, p->getCollisionNodeCount());
    EXPECT_EQ(post, collision);
    EXPECT_EQ(regular + collision, p->getNodeCount());
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_GE(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.numEdges(), p->getNodeCount() - 1 + collision);  // a tree, plus the collision -> post edges
    EXPECT_EQ(data.properties["nodes INTEGER"], std::to_string(p->getNodeCount()));
}

TEST(CIRRTstar, GoalwardCollisionNodesHeadForTheGoal)
{
    // every collision node's post-collision velocity has a positive component toward the goal position (4, 5), and
    // without the setting some do not (so the filter is what makes them all head for the goal)
    const Tunnel t;
    const auto awayCount = [&t](bool goalward, std::size_t &collisionNodes) {
        const auto p = planner(t, true, 5);
        p->setGoalwardCollisionNodes(goalward);
        EXPECT_EQ(p->getGoalwardCollisionNodes(), goalward);
        p->solve(iterations(p, 1000));
        ompl::base::PlannerData data(t.si);
        p->getPlannerData(data);
        std::size_t away = 0;
        collisionNodes = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            if (data.getVertex(i).getTag() != CIRRTstar::POST_COLLISION)
                continue;
            ++collisionNodes;
            const auto *post = data.getVertex(i).getState()->as<MulticopterStateSpace::StateType>();
            const Vector3 toGoal = Vector3(4, 5, 0) - post->position3();
            away += !(post->velocity3().dot(toGoal) > 0.0);
        }
        EXPECT_EQ(collisionNodes, p->getCollisionNodeCount());
        return away;
    };
    std::size_t with = 0, without = 0;
    EXPECT_EQ(awayCount(true, with), 0u);
    EXPECT_GT(with, 0u);
    EXPECT_GT(awayCount(false, without), 0u);
    EXPECT_GT(without, 0u);
}

TEST(CIRRTstar, ParametersAndProgressProperties)
{
    const Tunnel t;
    auto p = std::make_shared<CIRRTstar>(t.si);
    for (const char *name : {"goal_bias", "collision_inclusive", "time_horizon", "prescreen", "contact_time_tolerance"})
        EXPECT_TRUE(p->params().hasParam(name)) << name;
    EXPECT_TRUE(p->params().setParam("collision_inclusive", "0"));
    EXPECT_FALSE(p->getCollisionInclusive());
    EXPECT_TRUE(p->params().setParam("goal_bias", "0.1"));
    EXPECT_EQ(p->getGoalBias(), 0.1);
    // out-of-range values are refused as OMPL's ParamSet refuses them: false (and a warning), the value kept; the
    // setters throw std::invalid_argument, the only exception OMPL's SpecificParam::setValue() catches
    EXPECT_FALSE(p->params().setParam("goal_bias", "2"));
    EXPECT_FALSE(p->params().setParam("contact_time_tolerance", "0"));
    EXPECT_FALSE(p->params().setParam("time_horizon", "-1"));
    EXPECT_FALSE(p->params().setParam("free_end_fraction", "1.5"));
    EXPECT_EQ(p->getGoalBias(), 0.1);
    EXPECT_EQ(p->getContactTimeTolerance(), 1e-3);
    EXPECT_EQ(p->getTimeHorizon(), 0.0);
    EXPECT_TRUE(p->params().setParam("contact_time_tolerance", "0.002"));
    EXPECT_EQ(p->getContactTimeTolerance(), 0.002);
    EXPECT_FALSE(p->params().setParam("no_such_parameter", "1"));
    const auto &props = p->getPlannerProgressProperties();
    for (const char *name : {"best cost REAL", "iterations INTEGER", "nodes INTEGER", "collision nodes INTEGER"})
        EXPECT_TRUE(props.count(name)) << name;
    p->setProblemDefinition(t.pdef);
    p->setSeed(1);
    p->setup();
    p->solve(iterations(p, 500));
    EXPECT_EQ(props.at("nodes INTEGER")(), std::to_string(p->getNodeCount()));
    EXPECT_EQ(props.at("iterations INTEGER")(), "500");
    ASSERT_TRUE(p->getBestTrajectory());
    EXPECT_NEAR(std::stod(props.at("best cost REAL")()), p->getBestTime(), 1e-6);
}

TEST(CIRRTstar, TheProblemDefinitionHoldsTheCurrentBestTrajectory)
{
    // Rewiring lowers the jerk cost of the path to the best goal node after it was first reported: what the problem
    // definition holds after solve() must be the trajectory getBestTrajectory() returns, not the first version.
    for (std::uint_fast32_t seed = 1; seed <= 6; ++seed)
    {
        const Tunnel t;
        const auto p = planner(t, true, seed);
        p->solve(iterations(p, 3000));
        ASSERT_TRUE(t.pdef->hasExactSolution());
        const auto *held = dynamic_cast<const cirrt::MulticopterTrajectory *>(t.pdef->getSolutionPath().get());
        ASSERT_NE(held, nullptr);
        const auto best = p->getBestTrajectory();
        EXPECT_EQ(held->getDuration(), best->getDuration());
        EXPECT_EQ(held->getJerkCost(), best->getJerkCost());
        EXPECT_EQ(held->getSegments().size(), best->getSegments().size());
        EXPECT_TRUE(held->check());
    }
}

TEST(CIRRTstar, ANewGoalIsNotSolvedByTheOldTrajectory)
{
    const Tunnel t;
    const auto p = planner(t, true, 9);
    ASSERT_EQ(p->solve(iterations(p, 1000)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // move the goal to the far corner; no clear(), and the old solution stays in the problem definition
    ompl::base::ScopedState<MulticopterStateSpace> goal(t.space);
    goal->setFromVectors(Vector3(5.5, 0.5, 0), Vector3::Zero(), Vector3::Zero());
    goal->setTime(10.0);
    ASSERT_TRUE(t.pdef->hasExactSolution());
    t.pdef->setGoalState(goal);
    const double oldTime = p->getBestTime();
    const auto endsAtNewGoal = [](const cirrt::MulticopterTrajectory &trajectory) {
        const auto &last = trajectory.getSegments().back().primitive;
        return (last.position(last.getDuration()) - Vector3(5.5, 0.5, 0)).norm() < 1e-6;
    };
    // one iteration: unsolved, or (the goal sample connected at once) solved by a trajectory to the new goal; the
    // trajectory to the old goal is no solution of the new one either way
    const auto status = p->solve(iterations(p, p->getIterationCount() + 1));
    if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
    {
        const auto *held = dynamic_cast<const cirrt::MulticopterTrajectory *>(t.pdef->getSolutionPath().get());
        ASSERT_NE(held, nullptr);
        EXPECT_TRUE(endsAtNewGoal(*held));
        EXPECT_NE(p->getBestTime(), oldTime);
    }
    else
    {
        EXPECT_FALSE(t.pdef->hasSolution());
        EXPECT_TRUE(std::isinf(p->getBestTime()));
    }
    p->solve(iterations(p, p->getIterationCount() + 3000));
    const auto trajectory = p->getBestTrajectory();
    ASSERT_TRUE(trajectory);
    EXPECT_TRUE(endsAtNewGoal(*trajectory));
}

TEST(CIRRTstar, ParameterRangesAreEnforced)
{
    const Tunnel t;
    CIRRTstar p(t.si);
    EXPECT_THROW(p.setTimeHorizon(1e308), std::invalid_argument);
    EXPECT_THROW(p.setTimeHorizon(-1), std::invalid_argument);
    EXPECT_THROW(p.setContactTimeTolerance(1e300), std::invalid_argument);
    EXPECT_THROW(p.setContactTimeTolerance(1e-300), std::invalid_argument);  // was a stack overflow
    EXPECT_THROW(p.setGoalBias(std::nan("")), std::invalid_argument);
    EXPECT_THROW(p.setPropagationPathBias(-0.1), std::invalid_argument);
    p.setTimeHorizon(5000);  // accepted, and capped to the state space's time bound (10 s) when sampling
    p.setProblemDefinition(t.pdef);
    p.setup();
    p.solve(ompl::base::PlannerTerminationCondition([&p] { return p.getIterationCount() >= 500; }));
    ompl::base::PlannerData data(t.si);
    p.getPlannerData(data);
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        EXPECT_LE(data.getVertex(i).getState()->as<MulticopterStateSpace::StateType>()->getTime(), 10.0);
}

TEST(CIRRTstar, TheProblemDefinitionHoldsOnlyTheBestSolution)
{
    // addSolutionPath() appends: after several improvements the problem definition must still hold one solution,
    // the best trajectory, with its cost under the objective
    const Tunnel t;
    const auto p = planner(t, true, 2);
    Improvements improvements;
    recordImprovements(t, p, improvements);
    p->solve(iterations(p, 3000));
    ASSERT_GE(improvements.size(), 2u);
    EXPECT_EQ(t.pdef->getSolutionCount(), 1u);
    const auto *held = dynamic_cast<const cirrt::MulticopterTrajectory *>(t.pdef->getSolutionPath().get());
    ASSERT_NE(held, nullptr);
    EXPECT_NEAR(durationFromSegments(*held), improvements.back().second, 1e-9);
    EXPECT_NEAR(durationFromSegments(*held), p->getBestTime(), 1e-9);
    const auto solutions = t.pdef->getSolutions();
    ASSERT_EQ(solutions.size(), 1u);
    EXPECT_EQ(solutions[0].plannerName_, "CIRRTstar");
    EXPECT_NEAR(solutions[0].cost_.value(), durationFromSegments(*held), 1e-9);
    // the reported costs decrease strictly (each report is an improvement)
    for (std::size_t k = 1; k < improvements.size(); ++k)
        EXPECT_LT(improvements[k].second, improvements[k - 1].second);
}

TEST(CIRRTstar, AnotherPlannersSolutionStaysInASharedProblemDefinition)
{
    // A problem definition shared with another planner: CIRRTstar replaces its own solution at each improvement
    // and leaves the other planner's where it is.
    const Tunnel t;
    auto other = std::make_shared<ompl::geometric::PathGeometric>(t.si, t.pdef->getStartState(0));
    ompl::base::PlannerSolution theirs(other);
    theirs.setPlannerName("Other");
    theirs.setApproximate(1.0);
    t.pdef->addSolutionPath(theirs);
    const auto p = planner(t, true, 2);
    Improvements improvements;
    recordImprovements(t, p, improvements);
    p->solve(iterations(p, 3000));
    ASSERT_GE(improvements.size(), 2u);
    const auto solutions = t.pdef->getSolutions();
    ASSERT_EQ(solutions.size(), 2u);
    int ours = 0, others = 0;
    for (const auto &solution : solutions)
    {
        if (solution.plannerName_ == "Other")
        {
            ++others;
            EXPECT_EQ(solution.path_, other);
        }
        else
        {
            ++ours;
            EXPECT_NEAR(solution.cost_.value(), p->getBestTime(), 1e-9);
        }
    }
    EXPECT_EQ(ours, 1);
    EXPECT_EQ(others, 1);
}

TEST(CIRRTstar, WithoutAnObjectiveItMinimisesTheTrajectoryDuration)
{
    const Tunnel t;
    ASSERT_FALSE(t.pdef->hasOptimizationObjective());
    const auto p = planner(t, true, 3);  // (setup())
    const auto opt = t.pdef->getOptimizationObjective();
    ASSERT_TRUE(opt);
    EXPECT_NE(dynamic_cast<const cirrt::TrajectoryDurationObjective *>(opt.get()), nullptr);
    p->solve(iterations(p, 1500));
    ASSERT_TRUE(t.pdef->hasExactSolution());
    // the cost of the solution under the objective (the motions between its segments' end states) is the best time
    EXPECT_NEAR(t.pdef->getSolutionPath()->cost(opt).value(), p->getBestTime(), 1e-9);
}

TEST(CIRRTstar, RefusesAnObjectiveItDoesNotOptimise)
{
    const Tunnel t;
    t.pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(t.si));
    CIRRTstar p(t.si);
    p.setProblemDefinition(t.pdef);
    EXPECT_THROW(p.setup(), ompl::Exception);
    // a subclass of the duration objective is the duration
    struct Derived : cirrt::TrajectoryDurationObjective
    {
        using cirrt::TrajectoryDurationObjective::TrajectoryDurationObjective;
    };
    t.pdef->setOptimizationObjective(std::make_shared<Derived>(t.si));
    CIRRTstar q(t.si);
    q.setProblemDefinition(t.pdef);
    EXPECT_NO_THROW(q.setup());
    // an objective replaced after setup() is checked by solve()
    t.pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(t.si));
    EXPECT_THROW(q.solve(ompl::base::PlannerTerminationCondition([&q] { return q.getIterationCount() >= 10; })),
                 ompl::Exception);
}

TEST(CIRRTstar, StopsAtTheFirstSolutionThatMeetsTheCostThreshold)
{
    // The reference: the same seed without a threshold, its improvements (iteration, time). With a threshold the
    // planner must follow the same sequence (the runs are deterministic) and stop in the iteration of the first
    // improvement at or below the threshold.
    constexpr std::uint64_t budget = 4000;
    Improvements reference;
    {
        const Tunnel t;
        const auto p = planner(t, true, 4);
        recordImprovements(t, p, reference);
        p->solve(iterations(p, budget));
        EXPECT_EQ(p->getIterationCount(), budget);  // the default threshold (0) is never met
    }
    ASSERT_GE(reference.size(), 3u);
    const auto firstAtOrBelow = [&reference](double threshold) {
        for (const auto &r : reference)
            if (r.second <= threshold)
                return r;
        return std::pair<std::uint64_t, double>(0, 0.0);
    };
    // a threshold between two improvements, and one equal to an improvement (at the threshold: met)
    const double between = 0.5 * (reference[1].second + reference[2].second);
    for (const double threshold : {between, reference[2].second})
    {
        SCOPED_TRACE("threshold " + std::to_string(threshold));
        const auto expected = firstAtOrBelow(threshold);
        ASSERT_GT(expected.first, 0u);
        const Tunnel t;
        auto opt = std::make_shared<cirrt::TrajectoryDurationObjective>(t.si);
        opt->setCostThreshold(ompl::base::Cost(threshold));
        t.pdef->setOptimizationObjective(opt);
        const auto p = planner(t, true, 4);
        Improvements improvements;
        recordImprovements(t, p, improvements);
        EXPECT_EQ(p->solve(iterations(p, budget)), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(p->getIterationCount(), expected.first);
        EXPECT_EQ(p->getBestTime(), expected.second);
        ASSERT_FALSE(improvements.empty());
        EXPECT_EQ(improvements.back(), expected);
        // the solution says it meets the objective
        const auto solutions = t.pdef->getSolutions();
        ASSERT_EQ(solutions.size(), 1u);
        EXPECT_TRUE(solutions[0].optimized_);
        // solved: another solve() returns at once
        EXPECT_EQ(p->solve(iterations(p, budget)), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(p->getIterationCount(), expected.first);
    }
}
