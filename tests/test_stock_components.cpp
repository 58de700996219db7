// Tests of the pieces that let OMPL's stock planners solve cirrt's problems: the triple-integrator propagator and its
// receding-horizon steer, the minimum-time objective, the goal region, the control space information and the goal
// region problem definition, and two stock planners end to end on the tunnel.
#include "cirrt/benchmark/PathFigures.h"
#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/setup/ControlSetup.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"
#include "cirrt/spaces/TripleIntegratorPropagator.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Exception.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

namespace
{
    using cirrt::MulticopterStateSpace;
    using Eigen::Vector3d;
    using State = MulticopterStateSpace::StateType;
    using ScopedState = ompl::base::ScopedState<MulticopterStateSpace>;

    /** An iteration budget for OMPL's stock planners: they evaluate the termination condition once per iteration,
        so a condition that counts its own evaluations stops them after n iterations, at any machine speed. */
    ompl::base::PlannerTerminationCondition iterationBudget(unsigned int n)
    {
        auto count = std::make_shared<unsigned int>(0);
        return ompl::base::PlannerTerminationCondition([count, n] { return ++*count > n; });
    }

    const Vector3d kGravity(0.0, 0.0, -9.81);

    std::string tunnelPath()
    {
        const std::string file = __FILE__;
        return file.substr(0, file.find_last_of("/\\")) + "/../benchmark_configs/tunnel.cfg";
    }

    /** An open problem without obstacles: workspace [-5, 5]^2 x [-1, 1] (z at 0 in 2D), start at rest at the origin,
        goal at rest at (2, 1, 0), velocity <= 3, acceleration <= 5, thrust in [5, 30], body rate <= 20. */
    cirrt::Problem openProblem(unsigned int dimension)
    {
        cirrt::Problem p;
        p.source = "open.cfg";
        p.name = "open";
        p.world = cirrt::World::parse("bounds: {min: [-5, -5, -1], max: [5, 5, 1]}\nobstacles: []", "open.yaml");
        p.dimension = dimension;
        p.goal.position = Vector3d(2.0, 1.0, 0.0);
        p.volumeMin = Vector3d(-5.0, -5.0, dimension == 3 ? -1.0 : 0.0);
        p.volumeMax = Vector3d(5.0, 5.0, dimension == 3 ? 1.0 : 0.0);
        p.velocityMax = 3.0;
        p.accelerationMax = 5.0;
        p.vehicleRadius = 0.1;
        p.timeHorizon = 10.0;
        return p;
    }

    /** A random state: position in [-4, 4] (z in [-0.5, 0.5]), velocity in [-3, 3], acceleration in [-5, 5] per
        axis, time in [0, 5]. */
    void randomState(std::mt19937_64 &rng, State *s)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        s->setFromVectors(Vector3d(4 * u(rng), 4 * u(rng), 0.5 * u(rng)), 3 * Vector3d(u(rng), u(rng), u(rng)),
                          5 * Vector3d(u(rng), u(rng), u(rng)));
        s->setTime(2.5 + 2.5 * u(rng));
    }

    /** The triple integrator x' = (v, a, j) by classical Runge-Kutta (4th order) with \e steps steps: an independent
        integration of what propagate() computes in closed form. */
    std::array<Vector3d, 3> rungeKutta(const Vector3d &p, const Vector3d &v, const Vector3d &a, const Vector3d &j,
                                       double duration, int steps)
    {
        using X = std::array<Vector3d, 3>;
        const auto f = [&j](const X &x) -> X { return {x[1], x[2], j}; };
        const auto axpy = [](const X &x, double h, const X &k) -> X {
            return {x[0] + h * k[0], x[1] + h * k[1], x[2] + h * k[2]};
        };
        X x{p, v, a};
        const double h = duration / steps;
        for (int i = 0; i < steps; ++i)
        {
            const X k1 = f(x);
            const X k2 = f(axpy(x, h / 2, k1));
            const X k3 = f(axpy(x, h / 2, k2));
            const X k4 = f(axpy(x, h, k3));
            for (int c = 0; c < 3; ++c)
                x[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        }
        return x;
    }

    Vector3d jerkOf(const ompl::control::Control *control, unsigned int dimension)
    {
        const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        return {u[0], u[1], dimension == 3 ? u[2] : 0.0};
    }

    void setJerk(ompl::control::Control *control, const Vector3d &j, unsigned int dimension)
    {
        double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        for (unsigned int i = 0; i < dimension; ++i)
            u[i] = j[i];
    }

    /** One steer() call in either OMPL signature: the duration of the step, 0 on failure. */
    double steerOnce(const ompl::control::StatePropagator &propagator, const ompl::base::State *from,
                     const ompl::base::State *to, ompl::control::Control *control)
    {
#if OMPL_VERSION_VALUE >= 2000000
        return propagator.steer(from, to, control);
#else
        double duration = -1.0;
        return propagator.steer(from, to, control, duration) ? duration : 0.0;
#endif
    }

    /** Sum of the norms of the position, velocity and acceleration differences. */
    double kinematicDistance(const State *a, const State *b)
    {
        return (a->position() - b->position()).norm() + (a->velocity() - b->velocity()).norm() +
               (a->acceleration() - b->acceleration()).norm();
    }

    bool withinControlBounds(const ompl::control::SpaceInformationPtr &si, const ompl::control::Control *control)
    {
        const auto &bounds = si->getControlSpace()->as<ompl::control::RealVectorControlSpace>()->getBounds();
        const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        for (std::size_t i = 0; i < bounds.low.size(); ++i)
            if (!(u[i] >= bounds.low[i] && u[i] <= bounds.high[i]))
                return false;
        return true;
    }

    /** A state space, space information, control space information and problem definition of a problem. */
    struct Fixture
    {
        cirrt::Problem problem;
        cirrt::ProblemSetup setup;
        ompl::control::SpaceInformationPtr csi;

        explicit Fixture(cirrt::Problem p) : problem(std::move(p)), setup(cirrt::makeProblemSetup(problem))
        {
            csi = cirrt::makeControlSpaceInformation(setup, problem);
        }
    };
}  // namespace

