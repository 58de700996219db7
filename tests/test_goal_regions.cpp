// Tests of goal regions (position tolerance, free velocity and acceleration), the sampling box and the per-axis jerk
// bounds, through the problem of OMPL 2.0's multicopter demo (benchmark_configs/hysst_tunnel.cfg): the region's
// semantics and samples, the problem file's setup, and CIRRTstar solving it with an independent re-check of the
// returned trajectory (goal region, jerk bounds and workspace by dense sampling).
#include "TestUtilities.h"

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ControlSetup.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <filesystem>
#include <memory>

using cirrt::MulticopterGoalRegion;
using cirrt::MulticopterStateSpace;
using cirrt_test::Vector3;

namespace
{
    std::string hysstConfig()
    {
        return (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / "hysst_tunnel.cfg")
            .lexically_normal()
            .string();
    }

    /** A planar space on [0, 6]^2, velocity and acceleration in [-10, 10]. */
    ompl::base::SpaceInformationPtr planarSpace()
    {
        auto space = std::make_shared<MulticopterStateSpace>(2, 10.0);
        ompl::base::RealVectorBounds b(2);
        b.setLow(0.0);
        b.setHigh(6.0);
        space->setPositionBounds(b);
        space->setVelocityBounds(-10, 10);
        space->setAccelerationBounds(-10, 10);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setup();
        return si;
    }

    /** The jerk of every segment, sampled every 1e-3 s, against the problem's per-axis bounds. */
    double worstJerkExcess(const cirrt::MulticopterTrajectory &trajectory, const cirrt::Problem &problem)
    {
        double worst = -std::numeric_limits<double>::infinity();
        for (const auto &segment : trajectory.getSegments())
        {
            const auto &p = segment.primitive;
            const int n = static_cast<int>(std::ceil(p.getDuration() / 1e-3));
            for (int i = 0; i <= n; ++i)
            {
                const Vector3 j = p.jerk(std::min(p.getDuration(), i * 1e-3));
                for (int axis = 0; axis < 2; ++axis)
                    worst = std::max({worst, problem.jerkMin[axis] - j[axis], j[axis] - problem.jerkMax[axis]});
            }
        }
        return worst;
    }
}  // namespace

TEST(GoalRegion, DistanceAndSatisfactionFollowTheFreeComponents)
{
    const auto si = planarSpace();
    cirrt::KinematicState goal{Vector3(5, 4, 0), Vector3(1, 0, 0), Vector3::Zero()};
    MulticopterGoalRegion region(si, goal, 0.0);
    ompl::base::ScopedState<MulticopterStateSpace> s(si);
    const auto set = [&](const Vector3 &p, const Vector3 &v, const Vector3 &a)
    {
        s->setFromVectors(p, v, a);
        s->setTime(3.0);
    };
    // all fixed, no tolerance: the goal state itself is in the region, anything else only within the threshold
    set(Vector3(5, 4, 0), Vector3(1, 0, 0), Vector3::Zero());
    EXPECT_EQ(region.distanceGoal(s.get()), 0.0);
    EXPECT_TRUE(region.isSatisfied(s.get()));
    set(Vector3(5.1, 4, 0), Vector3(1, 0.2, 0), Vector3(0, 0.3, 0));
    EXPECT_NEAR(region.distanceGoal(s.get()), 0.1 + 0.2 + 0.3, 1e-12);
    EXPECT_FALSE(region.isSatisfied(s.get()));
    region.setThreshold(0.61);
    EXPECT_TRUE(region.isSatisfied(s.get()));
    region.setThreshold(0.0);
    // position tolerance and free components
    region.setPositionTolerance(0.2);
    region.setVelocityFree(true);
    EXPECT_EQ(region.getEndStateConstraint(), cirrt::EndStateConstraint::PositionAcceleration);
    set(Vector3(5.1, 4.1, 0), Vector3(-7, 3, 0), Vector3::Zero());  // 0.141 m away, any velocity
    EXPECT_EQ(region.distanceGoal(s.get()), 0.0);
    EXPECT_TRUE(region.isSatisfied(s.get()));
    set(Vector3(5.3, 4, 0), Vector3(-7, 3, 0), Vector3(0, 0.5, 0));
    EXPECT_NEAR(region.distanceGoal(s.get()), 0.1 + 0.5, 1e-12);
    EXPECT_FALSE(region.isSatisfied(s.get()));
    region.setAccelerationFree(true);
    EXPECT_EQ(region.getEndStateConstraint(), cirrt::EndStateConstraint::Position);
    EXPECT_NEAR(region.distanceGoal(s.get()), 0.1, 1e-12);
    region.setVelocityFree(false);
    EXPECT_EQ(region.getEndStateConstraint(), cirrt::EndStateConstraint::PositionVelocity);
    // the boundary of the ball belongs to the region
    region.setVelocityFree(true);
    set(Vector3(5.19999999, 4, 0), Vector3::Zero(), Vector3::Zero());
    EXPECT_TRUE(region.isSatisfied(s.get()));
    EXPECT_TRUE(region.contains({Vector3(5.19999999, 4, 0), Vector3(3, 3, 0), Vector3(1, 1, 0)}));
    EXPECT_FALSE(region.contains({Vector3(5.2001, 4, 0), Vector3::Zero(), Vector3::Zero()}));
    EXPECT_THROW(region.setPositionTolerance(-1.0), ompl::Exception);
    EXPECT_THROW(region.setPositionTolerance(std::nan("")), ompl::Exception);
}

