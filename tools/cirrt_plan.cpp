// cirrt_plan: one planning run of a problem file, its summary line and JSON, CSV, plot, HTML outputs.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_plan PROBLEM.cfg [--planner NAME] [--time SEC] [--iterations N] [--seed N] [--json FILE] [--csv FILE]
//            [--plot FILE] [--html FILE]
//
// Solves a problem file once and prints one summary line. Exit status: 0 solved, 1 not solved in time, 2 bad
// input (the message names the option, key or file).

#include "CommandLine.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/io/PlanFile.h"
#include "cirrt/io/TrajectoryCsv.h"
#include "cirrt/io/ViewerPage.h"
#include "cirrt/io/ViewerScene.h"
#include "cirrt/setup/PlannerRegistry.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/PlanningRun.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#ifndef CIRRT_PLOT_SCRIPT
#define CIRRT_PLOT_SCRIPT "plot_plan.py"
#endif
#ifndef CIRRT_INSTALLED_PLOT_SCRIPT
#define CIRRT_INSTALLED_PLOT_SCRIPT "../share/cirrt/plot_plan.py"
#endif

namespace
{
    using cirrt_tools::BadInput;

    const char *usage =
        "usage: cirrt_plan PROBLEM.cfg [--planner NAME] [--time SEC] [--iterations N] [--seed N] [--threads N]\n"
        "                  [--json FILE] [--inline-obstacles N] [--csv FILE] [--csv-step SEC] [--plot FILE]\n"
        "                  [--html FILE] [--quiet]\n"
        "  --planner NAME  cirrtstar (collision-inclusive, default), cerrtstar (collision-exclusive), or an OMPL\n"
        "                  planner by its benchmark name (geometric_rrtstar, control_sst; a unique short name works)\n"
        "  --time SEC      planning time (default 1)\n"
        "  --iterations N  stop after N iterations as well (whichever comes first): CIRRTstar's iteration count;\n"
        "                  OMPL's planners, N evaluations of the termination condition (one per iteration).\n"
        "                  With --seed, CIRRTstar's plan then does not depend on the machine's speed\n"
        "  --seed N        seed of OMPL's random number generators (default: OMPL's random seed)\n"
        "  --threads N     CIRRTstar's threads (its parameter threads, default 1 or the problem file's; 0: every\n"
        "                  core); with --seed, --iterations (counted over all threads) and N > 0 the plan is the\n"
        "                  same on every run\n"
        "  --json FILE     the trajectory (cirrt.trajectory.v1) with the world and the tree\n"
        "  --inline-obstacles N  a world of more obstacles (default 10000: a sensor map) is named in the JSON by\n"
        "                  its file, size and CRC-32, not written; the plots and cirrt_simulate read that file\n"
        "  --csv FILE      trajectory samples for a tracking controller, every --csv-step s (default 0.01)\n"
        "  --plot FILE     a PNG of the world, the tree and the trajectory (needs python3-matplotlib); 3D problems:\n"
        "                  a top and a side view\n"
        "  --html FILE     the interactive 3D viewer: one HTML file (no network needed) with the world, the tree,\n"
        "                  the trajectory coloured by speed, its contacts and a time slider\n"
        "exit status: 0 solved (exactly: OMPL's planners within goal.threshold), 1 not solved in time or only\n"
        "approximately, 2 bad input\n";

