/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// cirrt_scaling PROBLEM.cfg --csv FILE [--time SEC] [--seed N] [--index on|off|default]
//
// Runs the problem's first CIRRTstar entry once for --time seconds (one thread) and appends to the CSV, at
// log-spaced computation times from 0.01 s (10 per decade), the tree size, the iterations, the primitives whose
// cost was computed and the best trajectory time: what `make bench-scaling` plots (docs/scaling.png). --index on
// searches with the neighbour index from the first node, off with linear scans, default as the planner's defaults
// (linear scans up to neighbour_index_min_nodes). The best trajectory is checked (MulticopterTrajectory::check())
// at the end. Exit status: 0 done (and valid), 1 the best trajectory failed its check, 2 bad input.

#include "CommandLine.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/PlannerSetup.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
    const char *usage =
        "usage: cirrt_scaling PROBLEM.cfg --csv FILE [--time SEC] [--seed N] [--index on|off|default]\n";

    using cirrt_tools::BadInput;
}  // namespace

int main(int argc, char **argv)
{
    std::string problemPath, csvPath;
    double time = 30.0;
    unsigned long seed = 1;
    std::string index = "on";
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
    const cirrt::PlannerEntry *entry = nullptr;
    for (const auto &p : problem.planners)
        if (p.type == "cirrtstar" && entry == nullptr)
            entry = &p;
    if (entry == nullptr)
    {
        std::cerr << "cirrt_scaling: " << problemPath << ": no cirrtstar entry in [planner]\n";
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
        csv << "problem,index,seed,time,nodes,iterations,primitives,best_time\n";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, *entry);
    auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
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
            << '\n';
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
    std::printf("%s index=%s seed=%lu: %zu nodes, %llu iterations, best %.6f s, %s\n", name.c_str(), index.c_str(),
                seed, planner->getNodeCount(), static_cast<unsigned long long>(planner->getIterationCount()),
                planner->getBestTime(), best ? (valid ? "checked valid" : "INVALID") : "no trajectory");
    return best && !valid ? 1 : 0;
}