TEST(GoalRegion, SamplesFillTheRegion)
{
    const auto si = planarSpace();
    MulticopterGoalRegion region(si, {Vector3(5, 4, 0), Vector3::Zero(), Vector3(0, 1, 0)}, 0.0);
    region.setPositionTolerance(0.2);
    region.setVelocityFree(true);
    region.setSeed(3);
    ompl::base::ScopedState<MulticopterStateSpace> s(si);
    double outer = 0, maxVelocity = 0;
    Vector3 mean = Vector3::Zero();
    const int n = 20000;
    for (int i = 0; i < n; ++i)
    {
        region.sampleGoal(s.get());
        const Vector3 p = s->position3();
        ASSERT_TRUE(region.isSatisfied(s.get()));
        ASSERT_TRUE(region.contains({p, s->velocity3(), s->acceleration3()}));
        ASSERT_TRUE(si->satisfiesBounds(s.get()));
        EXPECT_EQ(s->acceleration3(), Vector3(0, 1, 0));  // fixed
        mean += p / n;
        // uniform in the disc: the fraction beyond radius 0.9 r is 1 - 0.81 = 0.19
        outer += (p - Vector3(5, 4, 0)).norm() > 0.18 ? 1.0 / n : 0.0;
        maxVelocity = std::max(maxVelocity, s->velocity3().cwiseAbs().maxCoeff());
    }
    EXPECT_LT((mean - Vector3(5, 4, 0)).norm(), 0.005);
    EXPECT_NEAR(outer, 0.19, 0.015);
    EXPECT_GT(maxVelocity, 9.0);  // free: drawn from the space's bounds
}

TEST(GoalRegion, SamplingBoxOfTheStateSpace)
{
    auto space = std::make_shared<MulticopterStateSpace>(2, 10.0);
    ompl::base::RealVectorBounds b(2), box(2);
    b.setLow(0, 0.5);
    b.setHigh(0, 6);
    b.setLow(1, 0);
    b.setHigh(1, 7);
    box.setLow(0, 1);
    box.setHigh(0, 6);
    box.setLow(1, 1);
    box.setHigh(1, 5);
    space->setPositionBounds(b);
    space->setPositionSamplingBounds(box);
    space->setup();
    ompl::RNG::setSeed(7);
    const auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<MulticopterStateSpace> s(space);
    Eigen::Vector2d low(10, 10), high(-10, -10);
    for (int i = 0; i < 5000; ++i)
    {
        sampler->sampleUniform(s.get());
        const Eigen::Vector2d p = s->position();
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
    }
    EXPECT_GE(low.minCoeff(), 1.0);
    EXPECT_LE(high[0], 6.0);
    EXPECT_LE(high[1], 5.0);
    EXPECT_LT(low[0], 1.01);
    EXPECT_GT(high[1], 4.99);
    // a box outside the position bounds is an error at setup
    box.setHigh(1, 8);
    space->setPositionSamplingBounds(box);
    EXPECT_THROW(space->setup(), ompl::Exception);
    space->clearPositionSamplingBounds();
    EXPECT_NO_THROW(space->setup());
    EXPECT_EQ(space->getPositionSamplingBounds().high, b.high);
}