    /** The plot script: installed beside the tools (bin/../share/cirrt/), else the source tree's. */
    std::string plotScript()
    {
        return cirrt_tools::toolDataFile(CIRRT_INSTALLED_PLOT_SCRIPT, CIRRT_PLOT_SCRIPT);
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string problemPath, plannerName = "cirrtstar", jsonPath, csvPath, plotPath, htmlPath;
    double time = 1.0, csvStep = 0.01;
    bool haveSeed = false, quiet = false;
    unsigned long seed = 0, inlineObstacles = cirrt::kPlanInlineObstacles;
    std::optional<unsigned long> iterations, threads;
    cirrt::Problem problem;
    std::optional<cirrt::PlannerSetup> setup;
    ompl::base::PlannerPtr planner;
    try
    {
        for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
        {
            const std::string &arg = args.current();
            if (arg == "--help" || arg == "-h")
            {
                std::cout << usage;
                return 0;
            }
            if (arg == "--planner")
                plannerName = cirrt_tools::lower(args.value());
            else if (arg == "--time")
                time = args.number(1e-3, 1e6, "number of seconds");
            else if (arg == "--iterations")
                iterations = args.count();
            else if (arg == "--seed")
            {
                seed = args.integer(18);
                haveSeed = true;
            }
            else if (arg == "--threads")
                threads = args.integer(4);
            else if (arg == "--json")
                jsonPath = args.value();
            else if (arg == "--inline-obstacles")
                inlineObstacles = args.integer(9);
            else if (arg == "--csv")
                csvPath = args.value();
            else if (arg == "--csv-step")
                csvStep = args.number(1e-4, 1e3, "number of seconds");
            else if (arg == "--plot")
                plotPath = args.value();
            else if (arg == "--html")
                htmlPath = args.value();
            else if (arg == "--quiet")
                quiet = true;
            else if (args.isOption())
                throw args.unknownOption();
            else if (problemPath.empty())
                problemPath = arg;
            else
                throw BadInput(arg + ": only one problem file is accepted");
        }
        if (problemPath.empty())
            throw BadInput("missing the problem file");
        if (haveSeed)
            ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN);

        problem = cirrt::loadProblem(problemPath);
        // the problem file's entry of this planner (its parameters and name), or the planner's defaults
        cirrt::PlannerEntry entry = cirrt::findPlannerEntry(problem, plannerName);
        const std::string type = cirrt::resolvePlannerName(entry.type);
        if (threads && type != "cirrtstar" && type != "cerrtstar")
            throw BadInput("--threads: only cirrtstar and cerrtstar plan with threads, not '" + type + "'");
        if (threads)
            cirrt::setPlannerParameter(entry, "threads", std::to_string(*threads));
        if (!htmlPath.empty() && cirrt_tools::viewerDirectory().empty())
            throw BadInput("--html: this cirrt_plan was built without the viewer (CMake option CIRRT_VIEWER=OFF)");
        if (!htmlPath.empty() && !std::ofstream(htmlPath, std::ios::app))  // before planning, not after it
            throw BadInput("--html: cannot write '" + htmlPath + "': " + std::strerror(errno));
        if ((!jsonPath.empty() || !csvPath.empty() || !plotPath.empty() || !htmlPath.empty()) &&
            cirrt::isControlPlanner(type))
            throw BadInput("--json, --csv, --plot and --html write minimum-jerk trajectories; control planner '" +
                           type +
                           "' returns piecewise-constant jerk (use cirrt_benchmark for its figures)");
        setup.emplace(cirrt::makePlannerSetup(problem, entry));
        planner = setup->planner;
    }
    catch (const BadInput &e)
    {
        std::cerr << "cirrt_plan: " << e.what() << "\n" << usage;
        return 2;
    }
    catch (const std::exception &e)  // ompl::Exception from the problem file, the world file or the planner
    {
        std::cerr << "cirrt_plan: " << e.what() << "\n";
        return 2;
    }

    std::optional<cirrt::PlanningRun> run;
    try
    {
        run.emplace(cirrt::solvePlanner(std::move(*setup), cirrt::planningBudget(*planner, time, iterations),
                                        haveSeed ? std::optional<unsigned long>(seed) : std::nullopt));
    }
    catch (const std::exception &e)  // values the checks let through but the planner cannot work with
    {
        std::cerr << "cirrt_plan: planning failed: " << e.what() << "\n";
        return 2;
    }
    std::printf("%s\n", run->summary(problem.name).c_str());
    const std::shared_ptr<const cirrt::MulticopterTrajectory> &trajectory = run->trajectory;

    try
    {
        const Eigen::Vector3d gravity(0, 0, -problem.gravity);
        std::string planPath = jsonPath;
        if (planPath.empty() && !plotPath.empty())
            planPath = plotPath + ".json";
        if (!planPath.empty())
        {
            const nlohmann::json plan =
                cirrt::planToJson(problem, run->setup.si, trajectory.get(), planner->getName(), run->solved, *run->tree,
                                  inlineObstacles);
            cirrt::writeJsonFile(plan, planPath);
        }
        if (!csvPath.empty() && trajectory)
        {
            std::ofstream out(csvPath);
            if (!out)
                throw ompl::Exception(csvPath + ": cannot write the CSV file");
            cirrt::writeTrajectoryCsv(*trajectory, out, csvStep, gravity);
        }
        if (!htmlPath.empty())
        {
            cirrt::ViewerContent content;
            content.trajectory = trajectory.get();
            content.planner = planner->getName();
            content.solved = run->solved;
            content.tree = run->tree.get();
            cirrt::writeViewerPage(cirrt::viewerScene(problem, content), cirrt_tools::viewerDirectory(), htmlPath);
        }
        if (!plotPath.empty())
        {
            const std::string command = "/usr/bin/python3 " + cirrt_tools::shellQuote(plotScript()) + " " +
                                        cirrt_tools::shellQuote(plotPath) + " " + cirrt_tools::shellQuote(planPath);
            if (std::system(command.c_str()) != 0)
                throw ompl::Exception("the plot script failed: " + command);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "cirrt_plan: " << e.what() << "\n";
        return 2;
    }
    return run->solved ? 0 : 1;
}
