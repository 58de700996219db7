/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// The planner a tool's --planner NAME means in a problem file, and its --time and --iterations budget: shared by
// cirrt_plan and cirrt_simulate.

#ifndef CIRRT_TOOLS_PLANNER_CHOICE_
#define CIRRT_TOOLS_PLANNER_CHOICE_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/PlannerRegistry.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace cirrt_tools
{
    inline std::string lower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    /** \brief The problem file's entry of planner \e name (lower case): the entry whose name (`type.name`) is
        \e name, else the first entry of that type, else an entry of just the type (the planner's defaults).
        \throws ompl::Exception for an unknown or ambiguous planner name. */
    inline cirrt::PlannerEntry plannerEntry(const cirrt::Problem &problem, const std::string &name)
    {
        for (const auto &e : problem.planners)
            if (!e.name.empty() && lower(e.name) == name)
                return e;
        const std::string type = cirrt::resolvePlannerName(name);
        for (const auto &e : problem.planners)
        {
            std::string t;
            try
            {
                t = cirrt::resolvePlannerName(e.type);
            }
            catch (const ompl::Exception &)
            {
                continue;  // another planner's problem; not ours to judge here
            }
            if (t == type)
                return e;
        }
        cirrt::PlannerEntry entry;
        entry.type = type;
        return entry;
    }

    /** \brief \e time seconds, or \e iterations iterations when given (whichever comes first): CIRRTstar counts its
        own, OMPL's planners evaluate the condition once per iteration. */
    inline ompl::base::PlannerTerminationCondition terminationCondition(const ompl::base::Planner &planner, double time,
                                                                 std::optional<unsigned long> iterations)
    {
        const ompl::base::PlannerTerminationCondition timed = ompl::base::timedPlannerTerminationCondition(time);
        if (!iterations)
            return timed;
        if (const auto *ours = dynamic_cast<const cirrt::CIRRTstar *>(&planner))
        {
            const std::uint64_t last = ours->getIterationCount() + *iterations;
            return ompl::base::plannerOrTerminationCondition(
                timed, ompl::base::PlannerTerminationCondition([ours, last]
                                                               { return ours->getIterationCount() >= last; }));
        }
        auto evaluations = std::make_shared<unsigned long>(0);
        const unsigned long n = *iterations;
        return ompl::base::plannerOrTerminationCondition(
            timed, ompl::base::PlannerTerminationCondition([evaluations, n] { return ++*evaluations > n; }));
    }

}  // namespace cirrt_tools

#endif
