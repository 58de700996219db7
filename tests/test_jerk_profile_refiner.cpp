// Tests of JerkProfileRefiner (the refinement of the inputs under a jerk box) on hysst_tunnel.cfg's vehicle and world,
// against independent truth: the flight of a profile against a numerical integration of the triple integrator, the
// goal entry against dense sampling, a contact against the wall's face and the collision model, every chain against
// MulticopterTrajectory::check() and the jerk bounds sampled densely.
#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/JerkProfileRefiner.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/setup/PlannerSetup.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

using cirrt::JerkProfile;
using cirrt::GoalSpecification;
using cirrt::JerkProfileRefiner;
using cirrt::Waypoint;
using Vector3 = Eigen::Vector3d;

namespace
{
    cirrt::Problem hysst()
    {
        cirrt::Problem problem = cirrt::loadProblem(
            (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / "hysst_tunnel.cfg").string());
        problem.minNormalSpeed = 0.5;  // (the constructed contacts strike at 0.5-1 m/s; tests/test_contact_rules.cpp
                                       // tests the rule itself)
        return problem;
    }

    struct Fixture
    {
        cirrt::PlannerSetup setup;
        std::shared_ptr<cirrt::MulticopterMotionValidator> validator;
        Vector3 jerkLow, jerkHigh;
        GoalSpecification goal;
        Waypoint start;

        explicit Fixture(const cirrt::Problem &problem = hysst())
          : setup(cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, "cirrtstar")))
        {
            validator = std::dynamic_pointer_cast<cirrt::MulticopterMotionValidator>(setup.si->getMotionValidator());
            const auto box = validator->getInputFeasibilityChecker().getJerkBox(2);
            jerkLow = box.first;
            jerkHigh = box.second;
            goal.state.position = problem.goal.position;
            goal.tolerance = problem.goalTolerance;
            goal.constraint = cirrt::EndStateConstraint::Position;
            start.state.position = problem.start.position;
        }

        JerkProfileRefiner refiner(bool contacts = true) const
        {
            return JerkProfileRefiner(validator.get(), cirrt::ReachabilityTest(), cirrt::TimeBounds(), jerkLow,
                                      jerkHigh, 2, goal, contacts, 20.0, 1e-6);
        }

        /** The chain as a trajectory, checked as the planner checks a refined one. */
        bool check(const std::vector<Waypoint> &chain) const
        {
            cirrt::MulticopterTrajectory trajectory(setup.si);
            const cirrt::World &world = *validator->getDetector().getWorld();
            for (std::size_t k = 1; k < chain.size(); ++k)
            {
                std::optional<cirrt::TrajectoryCollision> collision;
                if (chain[k].collision)
                    collision = cirrt::TrajectoryCollision{chain[k].time, chain[k].point, chain[k].normal,
                                                           chain[k].state, chain[k].post,
                                                           world.getObstacle(chain[k].obstacle).getName()};
                trajectory.append(chain[k - 1].time, cirrt::segmentOf(chain, k), collision);
            }
            return trajectory.check();
        }
    };

    /** The state after \e T of constant \e jerk from \e s, by 10^4 classical Runge-Kutta steps of x''' = j (a second
        method: no closed form). */
    cirrt::KinematicState integrate(cirrt::KinematicState s, const Vector3 &jerk, double T)
    {
        const int steps = 10000;
        const double h = T / steps;
        using D = std::array<Vector3, 3>;
        const auto f = [&](const D &x) { return D{x[1], x[2], jerk}; };
        D x{s.position, s.velocity, s.acceleration};
        for (int i = 0; i < steps; ++i)
        {
            const auto add = [](const D &a, const D &b, double c) {
                return D{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]};
            };
            const D k1 = f(x), k2 = f(add(x, k1, h / 2)), k3 = f(add(x, k2, h / 2)), k4 = f(add(x, k3, h));
            for (int c = 0; c < 3; ++c)
                x[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        }
        return {x[0], x[1], x[2]};
    }

    /** The largest excess of a primitive's jerk over [low, high] at 200 sample times. */
    double jerkExcess(const cirrt::MinimumJerkPrimitive &p, const Vector3 &low, const Vector3 &high)
    {
        double excess = 0.0;
        for (int i = 0; i <= 200; ++i)
        {
            const double t = p.getDuration() * i / 200.0;
            const Vector3 j = p.gamma() + p.beta() * t + p.alpha() * t * t / 2;
            excess = std::max({excess, (j - high).maxCoeff(), (low - j).maxCoeff()});
        }
        return excess;
    }
}  // namespace

