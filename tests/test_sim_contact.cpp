// Contact calibration (cirrt::sim): the engine's impacts follow the seed paper's collision model (Sec. V-A).
// The restitution is measured here, independently of calibrateContact()'s own search, by dropping the caged
// vehicle onto a floor and throwing it at a wall under gravity at other speeds than the calibration's.
#include "cirrt/sim/ContactCalibration.h"
#include "cirrt/sim/SimulationModel.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <tuple>

namespace
{
    constexpr double kG = 9.81;
    constexpr double kKappa = 0.2;

    cirrt::VehicleParameters unpoweredVehicle()
    {
        cirrt::VehicleParameters vehicle;
        vehicle.thrustMin = 0.0;  // the collective may be 0 as well: nothing but the contact pushes
        return vehicle;
    }

    /** Simulates until the first contact of the cage has ended; returns the velocity at the last step before the
        contact began and the first step after it ended. */
    std::pair<Eigen::Vector3d, Eigen::Vector3d> firstImpact(cirrt::SimulationModel &sim)
    {
        Eigen::Vector3d before = sim.getVelocity();
        bool touched = false;
        for (int i = 0; i < 5000; ++i)
        {
            const Eigen::Vector3d previous = sim.getVelocity();
            sim.step();
            const bool touching = sim.getCageContactCount() > 0;
            if (touching && !touched)
                before = previous;
            if (touched && !touching)
                return {before, sim.getVelocity()};
            touched = touched || touching;
        }
        ADD_FAILURE() << "no complete impact within 5 s";
        return {before, before};
    }

    /** calibrateContact() for the vehicle without thrust, once per (e, kappa, time step) in a process */
    const cirrt::ContactCalibration &calibrated(double e, double kappa = kKappa, double dt = 1e-3)
    {
        static std::map<std::tuple<double, double, double>, cirrt::ContactCalibration> cache;
        const auto key = std::make_tuple(e, kappa, dt);
        auto found = cache.find(key);
        if (found == cache.end())
            found = cache.emplace(key, cirrt::calibrateContact(e, kappa, unpoweredVehicle(), {}, 3.0, dt)).first;
        return found->second;
    }

    class CalibratedRestitution : public ::testing::TestWithParam<double>
    {
    };
}  // namespace

TEST_P(CalibratedRestitution, CalibrationMatchesTheModelAtItsOwnImpact)
{
    const double e = GetParam();
    const auto &calibration = calibrated(e);
    std::cout << "e = " << e << ": damping " << calibration.parameters.damping << " (stiffness "
              << calibration.parameters.stiffness << ", impedance " << calibration.parameters.impedance
              << "), restitution residual " << calibration.restitutionResidual << ", friction "
              << calibration.parameters.friction << "\n";
    for (std::size_t i = 0; i < calibration.angles.size(); ++i)
        std::cout << "  incidence " << calibration.angles[i] * 180.0 / M_PI << " deg: |dv_t|/|v_n| engine "
                  << calibration.tangentialEngine[i] << ", kappa law " << calibration.tangentialModel[i] << "\n";
    EXPECT_NEAR(calibration.restitution, e, 1e-3);
    EXPECT_NEAR(calibration.restitutionResidual, calibration.restitution - e, 1e-12);
    ASSERT_EQ(calibration.angles.size(), 5u);
    // the law, computed here, and the engine's changes within the reported residual
    double worst = 0.0;
    for (std::size_t i = 0; i < calibration.angles.size(); ++i)
    {
        EXPECT_NEAR(calibration.tangentialModel[i], kKappa * (1.0 + e) * calibration.angles[i], 1e-12);
        worst = std::max(worst, std::abs(calibration.tangentialEngine[i] - calibration.tangentialModel[i]));
    }
    EXPECT_NEAR(calibration.tangentialResidual, worst, 1e-12);
    // within a quarter of the law's largest change (at 75 degrees), which is the error of no friction at all
    EXPECT_LT(calibration.tangentialResidual, 0.25 * calibration.tangentialModel.back());
    EXPECT_GE(calibration.parameters.friction, 0.0);
    EXPECT_LE(calibration.parameters.friction, 1.0);
    EXPECT_GT(calibration.parameters.damping, 0.0);
}

