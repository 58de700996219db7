// Replanner: the problem with a new start, its planner entry set up and run within the budget.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/Replanner.h"

#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerRegistry.h"
#include "cirrt/setup/PlannerSetup.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Exception.h>

#include <cmath>

cirrt::Replanner::Replanner(const Problem &problem, const std::string &planner, double budget,
                            std::optional<std::uint64_t> iterations)
  : problem_(problem), budget_(budget), iterations_(iterations)
{
    if (!std::isfinite(budget) || budget <= 0.0)
        throw ompl::Exception("Replanner: the budget must be positive, got " + formatNumber(budget));
    entry_ = findPlannerEntry(problem, planner);
    const std::string type = resolvePlannerName(entry_.type);
    if (type != "cirrtstar" && type != "cerrtstar")
        throw ompl::Exception("Replanner: replanning uses CIRRTstar (cirrtstar or cerrtstar), not '" + planner + "'");
    makePlannerSetup(problem, entry_);  // the entry's parameters are checked now, not at the first replan
}

cirrt::ReplanResult cirrt::Replanner::plan(const KinematicState &start, std::uint_fast32_t seed) const
{
    ReplanResult result;
    Problem problem = problem_;
    problem.start = start;
    if (problem.dimension == 2)
    {
        problem.start.position.z() = 0.0;
        problem.start.velocity.z() = 0.0;
        problem.start.acceleration.z() = 0.0;
    }
    std::shared_ptr<PlannerSetup> setup;
    try
    {
        setup = std::make_shared<PlannerSetup>(makePlannerSetup(problem, entry_));
    }
    catch (const ompl::Exception &e)
    {
        result.reason = e.what();
        return result;
    }
    auto *planner = dynamic_cast<CIRRTstar *>(setup->planner.get());
    planner->setSeed(seed);
    // an iteration budget alone makes the replans the same on any machine (the simulated time still advances by
    // the budget); else the planner time
    if (iterations_)
        planner->setMaxIterations(*iterations_);
    planner->solve(iterations_ ? ompl::base::plannerNonTerminatingCondition()
                               : ompl::base::timedPlannerTerminationCondition(budget_));
    result.iterations = planner->getIterationCount();
    MulticopterTrajectoryPtr best = planner->getBestTrajectory();
    if (!best || best->getSegments().empty())
    {
        result.reason = "no solution within the budget";
        return result;
    }
    result.trajectory = best;  // it holds its space information
    return result;
}