TEST(StockComponents, PropagateIntegratesTheTripleIntegratorExactly)
{
    for (const unsigned int d : {2u, 3u})
    {
        Fixture f(openProblem(d));
        const ompl::control::StatePropagatorPtr propagator = f.csi->getStatePropagator();
        ASSERT_NE(dynamic_cast<const cirrt::TripleIntegratorPropagator *>(propagator.get()), nullptr);
        EXPECT_FALSE(propagator->canPropagateBackward());
        EXPECT_TRUE(propagator->canSteer());

        std::mt19937_64 rng(41 + d);
        const double jmax = cirrt::jerkBound(d, 5.0, 20.0);
        std::uniform_real_distribution<double> uj(-jmax, jmax), ud(1e-3, 0.5);
        ScopedState start(f.setup.space), result(f.setup.space), inPlace(f.setup.space);
        ompl::control::Control *control = f.csi->allocControl();
        for (int i = 0; i < 200; ++i)
        {
            randomState(rng, start.get());
            const Vector3d j = Vector3d(uj(rng), uj(rng), d == 3 ? uj(rng) : 0.0);
            setJerk(control, j, d);
            const double duration = ud(rng);
            propagator->propagate(start.get(), control, duration, result.get());

            const auto x = rungeKutta(start->position3(), start->velocity3(), start->acceleration3(), j, duration, 64);
            EXPECT_LT((result->position3() - x[0]).norm(), 1e-9) << "case " << i;
            EXPECT_LT((result->velocity3() - x[1]).norm(), 1e-9) << "case " << i;
            EXPECT_LT((result->acceleration3() - x[2]).norm(), 1e-9) << "case " << i;
            EXPECT_DOUBLE_EQ(result->getTime(), start->getTime() + duration);
            if (d == 2)
            {
                EXPECT_EQ(result->position3().z(), 0.0);
            }

            // The same in place (OMPL allows state == result).
            inPlace = start;
            propagator->propagate(inPlace.get(), control, duration, inPlace.get());
            EXPECT_EQ(f.setup.space->distance(inPlace.get(), result.get()), 0.0);
        }
        // Zero duration changes nothing.
        propagator->propagate(start.get(), control, 0.0, result.get());
        EXPECT_EQ(f.setup.space->distance(start.get(), result.get()), 0.0);
        f.csi->freeControl(control);
    }
}

