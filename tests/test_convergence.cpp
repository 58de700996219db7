// Tests of the additions of issue 21 to CIRRTstar, against independent truth: the bounds on time (TimeBounds) in
// closed form and against densely sampled primitives through contacts, the duration scan against the intervals it
// searches, the refinement (every refined trajectory passes MulticopterTrajectory::check(), the best time never
// rises) and the pruning (no node of a later, better trajectory would have been pruned), and the parameters' ranges.
// Every planner run is bounded by iterations and seeded.
#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/DurationSearch.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using cirrt::KinematicState;
using cirrt::TimeBounds;
using Vector3 = Eigen::Vector3d;

namespace
{
    std::string config(const std::string &name)
    {
        return (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / name).string();
    }

    /** Whether every velocity component of \e p stays within [-vmax, vmax] at 400 sample times (dense sampling). */
    bool keepsVelocity(const cirrt::MinimumJerkPrimitive &p, double vmax)
    {
        for (int i = 0; i <= 400; ++i)
        {
            const Vector3 v = p.velocity(p.getDuration() * i / 400.0);
            if (v.cwiseAbs().maxCoeff() > vmax)
                return false;
        }
        return true;
    }

    /** A planner of \e cfg's entry \e planner, seeded, with \e params set. */
    cirrt::PlannerSetup planner(const std::string &cfg, const std::string &name, std::uint_fast32_t seed,
                                const std::vector<std::pair<std::string, std::string>> &params = {})
    {
        const cirrt::Problem problem = cirrt::loadProblem(config(cfg));
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, name));
        auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
        for (const auto &[key, value] : params)
            EXPECT_TRUE(p->params().setParam(key, value)) << key << " = " << value;
        p->setSeed(seed);
        return setup;
    }

    TimeBounds boundsOf(const std::string &cfg)
    {
        const cirrt::Problem problem = cirrt::loadProblem(config(cfg));
        const Vector3 v = Vector3::Constant(problem.velocityMax);
        return TimeBounds(problem.dimension, problem.start.position, problem.goal.position, problem.goalTolerance, -v,
                          v);
    }
}  // namespace

TEST(TimeBounds, ClosedFormValues)
{
    const Vector3 start(1, 2, 0), goal(4, 5, 0);
    const TimeBounds symmetric(2, start, goal, 0.0, Vector3(-3, -3, -3), Vector3(3, 3, 3));
    EXPECT_DOUBLE_EQ(symmetric.toGoal(start), 1.0);
    EXPECT_DOUBLE_EQ(symmetric.fromStart(goal), 1.0);
    EXPECT_DOUBLE_EQ(symmetric.toGoal(Vector3(4, -1, 7)), 2.0);  // z is no axis of a planar problem
    EXPECT_DOUBLE_EQ(symmetric.toGoal(goal), 0.0);
    // asymmetric bounds: -x at most 1 m/s, +y at most 2 m/s
    const TimeBounds asymmetric(2, start, goal, 0.0, Vector3(-1, -3, 0), Vector3(3, 2, 0));
    EXPECT_DOUBLE_EQ(asymmetric.toGoal(Vector3(5, 2, 0)), 1.5);
    EXPECT_DOUBLE_EQ(asymmetric.toGoal(Vector3(6, 5, 0)), 2.0);
    EXPECT_DOUBLE_EQ(asymmetric.fromStart(Vector3(0, 2, 0)), 1.0);
    // a tolerance: the box of the goal ball, and 0 inside it
    const TimeBounds region(2, start, goal, 0.5, Vector3(-3, -3, -3), Vector3(3, 3, 3));
    EXPECT_DOUBLE_EQ(region.toGoal(start), 2.5 / 3.0);
    EXPECT_DOUBLE_EQ(region.toGoal(Vector3(4.3, 4.6, 0)), 0.0);
    // no velocity towards the goal: unreachable
    const TimeBounds stuck(2, start, goal, 0.0, Vector3(-3, -3, 0), Vector3(0, 3, 0));
    EXPECT_TRUE(std::isinf(stuck.toGoal(start)));
    EXPECT_DOUBLE_EQ(stuck.between(goal, start), 1.0);
}

