// Tests of IncumbentRefiner on a fixed trajectory, without a tree: a slow straight flight through the tunnel's
// corridor, refined. Truth: the rest-to-rest time of the double integrator at the velocity and acceleration bounds
// (a lower bound for any trajectory), densely sampled states of every returned chain, the share of the checks, and a
// second refiner continuing the first's search move for move.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/IncumbentRefiner.h"
#include "cirrt/planners/JerkProfileRefiner.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/planners/TrajectoryRefiner.h"
#include "cirrt/setup/PlannerSetup.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

using cirrt::IncumbentRefiner;
using cirrt::Waypoint;
using Vector3 = Eigen::Vector3d;

namespace
{
    /** The tunnel of tunnel.yaml with the start and the goal inside its corridor (x in [0.5, 4.5], y in [1.5, 2.5]),
        3 m apart on y = 2, both at rest; velocity at most 3 m/s and acceleration 5 m/s^2 per axis. */
    cirrt::Problem corridor()
    {
        const std::string configs =
            (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs").string();
        return cirrt::parseProblem("[problem]\nname = corridor\nworld = tunnel.yaml\ndimension = 2\n"
                                   "start.x = 1\nstart.y = 2\ngoal.x = 4\ngoal.y = 2\n"
                                   "volume.min.x = 0\nvolume.min.y = 0\nvolume.max.x = 6\nvolume.max.y = 6\n"
                                   "velocity.max = 3\nacceleration.max = 5\nvehicle.radius = 0.1\n"
                                   "vehicle.thrust.min = 5\nvehicle.thrust.max = 30\nvehicle.rate.max = 20\n"
                                   "time_horizon = 10\ncollision.restitution = 0.43\ncollision.kappa = 0.2\n"
                                   "collision.max_normal_speed = 6.5\n[planner]\ncirrtstar =\n",
                                   "corridor.cfg", configs);
    }

    struct Fixture
    {
        cirrt::Problem problem = corridor();
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, "cirrtstar"));
        const cirrt::MulticopterMotionValidator *validator =
            dynamic_cast<const cirrt::MulticopterMotionValidator *>(setup.si->getMotionValidator().get());
        cirrt::TimeBounds bounds{2, problem.start.position, problem.goal.position, 0.0, Vector3::Constant(-3.0),
                                 Vector3::Constant(3.0)};

        /** A refiner of waypoints (no profile moves). */
        IncumbentRefiner refiner() const
        {
            IncumbentRefiner r(setup.si);
            r.configure(cirrt::TrajectoryRefiner(validator, cirrt::ReachabilityTest(), bounds, 2, 1e-6),
                        cirrt::JerkProfileRefiner(), false);
            return r;
        }

        /** The fixed trajectory: start and goal at rest, 6 s apart (a slow, feasible primitive). */
        std::vector<Waypoint> slowChain() const
        {
            Waypoint a, b;
            a.state.position = problem.start.position;
            b.state.position = problem.goal.position;
            b.time = 6.0;
            return {a, b};
        }
    };

    /** Whether \e chain's primitives, sampled 400 times each, keep the bounds and the corridor's walls at the
        vehicle's radius (the tunnel's free corridor is y in [1.5, 2.5], x up to 4.5 inside it). */
    bool keepsBoundsAndWalls(const std::vector<Waypoint> &chain)
    {
        for (std::size_t k = 1; k < chain.size(); ++k)
        {
            const cirrt::MinimumJerkPrimitive p = cirrt::segmentOf(chain, k);
            for (int i = 0; i <= 400; ++i)
            {
                const double t = p.getDuration() * i / 400.0;
                const Vector3 x = p.position(t);
                if (p.velocity(t).cwiseAbs().maxCoeff() > 3.0 + 1e-9 ||
                    p.acceleration(t).cwiseAbs().maxCoeff() > 5.0 + 1e-9)
                    return false;
                if (x.x() > 0.6 && x.x() < 4.4 && (x.y() < 1.6 - 1e-9 || x.y() > 2.4 + 1e-9))
                    return false;
            }
        }
        return true;
    }
}  // namespace

