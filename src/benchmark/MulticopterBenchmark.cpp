// MulticopterBenchmark's experiments per planner, completed progress properties and versioned log.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/benchmark/MulticopterBenchmark.h"

#include <ompl/config.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <set>
#include <sstream>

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
