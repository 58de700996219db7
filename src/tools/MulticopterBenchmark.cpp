/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/tools/MulticopterBenchmark.h"

#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ControlSetup.h"
#include "cirrt/spaces/MulticopterStateSpace.h"
#include "cirrt/tools/PlannerRegistry.h"

#include <ompl/base/PlannerData.h>
#include <ompl/config.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace
{
    /** While it lives, OMPL's warnings are kept (the last one), not printed: params().setParam() reports a setter's
        std::invalid_argument only as a warning and false. */
    class WarningCapture : public ompl::msg::OutputHandler
    {
    public:
        WarningCapture() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(std::min(level_, ompl::msg::LOG_WARN));
        }
        ~WarningCapture() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override
        {
            if (level >= ompl::msg::LOG_WARN)
                last_ = text;
            else if (previous_ != nullptr && level >= level_)
                previous_->log(text, level, filename, line);
        }
        /** \brief The setter's message (OMPL's prefix removed), or "bad value" without one. */
        std::string reason() const
        {
            const std::size_t colon = last_.find("': ");
            return last_.empty() ? "bad value" : colon == std::string::npos ? last_ : last_.substr(colon + 3);
        }

    private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
        std::string last_;
    };

    std::string format(double value)
    {
        if (std::isinf(value))
            return value > 0 ? "inf" : "-inf";
        std::ostringstream s;
        s.precision(12);
        s << value;
        return s.str();
    }

    double stateTime(const ompl::base::State *state)
    {
        return state->as<cirrt::MulticopterStateSpace::StateType>()->getTime();
    }

    cirrt::KinematicState kinematic(const ompl::base::State *state)
    {
        const auto *s = state->as<cirrt::MulticopterStateSpace::StateType>();
        return {s->position3(), s->velocity3(), s->acceleration3()};
    }

    /** Duration and jerk cost of a solution path of any of the planners. */
    struct PathFigures
    {
        double duration{std::numeric_limits<double>::infinity()};
        double jerkCost{std::numeric_limits<double>::quiet_NaN()};
        std::size_t contacts{0};
    };

    PathFigures figures(const ompl::base::PathPtr &path)
    {
        PathFigures f;
        if (const auto *t = dynamic_cast<const cirrt::MulticopterTrajectory *>(path.get()))
        {
            f.duration = t->getDuration();
            f.jerkCost = t->getJerkCost();
            f.contacts = t->getCollisions().size();
        }
        else if (const auto *g = dynamic_cast<const ompl::geometric::PathGeometric *>(path.get()))
        {
            // consecutive states are joined by the minimum-jerk primitive (the motion validator's motions)
            const std::size_t n = g->getStateCount();
            if (n > 0)
                f.duration = stateTime(g->getState(n - 1)) - stateTime(g->getState(0));
            f.jerkCost = 0.0;
            for (std::size_t i = 0; i + 1 < n; ++i)
            {
                const double T = stateTime(g->getState(i + 1)) - stateTime(g->getState(i));
                if (!(T > 0.0))
                    continue;
                const cirrt::KinematicState a = kinematic(g->getState(i)), b = kinematic(g->getState(i + 1));
                f.jerkCost += cirrt::MinimumJerkPrimitive(a.position, a.velocity, a.acceleration, b.position,
                                                          b.velocity, b.acceleration, T)
                                  .getCost();
            }
        }
        else if (auto *c = dynamic_cast<ompl::control::PathControl *>(path.get()))
        {
            // piecewise-constant jerk: the integral of |j|^2 is the sum of |j_k|^2 dt_k
            f.duration = 0.0;
            f.jerkCost = 0.0;
            const auto *csi = static_cast<const ompl::control::SpaceInformation *>(c->getSpaceInformation().get());
            const unsigned int dimension = csi->getControlSpace()->getDimension();
            for (std::size_t k = 0; k < c->getControlCount(); ++k)
            {
                const double dt = c->getControlDuration(k);
                const auto *u = c->getControl(k)->as<ompl::control::RealVectorControlSpace::ControlType>();
                double j2 = 0.0;
                for (unsigned int i = 0; i < dimension; ++i)
                    j2 += u->values[i] * u->values[i];
                f.duration += dt;
                f.jerkCost += j2 * dt;
            }
        }
        else if (path)
            f.duration = path->length();
        return f;
    }

}  // namespace