TEST(StockComponents, ControlPathFiguresAreThoseOfItsConstantJerkArcs)
{
    // A control path of constant-jerk arcs: pathFigures() (through MulticopterTrajectory::fromPath) gives its
    // duration, the sum of the arcs' durations, and its jerk cost (seed paper Eq. 1), the sum of |j_k|^2 dt_k.
    for (const unsigned int d : {2u, 3u})
    {
        Fixture f(openProblem(d));
        const auto propagator = f.csi->getStatePropagator();
        std::mt19937_64 rng(7 + d);
        std::uniform_real_distribution<double> uj(-4.0, 4.0), ud(0.05, 0.4);
        ScopedState state(f.setup.space), next(f.setup.space);
        randomState(rng, state.get());
        auto path = std::make_shared<ompl::control::PathControl>(f.csi);
        path->append(state.get());
        ompl::control::Control *control = f.csi->allocControl();
        double duration = 0.0, cost = 0.0;
        for (int k = 0; k < 12; ++k)
        {
            const Vector3d j(uj(rng), uj(rng), d == 3 ? uj(rng) : 0.0);
            const double dt = ud(rng);
            setJerk(control, j, d);
            propagator->propagate(state.get(), control, dt, next.get());
            path->append(next.get(), control, dt);
            state = next;
            duration += dt;
            cost += j.squaredNorm() * dt;
        }
        f.csi->freeControl(control);
        const cirrt::PathFigures figures = cirrt::pathFigures(path);
        EXPECT_NEAR(figures.duration, duration, 1e-12 * duration);
        EXPECT_NEAR(figures.jerkCost, cost, 1e-8 * cost);
        EXPECT_EQ(figures.contacts, 0u);
        const auto trajectory = cirrt::MulticopterTrajectory::fromPath(path);
        ASSERT_NE(trajectory, nullptr);
        EXPECT_GE(trajectory->getSegments().size(), 12u);  // asGeometric() adds the propagation steps
        // a trajectory is its own; no path, no trajectory (and figures of nothing: no duration, no cost)
        EXPECT_EQ(cirrt::MulticopterTrajectory::fromPath(std::const_pointer_cast<cirrt::MulticopterTrajectory>(
                      trajectory)),
                  trajectory);
        EXPECT_EQ(cirrt::MulticopterTrajectory::fromPath(nullptr), nullptr);
        EXPECT_TRUE(std::isinf(cirrt::pathFigures(nullptr).duration));
        EXPECT_TRUE(std::isnan(cirrt::pathFigures(nullptr).jerkCost));
    }
}

TEST(StockComponents, PropagatorRejectsOtherSpaces)
{
    Fixture f(openProblem(3));
    // A control space of the wrong dimension.
    auto controls = std::make_shared<ompl::control::RealVectorControlSpace>(f.setup.space, 2);
    auto si = std::make_shared<ompl::control::SpaceInformation>(f.setup.space, controls);
    EXPECT_THROW(cirrt::TripleIntegratorPropagator{si}, ompl::Exception);
    // A state space that is not a MulticopterStateSpace.
    auto plain = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    auto plainControls = std::make_shared<ompl::control::RealVectorControlSpace>(plain, 3);
    auto plainSi = std::make_shared<ompl::control::SpaceInformation>(plain, plainControls);
    EXPECT_THROW(cirrt::TripleIntegratorPropagator{plainSi}, ompl::Exception);
}

TEST(StockComponents, TrajectoryDurationObjectiveIsTheElapsedTime)
{
    Fixture f(openProblem(2));
    const cirrt::TrajectoryDurationObjective objective(f.setup.si);
    EXPECT_EQ(objective.getDescription(), "Trajectory duration");
    EXPECT_FALSE(objective.isSymmetric());

    std::mt19937_64 rng(7);
    ScopedState a(f.setup.space), b(f.setup.space), c(f.setup.space);
    for (int i = 0; i < 100; ++i)
    {
        randomState(rng, a.get());
        randomState(rng, b.get());
        EXPECT_EQ(objective.stateCost(a.get()).value(), objective.identityCost().value());
        EXPECT_EQ(objective.identityCost().value(), 0.0);
        const double dt = b->getTime() - a->getTime();
        const ompl::base::Cost forward = objective.motionCost(a.get(), b.get());
        const ompl::base::Cost backward = objective.motionCost(b.get(), a.get());
        if (dt > 0.0)
        {
            EXPECT_DOUBLE_EQ(forward.value(), dt);
            EXPECT_TRUE(objective.isFinite(forward));
            EXPECT_FALSE(objective.isFinite(backward));  // time never runs back
        }
        else if (dt < 0.0)
        {
            EXPECT_DOUBLE_EQ(backward.value(), -dt);
            EXPECT_FALSE(objective.isFinite(forward));
        }
        // Costs add: a -> c -> b costs t_b - t_a when c lies between them in time.
        c = b;
        c->setTime(std::min(a->getTime(), b->getTime()) + 0.5 * std::abs(dt));
        const State *first = dt > 0.0 ? a.get() : b.get();
        const State *last = dt > 0.0 ? b.get() : a.get();
        if (std::abs(dt) > 1e-9)
        {
            const ompl::base::Cost sum =
                objective.combineCosts(objective.motionCost(first, c.get()), objective.motionCost(c.get(), last));
            EXPECT_NEAR(sum.value(), std::abs(dt), 1e-12);
        }
    }
    // Zero duration: no motion, infinite cost, even between equal states.
    b = a;
    EXPECT_FALSE(objective.isFinite(objective.motionCost(a.get(), b.get())));
    b->position()[0] += 1.0;
    EXPECT_FALSE(objective.isFinite(objective.motionCost(a.get(), b.get())));
    EXPECT_DOUBLE_EQ(objective.combineCosts(ompl::base::Cost(1.5), ompl::base::Cost(2.25)).value(), 3.75);
    EXPECT_FALSE(objective.isFinite(objective.combineCosts(ompl::base::Cost(1.0), objective.infiniteCost())));

    auto plain = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(2));
    EXPECT_THROW(cirrt::TrajectoryDurationObjective{plain}, ompl::Exception);
}