TEST_P(CalibratedRestitution, NormalDropOnAFloorGivesTheConfiguredRestitution)
{
    const double e = GetParam();
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("floor", {0, 0, -0.5}, {4, 4, 1}));

    // rotors off, dropped from 1 m: 4.4 m/s at the floor. Gravity acts through the 20 ms contact too and takes
    // up to 0.02 off e (at 2.4 m/s, a drop from 0.3 m, 0.05; in flight the rotors carry the weight, below), so
    // this drop runs at 0.25 ms, where where in a step the contact begins moves e by +-0.005 only. A normal
    // impact has no tangential motion: calibrated without friction (kappa = 0), which is faster.
    {
        const double dt = 2.5e-4, height = 1.0;
        const auto &calibration = calibrated(e, 0.0, dt);
        cirrt::SimulationModel sim(world, unpoweredVehicle(), calibration.parameters, kG, dt);
        sim.setVehicleState({0, 0, sim.getVehicle().cageRadius + height}, Eigen::Vector3d::Zero());
        const auto [before, after] = firstImpact(sim);
        EXPECT_NEAR(before.z(), -std::sqrt(2.0 * kG * height), 0.02) << "free fall";
        const double measured = -after.z() / before.z();
        std::cout << "e = " << e << ": drop from " << height << " m, rotors off, 0.25 ms: measured " << measured
                  << "\n";
        EXPECT_NEAR(measured, e, 0.03) << "drop from " << height << " m";
        EXPECT_NEAR(after.head<2>().norm(), 0.0, 1e-9);
    }

    // in flight, at 1 ms: the rotors hold the weight, the vehicle descends onto the floor at 2.4 m/s
    const auto &calibration = calibrated(e);
    cirrt::SimulationModel sim(world, unpoweredVehicle(), calibration.parameters, kG);
    const double quarter = sim.getVehicle().mass * kG / 4.0;
    sim.setVehicleState({0, 0, sim.getVehicle().cageRadius + 0.05}, {0, 0, -2.4});
    sim.setRotorThrusts({quarter, quarter, quarter, quarter});
    sim.setRotorCommands({quarter, quarter, quarter, quarter});
    const auto [before, after] = firstImpact(sim);
    EXPECT_NEAR(before.z(), -2.4, 1e-9);
    const double measured = -after.z() / before.z();
    std::cout << "e = " << e << ": descent at 2.4 m/s, thrust = weight, 1 ms: measured " << measured << "\n";
    EXPECT_NEAR(measured, e, 0.03) << "descent at 2.4 m/s in hover thrust";
}

TEST_P(CalibratedRestitution, ThrowAtAWallGivesTheConfiguredRestitution)
{
    const double e = GetParam();
    const auto &calibration = calibrated(e);
    cirrt::World world;
    world.addObstacle(cirrt::ConvexObstacle::box("wall", {0, 1.5, 0}, {4, 1, 4}));  // face at y = 1
    cirrt::SimulationModel sim(world, unpoweredVehicle(), calibration.parameters, kG);
    const double r = sim.getVehicle().cageRadius;
    for (double speed : {1.5, 5.0})
    {
        sim.reset();
        // 0.05 m at 5 m/s is 10 steps exactly: the contact would begin on a step boundary, at one end of the
        // engine's +-0.02 spread over where in a step it begins; half a step's travel more puts it mid-step
        sim.setVehicleState({0, 1.0 - r - 0.05 - 0.5e-3 * speed, 0}, {0, speed, 0});
        const auto [before, after] = firstImpact(sim);
        const double measured = -after.y() / before.y();
        std::cout << "e = " << e << ": throw at a wall at " << speed << " m/s: measured " << measured << "\n";
        EXPECT_NEAR(measured, e, 0.03) << "throw at " << speed << " m/s";
    }
    // at 45 degrees the tangential change is the one the calibration reports (its mean over where in a step the
    // contact begins; gravity is along the wall, not across the motion here)
    sim.reset();
    sim.setVehicleState({0, 1.0 - r - 0.05, 0}, {2.0, 2.0, 0});
    const auto [before, after] = firstImpact(sim);
    const double change = (before.x() - after.x()) / before.y();
    std::cout << "e = " << e << ": throw at 45 deg: |dv_t|/|v_n| " << change << ", calibration "
              << calibration.tangentialEngine[2] << ", kappa law " << calibration.tangentialModel[2] << "\n";
    EXPECT_NEAR(change, calibration.tangentialEngine[2], 0.03);
}

INSTANTIATE_TEST_SUITE_P(Sim, CalibratedRestitution, ::testing::Values(0.3, 0.43, 0.6));

TEST(SimContactCalibration, DampingFallsAsRestitutionGrows)
{
    const auto &low = calibrated(0.3, 0.0);
    const auto &high = calibrated(0.6, 0.0);
    EXPECT_GT(low.parameters.damping, high.parameters.damping);
}

TEST(SimContactCalibration, NoKappaNoFriction)
{
    const auto &calibration = calibrated(0.43, 0.0);
    EXPECT_EQ(calibration.parameters.friction, 0.0);
    // MuJoCo keeps a floor of 1e-5 on friction coefficients: a trace of tangential change remains
    for (double change : calibration.tangentialEngine)
        EXPECT_NEAR(change, 0.0, 1e-4);
}

TEST(SimContactCalibration, BadInputThrows)
{
    const auto vehicle = unpoweredVehicle();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double e : {0.0, 1.0, -0.2, nan})
        EXPECT_THROW(cirrt::calibrateContact(e, kKappa, vehicle), ompl::Exception) << e;
    EXPECT_THROW(cirrt::calibrateContact(0.43, -0.1, vehicle), ompl::Exception);
    EXPECT_THROW(cirrt::calibrateContact(0.43, kKappa, vehicle, {}, 0.0), ompl::Exception);
    EXPECT_THROW(cirrt::calibrateContact(0.43, kKappa, vehicle, {}, 3.0, 0.0), ompl::Exception);
    cirrt::ContactParameters soft;
    soft.stiffness = -1.0;
    EXPECT_THROW(cirrt::calibrateContact(0.43, kKappa, vehicle, soft), ompl::Exception);
    try
    {
        cirrt::calibrateContact(1.5, kKappa, vehicle);
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &error)
    {
        EXPECT_NE(std::string(error.what()).find("restitution e must be in (0, 1), got 1.5"), std::string::npos)
            << error.what();
    }
}
