// Flying plans in MuJoCo (cirrt::sim): the flat outputs against numerical differentiation, the mixer against the
// rotors' lever arms, the controller holding a hover and tracking a primitive, impacts sensed by the IMU when the
// engine has the contact, the reference re-timed at contacts, and the tunnel's collision-inclusive plan flown
// through its contact.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/sim/FlatOutputs.h"
#include "cirrt/sim/ImpactSensor.h"
#include "cirrt/sim/PlanReference.h"
#include "cirrt/sim/Replanner.h"
#include "cirrt/sim/SimulationOutput.h"
#include "cirrt/sim/SimulationModel.h"
#include "cirrt/sim/TrackingController.h"
#include "cirrt/sim/TrajectorySimulator.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <tuple>
#include <thread>

namespace
{
    constexpr double kG = 9.81;

    std::string config(const std::string &name)
    {
        return (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / name).string();
    }

    /** An open 3D problem: no obstacles, a 20 m box. */
    cirrt::Problem openProblem()
    {
        cirrt::Problem p;
        p.source = p.name = "open";
        p.world = std::make_shared<cirrt::World>();
        p.dimension = 3;
        p.volumeMin = Eigen::Vector3d::Constant(-10);
        p.volumeMax = Eigen::Vector3d::Constant(10);
        p.samplingMin = p.volumeMin;
        p.samplingMax = p.volumeMax;
        return p;
    }

    /** A trajectory of one primitive on the space of \e problem. */
    std::shared_ptr<cirrt::MulticopterTrajectory> onePrimitive(const cirrt::ProblemSetup &setup,
                                                               const cirrt::MinimumJerkPrimitive &primitive)
    {
        auto t = std::make_shared<cirrt::MulticopterTrajectory>(setup.si);
        t->append(0.0, primitive);
        return t;
    }

    /** The vehicle's true state, as the controller's estimate (no noise). */
    cirrt::VehicleEstimate trueEstimate(const cirrt::SimulationModel &sim)
    {
        cirrt::VehicleEstimate e;
        e.position = sim.getPosition();
        e.velocity = sim.getVelocity();
        e.attitude = sim.getAttitude().normalized().toRotationMatrix();
        e.bodyRates = sim.getBodyRates();
        return e;
    }

    cirrt::SimulationSettings nominal()
    {
        cirrt::SimulationSettings s;
        s.settleTime = 0.0;
        return s;
    }
}  // namespace

TEST(SimTracking, HoverHoldsPositionWithinACentimetreForFiveSeconds)
{
    cirrt::Problem problem = openProblem();
    problem.start.position = problem.goal.position = Eigen::Vector3d(1, -2, 3);
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const Eigen::Vector3d p(1, -2, 3), z = Eigen::Vector3d::Zero();
    const auto hover = onePrimitive(setup, cirrt::MinimumJerkPrimitive(p, z, z, p, z, z, 5.0));
    const cirrt::TrajectorySimulator sim(problem, hover, nominal());
    const cirrt::SimulationRun run = sim.run(1);
    ASSERT_TRUE(run.failure.empty()) << run.failure;
    ASSERT_GT(run.samples.size(), 2400u);
    double worst = 0.0;
    for (const auto &s : run.samples)
        worst = std::max(worst, (s.position - p).norm());
    EXPECT_LT(worst, 0.01);
    EXPECT_TRUE(run.reachedGoal);
    EXPECT_TRUE(run.contacts.empty());
    EXPECT_TRUE(run.sensedImpacts.empty());
}

TEST(SimTracking, CollisionFreePrimitiveIsTrackedWithinTwoCentimetresRms)
{
    cirrt::Problem problem = openProblem();
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const Eigen::Vector3d p0(0, 0, 1), p1(3, 1.5, 2);
    problem.start.position = p0;
    problem.goal.position = p1;
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const cirrt::MinimumJerkPrimitive primitive(p0, z, z, p1, z, z, 2.0);
    const auto plan = onePrimitive(setup, primitive);
    const cirrt::TrajectorySimulator sim(problem, plan, nominal());
    const cirrt::SimulationRun run = sim.run(1);
    ASSERT_TRUE(run.failure.empty()) << run.failure;
    // the error recomputed from the executed positions against the primitive itself
    double sum = 0.0, worst = 0.0;
    std::size_t n = 0;
    for (const auto &sample : run.samples)
        if (sample.time <= 2.0)
        {
            const double e = (sample.position - primitive.position(sample.time)).norm();
            sum += e * e;
            worst = std::max(worst, e);
            ++n;
        }
    ASSERT_GT(n, 900u);
    EXPECT_LT(std::sqrt(sum / n), 0.02);
    EXPECT_NEAR(std::sqrt(sum / n), run.rmsTrackingError, 1e-9);
    EXPECT_NEAR(worst, run.maxTrackingError, 1e-9);
    EXPECT_TRUE(run.sensedImpacts.empty());
}