TEST(TimeBounds, NeverAboveTheTimeOfAnyTrajectoryThroughAContact)
{
    // Dense enumeration: random starts below a wall at y = 3 (outward normal -y), primitives to a random point of
    // the wall with a random velocity into it and a duration from a grid, the paper's collision model there, and a
    // primitive from the post-contact state to the goal with a duration from a grid; every pair of segments that
    // keeps the velocity bounds (dense sampling) takes at least h(start), and the first at least between(). The
    // direct primitives to the goal too. The contact turns the velocity at once, so the bound may use the velocity
    // bounds only.
    const double vmax = 3.0;
    const Vector3 goal(1.0, 1.0, 0.0), normal(0, -1, 0);
    const cirrt::RestitutionCollisionModel model;
    ompl::RNG rng(7);
    rng.setLocalSeed(7);
    std::size_t feasible = 0, direct = 0;
    double tightest = std::numeric_limits<double>::infinity();
    for (int trial = 0; trial < 300; ++trial)
    {
        const Vector3 start(rng.uniformReal(0, 4), rng.uniformReal(0, 2.5), 0.0);
        const TimeBounds bounds(2, start, goal, 0.0, Vector3::Constant(-vmax), Vector3::Constant(vmax));
        const double h = bounds.toGoal(start);
        for (double T = 0.1; T <= 4.0; T += 0.1)
        {
            const cirrt::MinimumJerkPrimitive p(start, Vector3::Zero(), Vector3::Zero(), goal, Vector3::Zero(),
                                                Vector3::Zero(), T);
            if (keepsVelocity(p, vmax))
            {
                ++direct;
                EXPECT_GE(T, h - 1e-12);
                tightest = std::min(tightest, T / std::max(h, 1e-9));
            }
        }
        const KinematicState pre{Vector3(rng.uniformReal(0, 4), 3.0, 0.0),
                                 Vector3(rng.uniformReal(-vmax, vmax), rng.uniformReal(0.1, vmax), 0.0), Vector3::Zero()};
        const std::optional<KinematicState> post = model.postCollisionState(pre, normal);
        ASSERT_TRUE(post.has_value());
        ASSERT_EQ(post->position, pre.position);  // x+ = x: what the bound needs
        for (double T1 = 0.1; T1 <= 3.0; T1 += 0.1)
        {
            const cirrt::MinimumJerkPrimitive a(start, Vector3::Zero(), Vector3::Zero(), pre.position, pre.velocity,
                                                pre.acceleration, T1);
            if (!keepsVelocity(a, vmax))
                continue;
            EXPECT_GE(T1, bounds.between(start, pre.position) - 1e-12);
            for (double T2 = 0.1; T2 <= 3.0; T2 += 0.1)
            {
                const cirrt::MinimumJerkPrimitive b(post->position, post->velocity, post->acceleration, goal,
                                                    Vector3::Zero(), Vector3::Zero(), T2);
                if (!keepsVelocity(b, vmax))
                    continue;
                ++feasible;
                EXPECT_GE(T1 + T2, h - 1e-12) << "start " << start.transpose() << ", contact at "
                                              << pre.position.transpose();
            }
        }
    }
    EXPECT_GT(direct, 100u);
    EXPECT_GT(feasible, 1000u);
    EXPECT_LT(tightest, 2.0);  // (the bound is not vacuous: some direct flights come within 2x of it)
}