cirrt::PlannerSetup cirrt::makePlannerSetup(const Problem &problem, const PlannerEntry &entry)
{
    const auto where = [&](int line)
    { return problem.source + ": line " + std::to_string(line) + ": planner '" + entry.type + "'"; };
    std::string full;
    try
    {
        full = cirrt::resolvePlannerName(entry.type);
    }
    catch (const ompl::Exception &e)
    {
        throw ompl::Exception(where(entry.line) + ": " + e.what());
    }
    PlannerSetup r{full, cirrt::makeProblemSetup(problem), nullptr, nullptr, nullptr, ""};
    r.si = cirrt::isControlPlanner(full) ? cirrt::makeControlSpaceInformation(r.setup, problem) : r.setup.si;
    r.pdef = cirrt::makeGoalRegionProblemDefinition(r.si, problem, problem.goalThreshold);
    r.planner = cirrt::allocatePlanner(full, r.si);
    // the problem's contact time tolerance is CIRRTstar's (an entry's parameter may still override it)
    if (auto *ours = dynamic_cast<cirrt::CIRRTstar *>(r.planner.get()))
        ours->setContactTimeTolerance(problem.contactTimeTolerance);
    for (std::size_t k = 0; k < entry.parameters.size(); ++k)
    {
        const auto &[key, value] = entry.parameters[k];
        const int line = k < entry.parameterLines.size() ? entry.parameterLines[k] : entry.line;
        std::string why;
        try
        {
            if (!r.planner->params().hasParam(key))
            {
                std::vector<std::string> names;
                r.planner->params().getParamNames(names);
                std::string known;
                for (const auto &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                why = "unknown parameter (" + r.planner->getName() + " has: " + known + ")";
            }
            else if (r.planner->params()[key].getRangeSuggestion() == "0,1" && value != "0" && value != "1" &&
                     value != "true" && value != "false")
                why = "expected 0 or 1 (or true or false)";  // OMPL would read anything else as true
            else if (WarningCapture capture; !r.planner->params().setParam(key, value))
                why = capture.reason();  // our setters' std::invalid_argument, which OMPL logs
        }
        catch (const std::exception &e)  // OMPL's conversion errors (std::runtime_error)
        {
            why = e.what();
        }
        if (!why.empty())
            throw ompl::Exception(where(line) + ": parameter '" + key + "' = '" + value + "': " + why);
    }
    if (!entry.name.empty())
        r.planner->setName(entry.name);
    else if (cirrt::isControlPlanner(full))
        r.planner->setName(r.planner->getName() + " (jerk)");  // Planner Arena drops "control_" and "geometric_"
    r.planner->setProblemDefinition(r.pdef);
    try
    {
        r.planner->setup();  // OMPL checks some parameters only here
    }
    catch (const std::exception &e)
    {
        throw ompl::Exception(where(entry.line) + ": " + e.what());
    }
    r.logName = dynamic_cast<const cirrt::CIRRTstar *>(r.planner.get()) != nullptr
                    ? r.planner->getName()
                    : (cirrt::isControlPlanner(full) ? "control_" : "geometric_") + r.planner->getName();
    return r;
}

std::vector<std::string> cirrt::checkPlannerEntries(const Problem &problem)
{
    std::vector<std::string> names;
    for (const auto &entry : problem.planners)
        names.push_back(makePlannerSetup(problem, entry).logName);
    return names;
}

cirrt::BenchmarkRun cirrt::runBenchmarkOnce(const Problem &problem, const PlannerEntry &entry, double time,
                                            double memory, std::uint_fast32_t seed)
{
    static std::atomic<bool> seeded{false};
    if (!seeded.exchange(true))
        ompl::RNG::setSeed(seed);  // effective in a fresh process only (before the first random number)
    PlannerSetup r = makePlannerSetup(problem, entry);
    auto *ours = dynamic_cast<CIRRTstar *>(r.planner.get());
    if (ours != nullptr)
        ours->setSeed(seed);

    BenchmarkRun run;
    run.plannerName = r.logName;
    r.planner->params().getParams(run.parameters);

    // time to first solution: the first intermediate solution reported, or the first one seen
    const ompl::time::point start = ompl::time::now();
    std::atomic<double> firstSolution{std::numeric_limits<double>::infinity()};
    const auto noteSolution = [&]
    {
        double expected = std::numeric_limits<double>::infinity();
        firstSolution.compare_exchange_strong(expected, ompl::time::seconds(ompl::time::now() - start));
    };
    r.pdef->setIntermediateSolutionCallback(
        [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &, const ompl::base::Cost &)
        { noteSolution(); });

    // progress properties, sampled by a second thread as ompl::tools::Benchmark does; the memory limit too
    const auto properties = r.planner->getPlannerProgressProperties();
    const bool reportsBestCost = properties.count("best cost REAL") > 0;
    const auto sample = [&]
    {
        std::map<std::string, std::string> s;
        for (const auto &[name, value] : properties)
            s[name] = value();
        if (!reportsBestCost)
        {
            // only exact solutions: an approximate path does not reach the goal, its duration is no result
            const ompl::base::PathPtr path = r.pdef->hasExactSolution() ? r.pdef->getSolutionPath() : nullptr;
            s["best cost REAL"] = format(path ? figures(path).duration : std::numeric_limits<double>::infinity());
        }
        s["time REAL"] = format(ompl::time::seconds(ompl::time::now() - start));
        return s;
    };
    const ompl::machine::MemUsage_t memoryStart = ompl::machine::getProcessMemoryUsage();
    const auto memoryLimit = static_cast<ompl::machine::MemUsage_t>(memory * 1024.0 * 1024.0);
    std::atomic<bool> outOfMemory{false}, finished{false};
    std::mutex mutex;
    std::condition_variable wake;
    run.progress.push_back(sample());
    std::thread sampler(
        [&]
        {
            std::unique_lock<std::mutex> lock(mutex);
            while (
                !wake.wait_for(lock, std::chrono::duration<double>(progressInterval), [&] { return finished.load(); }))
            {
                run.progress.push_back(sample());
                if (r.pdef->hasExactSolution())
                    noteSolution();
                if (ompl::machine::getProcessMemoryUsage() > memoryStart + memoryLimit)
                    outOfMemory = true;
            }
        });
    ompl::base::PlannerStatus status;
    try
    {
        status = r.planner->solve(ompl::base::plannerOrTerminationCondition(
            ompl::base::timedPlannerTerminationCondition(time),
            ompl::base::PlannerTerminationCondition([&outOfMemory] { return outOfMemory.load(); })));
    }
    catch (const std::exception &)
    {
        status = ompl::base::PlannerStatus::CRASH;
    }
    const double used = ompl::time::seconds(ompl::time::now() - start);
    {
        std::lock_guard<std::mutex> lock(mutex);
        finished = true;
    }
    wake.notify_all();
    sampler.join();
    run.progress.push_back(sample());
    const ompl::machine::MemUsage_t memoryEnd = ompl::machine::getProcessMemoryUsage();

    auto &p = run.properties;
    p["time REAL"] = format(used);
    p["memory REAL"] =
        format(static_cast<double>(memoryEnd > memoryStart ? memoryEnd - memoryStart : 0) / (1024.0 * 1024.0));
    p["status ENUM"] = std::to_string(static_cast<int>(static_cast<ompl::base::PlannerStatus::StatusType>(status)));
    p["seed INTEGER"] = std::to_string(seed);
    const bool solved = r.pdef->hasSolution();
    p["solved BOOLEAN"] = r.pdef->hasExactSolution() ? "1" : "0";
    if (r.si->getMotionValidator())
        p["valid segment fraction REAL"] = format(r.si->getMotionValidator()->getValidMotionFraction());
    PathFigures f;
    if (solved)
    {
        const ompl::base::PathPtr path = r.pdef->getSolutionPath();
        p["approximate solution BOOLEAN"] = r.pdef->hasApproximateSolution() ? "1" : "0";
        p["solution difference REAL"] = format(r.pdef->getSolutionDifference());
        p["solution length REAL"] = format(path->length());
        p["correct solution BOOLEAN"] = path->check() ? "1" : "0";
        if (r.pdef->hasExactSolution())
        {
            // the trajectory figures are those of a trajectory that reaches the goal
            noteSolution();
            f = figures(path);
            p["trajectory duration REAL"] = format(f.duration);
            p["jerk cost REAL"] = format(f.jerkCost);
            p["time to first solution REAL"] = format(firstSolution.load());
        }
    }
    p["contacts INTEGER"] = std::to_string(f.contacts);
    ompl::base::PlannerData data(r.si);
    r.planner->getPlannerData(data);
    p["graph states INTEGER"] = std::to_string(data.numVertices());
    p["graph motions INTEGER"] = std::to_string(data.numEdges());
    if (ours != nullptr)
    {
        p["nodes INTEGER"] = std::to_string(ours->getNodeCount());
        p["collision nodes INTEGER"] = std::to_string(ours->getCollisionNodeCount());
        p["collision checks INTEGER"] = std::to_string(ours->getCollisionCheckCount());
        p["primitives INTEGER"] = std::to_string(ours->getPrimitiveCount());
    }
    else
    {
        p["nodes INTEGER"] = std::to_string(data.numVertices());
        p["collision nodes INTEGER"] = "0";
        if (isControlPlanner(r.type))
        {
            // control planners check states: every propagation step
            const auto *checker =
                dynamic_cast<const MulticopterStateValidityChecker *>(r.si->getStateValidityChecker().get());
            p["collision checks INTEGER"] = std::to_string(checker ? checker->getCheckCount() : 0);
            p["primitives INTEGER"] = "0";
        }
        else
        {
            // every motion the geometric planners check is one primitive
            p["collision checks INTEGER"] = std::to_string(r.setup.motionValidator->getCheckCount());
            p["primitives INTEGER"] = std::to_string(r.setup.motionValidator->getCheckCount());
        }
    }
    return run;
}

nlohmann::json cirrt::toJson(const BenchmarkRun &run)
{
    return {{"planner", run.plannerName},
            {"properties", run.properties},
            {"parameters", run.parameters},
            {"progress", run.progress}};
}

cirrt::BenchmarkRun cirrt::benchmarkRunFromJson(const nlohmann::json &json)
{
    BenchmarkRun run;
    try
    {
        run.plannerName = json.at("planner").get<std::string>();
        run.properties = json.at("properties").get<ompl::tools::Benchmark::RunProperties>();
        run.parameters = json.at("parameters").get<ompl::tools::Benchmark::RunProperties>();
        run.progress = json.at("progress").get<ompl::tools::Benchmark::RunProgressData>();
    }
    catch (const nlohmann::json::exception &e)
    {
        throw ompl::Exception(std::string("benchmark run: malformed record: ") + e.what());
    }
    return run;
}

cirrt::MulticopterBenchmark::MulticopterBenchmark(ompl::geometric::SimpleSetup &setup, const std::string &name,
                                                  double maxTime, double maxMemory, unsigned int runCount)
    : ompl::tools::Benchmark(setup, name)
{
    exp_.maxTime = maxTime;
    exp_.maxMem = maxMemory;
    exp_.runCount = runCount;
    exp_.startTime = ompl::time::now();
    exp_.totalDuration = 0.0;
    exp_.host = ompl::machine::getHostname();
    exp_.cpuInfo = ompl::machine::getCPUInfo();
    exp_.seed = 0;
}

void cirrt::MulticopterBenchmark::addRun(const BenchmarkRun &run)
{
    PlannerExperiment *experiment = nullptr;
    for (auto &e : exp_.planners)
        if (e.name == run.plannerName)
            experiment = &e;
    if (experiment == nullptr)
    {
        exp_.planners.emplace_back();
        experiment = &exp_.planners.back();
        experiment->name = run.plannerName;
    }
    if (experiment->common.empty())
        experiment->common = run.parameters;  // from the first run that has them (a failed run has none)
    experiment->runs.push_back(run.properties);
    experiment->runsProgressData.push_back(run.progress);
}

void cirrt::MulticopterBenchmark::setSetupInfo(const std::string &info)
{
    exp_.setupInfo = info;
}

void cirrt::MulticopterBenchmark::finish(double totalDuration, std::uint_fast32_t seed)
{
    exp_.totalDuration = totalDuration;
    exp_.seed = seed;
    // OMPL's log gives one list of progress properties per planner: every sample of every run must have them all
    // (a failed run's record has fewer); a missing value is "inf" for the best cost, else 0
    for (auto &e : exp_.planners)
    {
        std::set<std::string> names;
        for (const auto &run : e.runsProgressData)
            for (const auto &sample : run)
                for (const auto &entry : sample)
                    names.insert(entry.first);
        e.progressPropertyNames.assign(names.begin(), names.end());
        for (auto &run : e.runsProgressData)
        {
            if (run.empty())
                run.emplace_back();
            for (auto &sample : run)
                for (const auto &name : names)
                    if (!sample.count(name))
                        sample[name] = name == "best cost REAL" ? "inf" : "0";
        }
    }
}

bool cirrt::MulticopterBenchmark::saveResultsToStream(std::ostream &out) const
{
    std::ostringstream log;
    if (!ompl::tools::Benchmark::saveResultsToStream(log))
        return false;
    std::string text = log.str();
    const std::string version = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                                std::to_string(OMPL_PATCH_VERSION);
    const std::size_t eol = text.find('\n');
    if (text.rfind("OMPL version", 0) == 0 && eol != std::string::npos)
        text = "OMPL version " + version + text.substr(eol);
    out << text;
    return static_cast<bool>(out);
}

void cirrt::MulticopterBenchmark::benchmark(const Request &)
{
    throw ompl::Exception("MulticopterBenchmark: runs are made by runBenchmarkOnce() and added with addRun()");
}