TEST(SimTracking, TunnelPlanFliesThroughItsContact)
{
    const cirrt::Problem problem = cirrt::loadProblem(config("tunnel.cfg"));
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    auto planner = std::make_shared<cirrt::CIRRTstar>(setup.si);
    planner->setProblemDefinition(setup.pdef);
    planner->setSeed(1);
    planner->setPaper(true);  // (the paper's plan bounces off a wall; the refined one flies clear of it)
    planner->setup();
    planner->solve(ompl::base::PlannerTerminationCondition([&] { return planner->getIterationCount() >= 3000; }));
    const auto plan = planner->getBestTrajectory();
    ASSERT_TRUE(plan);
    ASSERT_FALSE(plan->getCollisions().empty());
    cirrt::SimulationSettings settings;
    const cirrt::TrajectorySimulator sim(problem, plan, settings);
    const cirrt::SimulationRun run = sim.run(1);
    ASSERT_TRUE(run.failure.empty()) << run.failure;
    EXPECT_TRUE(run.reachedGoal);
    ASSERT_FALSE(run.contacts.empty());
    EXPECT_NEAR(run.contacts[0].time, plan->getCollisions()[0].time, 0.03);
    EXPECT_LT((run.contacts[0].point - plan->getCollisions()[0].point).norm(), 0.05);
}

TEST(SimTracking, FlatOutputsAgreeWithTheAttitudeDifferentiatedNumerically)
{
    // along a primitive: the thrust is |a - g|, body z is along a - g, and the body rates are vee(R^T dR/dt) of
    // the attitude differentiated by central differences (zero-yaw-rate frames: the x and y rates only)
    const Eigen::Vector3d g(0, 0, -kG), z = Eigen::Vector3d::Zero();
    const cirrt::MinimumJerkPrimitive primitive({0, 0, 0}, {1, -0.5, 0.2}, {2, 1, -1}, {2, 1, 0.5}, z, z, 1.5);
    const double h = 1e-6;
    for (double t = 0.05; t < 1.5; t += 0.1)
    {
        const cirrt::FlatOutputs f = cirrt::flatOutputs(primitive.acceleration(t), primitive.jerk(t), g);
        EXPECT_NEAR(f.thrust, (primitive.acceleration(t) - g).norm(), 1e-12);
        EXPECT_LT((f.attitude.col(2) - (primitive.acceleration(t) - g).normalized()).norm(), 1e-12);
        EXPECT_LT((f.attitude.transpose() * f.attitude - Eigen::Matrix3d::Identity()).norm(), 1e-12);
        const Eigen::Matrix3d before = cirrt::flatOutputs(primitive.acceleration(t - h), primitive.jerk(t - h), g).attitude;
        const Eigen::Matrix3d after = cirrt::flatOutputs(primitive.acceleration(t + h), primitive.jerk(t + h), g).attitude;
        const Eigen::Matrix3d skew = f.attitude.transpose() * (after - before) / (2 * h);
        const Eigen::Vector2d numeric(skew(2, 1), skew(0, 2));
        EXPECT_LT((numeric - f.bodyRates.head<2>()).norm(), 1e-6 * (1 + numeric.norm())) << "t = " << t;
        // |(p, q)| is the exact rate of the feasibility test (math reference Sec. 2)
        EXPECT_NEAR(f.bodyRates.head<2>().norm(), primitive.bodyRate(t, g), 1e-9);
    }
}