TEST(DurationSearch, FindsTheFirstFeasibleDurationOfTheGrid)
{
    // feasible on a union of random intervals: the result is feasible, in the first feasible grid cell, and within
    // the bisection's resolution of the interval start inside it; empty when no grid point is feasible
    ompl::RNG rng(3);
    rng.setLocalSeed(3);
    const cirrt::DurationSearchSettings settings{16, 8};
    int found = 0, empty = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
        const double low = rng.uniformReal(0, 1), high = low + rng.uniformReal(0.1, 5);
        std::vector<std::pair<double, double>> intervals;
        const int n = rng.uniformInt(0, 3);
        for (int k = 0; k < n; ++k)
        {
            const double a = rng.uniformReal(low, high + 1);
            intervals.push_back({a, a + rng.uniformReal(0.001, 2)});
        }
        const auto feasible = [&](double T) {
            for (const auto &[a, b] : intervals)
                if (T >= a && T <= b)
                    return true;
            return false;
        };
        int calls = 0;
        const std::optional<double> r = cirrt::earliestFeasibleDuration(low, high, settings, [&](double T) {
            ++calls;
            return feasible(T);
        });
        EXPECT_LE(calls, 16 + 8);
        // the grid, computed here
        const double step = (high - low) / 16;
        int first = -1;
        for (int k = 1; k <= 16 && first < 0; ++k)
            if (feasible(k == 16 ? high : low + step * k))
                first = k;
        if (first < 0)
        {
            EXPECT_FALSE(r.has_value());
            ++empty;
            continue;
        }
        ASSERT_TRUE(r.has_value());
        ++found;
        EXPECT_TRUE(feasible(*r));
        const double cellLow = low + step * (first - 1), cellHigh = first == 16 ? high : low + step * first;
        EXPECT_GE(*r, cellLow);
        EXPECT_LE(*r, cellHigh);
        // one interval starting in the cell: found within the resolution
        int starts = 0;
        double start = 0.0;
        for (const auto &[a, b] : intervals)
            if (a > cellLow && a <= cellHigh)
            {
                ++starts;
                start = a;
            }
        bool ends = false;
        for (const auto &[a, b] : intervals)
            ends = ends || (b > cellLow && b < cellHigh);
        if (starts == 1 && !ends)
        {
            EXPECT_NEAR(*r, start, step / 256 + 1e-12);
        }
    }
    EXPECT_GT(found, 300);
    EXPECT_GT(empty, 300);
}

TEST(Refinement, EveryRefinedTrajectoryPassesTheCheckAndTheBestTimeNeverRises)
{
    // (hysst_tunnel.cfg: under its jerk box the refinement is JerkProfileRefiner's)
    for (const std::string cfg : {"tunnel.cfg", "gap.cfg", "corridor3d.cfg", "hysst_tunnel.cfg"})
        for (std::uint_fast32_t seed = 1; seed <= 2; ++seed)
        {
            cirrt::PlannerSetup setup = planner(cfg, "cirrtstar", seed);
            auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
            double best = std::numeric_limits<double>::infinity();
            std::size_t improvements = 0;
            // (the termination condition sees every iteration: each new best trajectory is checked there)
            p->solve(ompl::base::PlannerTerminationCondition([&] {
                const double t = p->getBestTime();
                if (t != best)
                {
                    EXPECT_LT(t, best) << cfg << " seed " << seed;
                    const cirrt::MulticopterTrajectoryPtr trajectory = p->getBestTrajectory();
                    EXPECT_TRUE(trajectory->check()) << cfg << " seed " << seed << " at " << t << " s";
                    EXPECT_NEAR(trajectory->getDuration(), t, 1e-9);
                    best = t;
                    ++improvements;
                }
                return p->getIterationCount() >= 1500;
            }));
            EXPECT_GT(p->getRefinementCount(), 0u) << cfg << " seed " << seed;
            EXPECT_GT(improvements, 1u) << cfg;
            std::cout << "[ stats    ] " << cfg << " seed " << seed << ": " << improvements << " improvements, "
                      << p->getRefinementCount() << " refinements, best " << best << " s" << std::endl;
        }
}

TEST(Pruning, NoNodeOfALaterBetterTrajectoryWouldHaveBeenPruned)
{
    // with pruning off: every node (t, p) of every trajectory found later keeps t + h(p) at or below that
    // trajectory's time, so below the best time of every earlier moment: pruning would have kept it
    for (const std::string cfg : {"tunnel.cfg", "gap.cfg", "hysst_tunnel.cfg"})
    {
        const TimeBounds bounds = boundsOf(cfg);
        cirrt::PlannerSetup setup = planner(cfg, "cirrtstar", 1, {{"pruning", "0"}});
        auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
        std::vector<cirrt::MulticopterTrajectoryPtr> found;
        double best = std::numeric_limits<double>::infinity();
        p->solve(ompl::base::PlannerTerminationCondition([&] {
            if (p->getBestTime() != best)
            {
                best = p->getBestTime();
                found.push_back(p->getBestTrajectory());
            }
            return p->getIterationCount() >= 1500;
        }));
        ASSERT_GT(found.size(), 1u) << cfg;
        std::size_t nodes = 0;
        for (std::size_t j = 1; j < found.size(); ++j)
            for (const cirrt::TrajectorySegment &s : found[j]->getSegments())
            {
                const double t = s.t0 - found[j]->getStartTime();
                const Vector3 position = s.primitive.position(0.0);
                for (std::size_t i = 0; i < j; ++i)
                    EXPECT_LT(t + bounds.toGoal(position), found[i]->getDuration()) << cfg << " trajectory " << j;
                EXPECT_LE(t + bounds.toGoal(position), found[j]->getDuration() + 1e-9) << cfg;
                ++nodes;
            }
        EXPECT_GT(nodes, 5u);
    }
}