TEST(StockComponents, GoalRegionDistanceThresholdAndSamples)
{
    for (const unsigned int d : {2u, 3u})
    {
        Fixture f(openProblem(d));
        cirrt::KinematicState goal;
        goal.position = Vector3d(2.0, 1.0, d == 3 ? 0.25 : 0.0);
        goal.velocity = Vector3d(0.5, -1.0, d == 3 ? 0.5 : 0.0);
        goal.acceleration = Vector3d(1.0, 0.0, 0.0);
        cirrt::MulticopterGoalRegion region(f.setup.si, goal, 0.5);
        EXPECT_EQ(region.getThreshold(), 0.5);
        EXPECT_EQ(region.getGoalState().velocity, goal.velocity);
        EXPECT_EQ(region.maxSampleCount(), std::numeric_limits<unsigned int>::max());
        EXPECT_TRUE(region.canSample());

        // The distance sums the norms of the errors and ignores the time.
        ScopedState s(f.setup.space);
        s->setFromVectors(goal.position + Vector3d(0.3, 0.4, 0.0), goal.velocity + Vector3d(0.0, 0.0, 0.0),
                          goal.acceleration + Vector3d(0.0, -0.1, 0.0));
        s->setTime(3.0);
        EXPECT_NEAR(region.distanceGoal(s.get()), 0.5 + 0.1, 1e-12);
        s->setTime(9.0);
        EXPECT_NEAR(region.distanceGoal(s.get()), 0.6, 1e-12);
        double distance = -1.0;
        EXPECT_FALSE(region.isSatisfied(s.get(), &distance));  // outside
        EXPECT_NEAR(distance, 0.6, 1e-12);

        // Inside.
        s->setFromVectors(goal.position + Vector3d(0.1, 0.0, 0.0), goal.velocity + Vector3d(0.0, 0.2, 0.0),
                          goal.acceleration);
        EXPECT_NEAR(region.distanceGoal(s.get()), 0.3, 1e-12);
        EXPECT_TRUE(region.isSatisfied(s.get()));

        // At the threshold: OMPL's GoalRegion is strict (distance < threshold), so a state exactly at it is out.
        s->setFromVectors(goal.position + Vector3d(0.5, 0.0, 0.0), goal.velocity, goal.acceleration);
        ASSERT_EQ(region.distanceGoal(s.get()), 0.5);
        EXPECT_FALSE(region.isSatisfied(s.get()));
        s->position()[0] = std::nextafter(goal.position[0] + 0.5, 0.0);
        EXPECT_TRUE(region.isSatisfied(s.get()));

        // Samples: the goal's p, v, a at a time in [0, horizon]; the same seed gives the same times.
        cirrt::MulticopterGoalRegion other(f.setup.si, goal, 0.5);
        region.setSeed(1234);
        other.setSeed(1234);
        EXPECT_EQ(region.getSeed(), 1234u);
        ScopedState g(f.setup.space), h(f.setup.space);
        double earliest = 1e9, latest = -1e9;
        for (int i = 0; i < 1000; ++i)
        {
            region.sampleGoal(g.get());
            other.sampleGoal(h.get());
            EXPECT_EQ(g->getTime(), h->getTime());
            EXPECT_EQ(g->position3(), goal.position);
            EXPECT_EQ(g->velocity3(), goal.velocity);
            EXPECT_EQ(g->acceleration3(), goal.acceleration);
            EXPECT_EQ(region.distanceGoal(g.get()), 0.0);
            EXPECT_TRUE(region.isSatisfied(g.get()));
            EXPECT_GE(g->getTime(), 0.0);
            EXPECT_LE(g->getTime(), f.setup.space->getTimeHorizon());
            earliest = std::min(earliest, g->getTime());
            latest = std::max(latest, g->getTime());
        }
        EXPECT_LT(earliest, 0.1);  // uniform over the horizon, not a fixed time
        EXPECT_GT(latest, 9.9);

        EXPECT_THROW(cirrt::MulticopterGoalRegion(f.setup.si, goal, -0.1), ompl::Exception);
        EXPECT_THROW(cirrt::MulticopterGoalRegion(f.setup.si, goal, std::nan("")), ompl::Exception);
        EXPECT_NO_THROW(cirrt::MulticopterGoalRegion(f.setup.si, goal, 0.0));
    }
    auto plain = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(2));
    EXPECT_THROW(cirrt::MulticopterGoalRegion(plain, cirrt::KinematicState{}, 0.5), ompl::Exception);
}

