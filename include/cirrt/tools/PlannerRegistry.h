/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_TOOLS_PLANNER_REGISTRY_
#define CIRRT_TOOLS_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The planner names that problem files and the command-line tools accept, lower-case:
        "cirrtstar" (CIRRTstar, collision-inclusive) and "cerrtstar" (the same class with
        collision_inclusive = 0, the paper's collision-exclusive planner). */
    std::vector<std::string> plannerNames();

    /** \brief A new planner by name (case-insensitive). \throws ompl::Exception for an unknown name; the
        message lists the known ones. */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);
}  // namespace cirrt

#endif
