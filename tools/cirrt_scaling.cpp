// cirrt_scaling: one CIRRTstar run's tree size, iterations and best time at log-spaced times, as CSV.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_scaling PROBLEM.cfg --csv FILE [--time SEC] [--seed N] [--index on|off|default] [--planner NAME]
//               [--set PARAM=VALUE ...]
//
// Runs the problem's first CIRRTstar entry (or the entry --planner names, cirrtstar or cerrtstar, with every --set
// parameter applied after the file's) once for --time seconds (one thread) and appends to the CSV, at
// log-spaced computation times from 0.01 s (10 per decade), the tree size, the iterations, the primitives whose
// cost was computed and the best trajectory time, with the planner's name and the --set parameters: what
// `make bench-scaling` (docs/scaling.png) and `make bench-convergence` (docs/convergence.png) plot. --index on
// searches with the neighbour index from the first node, off with linear scans, default as the planner's defaults
// (linear scans up to neighbour_index_min_nodes). The best trajectory is checked (MulticopterTrajectory::check())
// at the end. Exit status: 0 done (and valid), 1 the best trajectory failed its check, 2 bad input.

#include "CommandLine.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/PlannerSetup.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace
{
    const char *usage =
        "usage: cirrt_scaling PROBLEM.cfg --csv FILE [--time SEC] [--seed N] [--index on|off|default]\n"
        "                     [--planner cirrtstar|cerrtstar|NAME] [--set PARAM=VALUE ...]\n";

    using cirrt_tools::BadInput;
}  // namespace

int main(int argc, char **argv)
{
    std::string problemPath, csvPath;
    double time = 30.0;
    unsigned long seed = 1;
    std::string index = "on";
    std::string plannerName;
    std::vector<std::pair<std::string, std::string>> settings;
    cirrt::Problem problem;
    try
    {
        for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
        {
            const std::string &arg = args.current();
            if (arg == "--csv")
                csvPath = args.value();
            else if (arg == "--time")
                time = args.number(0.01, 3600);
            else if (arg == "--seed")
                seed = args.integer(18);  // as cirrt_plan reads it
            else if (arg == "--index")
            {
                index = args.value();
                if (index != "on" && index != "off" && index != "default")
                    throw BadInput("--index: expected on, off or default, got '" + index + "'");
            }
            else if (arg == "--planner")
                plannerName = args.value();
            else if (arg == "--set")
            {
                const std::string setting = args.value();
                const std::size_t equals = setting.find('=');
                if (equals == std::string::npos || equals == 0 || equals + 1 == setting.size())
                    throw BadInput("--set: expected PARAM=VALUE, got '" + setting + "'");
                settings.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
            }
            else if (args.isOption())
                throw args.unknownOption();
            else if (problemPath.empty())
                problemPath = arg;
            else
                throw BadInput(arg + ": only one problem file is accepted");
        }
        if (problemPath.empty() || csvPath.empty())
            throw BadInput("a problem file and --csv are required");
        problem = cirrt::loadProblem(problemPath);
    }
    catch (const std::exception &e)
    {
        std::cerr << "cirrt_scaling: " << e.what() << "\n" << usage;
        return 2;
    }
    cirrt::PlannerEntry entry;
    if (plannerName.empty())
    {
        const auto first = std::find_if(problem.planners.begin(), problem.planners.end(),
                                        [](const cirrt::PlannerEntry &p) { return p.type == "cirrtstar"; });
        if (first == problem.planners.end())
        {
            std::cerr << "cirrt_scaling: " << problemPath << ": no cirrtstar entry in [planner]\n";
            return 2;
        }
        entry = *first;
    }
    else
        try
        {
            entry = cirrt::findPlannerEntry(problem, plannerName);
        }
        catch (const std::exception &e)
        {
            std::cerr << "cirrt_scaling: " << e.what() << "\n";
            return 2;
        }
    std::string parameters;  // as the CSV names them
    for (const auto &[key, value] : settings)
    {
        entry.parameters.push_back({key, value, 0});
        parameters += (parameters.empty() ? "" : ";") + key + "=" + value;
    }
    if (parameters.empty())
        parameters = "-";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::optional<cirrt::PlannerSetup> setup;
    try
    {
        setup.emplace(cirrt::makePlannerSetup(problem, entry));
    }
    catch (const std::exception &e)
    {
        std::cerr << "cirrt_scaling: " << e.what() << "\n";
        return 2;
    }
    auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup->planner.get());
    if (planner == nullptr)
    {
        std::cerr << "cirrt_scaling: --planner: " << plannerName << " is not CIRRTstar or CERRTstar\n";
        return 2;
    }
    const bool exists = std::filesystem::exists(csvPath);
    std::ofstream csv(csvPath, std::ios::app);
    if (!csv)
    {
        std::cerr << "cirrt_scaling: cannot write " << csvPath << "\n";
        return 2;
    }
    if (!exists)
        csv << "problem,index,seed,time,nodes,iterations,primitives,best_time,planner,parameters\n";
    planner->setNeighbourIndex(index != "off");
    if (index == "on")
        planner->setNeighbourIndexMinNodes(0);
    planner->setSeed(static_cast<std::uint_fast32_t>(seed));
    const std::string name = std::filesystem::path(problemPath).stem().string();
    // snapshots at 0.01 s * 10^(k/10), and at the end
    const auto start = std::chrono::steady_clock::now();
    int k = 0;
    const auto snapshot = [&](double t) {
        csv << name << ',' << index << ',' << seed << ',' << t << ',' << planner->getNodeCount() << ','
            << planner->getIterationCount() << ',' << planner->getPrimitiveCount() << ',' << planner->getBestTime()
            << ',' << planner->getName() << ',' << parameters << '\n';
    };
    planner->solve(ompl::base::PlannerTerminationCondition([&] {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        while (t >= 0.01 * std::pow(10.0, k / 10.0))
        {
            snapshot(t);
            ++k;
        }
        return t >= time;
    }));
    snapshot(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const auto best = planner->getBestTrajectory();
    const bool valid = best && best->check();
    std::printf("%s %s%s%s index=%s seed=%lu: %zu nodes, %llu iterations, best %.6f s, %s\n", name.c_str(),
                planner->getName().c_str(), parameters == "-" ? "" : " ", parameters == "-" ? "" : parameters.c_str(),
                index.c_str(), seed, planner->getNodeCount(),
                static_cast<unsigned long long>(planner->getIterationCount()), planner->getBestTime(),
                best ? (valid ? "checked valid" : "INVALID") : "no trajectory");
    return best && !valid ? 1 : 0;
}