TEST(StockComponents, SteerIsOneStepAlongTheMinimumJerkPrimitive)
{
    Fixture f(openProblem(3));
    const auto *propagator = dynamic_cast<const cirrt::TripleIntegratorPropagator *>(f.csi->getStatePropagator().get());
    ASSERT_NE(propagator, nullptr);
    const double h = f.csi->getPropagationStepSize();
    ScopedState from(f.setup.space), to(f.setup.space);
    from->setFromVectors(Vector3d(0.1, -0.2, 0.0), Vector3d(0.5, 0.0, 0.1), Vector3d(0.2, 0.3, -0.1));
    from->setTime(1.0);
    to->setFromVectors(Vector3d(1.0, 0.5, 0.2), Vector3d(0.0, 0.5, 0.0), Vector3d::Zero());
    to->setTime(3.0);
    ompl::control::Control *control = f.csi->allocControl();

    double duration = steerOnce(*propagator, from.get(), to.get(), control);
    EXPECT_EQ(duration, h);
    // The mean jerk of the primitive over the first step, from the primitive itself.
    const cirrt::MinimumJerkPrimitive p(from->position3(), from->velocity3(), from->acceleration3(), to->position3(),
                                        to->velocity3(), to->acceleration3(), 2.0);
    const Vector3d mean = (p.acceleration(h) - p.acceleration(0.0)) / h;
    EXPECT_LT((jerkOf(control, 3) - mean).norm(), 1e-9);
    EXPECT_TRUE(withinControlBounds(f.csi, control));

    // A primitive shorter than the step is steered whole.
    to->setTime(from->getTime() + 0.3 * h);
    duration = steerOnce(*propagator, from.get(), to.get(), control);
    EXPECT_NEAR(duration, 0.3 * h, 1e-15);

    // Time must increase.
    to->setTime(from->getTime());
    EXPECT_EQ(steerOnce(*propagator, from.get(), to.get(), control), 0.0);
    to->setTime(from->getTime() - 1.0);
    EXPECT_EQ(steerOnce(*propagator, from.get(), to.get(), control), 0.0);

    // An aggressive target: the jerk is clipped to the bounds.
    to->setFromVectors(Vector3d(4.0, -4.0, 0.5), Vector3d(-3.0, 3.0, 0.0), Vector3d::Zero());
    to->setTime(from->getTime() + 0.3);
    ASSERT_GT(steerOnce(*propagator, from.get(), to.get(), control), 0.0);
    EXPECT_TRUE(withinControlBounds(f.csi, control));
    const double jmax = cirrt::jerkBound(3, 5.0, 20.0);
    EXPECT_EQ(jerkOf(control, 3).cwiseAbs().maxCoeff(), jmax);
    f.csi->freeControl(control);
}