TEST(JerkProfileRefiner, AProfileInFreeSpaceFliesAsTheIntegratedTripleIntegratorToTheGoalEntry)
{
    const Fixture f;
    JerkProfileRefiner refiner = f.refiner();
    // out of the tunnel's open end and up to the goal: the right half of the tunnel is free (the walls end at x =
    // 4.5), so start at rest at (4.7, 2) and rise
    Waypoint start;
    start.state.position = {4.7, 2.0, 0.0};
    const JerkProfile profile{{Vector3(0.3, 0.9, 0), Vector3(-0.45, 0.6, 0), Vector3(0, -0.9, 0)}, {1.2, 1.0, 3.0}};
    double score = 0.0;
    const std::vector<Waypoint> chain = refiner.simulate(start, profile, score);
    ASSERT_GE(chain.size(), 2u);
    EXPECT_DOUBLE_EQ(score, chain.back().time);
    // the piece ends as the numerical integration has them
    cirrt::KinematicState s = start.state;
    for (std::size_t k = 1; k + 1 < chain.size(); ++k)
    {
        s = integrate(s, profile.jerk[k - 1], profile.duration[k - 1]);
        EXPECT_LT((chain[k].state.position - s.position).norm(), 1e-9) << "piece " << k;
        EXPECT_LT((chain[k].state.velocity - s.velocity).norm(), 1e-9) << "piece " << k;
    }
    // the end: within the tolerance, and no earlier time of the flight (sampled every 1 ms) is
    const Vector3 &goal = f.goal.state.position;
    EXPECT_LE((chain.back().state.position - goal).norm(), f.goal.tolerance);
    cirrt::KinematicState t = start.state;
    double time = 0.0;
    std::size_t samples = 0;
    for (std::size_t k = 0; k < profile.jerk.size() && time < chain.back().time; ++k)
    {
        for (double tau = 1e-3; tau <= profile.duration[k] + 1e-12 && time + tau < chain.back().time - 1e-6;
             tau += 1e-3, ++samples)
            EXPECT_GT((integrate(t, profile.jerk[k], tau).position - goal).norm(), f.goal.tolerance * (1 - 1e-6))
                << "inside at " << time + tau << " s, entry " << chain.back().time;
        t = integrate(t, profile.jerk[k], profile.duration[k]);
        time += profile.duration[k];
    }
    EXPECT_GT(samples, 2000u);  // (the flight up to the entry, 2.2 s and more)
    EXPECT_TRUE(f.check(chain));
}

