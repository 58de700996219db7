// PlannerSetup and makePlannerSetup(): a problem file's planner entry, built and set up; entry lookup.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SETUP_PLANNER_SETUP_
#define CIRRT_SETUP_PLANNER_SETUP_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/ProblemSetup.h"

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace cirrt
{
    /** \brief A planner of a problem file with everything it runs on. */
    struct PlannerSetup
    {
        /** \brief The planner's registry name ("cirrtstar", "geometric_rrtstar", "control_sst", ...). */
        std::string type;
        ProblemSetup setup;
        /** \brief setup.si for CIRRTstar and the geometric planners, makeControlSpaceInformation() for the
            control planners. */
        ompl::base::SpaceInformationPtr si;
        /** \brief makeGoalRegionProblemDefinition() with the problem's goal.threshold: the same start, goal and
            minimum-time objective for every planner (CIRRTstar reaches the goal state exactly). */
        ompl::base::ProblemDefinitionPtr pdef;
        /** \brief The planner with the entry's parameters and name applied, its problem definition set, set up. */
        ompl::base::PlannerPtr planner;
        /** \brief Its name in benchmark logs: OMPL's ("geometric_RRTstar", "control_SST"), or CIRRTstar's
            name, or the entry's `type.name`. */
        std::string logName;
    };

    /** \brief Build the planner of \e entry (of \e problem's [planner] section, or made up with just a type) and
        everything it runs on. \throws ompl::Exception naming the problem file and line for an unknown or
        ambiguous planner name, an unknown parameter or a bad value (with the reason the planner's setter gave:
        OMPL's setParam() only logs it, so while the parameters are set OMPL's output handler is replaced by one
        that keeps the last warning, one call at a time; other threads' OMPL warnings in that moment are not
        printed). */
    PlannerSetup makePlannerSetup(const Problem &problem, const PlannerEntry &entry);

    /** \brief The entry of \e problem's [planner] section a tool's <tt>--planner NAME</tt> means (case-insensitive):
        the entry whose name (<tt>type.name</tt>) is \e name, else the first entry of the planner \e name resolves
        to (resolvePlannerName()), else an entry of just that type (the planner's defaults).
        \throws ompl::Exception for an unknown or ambiguous planner name. */
    PlannerEntry findPlannerEntry(const Problem &problem, const std::string &name);

    /** \brief Parameter \e name of \e entry becomes \e value, given outside the problem file (line 0): the file's
        value is replaced, or the parameter added. */
    void setPlannerParameter(PlannerEntry &entry, const std::string &name, const std::string &value);

    /** \brief The same on the entry of \e problem that findPlannerEntry() gives for \e planner (added to the
        problem when the file has none), so that every later findPlannerEntry() sees it. */
    void setPlannerParameter(Problem &problem, const std::string &planner, const std::string &name,
                             const std::string &value);

    /** \brief Check the planner entries of \e problem (names and parameters) without running them; returns the
        name each gets in the log. \throws ompl::Exception naming the file and line of the first bad entry. */
    std::vector<std::string> checkPlannerEntries(const Problem &problem);

}  // namespace cirrt

#endif