TEST(SimTracking, AllocationGivesThrustAndMomentsOfTheLeverArmsAndKeepsThrustWhenSaturated)
{
    const cirrt::VehicleParameters v;
    const cirrt::TrackingController controller(v);
    const double a = v.armLength / std::sqrt(2.0);
    const double x[4] = {a, -a, -a, a}, y[4] = {a, a, -a, -a}, s[4] = {1, -1, 1, -1};
    const auto forward = [&](const std::array<double, 4> &f)
    {
        Eigen::Vector4d out = Eigen::Vector4d::Zero();
        for (int i = 0; i < 4; ++i)
            out += f[i] * Eigen::Vector4d(1, y[i], -x[i], s[i] * v.yawMomentRatio);  // r x (0, 0, f) and drag
        return out;
    };
    // unsaturated: exactly the requested thrust and moment
    const Eigen::Vector3d small(0.01, -0.02, 0.003);
    const Eigen::Vector4d got = forward(controller.allocate(3.0, small));
    EXPECT_LT((got - Eigen::Vector4d(3.0, small.x(), small.y(), small.z())).norm(), 1e-12);
    // a yaw moment far beyond the drag's authority: thrust and roll/pitch kept, yaw reduced, all in range
    const Eigen::Vector3d yawHeavy(0.02, 0.01, 5.0);
    const std::array<double, 4> f = controller.allocate(3.0, yawHeavy);
    const Eigen::Vector4d kept = forward(f);
    EXPECT_NEAR(kept[0], 3.0, 1e-12);
    EXPECT_NEAR(kept[1], 0.02, 1e-12);
    EXPECT_NEAR(kept[2], 0.01, 1e-12);
    EXPECT_GT(kept[3], 0.0);
    EXPECT_LT(kept[3], 5.0);
    for (double fi : f)
    {
        EXPECT_GE(fi, v.rotorThrustMin() - 1e-12);
        EXPECT_LE(fi, v.rotorThrustMax() + 1e-12);
    }
}

TEST(SimTracking, SpinningHoverKeepsItsTilt)
{
    // a contact's friction spins the caged vehicle about z; the attitude loop must keep the thrust axis (without
    // the spin compensation the tilt grows past 1 rad within a second at 10 rad/s)
    for (double spin : {5.0, 10.0})
    {
        const cirrt::VehicleParameters v;
        cirrt::SimulationModel sim(cirrt::World(), v, cirrt::ContactParameters{}, kG, 1e-3);
        const cirrt::TrackingController controller(v, cirrt::TrackingGains{}, kG);
        sim.setVehicleState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())), {0, 0, spin});
        const double hover = v.mass * kG / 4;
        sim.setRotorThrusts({hover, hover, hover, hover});
        double worstTilt = 0.0;
        for (int k = 0; k < 1500; ++k)
        {
            const cirrt::VehicleEstimate e = trueEstimate(sim);
            sim.setRotorCommands(controller.compute(cirrt::TrackingReference{}, e, false).rotorThrusts);
            sim.step();
            sim.step();
            if (k > 100)
                worstTilt = std::max(worstTilt, std::acos(std::min(1.0, e.attitude(2, 2))));
        }
        EXPECT_LT(worstTilt, 0.25) << "spin " << spin;
        EXPECT_LT(sim.getPosition().norm(), 0.1) << "spin " << spin;
    }
}

