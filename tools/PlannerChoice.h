/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// What cirrt_plan and cirrt_simulate share beyond CommandLine.h: --planner's lower-casing and the --time and
// --iterations budget (the planner a name means in a problem file is cirrt::findPlannerEntry()).

#ifndef CIRRT_TOOLS_PLANNER_CHOICE_
#define CIRRT_TOOLS_PLANNER_CHOICE_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"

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