TEST(IncumbentRefiner, ReturnsOnlyEarlierChainsThatKeepTheBoundsAndNeverBeatTheDoubleIntegrator)
{
    const Fixture f;
    IncumbentRefiner r = f.refiner();
    ompl::RNG rng(3);
    int keys[64];
    std::vector<Waypoint> best = f.slowChain();
    std::size_t incumbent = 0, adoptions = 0;
    std::uint64_t checks = 1000000;  // (the tree's: the share never limits here)
    for (int call = 0; call < 400 && incumbent + 1 < 64; ++call)
    {
        const std::optional<std::vector<Waypoint>> chain =
            r.refine(&keys[incumbent], best.back().time, [&] { return best; }, 0.5, checks, rng);
        if (!chain)
            continue;
        EXPECT_LT(chain->back().time, best.back().time);
        EXPECT_TRUE(keepsBoundsAndWalls(*chain)) << "call " << call;
        EXPECT_EQ(chain->front().time, 0.0);
        EXPECT_TRUE(cirrt::sameState(chain->front().state, best.front().state));
        EXPECT_EQ(chain->back().state.position, f.problem.goal.position);
        best = *chain;
        r.adopted(&keys[++incumbent]);
        EXPECT_TRUE(r.refining(&keys[incumbent]));
        ++adoptions;
    }
    // 3 m from rest to rest at 3 m/s and 5 m/s^2: at least d / v + v / a = 1.6 s (bang-coast-bang), for any jerk
    EXPECT_GE(best.back().time, 1.6);
    EXPECT_LT(best.back().time, 3.0);  // (from 6 s: the retiming alone brings it near the bound)
    EXPECT_GT(adoptions, 1u);
    EXPECT_GT(r.getCheckCount(), 0u);
}

TEST(IncumbentRefiner, SpendsAtMostItsShareOfTheChecks)
{
    const Fixture f;
    for (const double share : {0.2, 0.5, 0.8})
    {
        IncumbentRefiner r = f.refiner();
        ompl::RNG rng(5);
        int key = 0;
        const std::vector<Waypoint> chain = f.slowChain();
        const std::uint64_t tree = 300;  // the checks of the tree, fixed
        std::uint64_t checks = tree;
        std::uint64_t before = 0;
        for (int call = 0; call < 200; ++call)
        {
            before = r.getCheckCount();
            if (r.refine(&key, chain.back().time, [&] { return chain; }, share, checks, rng))
                r.adopted(&key);  // (the same incumbent: only its refinement goes on)
        }
        EXPECT_EQ(checks, tree + r.getCheckCount());  // (every check it spends is counted in)
        // no move starts once the share is spent: beyond it at most one move's checks (two segments retimed, each
        // scan at most 16 + 10 durations)
        const double allowed = share / (1.0 - share) * static_cast<double>(tree);
        EXPECT_LE(static_cast<double>(r.getCheckCount()), allowed + 52.0) << share;
        EXPECT_GT(static_cast<double>(r.getCheckCount()), 0.5 * allowed) << share;
        EXPECT_EQ(r.getCheckCount(), before) << "the share was spent, yet calls went on checking, share " << share;
    }
}

TEST(IncumbentRefiner, ASecondRefinerContinuesTheSearchMoveForMove)
{
    const Fixture f;
    IncumbentRefiner a = f.refiner(), b = f.refiner();
    ompl::RNG rng(7);
    int keyA = 0, keyB = 0;
    const std::vector<Waypoint> chain = f.slowChain();
    std::uint64_t checks = 1000000;
    for (int call = 0; call < 5; ++call)
        if (a.refine(&keyA, chain.back().time, [&] { return chain; }, 0.5, checks, rng))
            a.adopted(&keyA);
    ASSERT_TRUE(a.refining(&keyA));
    b.continueFrom(a, &keyA, &keyB);
    EXPECT_TRUE(b.refining(&keyB));
    // the same moves from the same random numbers: the same chains
    ompl::RNG ra(11), rb(11);
    std::uint64_t ca = checks, cb = checks;
    for (int call = 0; call < 20; ++call)
    {
        const auto x = a.refine(&keyA, 10.0, [&] { return chain; }, 0.5, ca, ra);
        const auto y = b.refine(&keyB, 10.0, [&] { return chain; }, 0.5, cb, rb);
        ASSERT_EQ(x.has_value(), y.has_value()) << call;
        if (x)
        {
            ASSERT_EQ(x->size(), y->size());
            for (std::size_t k = 0; k < x->size(); ++k)
            {
                EXPECT_EQ((*x)[k].time, (*y)[k].time);
                EXPECT_TRUE(cirrt::sameState((*x)[k].state, (*y)[k].state));
            }
            a.adopted(&keyA);
            b.adopted(&keyB);
        }
    }
    // forget() drops the refinement: any key starts from its chain again
    b.forget();
    EXPECT_FALSE(b.refining(&keyB));
}
