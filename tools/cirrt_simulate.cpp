// cirrt_simulate: a plan read or planned, flown in MuJoCo runs, with per-run lines and a summary.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt_simulate PROBLEM.cfg [PLAN.json] [--runs N] [--seed S] [--perturb] [--replan] [--json OUT] [--csv OUT]
//                [--plot OUT] [--html OUT] [--video OUT.mp4] ...
//
// Flies a plan (cirrt_plan --json) in MuJoCo (cirrt::sim), or plans first when no plan is given, and prints one
// line per run (up to 20 runs) and a summary. Exit status: 0 every run reached the goal and survived its contacts,
// 1 some did not, 2 bad input.

#include "CommandLine.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/io/PlanFile.h"
#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/io/ViewerPage.h"
#include "cirrt/io/ViewerScene.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerRegistry.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/PlanningRun.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/sim/FlightVideo.h"
#include "cirrt/sim/SimulationOutput.h"
#include "cirrt/sim/TrajectorySimulator.h"

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#ifndef CIRRT_SIM_PLOT_SCRIPT
#define CIRRT_SIM_PLOT_SCRIPT "plot_simulation.py"
#endif
#ifndef CIRRT_INSTALLED_SIM_PLOT_SCRIPT
#define CIRRT_INSTALLED_SIM_PLOT_SCRIPT "../share/cirrt/plot_simulation.py"
#endif

namespace
{
    using cirrt_tools::BadInput;

    const char *usage =
        "usage: cirrt_simulate PROBLEM.cfg [PLAN.json] [--runs N] [--seed S] [--perturb] [--replan]\n"
        "                      [--replan-time SEC] [--replan-iterations N] [--planner NAME] [--time SEC]\n"
        "                      [--iterations N] [--threads N] [--boost F] [--boost-time SEC] [--boost-thrust F]\n"
        "                      [--json OUT] [--csv OUT] [--plot OUT] [--html OUT] [--video OUT.mp4]\n"
        "                      [--video-speed F] [--quiet]\n"
        "  PLAN.json            a plan written by cirrt_plan --json (cirrt.trajectory.v1) for this problem;\n"
        "                       without it the tool plans first (--planner, --time, --iterations, --seed)\n"
        "  --runs N             flights (default 1); run i draws its perturbation and noise from seed S + i\n"
        "  --seed S             seed of the runs and of the planners (default 1)\n"
        "  --perturb            per run: restitution x U(0.8, 1.2), kappa x U(0.5, 1.5), 2 cm and 2 deg initial\n"
        "                       errors; noise on position 2 mm, velocity 2 cm/s, attitude 0.5 deg, gyro\n"
        "                       0.02 rad/s, accelerometer 0.3 m/s^2 (standard deviations, per control step)\n"
        "  --replan             after each sensed impact, plan again from the measured state with CIRRTstar\n"
        "  --replan-time SEC    planner time per replan, counted in simulated time (default 0.05)\n"
        "  --replan-iterations N  N iterations per replan instead of the planner time (runs then repeat on any\n"
        "                       machine; the simulated time still advances by --replan-time)\n"
        "  --boost F            attitude and rate gains times F after a sensed impact (default 2; 1: no boost)\n"
        "  --boost-time SEC     for SEC seconds (default 0.3, the seed paper's)\n"
        "  --boost-thrust F     meanwhile the collective at least F times vehicle.thrust.max (default 0.35, in\n"
        "                       [0, 1]; 0: none): rotors away from idle keep moment to stop the impact's spin\n"
        "  --planner NAME       cirrtstar (default) or cerrtstar, to plan (without PLAN.json) and to replan\n"
        "  --threads N          the planner's threads, to plan and to replan (CIRRTstar's parameter threads;\n"
        "                       0: every core); N > 0 with --iterations / --replan-iterations: still reproducible\n"
        "  --time SEC           planning time without PLAN.json (default 1); --iterations N as in cirrt_plan\n"
        "  --json OUT           the results (cirrt.simulation.v1)\n"
        "  --csv OUT            the executed state at the control rate beside the reference and the plan\n"
        "  --plot OUT           a PNG of planned and executed paths and the tracking error (python3-matplotlib)\n"
        "  --html OUT           the interactive 3D viewer (one HTML file): the world, the plan with its contacts\n"
        "                       and a time slider, and the executed paths of the first 20 runs\n"
        "  --video OUT.mp4      the first run filmed with MuJoCo's renderer off screen (EGL, no display needed;\n"
        "                       ffmpeg encodes it): a camera tracking the vehicle, the contacts flashed, at half\n"
        "                       speed (--video-speed F: simulated seconds per second of video)\n"
        "exit status: 0 every run reached the goal and survived its contacts, 1 some did not, 2 bad input\n";

