// SimulationModel (cirrt::sim): the MJCF written from a World and the vehicle, checked in the engine: the
// obstacles stand where the World has them (a cage comes to rest on each), the vehicle has its mass, inertia and
// rotor ranges, the rotors follow their first-order response, and thrust equal to weight holds a hover.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/sim/SimulationModel.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <ompl/util/Exception.h>

#include <array>
#include <cmath>
#include <limits>

namespace
{
    constexpr double kG = 9.81;

    /** Lowers the cage onto whatever is below (x, y) from \e drop above \e top and lets it settle for 1 s. */
    double restingHeight(const cirrt::World &world, double x, double y, double top, double drop = 0.01)
    {
        cirrt::VehicleParameters vehicle;
        vehicle.thrustMin = 0.0;
        cirrt::ContactParameters contact;
        contact.damping = 300.0;  // well damped: settles quickly
        cirrt::SimulationModel sim(world, vehicle, contact, kG);
        sim.setVehicleState({x, y, top + vehicle.cageRadius + drop}, Eigen::Vector3d::Zero());
        for (int i = 0; i < 1000; ++i)
            sim.step();
        EXPECT_LT(std::abs(sim.getVelocity().z()), 1e-3);  // at rest vertically (on a sphere it may roll off)
        EXPECT_GT(sim.getCageContactCount(), 0);
        return sim.getPosition().z() - vehicle.cageRadius;
    }

    // static penetration of a resting contact: g / (impedance stiffness) = 0.5 mm with the defaults
    constexpr double kRestTolerance = 2e-3;
}  // namespace

TEST(SimModel, BoxSphereAndHullStandWhereTheWorldHasThem)
{
    {
        cirrt::World world;
        world.addObstacle(cirrt::ConvexObstacle::box("floor", {0.3, -0.2, -0.25}, {2, 2, 0.5}));
        EXPECT_NEAR(restingHeight(world, 0.3, -0.2, 0.0), 0.0, kRestTolerance);
    }
    {
        // a 0.4 m thick slab turned up on its side (roll 90 deg): its top is 1 m above its centre, not 0.2 m
        cirrt::World world;
        world.addObstacle(cirrt::ConvexObstacle::box("slab", {0, 0, -1}, {1, 2, 0.4}, {M_PI / 2, 0, 0}));
        EXPECT_NEAR(restingHeight(world, 0, 0, 0.0), 0.0, kRestTolerance);
    }
    {
        cirrt::World world;
        world.addObstacle(cirrt::ConvexObstacle::sphere("ball", {1, 1, 0.5}, 0.5));
        EXPECT_NEAR(restingHeight(world, 1, 1, 1.0), 1.0, kRestTolerance);
    }
    {
        // a triangular prism whose centroid is away from the origin: MuJoCo recentres meshes, the geom must not
        // move
        cirrt::World world;
        world.addObstacle(cirrt::ConvexObstacle::hull(
            "prism", {{0, 0, -1}, {2, 0, -1}, {0, 2, -1}, {0, 0, 0.25}, {2, 0, 0.25}, {0, 2, 0.25}}));
        EXPECT_NEAR(restingHeight(world, 0.5, 0.5, 0.25), 0.25, kRestTolerance);
    }
}

TEST(SimModel, VehicleHasItsMassInertiaAndRotorRanges)
{
    cirrt::VehicleParameters vehicle;
    vehicle.thrustMin = 2.0;
    vehicle.thrustMax = 24.0;
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("a", {5, 0, 0}, {1, 1, 1}));
    world.addObstacle(cirrt::ConvexObstacle::sphere("b", {-5, 0, 0}, 1));
    const cirrt::SimulationModel sim(world, vehicle, {}, kG);
    const mjModel *m = sim.getModel();
    EXPECT_EQ(m->ngeom, 3);
    EXPECT_EQ(m->nu, 4);
    EXPECT_EQ(m->na, 4);
    EXPECT_NEAR(m->opt.gravity[2], -kG, 1e-12);
    EXPECT_NEAR(m->opt.timestep, 1e-3, 1e-15);
    const int body = mj_name2id(m, mjOBJ_BODY, "vehicle");
    ASSERT_GE(body, 0);
    EXPECT_NEAR(m->body_mass[body], 0.3, 1e-12);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(m->body_inertia[3 * body + i], vehicle.inertia[i], 1e-12);
    EXPECT_NEAR(m->geom_size[3 * sim.getCageGeom()], vehicle.cageRadius, 1e-12);
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_EQ(m->actuator_ctrlrange[2 * i], 0.0);  // idle
        EXPECT_NEAR(m->actuator_ctrlrange[2 * i + 1], 0.3 * 24.0 / 4.0, 1e-12);
        // rotor sites at the arm length in the body's x-y plane
        const int site = m->actuator_trnid[2 * i];
        EXPECT_NEAR(std::hypot(m->site_pos[3 * site], m->site_pos[3 * site + 1]), vehicle.armLength, 1e-12);
        EXPECT_NEAR(m->site_pos[3 * site + 2], 0.0, 1e-12);
    }
}