TEST(GoalRegion, TheHysstProblemFile)
{
    const cirrt::Problem p = cirrt::loadProblem(hysstConfig());
    EXPECT_EQ(p.dimension, 2u);
    EXPECT_EQ(p.goalTolerance, 0.2);
    EXPECT_TRUE(p.goalVelocityFree);
    EXPECT_TRUE(p.goalAccelerationFree);
    EXPECT_EQ(p.goalThreshold, 0.0);
    EXPECT_EQ(p.thrustMin, 0.0);
    EXPECT_TRUE(std::isinf(p.thrustMax));
    EXPECT_TRUE(std::isinf(p.rateMax));
    EXPECT_EQ(p.jerkMin.head(2), Eigen::Vector2d(-0.5, -1));
    EXPECT_EQ(p.jerkMax.head(2), Eigen::Vector2d(1, 1));
    EXPECT_EQ(p.samplingMin.head(2), Eigen::Vector2d(1, 1));
    EXPECT_EQ(p.samplingMax.head(2), Eigen::Vector2d(6, 5));
    EXPECT_EQ(p.volumeMin.head(2), Eigen::Vector2d(0.5, 0));
    EXPECT_EQ(p.volumeMax.head(2), Eigen::Vector2d(6, 7));

    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(p);
    const auto *region = dynamic_cast<const MulticopterGoalRegion *>(setup.pdef->getGoal().get());
    ASSERT_NE(region, nullptr);
    EXPECT_EQ(region->getPositionTolerance(), 0.2);
    EXPECT_EQ(region->getEndStateConstraint(), cirrt::EndStateConstraint::Position);
    EXPECT_EQ(region->getThreshold(), 0.0);
    EXPECT_TRUE(setup.inputs.hasJerkBounds());
    EXPECT_TRUE(setup.space->hasPositionSamplingBounds());
    // the stock planners get the same region, and the control planners the jerk bounds as their control box
    const cirrt::PlannerEntry entry{"control_sst", "", {}, 1};
    const cirrt::PlannerSetup control = cirrt::makePlannerSetup(p, entry);
    const auto *stockRegion = dynamic_cast<const MulticopterGoalRegion *>(control.pdef->getGoal().get());
    ASSERT_NE(stockRegion, nullptr);
    EXPECT_EQ(stockRegion->getPositionTolerance(), 0.2);
    EXPECT_EQ(stockRegion->getThreshold(), 0.0);
    const auto csi = std::dynamic_pointer_cast<ompl::control::SpaceInformation>(control.si);
    ASSERT_TRUE(csi);
    const auto *controls = csi->getControlSpace()->as<ompl::control::RealVectorControlSpace>();
    EXPECT_EQ(controls->getBounds().low, (std::vector<double>{-0.5, -1}));
    EXPECT_EQ(controls->getBounds().high, (std::vector<double>{1, 1}));

    // an all-fixed goal without tolerance stays an exact GoalState
    cirrt::Problem exact = p;
    exact.goalTolerance = 0;
    exact.goalVelocityFree = exact.goalAccelerationFree = false;
    EXPECT_NE(dynamic_cast<const ompl::base::GoalState *>(cirrt::makeProblemSetup(exact).pdef->getGoal().get()),
              nullptr);
}