    struct Options
    {
        std::string problemPath, planPath, jsonPath, csvPath, plotPath, htmlPath, videoPath, planner{"cirrtstar"};
        cirrt::FlightVideoSettings video;
        unsigned long runs{1}, seed{1};
        double time{1.0};
        std::optional<unsigned long> iterations, threads;
        bool quiet{false};
        cirrt::SimulationSettings settings;
    };

    Options readOptions(int argc, char **argv)
    {
        Options o;
        for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
        {
            const std::string &arg = args.current();
            if (arg == "--help" || arg == "-h")
            {
                std::cout << usage;
                std::exit(0);
            }
            if (arg == "--runs")
                o.runs = args.count();
            else if (arg == "--seed")
                o.seed = args.integer(9);
            else if (arg == "--perturb")
                o.settings.perturb = true;
            else if (arg == "--replan")
                o.settings.replan = true;
            else if (arg == "--replan-time")
                o.settings.replanBudget = args.number(1e-4, 10.0, "number of seconds");
            else if (arg == "--replan-iterations")
                o.settings.replanIterations = args.count();
            else if (arg == "--boost")
                o.settings.gains.boostFactor = args.number(1.0, 10.0, "factor");
            else if (arg == "--boost-time")
                o.settings.gains.boostDuration = args.number(0.0, 10.0, "number of seconds");
            else if (arg == "--boost-thrust")
                o.settings.gains.boostThrustFraction = args.number(0.0, 1.0, "fraction");
            else if (arg == "--planner")
                o.planner = cirrt_tools::lower(args.value());
            else if (arg == "--threads")
                o.threads = args.integer(4);
            else if (arg == "--time")
                o.time = args.number(1e-3, 1e6, "number of seconds");
            else if (arg == "--iterations")
                o.iterations = args.count();
            else if (arg == "--json")
                o.jsonPath = args.value();
            else if (arg == "--csv")
                o.csvPath = args.value();
            else if (arg == "--plot")
                o.plotPath = args.value();
            else if (arg == "--html")
                o.htmlPath = args.value();
            else if (arg == "--video")
                o.videoPath = args.value();
            else if (arg == "--video-speed")
                o.video.speed = args.number(0.01, 100.0, "factor");
            else if (arg == "--quiet")
                o.quiet = true;
            else if (args.isOption())
                throw args.unknownOption();
            else if (o.problemPath.empty())
                o.problemPath = arg;
            else if (o.planPath.empty())
                o.planPath = arg;
            else
                throw BadInput(arg + ": only one problem file and one plan file are accepted");
        }
        if (o.problemPath.empty())
            throw BadInput("missing the problem file");
        if (!o.htmlPath.empty() && cirrt_tools::viewerDirectory().empty())
            throw BadInput("--html: this cirrt_simulate was built without the viewer (CMake option CIRRT_VIEWER=OFF)");
        if (o.runs > 100000)
            throw BadInput("--runs: at most 100000, got " + std::to_string(o.runs));
        return o;
    }