TEST(SimModel, CageRadiusFromTheProblemOrTheDefaultForAPointVehicle)
{
    cirrt::Problem problem;
    problem.vehicleRadius = 0.0;
    problem.thrustMin = 3.0;
    problem.thrustMax = 25.0;
    auto vehicle = cirrt::VehicleParameters::fromProblem(problem);
    EXPECT_EQ(vehicle.cageRadius, cirrt::VehicleParameters::kDefaultCageRadius);
    EXPECT_EQ(vehicle.thrustMin, 3.0);
    EXPECT_EQ(vehicle.thrustMax, 25.0);
    problem.vehicleRadius = 0.25;
    vehicle = cirrt::VehicleParameters::fromProblem(problem);
    EXPECT_EQ(vehicle.cageRadius, 0.25);
}

TEST(SimModel, RotorsFollowAFirstOrderResponseAndSaturate)
{
    cirrt::World world;
    cirrt::VehicleParameters vehicle;
    vehicle.thrustMin = 0.0;
    cirrt::SimulationModel sim(world, vehicle, {}, 0.0);
    const double command = 0.5;  // N, inside [0, 2.25]
    sim.setRotorCommands({command, command, command, 10.0});
    const int steps = static_cast<int>(std::lround(vehicle.motorTimeConstant / sim.getTimestep()));
    for (int i = 0; i < steps; ++i)
        sim.step();
    // after one time constant: 1 - 1/e of the step (Euler's discretisation is within 1 % of it)
    EXPECT_NEAR(sim.getRotorThrusts()[0], command * (1.0 - std::exp(-1.0)), 0.01 * command);
    for (int i = 0; i < 20 * steps; ++i)
        sim.step();
    EXPECT_NEAR(sim.getRotorThrusts()[1], command, 1e-6);
    // the fourth was commanded beyond its range: it settles at the maximum, mass thrustMax / 4
    EXPECT_NEAR(sim.getRotorThrusts()[3], vehicle.rotorThrustMax(), 1e-6);
}

TEST(SimModel, ThrustEqualToWeightHoldsAHover)
{
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("floor", {0, 0, -0.5}, {4, 4, 1}));
    cirrt::VehicleParameters vehicle;
    cirrt::SimulationModel sim(world, vehicle, {}, kG);
    const double quarter = vehicle.mass * kG / 4.0;
    const Eigen::Vector3d start(0.2, -0.1, 1.0);
    sim.setVehicleState(start, Eigen::Vector3d::Zero());
    sim.setRotorThrusts({quarter, quarter, quarter, quarter});
    sim.setRotorCommands({quarter, quarter, quarter, quarter});
    for (int i = 0; i < 5000; ++i)
        sim.step();
    EXPECT_NEAR(sim.getTime(), 5.0, 1e-9);
    EXPECT_LT((sim.getPosition() - start).norm(), 0.01);
    EXPECT_LT(sim.getBodyRates().norm(), 1e-6);
    EXPECT_NEAR(sim.getAttitude().angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-6);

    // and 10 % less thrust sinks it as a falling mass: z = z0 - (0.1 g) t^2 / 2 over 0.5 s
    sim.reset();
    sim.setVehicleState(start, Eigen::Vector3d::Zero());
    sim.setRotorThrusts({0.9 * quarter, 0.9 * quarter, 0.9 * quarter, 0.9 * quarter});
    sim.setRotorCommands({0.9 * quarter, 0.9 * quarter, 0.9 * quarter, 0.9 * quarter});
    for (int i = 0; i < 500; ++i)
        sim.step();
    EXPECT_NEAR(sim.getPosition().z(), start.z() - 0.5 * 0.1 * kG * 0.25, 2e-3);
}