TEST(GoalRegion, CIRRTstarSolvesTheHysstProblem)
{
    // 5 fixed seeds, 2000 iterations each (the first solution takes 20 to 80; a release build runs about 8000 in
    // 1 s), with the planner entry of the shipped file; the trajectory re-checked by sampling:
    // it starts at rest at (1, 2), ends within 0.2 m of (5, 4), keeps every jerk component within its bounds and
    // stays in the workspace x in [0.5, 6], y in [0, 7].
    const cirrt::Problem problem = cirrt::loadProblem(hysstConfig());
    ASSERT_FALSE(problem.planners.empty());
    ASSERT_EQ(problem.planners.front().type, "cirrtstar");
    for (std::uint_fast32_t seed = 1; seed <= 5; ++seed)
    {
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, problem.planners.front());
        auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
        ASSERT_NE(planner, nullptr);
        EXPECT_EQ(planner->getPropagationFraction(), 0.8);
        planner->setSeed(seed);
        ASSERT_EQ(planner->solve(ompl::base::PlannerTerminationCondition(
                      [&] { return planner->getIterationCount() >= 2000; })),
                  ompl::base::PlannerStatus::EXACT_SOLUTION)
            << "seed " << seed;
        const auto trajectory = planner->getBestTrajectory();
        ASSERT_TRUE(trajectory);
        EXPECT_TRUE(trajectory->check());
        const auto &first = trajectory->getSegments().front().primitive;
        EXPECT_LT((first.position(0) - Vector3(1, 2, 0)).norm() + first.velocity(0).norm(), 1e-12);
        const auto &last = trajectory->getSegments().back().primitive;
        EXPECT_LE((last.position(last.getDuration()) - Vector3(5, 4, 0)).norm(), 0.2 + 1e-9) << "seed " << seed;
        EXPECT_LE(worstJerkExcess(*trajectory, problem), 1e-9) << "seed " << seed;
        for (const auto &segment : trajectory->getSegments())
            for (int i = 0; i <= 200; ++i)
            {
                const Vector3 x = segment.primitive.position(segment.primitive.getDuration() * i / 200);
                ASSERT_TRUE(x.x() >= 0.5 - 1e-9 && x.x() <= 6 + 1e-9 && x.y() >= -1e-9 && x.y() <= 7 + 1e-9);
            }
        ompl::base::ScopedState<MulticopterStateSpace> end(setup.setup.space);
        const double D = last.getDuration();
        end->setFromVectors(last.position(D), last.velocity(D), last.acceleration(D));
        end->setTime(trajectory->getDuration());
        EXPECT_TRUE(setup.pdef->getGoal()->isSatisfied(end.get()));
        std::cout << "[ stats    ] seed " << seed << ": trajectory time " << trajectory->getDuration() << " s, "
                  << planner->getNodeCount() << " nodes, " << trajectory->getCollisions().size() << " contacts"
                  << std::endl;
    }
}

TEST(GoalRegion, FreeEndLeavesFollowTheirParentWhenRewired)
{
    // Every node's state is the end of the primitive from its parent (rebuilt from the planner data's edges):
    // also for goal nodes whose free velocity and acceleration changed when they were rewired.
    const cirrt::Problem problem = cirrt::loadProblem(hysstConfig());
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, problem.planners.front());
    auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    planner->setSeed(11);
    planner->setGoalBias(0.3);
    planner->setRestartAfter(0);  // (a restart would leave a tree of the best trajectory only)
    planner->solve(ompl::base::PlannerTerminationCondition([&] { return planner->getIterationCount() >= 3000; }));
    const auto trajectory = planner->getBestTrajectory();
    ASSERT_TRUE(trajectory);
    // consecutive segments join (state continuity) unless a contact separates them
    const auto &segments = trajectory->getSegments();
    for (std::size_t k = 0; k + 1 < segments.size(); ++k)
    {
        const auto &p = segments[k].primitive;
        const auto &q = segments[k + 1].primitive;
        const double D = p.getDuration();
        EXPECT_LT((q.position(0) - p.position(D)).norm(), 1e-9);
        if (!segments[k].endsInCollision)
        {
            EXPECT_LT((q.velocity(0) - p.velocity(D)).norm(), 1e-9);
            EXPECT_LT((q.acceleration(0) - p.acceleration(D)).norm(), 1e-9);
        }
    }
    ompl::base::PlannerData data(setup.si);
    planner->getPlannerData(data);
    EXPECT_GE(data.numGoalVertices(), 1u);
    for (unsigned int i = 0; i < data.numGoalVertices(); ++i)
        EXPECT_TRUE(setup.pdef->getGoal()->isSatisfied(data.getGoalVertex(i).getState()));
    // every tree edge is the primitive from its parent's (departure) state to its child's whole stored state: the
    // cost of the fully specified primitive between the two states equals the edge's cost, for the leaves too
    // (the free-end primitive is the fully specified one to its own end state), also after they were rewired
    std::size_t edges = 0, leaves = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int w : out)
        {
            if (data.getVertex(v).getTag() == cirrt::CIRRTstar::COLLISION)
                continue;  // the zero-cost link of a collision vertex to its post-collision vertex
            const auto *a = data.getVertex(v).getState()->as<MulticopterStateSpace::StateType>();
            const auto *b = data.getVertex(w).getState()->as<MulticopterStateSpace::StateType>();
            ompl::base::Cost cost;
            ASSERT_TRUE(data.getEdgeWeight(v, w, &cost));
            const double closed = cirrt::MinimumJerkPrimitive::fullySpecifiedCost(
                a->position3(), a->velocity3(), a->acceleration3(), b->position3(), b->velocity3(), b->acceleration3(),
                b->getTime() - a->getTime());
            EXPECT_NEAR(closed, cost.value(), 1e-6 * std::max(1.0, cost.value()));
            ++edges;
            leaves += data.isGoalVertex(w) ? 1 : 0;
        }
    }
    EXPECT_GT(edges, 100u);
    EXPECT_GT(leaves, 10u);
}