TEST(SimTracking, BoostedCollectiveKeepsTheMomentToStopAnImpactsSpin)
{
    const cirrt::VehicleParameters v;
    const cirrt::TrackingGains defaults;
    cirrt::TrackingGains none;
    none.boostThrustFraction = 0.0;
    // the body pitched 80 degrees, the reference a hover: the projected collective |g| cos 80 deg is below
    // thrustMin; boosted it is raised to boostThrustFraction * thrustMax, and so is the pitch moment the rotors can
    // give: 4 (a / sqrt 2) min(f, f_max - f) per rotor thrust f = m c / 4 (the lever arms of the X)
    cirrt::VehicleEstimate tilted;
    tilted.attitude = Eigen::AngleAxisd(80.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    tilted.bodyRates = {0.0, 17.0, 0.0};
    const cirrt::TrackingReference hover;
    const double a = v.armLength / std::sqrt(2.0);
    const auto pitchMoment = [&](const std::array<double, 4> &f) { return a * (-f[0] + f[1] + f[2] - f[3]); };
    for (const auto &[gains, boosted, collective] :
         {std::tuple{defaults, false, v.thrustMin}, std::tuple{defaults, true, 0.35 * v.thrustMax},
          std::tuple{none, true, v.thrustMin}})
    {
        const cirrt::ControlOutput out = cirrt::TrackingController(v, gains, kG).compute(hover, tilted, boosted);
        EXPECT_NEAR(out.thrust, collective, 1e-12) << boosted;
        const double each = v.mass * collective / 4.0;
        EXPECT_NEAR(std::abs(pitchMoment(out.rotorThrusts)), 4.0 * a * std::min(each, v.rotorThrustMax() - each),
                    1e-12);
    }
    // flown: a level hover spun at 17 rad/s about y (an impact's friction, make bench-flights' 3D hairpin), boosted
    // for 0.3 s as after a sensed impact: with the floor the tilt peaks lower and the hover is back
    const auto peakTilt = [&](const cirrt::TrackingGains &gains, double &finalTilt)
    {
        cirrt::SimulationModel sim(cirrt::World(), v, cirrt::ContactParameters{}, kG, 1e-3);
        const cirrt::TrackingController controller(v, gains, kG);
        sim.setVehicleState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                            {0.0, 17.0, 0.0});
        const double h = v.mass * kG / 4;
        sim.setRotorThrusts({h, h, h, h});
        double peak = 0.0;
        for (int k = 0; k < 750; ++k)
        {
            const cirrt::VehicleEstimate e = trueEstimate(sim);
            sim.setRotorCommands(controller.compute(hover, e, k < 150).rotorThrusts);
            sim.step();
            sim.step();
            finalTilt = std::acos(std::clamp(e.attitude(2, 2), -1.0, 1.0));
            peak = std::max(peak, finalTilt);
        }
        return peak;
    };
    double withFloor = 0.0, withoutFloor = 0.0;
    const double peakWith = peakTilt(defaults, withFloor), peakWithout = peakTilt(none, withoutFloor);
    std::cout << "peak tilt " << peakWith << " (final " << withFloor << "), without the floor " << peakWithout
              << " (final " << withoutFloor << ")\n";
    EXPECT_LT(peakWith, peakWithout - 0.1);
    EXPECT_LT(withFloor, 0.05);
    EXPECT_GT(withoutFloor, 0.5);  // still tilted over after 1.5 s
}

TEST(SimTracking, ImpactSensorSeesTheSpikeOfAWallContactAndNothingInFreeFlight)
{
    cirrt::ImpactSensor sensor(20.0, 0.05);
    // thrust only: no spike, however large the thrust
    for (int k = 0; k < 100; ++k)
        EXPECT_FALSE(sensor.update(k * 0.002, {0, 0, 25.0}, 25.0).spike);
    // the engine: the cage thrown at a wall at 1 m/s without gravity; the accelerometer is the body's
    // acceleration; the first spike comes within one control step of the engine's first contact
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("wall", {1.0, 0, 0}, {0.2, 4, 4}));
    cirrt::VehicleParameters v;
    v.thrustMin = 0.0;
    cirrt::SimulationModel sim(world, v, cirrt::ContactParameters{}, 0.0, 1e-3);
    sim.setVehicleState({0.5, 0, 0}, {1.0, 0, 0});
    cirrt::ImpactSensor wall(20.0, 0.05);
    double firstContact = -1, firstSpike = -1;
    int started = 0, ended = 0;
    for (int k = 0; k < 600; ++k)
    {
        const double t = sim.getTime();
        if (sim.getCageContactCount() > 0 && firstContact < 0)
            firstContact = t;
        if (k % 2 == 0)
        {
            const mjData *d = sim.getData();
            const cirrt::ImpactSensor::Reading r = wall.update(t, {d->qacc[0], d->qacc[1], d->qacc[2]}, 0.0);
            started += r.impactStarted ? 1 : 0;
            ended += r.impactEnded ? 1 : 0;
            if (r.spike && firstSpike < 0)
                firstSpike = t;
        }
        sim.step();
    }
    ASSERT_GT(firstContact, 0.0);
    EXPECT_GE(firstSpike, firstContact - 1e-9);
    EXPECT_LE(firstSpike, firstContact + 0.0045);
    EXPECT_EQ(started, 1);
    EXPECT_EQ(ended, 1);
}

