// ci_vs_ce: CIRRTstar against CERRTstar on one problem file for the same time, both plans written as JSON.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The paper's comparison in code: the collision-inclusive CIRRTstar and the collision-exclusive CERRTstar on the
// same problem file, each for the same planning time, both plans written as JSON (trajectory, world, tree) for
// demos/plot_plan.py. `make demo` runs it on the tunnel (Fig. 5) and on the gap (Fig. 7).
//
//   ci_vs_ce PROBLEM.cfg OUTPUT_PREFIX [--time SEC] [--seed N]
//
// writes OUTPUT_PREFIX-ci.json and OUTPUT_PREFIX-ce.json. Exit status 2 on bad input.

#include "cirrt/io/PlanFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ProblemSetup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <iostream>
#include <string>

int main(int argc, char **argv)
{
    if (argc < 3)
    {
        std::cerr << "usage: ci_vs_ce PROBLEM.cfg OUTPUT_PREFIX [--time SEC] [--seed N]\n";
        return 2;
    }
    double time = 0.1;
    unsigned long seed = 1;
    for (int i = 3; i < argc; ++i)
    {
        const std::string arg = argv[i];
        try
        {
            if (arg == "--time" && i + 1 < argc)
                time = std::stod(argv[++i]);
            else if (arg == "--seed" && i + 1 < argc)
                seed = std::stoul(argv[++i]);
            else
                throw std::invalid_argument(arg);
        }
        catch (const std::exception &)
        {
            std::cerr << "ci_vs_ce: bad option or value near '" << arg << "'\n";
            return 2;
        }
    }
    if (!(time > 0.0))
    {
        std::cerr << "ci_vs_ce: --time must be positive\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const cirrt::Problem problem = cirrt::loadProblem(argv[1]);
        for (const bool inclusive : {true, false})
        {
            // a fresh set-up per planner, as a user would have
            const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
            auto planner = std::make_shared<cirrt::CIRRTstar>(setup.si, inclusive);
            planner->setSeed(static_cast<std::uint_fast32_t>(seed));
            planner->setProblemDefinition(setup.pdef);
            planner->setup();
            const bool solved = planner->solve(time) == ompl::base::PlannerStatus::EXACT_SOLUTION;
            const auto trajectory = planner->getBestTrajectory();
            ompl::base::PlannerData data(setup.si);
            planner->getPlannerData(data);
            const nlohmann::json plan =
                cirrt::planToJson(problem, setup.si, trajectory.get(), planner->getName(), solved, data);
            const std::string path = std::string(argv[2]) + (inclusive ? "-ci.json" : "-ce.json");
            cirrt::writeJsonFile(plan, path);
            std::printf("%s %s: %s, trajectory time %.3f s, %zu nodes (%zu collision nodes), %zu contacts -> %s\n",
                        problem.name.c_str(), planner->getName().c_str(), solved ? "solved" : "not solved",
                        solved ? trajectory->getDuration() : 0.0, planner->getNodeCount(),
                        planner->getCollisionNodeCount(), solved ? trajectory->getCollisions().size() : 0,
                        path.c_str());
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "ci_vs_ce: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
