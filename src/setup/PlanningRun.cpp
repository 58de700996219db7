// solvePlanner()'s seeding, solve and result, planningBudget(), and PlanningRun's summary line.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/setup/PlanningRun.h"

#include "cirrt/planners/CIRRTstar.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

std::string cirrt::PlanningRun::status() const
{
    return solved ? "solved" : approximate ? "approximate" : "not_solved";
}

std::string cirrt::PlanningRun::summary(const std::string &problemName) const
{
    char line[512];
    std::snprintf(line, sizeof line, " planner=%s trajectory_time=%.6g jerk_cost=%.6g nodes=%zu collision_nodes=%zu "
                  "contacts=%zu", setup.logName.c_str(), trajectory ? trajectory->getDuration() : NAN,
                  trajectory ? trajectory->getJerkCost() : NAN, nodes, collisionNodes,
                  trajectory ? trajectory->getCollisions().size() : 0);
    return problemName + ": " + status() + line;
}

ompl::base::PlannerTerminationCondition cirrt::planningBudget(ompl::base::Planner &planner, double time,
                                                              std::optional<unsigned long> iterations)
{
    const ompl::base::PlannerTerminationCondition timed = ompl::base::timedPlannerTerminationCondition(time);
    if (auto *ours = dynamic_cast<CIRRTstar *>(&planner))
    {
        ours->setMaxIterations(iterations ? *iterations : 0);
        return timed;
    }
    if (!iterations)
        return timed;
    auto evaluations = std::make_shared<unsigned long>(0);
    const unsigned long n = *iterations;
    return ompl::base::plannerOrTerminationCondition(
        timed, ompl::base::PlannerTerminationCondition([evaluations, n] { return ++*evaluations > n; }));
}

cirrt::PlanningRun cirrt::solvePlanner(PlannerSetup setup, const ompl::base::PlannerTerminationCondition &ptc,
                                       std::optional<unsigned long> seed)
{
    PlanningRun run{std::move(setup), false, false, nullptr, nullptr, 0, 0};
    const ompl::base::PlannerPtr &planner = run.setup.planner;
    auto *ours = dynamic_cast<CIRRTstar *>(planner.get());
    if (ours != nullptr && seed)
        ours->setSeed(static_cast<std::uint_fast32_t>(*seed));  // as cirrt_benchmark's run with this seed
    planner->solve(ptc);
    const ompl::base::ProblemDefinitionPtr &pdef = run.setup.pdef;
    run.solved = pdef->hasExactSolution();
    run.approximate = !run.solved && pdef->hasApproximateSolution();
    if (ours != nullptr)
        run.trajectory = ours->getBestTrajectory();
    else if (pdef->hasSolution())
        run.trajectory = MulticopterTrajectory::fromPath(pdef->getSolutionPath());
    run.tree = std::make_shared<ompl::base::PlannerData>(run.setup.si);
    planner->getPlannerData(*run.tree);
    run.nodes = ours != nullptr ? ours->getNodeCount() : static_cast<std::size_t>(run.tree->numVertices());
    run.collisionNodes = ours != nullptr ? ours->getCollisionNodeCount() : 0;
    return run;
}