    /** The plan file's "problem" (planToJson) against the problem: the same name, start and goal. */
    void checkPlanIsFor(const nlohmann::json &plan, const cirrt::Problem &problem, const std::string &path)
    {
        const auto it = plan.find("problem");
        if (it == plan.end() || !it->is_object())
            throw BadInput(path + ": key 'problem': missing (write plans with cirrt_plan --json)");
        const auto differs = [&](const char *key, const Eigen::Vector3d &ours)
        {
            const auto v = it->find(key);
            if (v == it->end() || !v->is_array() || v->size() != 3)
                return true;
            for (int i = 0; i < 3; ++i)
                if (!(*v)[i].is_number() || std::abs((*v)[i].get<double>() - ours[i]) > 1e-9)
                    return true;
            return false;
        };
        const auto name = it->find("name");
        if (name == it->end() || !name->is_string() || name->get<std::string>() != problem.name)
            throw BadInput(path + ": key 'problem.name': the plan is for problem " +
                           (name != it->end() ? name->dump() : std::string("(none)")) + ", not '" + problem.name +
                           "' (" + problem.source + ")");
        if (differs("start", problem.start.position))
            throw BadInput(path + ": key 'problem.start': " + it->value("start", nlohmann::json()).dump() +
                           " is not the start " + cirrt::formatVector(problem.start.position, 3) + " of " +
                           problem.source);
        if (differs("goal", problem.goal.position))
            throw BadInput(path + ": key 'problem.goal': " + it->value("goal", nlohmann::json()).dump() +
                           " is not the goal " + cirrt::formatVector(problem.goal.position, 3) + " of " +
                           problem.source);
    }

    /** A plan file for this problem, read back. */
    std::shared_ptr<const cirrt::MulticopterTrajectory> readPlan(const std::string &path,
                                                                 const cirrt::Problem &problem,
                                                                 const cirrt::ProblemSetup &setup)
    {
        std::ifstream in(path);
        if (!in)
            throw BadInput(path + ": cannot read the plan file");
        nlohmann::json plan;
        try
        {
            plan = nlohmann::json::parse(in);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw BadInput(path + ": not JSON: " + e.what());
        }
        if (!plan.is_object() || !plan.contains("format") || plan["format"] != cirrt::TRAJECTORY_JSON_FORMAT)
            throw BadInput(path + ": key 'format': expected \"" + std::string(cirrt::TRAJECTORY_JSON_FORMAT) +
                           "\", got " + (plan.is_object() && plan.contains("format") ? plan["format"].dump() : "none"));
        checkPlanIsFor(plan, problem, path);
        try
        {
            // a plan of a sensor map names the map's file: it must be the problem's
            cirrt::checkPlanWorldFile(plan, problem.worldPath, path);
        }
        catch (const ompl::Exception &e)
        {
            throw BadInput(e.what());
        }
        cirrt::MulticopterTrajectoryPtr trajectory;
        try
        {
            trajectory = cirrt::trajectoryFromJson(plan, setup.si).trajectory;
        }
        catch (const ompl::Exception &e)
        {
            throw BadInput(path + ": " + e.what());
        }
        if (trajectory->getSegments().empty())
            throw BadInput(path + ": the plan has no trajectory (key 'solved' is " + plan.value("solved", nlohmann::json()).dump() + ")");
        return trajectory;
    }