TEST(SimTracking, ReferenceIsRetimedAtTheContactAndGivesUpWaitingAfterTheWindow)
{
    // a plan of two segments joined by a contact at t = 1: toward a wall at x = 1, and back
    const cirrt::Problem problem = cirrt::loadProblem(config("tunnel.cfg"));
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const cirrt::MinimumJerkPrimitive in({0, 0, 0}, z, z, {1, 0, 0}, {2, 0, 0}, z, 1.0);
    const cirrt::MinimumJerkPrimitive out({1, 0, 0}, {-0.8, 0, 0}, z, {0, 0, 0}, z, z, 2.0);
    cirrt::TrajectoryCollision contact;
    contact.time = 1.0;
    contact.point = {1.1, 0, 0};
    contact.normal = {-1, 0, 0};
    contact.before = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0), z};
    contact.after = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.8, 0, 0), z};
    auto plan = std::make_shared<cirrt::MulticopterTrajectory>(setup.si);
    plan->append(0.0, in, contact);
    plan->append(1.0, out);

    {
        // early: sensed at 0.95, the reference jumps to the post-collision state and runs 0.05 s ahead
        cirrt::PlanReference r(plan, 0.0, 0.15);
        EXPECT_NEAR(r.update(0.5).position.x(), in.position(0.5).x(), 1e-12);
        ASSERT_EQ(r.onContact(0.95), std::optional<std::size_t>(0));
        EXPECT_NEAR(r.update(0.95).velocity.x(), -0.8, 1e-12);
        EXPECT_NEAR(r.update(1.45).position.x(), out.position(0.5).x(), 1e-12);
        EXPECT_NEAR(r.endTime(), 2.95, 1e-12);
        EXPECT_FALSE(r.onContact(1.5));  // no planned contact left
    }
    {
        // late: past t = 1 the pre-collision polynomial continues until the contact comes at 1.1
        cirrt::PlanReference r(plan, 0.0, 0.15);
        EXPECT_NEAR(r.update(1.05).position.x(), in.position(1.05).x(), 1e-12);
        EXPECT_GT(r.update(1.05).velocity.x(), 1.0);
        ASSERT_TRUE(r.onContact(1.1));
        EXPECT_NEAR(r.update(1.1).velocity.x(), -0.8, 1e-12);
        EXPECT_NEAR(r.endTime(), 3.1, 1e-12);
    }
    {
        // never: after the window the post-collision segment as planned, without re-timing
        cirrt::PlanReference r(plan, 0.0, 0.15);
        EXPECT_GT(r.update(1.1).velocity.x(), 1.0);
        EXPECT_NEAR(r.update(1.2).position.x(), out.position(0.2).x(), 1e-12);
        EXPECT_FALSE(r.onContact(1.21));
        EXPECT_NEAR(r.endTime(), 3.0, 1e-12);
        // after the end: a hover at the final position
        const cirrt::TrackingReference end = r.update(3.5);
        EXPECT_NEAR(end.position.x(), 0.0, 1e-12);
        EXPECT_EQ(end.velocity.norm(), 0.0);
    }
}

TEST(SimTracking, BadSettingsThrow)
{
    cirrt::Problem problem = openProblem();
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const auto plan = onePrimitive(setup, cirrt::MinimumJerkPrimitive(z, z, z, {1, 0, 0}, z, z, 1.0));
    cirrt::SimulationSettings s;
    s.controlRate = 300;  // 1 ms does not divide 3.33 ms
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, plan, s), ompl::Exception);
    s = cirrt::SimulationSettings{};
    s.gains.boostFactor = 0.5;
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, plan, s), ompl::Exception);
    s = cirrt::SimulationSettings{};
    s.gains.boostThrustFraction = 1.5;
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, plan, s), ompl::Exception);
    s = cirrt::SimulationSettings{};
    s.perturbation.restitutionSpread = 1.5;
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, plan, s), ompl::Exception);
    s = cirrt::SimulationSettings{};
    s.replan = true;
    s.replanPlanner = "geometric_rrtstar";
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, plan, s), ompl::Exception);
    EXPECT_THROW(cirrt::TrajectorySimulator(problem, nullptr, cirrt::SimulationSettings{}), ompl::Exception);
    EXPECT_THROW(cirrt::ImpactSensor(0.0), ompl::Exception);
}