TEST(StockComponents, RepeatedSteerFollowsThePrimitiveToTheTarget)
{
    for (const unsigned int d : {2u, 3u})
    {
        Fixture f(openProblem(d));
        const ompl::control::StatePropagatorPtr propagator = f.csi->getStatePropagator();
        ScopedState start(f.setup.space), target(f.setup.space), s(f.setup.space);
        ompl::control::Control *control = f.csi->allocControl();
        std::mt19937_64 rng(99 + d);
        std::uniform_real_distribution<double> u(-1.0, 1.0), uT(1.5, 3.0);
        for (int c = 0; c < 20; ++c)
        {
            // Reachable targets: moderate changes of state over 1.5 to 3 s (the primitive's jerk stays well inside
            // the bounds, so the steer is not clipped and follows it).
            start->setFromVectors(Vector3d(u(rng), u(rng), 0.2 * u(rng)), Vector3d(u(rng), u(rng), 0.2 * u(rng)),
                                  Vector3d(u(rng), u(rng), 0.2 * u(rng)));
            start->setTime(0.5);
            target->setFromVectors(Vector3d(2 + u(rng), 1 + u(rng), 0.2 * u(rng)),
                                   Vector3d(u(rng), u(rng), 0.2 * u(rng)), Vector3d(u(rng), u(rng), 0.2 * u(rng)));
            target->setTime(start->getTime() + uT(rng));
            const double initial = kinematicDistance(start.get(), target.get());

            s = start;
            int steps = 0;
            double duration = 0.0;
            while (target->getTime() - s->getTime() > 1e-9 && steps < 1000)
            {
                duration = steerOnce(*propagator, s.get(), target.get(), control);
                ASSERT_GT(duration, 0.0);
                ASSERT_TRUE(withinControlBounds(f.csi, control)) << "case " << c << " step " << steps;
                propagator->propagate(s.get(), control, duration, s.get());
                ++steps;
            }
            const double T = target->getTime() - start->getTime();
            EXPECT_LE(steps, static_cast<int>(std::ceil(T / f.csi->getPropagationStepSize())) + 1);
            EXPECT_NEAR(s->getTime(), target->getTime(), 1e-9);
            EXPECT_LT(kinematicDistance(s.get(), target.get()), 1e-3 * initial)
                << "case " << c << ": " << kinematicDistance(s.get(), target.get()) << " of " << initial;
        }
        f.csi->freeControl(control);
    }
}

TEST(StockComponents, JerkBoundsImplyTheBodyRateLimit)
{
    for (const unsigned int d : {2u, 3u})
        for (const auto &limits : {std::array<double, 2>{5.0, 20.0}, std::array<double, 2>{2.0, 7.5}})
        {
            cirrt::Problem problem = openProblem(d);
            problem.thrustMin = limits[0];
            problem.rateMax = limits[1];
            Fixture f(problem);
            const double jmax = problem.thrustMin * problem.rateMax / std::sqrt(static_cast<double>(d));
            EXPECT_DOUBLE_EQ(cirrt::jerkBound(d, problem.thrustMin, problem.rateMax), jmax);
            const auto &bounds = f.csi->getControlSpace()->as<ompl::control::RealVectorControlSpace>()->getBounds();
            ASSERT_EQ(bounds.low.size(), d);
            for (unsigned int i = 0; i < d; ++i)
            {
                EXPECT_DOUBLE_EQ(bounds.low[i], -jmax);
                EXPECT_DOUBLE_EQ(bounds.high[i], jmax);
            }

            // Random controls from the control space's own sampler and random accelerations with thrust at least
            // thrustMin: the body rate bound |j| / f never exceeds the limit.
            ompl::control::ControlSamplerPtr sampler = f.csi->allocControlSampler();
            ompl::control::Control *control = f.csi->allocControl();
            std::mt19937_64 rng(5 + d);
            std::uniform_real_distribution<double> ua(-15.0, 15.0);
            double worst = 0.0;
            for (int i = 0; i < 20000; ++i)
            {
                sampler->sample(control);
                const Vector3d j = jerkOf(control, d);
                if (i % 4 == 0)  // a corner of the box, the largest |j|
                    setJerk(control, jmax * j.cwiseSign(), d);
                const Vector3d jj = jerkOf(control, d);
                Vector3d a(ua(rng), ua(rng), d == 3 ? ua(rng) : 0.0);
                double fThrust = (a - kGravity).norm();
                if (fThrust < problem.thrustMin)
                    continue;
                if (i % 8 == 0)  // the smallest thrust: thrustMin in 3D, gravity (a = 0) in planar flight
                {
                    a = d == 3 ? Vector3d(kGravity + problem.thrustMin * (a - kGravity).normalized())
                               : Vector3d::Zero();
                    fThrust = (a - kGravity).norm();
                }
                const double rate = jj.norm() / fThrust;
                worst = std::max(worst, rate / problem.rateMax);
                EXPECT_LE(rate, problem.rateMax * (1.0 + 1e-12));
            }
            // The check reached the largest rate the bounds allow: the limit itself in 3D; in planar flight the thrust
            // is at least g, so the bound is conservative there by thrustMin / g.
            const double tightest = d == 3 ? 1.0 : std::min(1.0, problem.thrustMin / kGravity.norm());
            EXPECT_NEAR(worst, tightest, 1e-9);
            f.csi->freeControl(control);
        }
    EXPECT_EQ(cirrt::jerkBound(3, 5.0, std::numeric_limits<double>::infinity()), 100.0);
    EXPECT_THROW(cirrt::jerkBound(3, 0.0, 20.0), ompl::Exception);
}