TEST(Convergence, ParametersAndThePaperSwitch)
{
    cirrt::PlannerSetup setup = planner("tunnel.cfg", "cirrtstar", 1);
    auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    EXPECT_FALSE(p->getPaper());
    EXPECT_DOUBLE_EQ(p->getInformedFraction(), 0.8);
    EXPECT_TRUE(p->getPruning());
    EXPECT_TRUE(p->getArrivalSearch());
    EXPECT_DOUBLE_EQ(p->getRefinementShare(), 0.5);
    EXPECT_TRUE(p->params().setParam("paper", "1"));
    EXPECT_TRUE(p->getPaper());
    EXPECT_EQ(p->getInformedFraction(), 0.0);
    EXPECT_FALSE(p->getPruning());
    EXPECT_FALSE(p->getArrivalSearch());
    EXPECT_EQ(p->getRefinementShare(), 0.0);
    EXPECT_EQ(p->getCollisionNodeFraction(), 1.0);
    EXPECT_EQ(p->getRestartAfter(), 0u);
    EXPECT_TRUE(p->params().setParam("paper", "0"));
    EXPECT_DOUBLE_EQ(p->getRefinementShare(), 0.5);
    EXPECT_TRUE(p->params().setParam("pruning", "0"));
    EXPECT_FALSE(p->getPaper());  // (the preset as set, whatever the additions)
    for (const auto &[key, value] : std::vector<std::pair<std::string, std::string>>{
             {"refinement_share", "0.95"}, {"refinement_share", "-0.1"}, {"informed_fraction", "1.5"}})
        EXPECT_FALSE(p->params().setParam(key, value)) << key << " = " << value;
    EXPECT_DOUBLE_EQ(p->getRefinementShare(), 0.5);
    EXPECT_THROW(p->setRefinementShare(1.0), std::invalid_argument);
    EXPECT_THROW(p->setInformedFraction(-1.0), std::invalid_argument);

    // the share's default follows the problem at setup(): 0.8 under hysst_tunnel's jerk box, where the refinement
    // moves the input (JerkProfileRefiner); the paper preset's 0 stays when one addition is switched back on
    cirrt::PlannerSetup jerk = planner("hysst_tunnel.cfg", "cirrtstar", 1);
    auto *q = dynamic_cast<cirrt::CIRRTstar *>(jerk.planner.get());
    EXPECT_DOUBLE_EQ(q->getRefinementShare(), 0.8);
    EXPECT_TRUE(q->params().setParam("paper", "1"));
    EXPECT_TRUE(q->params().setParam("restart_after", "300"));
    q->setup();
    EXPECT_TRUE(q->getPaper());
    EXPECT_EQ(q->getRestartAfter(), 300u);
    EXPECT_EQ(q->getRefinementShare(), 0.0);
    EXPECT_TRUE(q->params().setParam("paper", "0"));
    q->setup();
    EXPECT_DOUBLE_EQ(q->getRefinementShare(), 0.8);
    EXPECT_TRUE(q->params().setParam("refinement_share", "0.3"));
    q->setup();
    EXPECT_DOUBLE_EQ(q->getRefinementShare(), 0.3);
}