TEST(SimTracking, PercentilesInterpolateBetweenOrderStatistics)
{
    // NumPy's default (linear): for 1..10 the median is 5.5 and the 95th percentile 9 + 0.55 = 9.55
    const cirrt::Percentiles p = cirrt::percentiles({7, 3, 10, 1, 5, 9, 2, 8, 6, 4});
    EXPECT_DOUBLE_EQ(p.median, 5.5);
    EXPECT_NEAR(p.p95, 9.55, 1e-12);
    EXPECT_DOUBLE_EQ(cirrt::percentiles({2.0}).p95, 2.0);
    EXPECT_DOUBLE_EQ(cirrt::percentiles({}).median, 0.0);
}

TEST(SimTracking, ReplannerPlansFromAStateOrSaysWhyNot)
{
    const cirrt::Problem problem = cirrt::loadProblem(config("tunnel.cfg"));
    const cirrt::Replanner replanner(problem, "cirrtstar", 10.0, 2000);
    cirrt::KinematicState start;
    start.position = {3.0, 2.0, 0.0};
    start.velocity = {1.0, 0.5, 0.0};
    const cirrt::ReplanResult result = replanner.plan(start, 7);
    ASSERT_TRUE(result.trajectory) << result.reason;
    EXPECT_EQ(result.iterations, 2000u);
    EXPECT_LT((result.trajectory->stateAt(0.0).position - start.position).norm(), 1e-9);
    EXPECT_LT((result.trajectory->stateAt(0.0).velocity - start.velocity).norm(), 1e-9);
    EXPECT_LT((result.trajectory->stateAt(result.trajectory->getEndTime()).position - problem.goal.position).norm(),
              1e-6);
    // the same seed and iterations: the same plan
    EXPECT_EQ(replanner.plan(start, 7).trajectory->getDuration(), result.trajectory->getDuration());
    // inside the back wall: no plan, and the reason names the start
    start.position = {0.25, 2.0, 0.0};
    const cirrt::ReplanResult inside = replanner.plan(start, 7);
    EXPECT_FALSE(inside.trajectory);
    EXPECT_NE(inside.reason.find("start"), std::string::npos) << inside.reason;
}

TEST(SimTracking, RunsDependOnlyOnTheSeedAndMayRunInParallel)
{
    const cirrt::Problem problem = cirrt::loadProblem(config("gap.cfg"));
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const auto plan = onePrimitive(setup, cirrt::MinimumJerkPrimitive({1, 1, 0}, z, z, {3, 1.2, 0}, z, z, 2.0));
    cirrt::SimulationSettings settings = nominal();
    settings.perturb = true;
    const cirrt::TrajectorySimulator sim(problem, plan, settings);
    cirrt::SimulationRun a, b;
    std::thread first([&] { a = sim.run(11); });
    std::thread second([&] { b = sim.run(12); });
    first.join();
    second.join();
    const cirrt::SimulationRun again = sim.run(11);
    EXPECT_EQ(a.rmsTrackingError, again.rmsTrackingError);
    EXPECT_EQ(a.restitution, again.restitution);
    EXPECT_EQ(a.samples.back().position, again.samples.back().position);
    EXPECT_NE(a.restitution, b.restitution);  // another seed, other draws
}

TEST(SimTracking, AContactThatCannotBeCalibratedFailsTheRunNotTheProgram)
{
    cirrt::Problem problem = cirrt::loadProblem(config("gap.cfg"));
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const auto plan = onePrimitive(setup, cirrt::MinimumJerkPrimitive({1, 1, 0}, z, z, {1.5, 1, 0}, z, z, 1.0));
    problem.restitution = 0.048;  // calibrated; perturbed below about 0.042 it no longer can be
    cirrt::SimulationSettings settings = nominal();
    settings.perturb = true;
    const cirrt::TrajectorySimulator sim(problem, plan, settings);
    std::size_t failed = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
    {
        const cirrt::SimulationRun run = sim.run(seed);
        if (!run.failure.empty())
        {
            ++failed;
            EXPECT_NE(run.failure.find("restitution"), std::string::npos) << run.failure;
            EXPECT_FALSE(run.success());
        }
    }
    EXPECT_GT(failed, 0u);
}