TEST(StockComponents, ControlSpaceInformationIsConfigured)
{
    Fixture f(openProblem(2));
    EXPECT_EQ(f.csi->getStateSpace(), f.setup.si->getStateSpace());
    EXPECT_EQ(f.csi->getControlSpace()->getDimension(), 2u);
    EXPECT_DOUBLE_EQ(f.csi->getPropagationStepSize(), 0.02);
    EXPECT_EQ(f.csi->getMinControlDuration(), 1u);
    EXPECT_EQ(f.csi->getMaxControlDuration(), 10u);
    EXPECT_TRUE(f.csi->isSetup());
    EXPECT_NE(dynamic_cast<const cirrt::MulticopterStateValidityChecker *>(f.csi->getStateValidityChecker().get()),
              nullptr);

    // The validity checker is the problem's: a state in collision with the walls of the tunnel is invalid.
    Fixture tunnel(cirrt::loadProblem(tunnelPath()));
    ScopedState s(tunnel.setup.space);
    s->setFromVectors(Vector3d(1.0, 2.0, 0.0), Vector3d::Zero(), Vector3d::Zero());
    s->setTime(0.0);
    EXPECT_TRUE(tunnel.csi->isValid(s.get()));
    s->position()[1] = 1.45;  // inside the bottom wall (radius 0.1)
    EXPECT_FALSE(tunnel.csi->isValid(s.get()));
    s->position()[1] = 2.0;
    s->setTime(tunnel.problem.timeHorizon + 0.1);  // after the horizon
    EXPECT_FALSE(tunnel.csi->isValid(s.get()));

    auto other = cirrt::makeControlSpaceInformation(f.setup, f.problem, 0.05, 2, 4);
    EXPECT_DOUBLE_EQ(other->getPropagationStepSize(), 0.05);
    EXPECT_EQ(other->getMinControlDuration(), 2u);
    EXPECT_EQ(other->getMaxControlDuration(), 4u);
    EXPECT_THROW(cirrt::makeControlSpaceInformation(f.setup, f.problem, 0.0), ompl::Exception);
    EXPECT_THROW(cirrt::makeControlSpaceInformation(f.setup, f.problem, 0.02, 5, 4), ompl::Exception);
    EXPECT_THROW(cirrt::makeControlSpaceInformation(f.setup, f.problem, 0.02, 0, 4), ompl::Exception);
}

TEST(StockComponents, GoalRegionProblemDefinition)
{
    Fixture f(openProblem(3));
    f.problem.start.velocity = Vector3d(0.5, 0.0, 0.0);
    for (const ompl::base::SpaceInformationPtr &si : {f.setup.si, ompl::base::SpaceInformationPtr(f.csi)})
    {
        const ompl::base::ProblemDefinitionPtr pdef = cirrt::makeGoalRegionProblemDefinition(si, f.problem);
        ASSERT_EQ(pdef->getStartStateCount(), 1u);
        const auto *start = pdef->getStartState(0)->as<State>();
        EXPECT_EQ(start->getTime(), 0.0);
        EXPECT_EQ(start->position3(), f.problem.start.position);
        EXPECT_EQ(start->velocity3(), f.problem.start.velocity);
        const auto goal = std::dynamic_pointer_cast<cirrt::MulticopterGoalRegion>(pdef->getGoal());
        ASSERT_TRUE(goal);
        EXPECT_EQ(goal->getThreshold(), 0.5);
        EXPECT_EQ(goal->getGoalState().position, f.problem.goal.position);
        ASSERT_TRUE(pdef->hasOptimizationObjective());
        EXPECT_NE(dynamic_cast<const cirrt::TrajectoryDurationObjective *>(pdef->getOptimizationObjective().get()),
                  nullptr);
    }
    // The threshold is the problem's (goal.threshold, default 0.5), or given.
    f.problem.goalThreshold = 0.7;
    auto pdef = cirrt::makeGoalRegionProblemDefinition(f.setup.si, f.problem);
    EXPECT_EQ(pdef->getGoal()->as<cirrt::MulticopterGoalRegion>()->getThreshold(), 0.7);
    pdef = cirrt::makeGoalRegionProblemDefinition(f.setup.si, f.problem, 0.2);
    EXPECT_EQ(pdef->getGoal()->as<cirrt::MulticopterGoalRegion>()->getThreshold(), 0.2);
    EXPECT_THROW(cirrt::makeGoalRegionProblemDefinition(f.setup.si, f.problem, -1.0), ompl::Exception);
}