TEST(Convergence, SolvesTheLargeClutteredMapOnEverySeed)
{
    // the pillar hall (20 m x 20 m x 4 m, 98 pillars): every seed finds a checked trajectory within what one second
    // allows on this machine kind (CIRRTstar: 4000 iterations, about one second's since contacts must be real impacts
    // and passes keep the clearance; CERRTstar, whose iterations are cheaper: 8000 of about 11000)
    for (const auto &[name, iterations] : std::vector<std::pair<std::string, std::uint64_t>>{{"cirrtstar", 4000},
                                                                                            {"cerrtstar", 8000}})
        for (std::uint_fast32_t seed = 1; seed <= 8; ++seed)
        {
            cirrt::PlannerSetup setup = planner("pillars.cfg", name, seed);
            auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
            const std::uint64_t n = iterations;
            p->solve(ompl::base::PlannerTerminationCondition([&] { return p->getIterationCount() >= n; }));
            ASSERT_TRUE(p->getBestTrajectory() != nullptr) << name << " seed " << seed;
            EXPECT_TRUE(p->getBestTrajectory()->check()) << name << " seed " << seed;
            // (at least the straight-line bound: 18 m along x and y at 5 m/s)
            EXPECT_GE(p->getBestTime(), 18.0 / 5.0) << name << " seed " << seed;
        }
}

TEST(Convergence, RestartsKeepTheBestTrajectoryAndBuildANewTree)
{
    // restart after 40 iterations without improvement (80, 160, ... after the first): the tree shrinks to the root
    // and the best trajectory (the node count falls), the best time never rises across a restart, and every best
    // trajectory passes its check
    cirrt::PlannerSetup setup = planner("tunnel.cfg", "cirrtstar", 3, {{"restart_after", "40"}});
    auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    double best = std::numeric_limits<double>::infinity();
    std::size_t nodes = 0, shrinks = 0;
    std::uint64_t restarts = 0;
    p->solve(ompl::base::PlannerTerminationCondition([&] {
        if (p->getRestartCount() != restarts)
        {
            restarts = p->getRestartCount();
            EXPECT_LT(p->getNodeCount(), nodes);
            // the root and the best trajectory's nodes only
            EXPECT_EQ(p->getNodeCount(), p->getBestTrajectory()->getSegments().size() + 1);
            ++shrinks;
        }
        nodes = p->getNodeCount();
        const double t = p->getBestTime();
        EXPECT_LE(t, best);
        if (t < best)
        {
            EXPECT_TRUE(p->getBestTrajectory()->check()) << "at " << t << " s";
            best = t;
        }
        return p->getIterationCount() >= 3000;
    }));
    EXPECT_GE(shrinks, 1u);
    EXPECT_EQ(p->getRestartCount(), shrinks);
    EXPECT_TRUE(p->getBestTrajectory()->check());
    EXPECT_LT(p->getBestTime(), 3.31);  // (the 1 s target of issue 21 for this problem, here in 3000 iterations)
}

TEST(Convergence, AGoalStateAfterAGoalRegionAtTheSameCentreIsReachedExactly)
{
    // a region (0.3 m, any velocity) first, then the goal state at its centre: the trajectories of the second solve
    // end at the goal state itself, not in the old region (the goal is read whole each time)
    cirrt::PlannerSetup setup = planner("tunnel.cfg", "cirrtstar", 2);
    auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    const ompl::base::GoalPtr state = setup.pdef->getGoal();
    const KinematicState centre{Vector3(4, 5, 0), Vector3::Zero(), Vector3::Zero()};
    auto region = std::make_shared<cirrt::MulticopterGoalRegion>(setup.si, centre, 0.0);
    region->setPositionTolerance(0.3);
    region->setVelocityFree(true);
    region->setAccelerationFree(true);
    setup.pdef->setGoal(region);
    p->solve(ompl::base::PlannerTerminationCondition([&] { return p->getIterationCount() >= 800; }));
    ASSERT_TRUE(p->getBestTrajectory() != nullptr);
    const double regionTime = p->getBestTime();
    setup.pdef->setGoal(state);
    p->solve(ompl::base::PlannerTerminationCondition([&] { return p->getIterationCount() >= 2000; }));
    const cirrt::MulticopterTrajectoryPtr t = p->getBestTrajectory();
    ASSERT_TRUE(t != nullptr);
    const KinematicState end = t->stateAt(t->getEndTime());
    EXPECT_LT((end.position - centre.position).norm(), 1e-9);
    EXPECT_LT(end.velocity.norm(), 1e-9);
    EXPECT_LT(end.acceleration.norm(), 1e-9);
    EXPECT_GE(p->getBestTime(), regionTime - 1e-9);  // (the region is the easier goal)
    EXPECT_TRUE(t->check());
}
