// Flying plans in MuJoCo (cirrt::sim): the flat outputs against numerical differentiation, the mixer against the
// rotors' lever arms, the controller holding a hover and tracking a primitive, impacts sensed by the IMU when the
// engine has the contact, the reference re-timed at contacts, and the tunnel's collision-inclusive plan flown
// through its contact.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/sim/FlatOutputs.h"
#include "cirrt/sim/PlanReference.h"
#include "cirrt/sim/TrackingController.h"
#include "cirrt/sim/TrajectorySimulator.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <filesystem>
#include <random>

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
    std::cout << "rms " << run.rmsTrackingError << " max " << run.maxTrackingError << "\n";
    EXPECT_LT(run.rmsTrackingError, 0.02);
    EXPECT_TRUE(run.sensedImpacts.empty());
}

TEST(SimTracking, TunnelPlanFliesThroughItsContact)
{
    const cirrt::Problem problem = cirrt::loadProblem(config("tunnel.cfg"));
    const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
    auto planner = std::make_shared<cirrt::CIRRTstar>(setup.si);
    planner->setProblemDefinition(setup.pdef);
    planner->setSeed(1);
    planner->setup();
    planner->solve(ompl::base::PlannerTerminationCondition([&] { return planner->getIterationCount() >= 3000; }));
    const auto plan = planner->getBestTrajectory();
    ASSERT_TRUE(plan);
    ASSERT_FALSE(plan->getCollisions().empty());
    cirrt::SimulationSettings settings;
    const cirrt::TrajectorySimulator sim(problem, plan, settings);
    const cirrt::SimulationRun run = sim.run(1);
    std::cout << "plan " << plan->getDuration() << " s, contacts " << plan->getCollisions().size() << " first at "
              << plan->getCollisions()[0].time << " point " << plan->getCollisions()[0].point.transpose() << "\n";
    for (const auto &c : run.contacts)
        std::cout << "contact " << c.time << " point " << c.point.transpose() << " vn " << c.normalSpeed
                  << " sensed " << (c.sensedTime ? *c.sensedTime : -1) << "\n";
    std::cout << "reached " << run.reachedGoal << " err " << run.finalPositionError << " rms "
              << run.rmsTrackingError << " max " << run.maxTrackingError << " " << run.failure << "\n";
    if (std::getenv("CIRRT_DEBUG"))
        for (std::size_t i = 0; i < run.samples.size(); i += 10)
        {
            const auto &s = run.samples[i];
            std::cout << s.time << " p " << s.position.transpose() << " ref " << s.reference.transpose() << " w "
                      << s.bodyRates.transpose() << " q " << s.attitude.coeffs().transpose() << " T " << s.thrust
                      << " b " << s.boosted << "\n";
        }
    ASSERT_TRUE(run.failure.empty()) << run.failure;
    EXPECT_TRUE(run.reachedGoal);
    ASSERT_FALSE(run.contacts.empty());
    EXPECT_NEAR(run.contacts[0].time, plan->getCollisions()[0].time, 0.03);
    EXPECT_LT((run.contacts[0].point - plan->getCollisions()[0].point).norm(), 0.05);
}