TEST(JerkProfileRefiner, AContactLiesOnTheFaceWithTheModelsStateAfterIt)
{
    Fixture f;
    // from the start at rest, down into the bottom wall (its face y = 1.5, from x = 0.5 to 4.5) and on along the
    // tunnel to a goal region in it, about where the piece ends after the bounce
    f.goal.state.position = {3.15, 1.67, 0.0};
    const JerkProfile profile{{Vector3(0.99, -0.4, 0)}, {2.5}};
    double score = 0.0;
    JerkProfileRefiner refiner = f.refiner();
    const std::vector<Waypoint> chain = refiner.simulate(f.start, profile, score);
    ASSERT_EQ(chain.size(), 3u);
    const Waypoint &c = chain[1];
    ASSERT_TRUE(c.collision);
    // the contact time of y(t) = 2 - 0.4 t^3 / 6 = 1.5 (closed form), within the detector's tolerance before it
    EXPECT_NEAR(c.time, std::cbrt(7.5), 1e-3);
    EXPECT_LE(c.time, std::cbrt(7.5));
    EXPECT_NEAR(c.point.y(), 1.5, 1e-9);
    EXPECT_NEAR(c.normal.y(), 1.0, 1e-12);
    // the pre-contact state is the integrated one at the contact time (a second method)
    const cirrt::KinematicState pre = integrate(f.start.state, profile.jerk[0], c.time);
    EXPECT_LT((c.state.position - pre.position).norm(), 1e-9);
    EXPECT_LT((c.state.velocity - pre.velocity).norm(), 1e-9);
    // the collision model's state after it: restitution reverses the normal velocity, scaled by e = 0.43
    const auto post = f.validator->getCollisionModel()->postCollisionState(c.state, c.normal);
    ASSERT_TRUE(post.has_value());
    EXPECT_LT((c.post.velocity - post->velocity).norm(), 1e-12);
    EXPECT_NEAR(c.post.velocity.y(), -0.43 * c.state.velocity.y(), 1e-9);
    // the piece flies on from the post-collision state into the goal region, before its end
    const Waypoint &end = chain[2];
    EXPECT_GT(end.time, c.time);
    EXPECT_LT(end.time, profile.duration[0]);
    EXPECT_DOUBLE_EQ(score, end.time);
    EXPECT_LE((end.state.position - f.goal.state.position).norm(), f.goal.tolerance);
    const cirrt::KinematicState after = integrate(c.post, profile.jerk[0], end.time - c.time);
    EXPECT_LT((end.state.position - after.position).norm(), 1e-9);
    for (std::size_t k = 1; k < chain.size(); ++k)
        EXPECT_LT(jerkExcess(cirrt::segmentOf(chain, k), f.jerkLow, f.jerkHigh), 1e-6) << k;
    EXPECT_TRUE(f.check(chain));
    // the collision-exclusive refiner refuses the profile
    JerkProfileRefiner exclusive = f.refiner(false);
    EXPECT_TRUE(exclusive.simulate(f.start, profile, score).empty());
    EXPECT_GT(score, 1e5);
}

TEST(JerkProfileRefiner, MovesNeverRaiseTheArrivalAndEveryImprovementPassesTheCheck)
{
    const Fixture f;
    JerkProfileRefiner refiner = f.refiner();
    // a slow start: out of the tunnel along its axis, then up
    JerkProfile profile{{Vector3(0.5, 0, 0), Vector3(-0.25, 0.5, 0), Vector3(0, 0.2, 0), Vector3(0, -0.5, 0)},
                        {3.0, 1.5, 1.5, 2.0}};
    double score = 0.0;
    refiner.simulate(f.start, profile, score);
    const double first = score;
    ompl::RNG rng(7);
    int improvements = 0;
    for (int i = 0; i < 600; ++i)
    {
        const double before = score;
        if (!refiner.improve(f.start, profile, score, rng))
        {
            EXPECT_EQ(score, before);
            continue;
        }
        ++improvements;
        EXPECT_LT(score, before);
        double again = 0.0;
        const std::vector<Waypoint> chain = refiner.simulate(f.start, profile, again);
        EXPECT_EQ(again, score);
        if (score < 1e5)
        {
            ASSERT_GE(chain.size(), 2u);
            EXPECT_DOUBLE_EQ(chain.back().time, score);
            EXPECT_TRUE(f.check(chain)) << "after move " << i;
            for (const Vector3 &j : profile.jerk)
                EXPECT_TRUE((j.array() >= f.jerkLow.array()).all() && (j.array() <= f.jerkHigh.array()).all());
        }
    }
    EXPECT_GT(improvements, 5);
    EXPECT_LT(score, 1e5);  // arrives
    EXPECT_LT(score, first);
    std::cout << "[ stats    ] " << improvements << " improvements: " << first << " -> " << score << " s" << std::endl;
}
