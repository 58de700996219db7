// plannerNames(), resolvePlannerName() and allocatePlanner(): the planners accepted by name.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SETUP_PLANNER_REGISTRY_
#define CIRRT_SETUP_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The planner names that problem files and the command-line tools accept: OMPL's benchmark names,
        lower-cased.

        - "cirrtstar" (CIRRTstar, collision-inclusive) and "cerrtstar" (the same class with
          collision_inclusive = 0, the paper's collision-exclusive planner);
        - geometric planners of OMPL 1.5.2 on the multicopter state space with its directed, time-ordered motion
          validator: "geometric_rrt", "geometric_rrtstar", "geometric_est", "geometric_kpiece1", "geometric_sst",
          "geometric_pdst". They grow one tree from the start, so every motion they check runs forward in time.
          Left out: bidirectional planners (RRTConnect, BKPIECE1, LBKPIECE1, SBL, BiEST, BiTRRT), which connect a
          goal tree by motions that would run backwards in time; roadmaps (PRM and its relatives, SPARS), which
          assume undirected edges; and FMT*, BFMT* and BIT*, which assume a symmetric cost;
        - control planners with jerk as the control: "control_rrt", "control_sst", "control_kpiece1",
          "control_est", "control_pdst". */
    std::vector<std::string> plannerNames();

    /** \brief The full name for \e name (case-insensitive): a full name, or a short one ("rrtstar", "sst")
        that only one planner has. \throws ompl::Exception for an unknown name, or an ambiguous one (the message
        lists the choices). */
    std::string resolvePlannerName(const std::string &name);

    /** \brief True for the control-based planners ("control_..."), which need an ompl::control::SpaceInformation. */
    bool isControlPlanner(const std::string &fullName);

    /** \brief A new planner by name (resolved as resolvePlannerName() does). Control planners need \e si to be an
        ompl::control::SpaceInformation. \throws ompl::Exception for an unknown or ambiguous name or a wrong
        space information. */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);
}  // namespace cirrt

#endif
