// The planner table (CIRRTstar, CERRTstar, OMPL's geometric and control planners), lookup, allocation.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/setup/PlannerRegistry.h"

#include "cirrt/planners/CIRRTstar.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <utility>

namespace
{
    using Allocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

    template <typename P>
    Allocator geometric()
    {
        return [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
    }

    template <typename P>
    Allocator control()
    {
        return [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
        {
            auto csi = std::dynamic_pointer_cast<ompl::control::SpaceInformation>(si);
            if (!csi)
                throw ompl::Exception("control planners need an ompl::control::SpaceInformation");
            return std::make_shared<P>(csi);
        };
    }

    const std::vector<std::pair<std::string, Allocator>> &registry()
    {
        static const std::vector<std::pair<std::string, Allocator>> planners = {
            {"cirrtstar", [](const ompl::base::SpaceInformationPtr &si)
             { return std::make_shared<cirrt::CIRRTstar>(si, true); }},
            {"cerrtstar", [](const ompl::base::SpaceInformationPtr &si)
             { return std::make_shared<cirrt::CIRRTstar>(si, false); }},
            {"geometric_rrt", geometric<ompl::geometric::RRT>()},
            {"geometric_rrtstar", geometric<ompl::geometric::RRTstar>()},
            {"geometric_est", geometric<ompl::geometric::EST>()},
            {"geometric_kpiece1", geometric<ompl::geometric::KPIECE1>()},
            {"geometric_sst", geometric<ompl::geometric::SST>()},
            {"geometric_pdst", geometric<ompl::geometric::PDST>()},
            {"control_rrt", control<ompl::control::RRT>()},
            {"control_sst", control<ompl::control::SST>()},
            {"control_kpiece1", control<ompl::control::KPIECE1>()},
            {"control_est", control<ompl::control::EST>()},
            {"control_pdst", control<ompl::control::PDST>()},
        };
        return planners;
    }

    std::string lower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    std::string shortName(const std::string &full)
    {
        for (const char *prefix : {"geometric_", "control_"})
            if (full.rfind(prefix, 0) == 0)
                return full.substr(std::char_traits<char>::length(prefix));
        return full;
    }

    std::string list(const std::vector<std::string> &names)
    {
        std::string s;
        for (const auto &n : names)
            s += (s.empty() ? "" : ", ") + n;
        return s;
    }
}  // namespace

std::vector<std::string> cirrt::plannerNames()
{
    std::vector<std::string> names;
    for (const auto &entry : registry())
        names.push_back(entry.first);
    return names;
}

std::string cirrt::resolvePlannerName(const std::string &name)
{
    const std::string key = lower(name);
    std::vector<std::string> matches;
    for (const auto &entry : registry())
    {
        if (entry.first == key)
            return key;
        if (shortName(entry.first) == key)
            matches.push_back(entry.first);
    }
    if (matches.size() == 1)
        return matches.front();
    if (matches.empty())
        throw ompl::Exception("unknown planner '" + name + "' (known: " + list(plannerNames()) + ")");
    throw ompl::Exception("ambiguous planner name '" + name + "': one of " + list(matches));
}

bool cirrt::isControlPlanner(const std::string &fullName)
{
    return fullName.rfind("control_", 0) == 0;
}

ompl::base::PlannerPtr cirrt::allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
{
    const std::string full = resolvePlannerName(name);
    for (const auto &entry : registry())
        if (entry.first == full)
            return entry.second(si);
    throw ompl::Exception("unknown planner '" + name + "'");  // not reached
}