TEST(SimModel, DifferentialThrustGivesTheMomentsOfItsLeverArms)
{
    // From a hover, extra thrust dT on one rotor at (x, y) = (+-a, +-a), a = arm / sqrt(2), gives the body the
    // moment r x F = (y dT, -x dT, 0) plus a yaw moment of +-k dT (alternating between neighbouring rotors), and
    // the angular acceleration I^-1 tau (Euler's equations at rest: no gyroscopic term); the extra thrust lifts the
    // body with dT / m. Measured after 20 steps of 1 ms from rest: omega = alpha t to within the small rotation.
    cirrt::World world;
    const cirrt::VehicleParameters vehicle;
    const double a = vehicle.armLength / std::sqrt(2.0), k = vehicle.yawMomentRatio, dT = 0.05;
    const double quarter = vehicle.mass * kG / 4.0, t = 0.02;
    const double x[4] = {a, -a, -a, a}, y[4] = {a, a, -a, -a};
    double yaw[4];
    for (int i = 0; i < 4; ++i)
    {
        cirrt::SimulationModel sim(world, vehicle, {}, kG);
        sim.setVehicleState({0, 0, 1}, Eigen::Vector3d::Zero());
        std::array<double, 4> thrusts{quarter, quarter, quarter, quarter};
        thrusts[i] += dT;
        sim.setRotorThrusts(thrusts);
        sim.setRotorCommands(thrusts);
        for (int n = 0; n < 20; ++n)
            sim.step();
        const Eigen::Vector3d rates = sim.getBodyRates();
        EXPECT_NEAR(rates.x(), y[i] * dT / vehicle.inertia.x() * t, 0.02 * a * dT / vehicle.inertia.x() * t)
            << "rotor " << i;
        EXPECT_NEAR(rates.y(), -x[i] * dT / vehicle.inertia.y() * t, 0.02 * a * dT / vehicle.inertia.y() * t)
            << "rotor " << i;
        EXPECT_NEAR(std::abs(rates.z()), k * dT / vehicle.inertia.z() * t, 0.02 * k * dT / vehicle.inertia.z() * t)
            << "rotor " << i;
        yaw[i] = rates.z();
        EXPECT_NEAR(sim.getVelocity().z(), dT / vehicle.mass * t, 0.02 * dT / vehicle.mass * t) << "rotor " << i;
    }
    // neighbours turn the body the opposite ways, diagonal rotors the same way: with equal thrusts, no yaw
    EXPECT_LT(yaw[0] * yaw[1], 0.0);
    EXPECT_GT(yaw[0] * yaw[2], 0.0);
    EXPECT_LT(yaw[1] * yaw[2], 0.0);
    EXPECT_GT(yaw[1] * yaw[3], 0.0);
}

TEST(SimModel, MjcfIsTextTheModelWasLoadedFrom)
{
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("a", {5, 0, 0}, {1, 1, 1}));
    const cirrt::SimulationModel sim(world, {}, {}, kG);
    const std::string &mjcf = sim.getMjcf();
    EXPECT_NE(mjcf.find("<mujoco"), std::string::npos);
    EXPECT_NE(mjcf.find("solref=\"-20000 -80\""), std::string::npos);
    EXPECT_NE(mjcf.find("dyntype=\"filter\""), std::string::npos);
}

TEST(SimModel, BadInputThrows)
{
    cirrt::World world;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    cirrt::VehicleParameters vehicle;
    vehicle.mass = -1.0;
    EXPECT_THROW(cirrt::SimulationModel(world, vehicle, {}), ompl::Exception);
    vehicle = {};
    vehicle.thrustMin = 30.0;
    vehicle.thrustMax = 20.0;
    EXPECT_THROW(cirrt::SimulationModel(world, vehicle, {}), ompl::Exception);
    vehicle = {};
    vehicle.inertia = {1e-3, 1e-3, 5e-3};
    EXPECT_THROW(cirrt::SimulationModel(world, vehicle, {}), ompl::Exception);
    cirrt::ContactParameters contact;
    contact.impedance = 1.0;
    EXPECT_THROW(cirrt::SimulationModel(world, {}, contact), ompl::Exception);
    EXPECT_THROW(cirrt::SimulationModel(world, {}, {}, -1.0), ompl::Exception);
    EXPECT_THROW(cirrt::SimulationModel(world, {}, {}, kG, 0.0), ompl::Exception);
    cirrt::SimulationModel sim(world, {}, {}, kG);
    EXPECT_THROW(sim.setVehicleState({nan, 0, 0}, Eigen::Vector3d::Zero()), ompl::Exception);
    EXPECT_THROW(sim.setRotorCommands({0, nan, 0, 0}), ompl::Exception);
    try
    {
        cirrt::VehicleParameters light;
        light.mass = 0.0;
        cirrt::SimulationModel(world, light, {});
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &error)
    {
        EXPECT_NE(std::string(error.what()).find("mass must be positive"), std::string::npos) << error.what();
    }
}