TEST(StockComponents, ControlSSTSolvesTheTunnel)
{
    // The stock control-based SST with jerk as the control, on the tunnel, for 5000 iterations (about 0.5 s in a
    // release build). OMPL's RNG is seeded once by the test runner, so the run depends on the tests before it: only a
    // solution is required, exact or approximate (in 1 s it finds approximate ones, 3 to 4 in goal distance; see the
    // report of the change).
    Fixture f(cirrt::loadProblem(tunnelPath()));
    const ompl::base::ProblemDefinitionPtr pdef = cirrt::makeGoalRegionProblemDefinition(f.csi, f.problem);
    pdef->getOptimizationObjective()->setCostThreshold(pdef->getOptimizationObjective()->infiniteCost());
    ompl::base::PlannerPtr planner = std::make_shared<ompl::control::SST>(f.csi);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ompl::base::PlannerStatus status = planner->solve(iterationBudget(5000));
    ASSERT_TRUE(status == ompl::base::PlannerStatus::EXACT_SOLUTION ||
                status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION)
        << status.asString();
    const auto path = std::dynamic_pointer_cast<ompl::control::PathControl>(pdef->getSolutionPath());
    ASSERT_TRUE(path);
    ASSERT_GE(path->getStateCount(), 1u);
    const auto *goal = pdef->getGoal()->as<cirrt::MulticopterGoalRegion>();
    const ompl::base::State *last = path->getState(path->getStateCount() - 1);
    EXPECT_NEAR(goal->distanceGoal(last), pdef->getSolutionDifference() > 0.0 ? pdef->getSolutionDifference() : 0.0,
                1e-9);
    if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
    {
        EXPECT_TRUE(goal->isSatisfied(last));
    }
    // Every state valid, durations within the limits, and the times consistent with the durations.
    const double step = f.csi->getPropagationStepSize();
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
        EXPECT_TRUE(f.csi->isValid(path->getState(i))) << "state " << i;
    for (std::size_t i = 0; i < path->getControlCount(); ++i)
    {
        const double duration = path->getControlDuration(i);
        EXPECT_GE(duration, step * f.csi->getMinControlDuration() - 1e-12);
        EXPECT_LE(duration, step * f.csi->getMaxControlDuration() + 1e-12);
        EXPECT_NEAR(path->getState(i + 1)->as<State>()->getTime(), path->getState(i)->as<State>()->getTime() + duration,
                    1e-9);
        EXPECT_TRUE(withinControlBounds(f.csi, path->getControl(i)));
    }
    // Every propagation step along it is valid too.
    const ompl::geometric::PathGeometric dense = path->asGeometric();
    for (std::size_t i = 0; i < dense.getStateCount(); ++i)
        EXPECT_TRUE(f.csi->isValid(dense.getState(i))) << "propagated state " << i;
}

TEST(StockComponents, GeometricRRTstarSolvesTheTunnel)
{
    // The stock geometric RRT* on cirrt's space information (the minimum-jerk motion validator) with the goal region
    // and the minimum-time objective; it stops at its first exact solution (cost threshold infinity).
    Fixture f(cirrt::loadProblem(tunnelPath()));
    const ompl::base::ProblemDefinitionPtr pdef = cirrt::makeGoalRegionProblemDefinition(f.setup.si, f.problem);
    const ompl::base::OptimizationObjectivePtr objective = pdef->getOptimizationObjective();
    objective->setCostThreshold(objective->infiniteCost());
    ompl::base::PlannerPtr planner = std::make_shared<ompl::geometric::RRTstar>(f.setup.si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // at most 20000 iterations: it stops at its first solution, after 300 to 700 (depending on the RNG's state)
    const ompl::base::PlannerStatus status = planner->solve(ompl::base::plannerOrTerminationCondition(
        iterationBudget(20000), ompl::base::exactSolnPlannerTerminationCondition(pdef)));
    ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << status.asString();
    const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
    ASSERT_TRUE(path);
    ASSERT_GE(path->getStateCount(), 2u);
    EXPECT_EQ(path->getState(0)->as<State>()->getTime(), 0.0);
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
    {
        const ompl::base::State *a = path->getState(i), *b = path->getState(i + 1);
        EXPECT_GT(b->as<State>()->getTime(), a->as<State>()->getTime()) << "segment " << i;
        EXPECT_TRUE(f.setup.si->checkMotion(a, b)) << "segment " << i;
    }
    const ompl::base::State *last = path->getState(path->getStateCount() - 1);
    EXPECT_TRUE(pdef->getGoal()->isSatisfied(last));
    // The path cost under the objective is the trajectory duration.
    EXPECT_NEAR(path->cost(objective).value(), last->as<State>()->getTime(), 1e-9);
    EXPECT_LE(last->as<State>()->getTime(), f.problem.timeHorizon);
}
