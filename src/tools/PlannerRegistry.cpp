/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/tools/PlannerRegistry.h"

#include "cirrt/planners/CIRRTstar.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>

std::vector<std::string> cirrt::plannerNames()
{
    return {"cirrtstar", "cerrtstar"};
}

ompl::base::PlannerPtr cirrt::allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
{
    std::string key = name;
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
    if (key == "cirrtstar")
        return std::make_shared<CIRRTstar>(si, true);
    if (key == "cerrtstar")
        return std::make_shared<CIRRTstar>(si, false);
    std::string known;
    for (const auto &n : plannerNames())
        known += (known.empty() ? "" : ", ") + n;
    throw ompl::Exception("unknown planner '" + name + "' (known: " + known + ")");
}
