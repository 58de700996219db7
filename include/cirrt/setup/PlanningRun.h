// PlanningRun, planningBudget() and solvePlanner(): one planning run of a problem file and its result.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SETUP_PLANNING_RUN_
#define CIRRT_SETUP_PLANNING_RUN_

#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/setup/PlannerSetup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace cirrt
{
    /** \brief One planning run of a problem file's planner and what it gives: the figures cirrt_plan prints and
        what its --json, --csv and --plot write. The command line (tools/cirrt_plan) and the Python package both
        run plans through solvePlanner(), so the same problem, planner, seed and budget give the same plan. */
    struct PlanningRun
    {
        /** \brief The planner and everything it ran on. */
        PlannerSetup setup;
        /** \brief An exact solution (CIRRTstar: the goal region reached; OMPL's planners: within goal.threshold). */
        bool solved{false};
        /** \brief Only an approximate solution. */
        bool approximate{false};
        /** \brief The best trajectory (CIRRTstar's, or the solution path of another planner as a trajectory); null
            without one. */
        std::shared_ptr<const MulticopterTrajectory> trajectory;
        /** \brief The planner's tree (ompl::base::Planner::getPlannerData()). */
        std::shared_ptr<ompl::base::PlannerData> tree;
        /** \brief Tree size: CIRRTstar's node count, else the planner data's vertex count. */
        std::size_t nodes{0};
        /** \brief CIRRTstar's collision nodes (0 for other planners). */
        std::size_t collisionNodes{0};

        /** \brief "solved", "approximate" or "not_solved". */
        std::string status() const;

        /** \brief The summary line cirrt_plan prints (without the newline):
            <tt>tunnel: solved planner=CIRRTstar trajectory_time=3.58 jerk_cost=... nodes=... collision_nodes=...
            contacts=1</tt> (numbers with 6 significant digits, nan without a trajectory). */
        std::string summary(const std::string &problemName) const;
    };

    /** \brief The budget of a planning run: \e time seconds, or \e iterations iterations as well when given,
        whichever comes first. CIRRTstar counts its own iterations, over all its threads (CIRRTstar::setMaxIterations(),
        set here to \e iterations, or to no limit without it), so that with a seed its
        plan does not depend on the machine's speed; OMPL's planners evaluate the condition once per iteration. */
    ompl::base::PlannerTerminationCondition planningBudget(ompl::base::Planner &planner, double time,
                                                           std::optional<unsigned long> iterations);

    /** \brief Seed \e setup's planner when it is a CIRRTstar (its own generator), run it until \e ptc, and collect
        the result. \throws whatever the planner throws for values the checks let through. */
    PlanningRun solvePlanner(PlannerSetup setup, const ompl::base::PlannerTerminationCondition &ptc,
                             std::optional<unsigned long> seed = std::nullopt);
}  // namespace cirrt

#endif