TEST(GoalRegion, SamplingParametersAreChecked)
{
    const cirrt::Problem problem = cirrt::loadProblem(hysstConfig());
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, problem.planners.front());
    auto &planner = *setup.planner;
    for (const char *name : {"free_end_fraction", "propagation_fraction", "propagation_path_bias"})
    {
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
        EXPECT_FALSE(planner.params().setParam(name, "1.5")) << name;  // refused, as OMPL's ParamSet refuses
        EXPECT_FALSE(planner.params().setParam(name, "-0.1")) << name;
        EXPECT_TRUE(planner.params().setParam(name, "0.25")) << name;
        EXPECT_EQ(planner.params()[name].getValue(), "0.25") << name;
    }
}

TEST(GoalRegion, ANewRegionAroundTheStartDoesNotMakeTheRootTheGoal)
{
    // A new goal region that contains the start: the root is no goal node (a trajectory lasts a positive time),
    // and sampling from the best trajectory's nodes must cope with a best trajectory of one segment.
    const cirrt::Problem problem = cirrt::loadProblem(hysstConfig());
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, problem.planners.front());
    auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    planner->setSeed(4);
    planner->setPropagationPathBias(1.0);
    planner->solve(ompl::base::PlannerTerminationCondition([&] { return planner->getIterationCount() >= 300; }));
    ASSERT_TRUE(planner->getBestTrajectory());
    cirrt::Problem wide = problem;
    wide.goalTolerance = 5.0;
    setup.pdef->clearSolutionPaths();
    setup.pdef->setGoal(cirrt::makeGoalRegion(setup.si, wide, 0.0));
    planner->solve(ompl::base::PlannerTerminationCondition([&] { return planner->getIterationCount() >= 900; }));
    const auto trajectory = planner->getBestTrajectory();
    ASSERT_TRUE(trajectory);
    EXPECT_GT(trajectory->getSegments().size(), 0u);
    EXPECT_GT(planner->getBestTime(), 0.0);
    EXPECT_TRUE(trajectory->check());
}

TEST(GoalRegion, SamplingDefaultsAreDerivedFromTheProblem)
{
    // the HySST problem written without planner settings gets the sampling its file sets (explicit jerk bounds:
    // 0.8 from the reachable set, 0.5 of the rest with free ends); the tunnel (no jerk bounds) free ends only, and
    // in the paper's algorithm the paper's samples; a value set by the user is kept
    cirrt::Problem plain = cirrt::loadProblem(hysstConfig());
    plain.planners.front().parameters.clear();
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(plain, plain.planners.front());
    auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    ASSERT_NE(planner, nullptr);
    EXPECT_EQ(planner->getPropagationFraction(), 0.8);
    EXPECT_EQ(planner->getFreeEndFraction(), 0.5);

    const cirrt::Problem tunnel = cirrt::loadProblem(
        (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / "tunnel.cfg").string());
    cirrt::PlannerSetup tunnelSetup = cirrt::makePlannerSetup(tunnel, tunnel.planners.front());
    auto *paper = dynamic_cast<cirrt::CIRRTstar *>(tunnelSetup.planner.get());
    ASSERT_NE(paper, nullptr);
    EXPECT_EQ(paper->getPropagationFraction(), 0.0);
    EXPECT_EQ(paper->getFreeEndFraction(), 0.5);  // (free-end samples outside the paper's algorithm)
    ASSERT_TRUE(paper->params().setParam("paper", "1"));
    paper->setup();
    EXPECT_EQ(paper->getPropagationFraction(), 0.0);
    EXPECT_EQ(paper->getFreeEndFraction(), 0.0);  // the paper's full-state samples

    cirrt::CIRRTstar chosen(setup.si);
    chosen.setProblemDefinition(setup.pdef);
    chosen.setPropagationFraction(0.1);
    chosen.setFreeEndFraction(0.0);
    chosen.setup();
    EXPECT_EQ(chosen.getPropagationFraction(), 0.1);
    EXPECT_EQ(chosen.getFreeEndFraction(), 0.0);
}