    /** Plan the problem as cirrt_plan would; the plan file is written to \e planOut when given. */
    std::shared_ptr<const cirrt::MulticopterTrajectory> planFirst(const Options &o, const cirrt::Problem &problem,
                                                                  const std::string &planOut)
    {
        const cirrt::PlannerEntry entry = cirrt::findPlannerEntry(problem, o.planner);
        const std::string type = cirrt::resolvePlannerName(entry.type);
        if (type != "cirrtstar" && type != "cerrtstar")
            throw BadInput("--planner: cirrt_simulate plans with cirrtstar or cerrtstar, got '" + o.planner + "'");
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, entry);
        auto *planner = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
        planner->setSeed(static_cast<std::uint_fast32_t>(o.seed));
        planner->solve(cirrt::planningBudget(*planner, o.time, o.iterations));
        const cirrt::MulticopterTrajectoryPtr best = planner->getBestTrajectory();
        if (!planOut.empty())
        {
            ompl::base::PlannerData data(setup.si);
            planner->getPlannerData(data);
            cirrt::writeJsonFile(cirrt::planToJson(problem, setup.si, best.get(), planner->getName(),
                                                   setup.pdef->hasExactSolution(), data),
                                 planOut);
        }
        return best;
    }

    /** The plot script: installed beside the tools (bin/../share/cirrt/), else the source tree's. */
    std::string plotScript()
    {
        return cirrt_tools::toolDataFile(CIRRT_INSTALLED_SIM_PLOT_SCRIPT, CIRRT_SIM_PLOT_SCRIPT);
    }

    void printRun(const cirrt::SimulationRun &r)
    {
        std::size_t matched = 0;
        for (const auto &c : r.contacts)
            matched += c.plannedTime ? 1 : 0;
        std::printf("run seed=%llu %s reached_goal=%d final_error=%.3g final_speed=%.3g max_tracking=%.3g "
                    "rms_tracking=%.3g contacts=%zu matched=%zu replans=%zu%s%s\n",
                    static_cast<unsigned long long>(r.seed), r.success() ? "success" : "failure",
                    r.reachedGoal ? 1 : 0, r.finalPositionError, r.finalSpeed, r.maxTrackingError,
                    r.rmsTrackingError, r.contacts.size(), matched, r.replans.size(), r.failure.empty() ? "" : " ",
                    r.failure.c_str());
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    cirrt::Problem problem;
    std::optional<cirrt::ProblemSetup> setup;
    std::shared_ptr<const cirrt::MulticopterTrajectory> plan;
    std::optional<cirrt::TrajectorySimulator> simulator;
    std::string planForPlot;
    try
    {
        o = readOptions(argc, argv);
        ompl::RNG::setSeed(o.seed);
        ompl::msg::setLogLevel(o.quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN);
        o.settings.replanPlanner = o.planner;
        o.settings.recordSamples =
            !o.csvPath.empty() || !o.plotPath.empty() || !o.htmlPath.empty() || !o.videoPath.empty();
        problem = cirrt::loadProblem(o.problemPath);
        if (o.threads)  // (the entry the first plan and the replans take)
            cirrt::setPlannerParameter(problem, o.planner, "threads", std::to_string(*o.threads));
        setup.emplace(cirrt::makeProblemSetup(problem));
        if (!o.planPath.empty())
        {
            plan = readPlan(o.planPath, problem, *setup);
            planForPlot = o.planPath;
        }
        else
        {
            planForPlot = o.plotPath.empty() ? "" : o.plotPath + ".plan.json";
            plan = planFirst(o, problem, planForPlot);
            if (!plan || plan->getSegments().empty())
            {
                std::fprintf(stderr, "cirrt_simulate: %s: %s found no trajectory within the budget\n",
                             problem.name.c_str(), o.planner.c_str());
                return 1;
            }
        }
        simulator.emplace(problem, plan, o.settings);
    }
    catch (const BadInput &e)
    {
        std::cerr << "cirrt_simulate: " << e.what() << "\n" << usage;
        return 2;
    }
    catch (const std::exception &e)  // ompl::Exception from the problem file, the world file or the settings
    {
        std::cerr << "cirrt_simulate: " << e.what() << "\n";
        return 2;
    }

    // the CSV is written a run at a time (the samples of many runs do not fit in memory); the JSON at the end
    std::string jsonPath = o.jsonPath, csvPath = o.csvPath;
    if (!o.plotPath.empty())
    {
        if (jsonPath.empty())
            jsonPath = o.plotPath + ".json";
        if (csvPath.empty())
            csvPath = o.plotPath + ".csv";
    }
    if (!jsonPath.empty() && !std::ofstream(jsonPath, std::ios::app))
    {
        std::cerr << "cirrt_simulate: " << jsonPath << ": cannot write the JSON file\n";
        return 2;
    }
    if (!o.htmlPath.empty() && !std::ofstream(o.htmlPath, std::ios::app))  // before the runs, not after them
    {
        std::cerr << "cirrt_simulate: " << o.htmlPath << ": cannot write the viewer's page\n";
        return 2;
    }
    std::ofstream csv;
    if (!csvPath.empty())
    {
        csv.open(csvPath);
        if (!csv)
        {
            std::cerr << "cirrt_simulate: " << csvPath << ": cannot write the CSV file\n";
            return 2;
        }
        cirrt::writeSimulationCsvHeader(csv);
    }
    std::vector<cirrt::SimulationRun> runs;
    std::vector<cirrt::ViewerRun> executed;  // the viewer's paths: the first runs'
    constexpr std::size_t viewerRuns = 20;
    const auto started = std::chrono::steady_clock::now();
    double simulated = 0.0;
    for (unsigned long i = 0; i < o.runs; ++i)
    {
        runs.push_back(simulator->run(o.seed + i));
        simulated += runs.back().duration;
        if (o.runs <= 20)
            printRun(runs.back());
        if (csv.is_open())
            cirrt::writeSimulationCsvRows(runs.back(), i, csv);
        if (!o.videoPath.empty() && i == 0)
        {
            try
            {
                const std::size_t frames = cirrt::writeFlightVideo(problem, simulator->getVehicle(), runs.back(),
                                                                   plan.get(), o.videoPath, o.video);
                std::printf("video %s: %zu frames of run seed=%llu\n", o.videoPath.c_str(), frames,
                            static_cast<unsigned long long>(runs.back().seed));
            }
            catch (const std::exception &e)
            {
                std::cerr << "cirrt_simulate: --video: " << e.what() << "\n";
                return 2;
            }
        }
        if (!o.htmlPath.empty() && executed.size() < viewerRuns)
        {
            cirrt::ViewerRun path{"run seed " + std::to_string(runs.back().seed), runs.back().success(), {}};
            for (const cirrt::SimulationSample &sample : runs.back().samples)
                path.positions.push_back(sample.position);
            executed.push_back(std::move(path));
        }
        runs.back().samples.clear();
        runs.back().samples.shrink_to_fit();
    }
    if (csv.is_open())
    {
        csv.close();
        if (!csv)
        {
            std::cerr << "cirrt_simulate: " << csvPath << ": writing the CSV file failed\n";
            return 2;
        }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::size_t successes = 0;
    for (const auto &r : runs)
        successes += r.success() ? 1 : 0;
    std::printf("%s: runs=%zu success=%zu success_rate=%.3f plan_duration=%.4g contacts_planned=%zu "
                "simulated=%.4g s wall=%.4g s real_time_factor=%.1f\n",
                problem.name.c_str(), runs.size(), successes, static_cast<double>(successes) / runs.size(),
                plan->getDuration(), plan->getCollisions().size(), simulated, wall, simulated / wall);

    try
    {
        const std::optional<std::string> planPath =
            o.planPath.empty() ? std::nullopt : std::optional<std::string>(o.planPath);
        if (!jsonPath.empty())
            cirrt::writeJsonFile(cirrt::simulationToJson(o.problemPath, problem.name, planPath, *simulator, runs),
                                 jsonPath);
        if (!o.htmlPath.empty())
        {
            cirrt::ViewerContent content;
            content.trajectory = plan.get();
            content.planner = o.planPath.empty() ? o.planner : "plan " + std::filesystem::path(o.planPath).filename().string();
            content.solved = true;
            content.runs = std::move(executed);
            content.title = problem.name + ": " + std::to_string(runs.size()) + " simulated run" +
                            (runs.size() == 1 ? "" : "s");
            cirrt::writeViewerPage(cirrt::viewerScene(problem, content), cirrt_tools::viewerDirectory(), o.htmlPath);
        }
        if (!o.plotPath.empty())
        {
            const std::string label = problem.name + " " + o.planner;
            using cirrt_tools::shellQuote;
            const std::string command = "/usr/bin/python3 " + shellQuote(plotScript()) + " " + shellQuote(o.plotPath) +
                                        " --case " + shellQuote(label) + " " + shellQuote(planForPlot) + " " +
                                        shellQuote(jsonPath) + " " + shellQuote(csvPath);
            if (std::system(command.c_str()) != 0)
                throw ompl::Exception("the plot script failed: " + command);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "cirrt_simulate: " << e.what() << "\n";
        return 2;
    }
    return successes == runs.size() ? 0 : 1;
}
