// problem_file::readPlanners(): the planner entries of a problem file and their parameters.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The [planner] section of a problem file, read as OMPL.app reads its benchmark configurations.

#include "ProblemFileSyntax.h"

#include <algorithm>

void cirrt::problem_file::readPlanners(const std::string &source, const std::vector<Entry> &entries, Problem &problem)
{
    for (const Entry &e : entries)
    {
        if (e.section != "planner")
            continue;
        const std::string where = source + (e.line > 0 ? ": line " + std::to_string(e.line) : std::string()) +
                                  ": key '" + e.key + "' in [planner]: ";
        const auto dot = e.key.find('.');
        if (dot == std::string::npos)
        {
            PlannerEntry planner;
            planner.type = lower(e.key);
            planner.line = e.line;
            problem.planners.push_back(std::move(planner));
            continue;
        }
        const std::string type = lower(e.key.substr(0, dot));
        const std::string parameter = e.key.substr(dot + 1);
        if (type.empty() || parameter.empty())
            throw ProblemFileError(where +
                                          "expected 'type =' (a planner) or 'type.parameter = value', got '" +
                                          e.key + " = " + e.value + "'");
        const auto planner = std::find_if(problem.planners.rbegin(), problem.planners.rend(),
                                          [&type](const PlannerEntry &p) { return p.type == type; });
        if (planner == problem.planners.rend())
            throw ProblemFileError(where + "parameter of planner '" + type + "' (value '" + e.value +
                                          "') before any '" + type + " =' line declares that planner");
        if (lower(parameter) == "name")
        {
            if (e.value.empty())
                throw ProblemFileError(where + "the display name must not be empty");
            if (!planner->name.empty())
                throw ProblemFileError(where + "given twice for the planner of line " +
                                              std::to_string(planner->line) + " (first '" + planner->name +
                                              "'), got '" + e.value + "' again");
            planner->name = e.value;
            continue;
        }
        for (const PlannerParameter &given : planner->parameters)
            if (given.name == parameter)
                throw ProblemFileError(where + "given twice for the planner of line " +
                                              std::to_string(planner->line) + " (first at line " +
                                              std::to_string(given.line) + " with '" + given.value + "'), got '" +
                                              e.value + "' again");
        planner->parameters.push_back({parameter, e.value, e.line});
    }
}
