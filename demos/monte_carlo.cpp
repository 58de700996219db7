// monte_carlo: CIRRTstar and CERRTstar over many seeds, best trajectory time and tree size per checkpoint.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The Monte Carlo experiment of the seed paper (Zha & Mueller, ICRA 2021, Sec. IV, Fig. 6): CIRRTstar (CI) and
// CERRTstar (CE) on a problem file for many seeds, recording after every checkpoint of computation time the best
// trajectory time found so far and the number of nodes in the tree.
//
//   monte_carlo PROBLEM.cfg [--runs N] [--time SEC] [--jobs N] [--shard I/N] [--seed BASE] [--csv FILE]
//               [--summary FILE]
//
// Run r (0 <= r < N) of each planner uses seed BASE + r, so shards I/N (the runs with r % N == I) partition the
// experiment and can be merged by concatenating their CSV files. --csv writes one row per run and checkpoint,
// --summary the medians per planner and checkpoint (what demos/plot_monte_carlo.py draws).

#include "CommandLine.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ProblemSetup.h"

#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace
{
    struct Sample
    {
        double best;  // infinity before the first solution
        std::size_t nodes;
    };

    /** Checkpoints of computation time: 0.01 s to the budget, 10 per decade. */
    std::vector<double> checkpoints(double budget)
    {
        std::vector<double> t;
        for (int k = 0;; ++k)
        {
            const double x = 0.01 * std::pow(10.0, k / 10.0);
            if (x > budget * (1 + 1e-9))
                break;
            t.push_back(x);
        }
        if (t.empty() || t.back() < budget * (1 - 1e-9))
            t.push_back(budget);
        return t;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    const char *usage =
        "usage: monte_carlo PROBLEM.cfg [--runs N] [--time SEC] [--jobs N] [--shard I/N] [--seed BASE]\n"
        "                   [--csv FILE] [--summary FILE]\n";

    /** What the command line asks for. */
    struct Options
    {
        std::string problemPath, csvPath, summaryPath;
        unsigned long runs = 100, jobs = 2, shard = 0, shards = 1, seedBase = 1;
        double budget = 1.0;
    };

    /** The options of \e argv; throws cirrt_tools::BadInput on a bad one. */
    Options readOptions(int argc, char **argv)
    {
        using cirrt_tools::BadInput;
        Options o;
        for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
        {
            const std::string &arg = args.current();
            if (arg == "--runs")
                o.runs = args.count();
            else if (arg == "--jobs")
                o.jobs = args.jobs();
            else if (arg == "--seed")
                o.seedBase = args.integer();
            else if (arg == "--time")
            {
                const std::string text = args.value();
                const std::optional<double> budget = cirrt_tools::parseFinite(text);
                if (!budget || !(*budget >= 0.01))
                    throw BadInput("--time: expected a number of seconds >= 0.01, got '" + text + "'");
                o.budget = *budget;
            }
            else if (arg == "--shard")
            {
                const cirrt_tools::Shard shard =
                    cirrt_tools::parseShard(arg, args.value(), 0, "a non-negative integer");
                o.shard = shard.index;
                o.shards = shard.count;
            }
            else if (arg == "--csv")
                o.csvPath = args.value();
            else if (arg == "--summary")
                o.summaryPath = args.value();
            else if (args.isOption())
                throw args.unknownOption();
            else if (o.problemPath.empty())
                o.problemPath = arg;
            else
                throw BadInput(arg + ": only one problem file is accepted");
        }
        if (o.problemPath.empty())
            throw BadInput("missing the problem file");
        return o;
    }

    const char *const plannerNames[2] = {"CIRRTstar", "CERRTstar"};

    /** The experiment's runs of this shard and what they recorded: samples[planner][k][checkpoint] of run
        runs[k] (planner 0: CIRRTstar, 1: CERRTstar). */
    struct Results
    {
        std::vector<unsigned long> runs;
        std::vector<double> times;
        std::vector<std::vector<std::vector<Sample>>> samples;
    };

    /** One run: \e planner (0 CI, 1 CE) with \e seed, the best trajectory time and the node count at each of
        \e times. The termination condition is evaluated every iteration (and often inside one): it records the
        search at each checkpoint it passes, without a second thread. */
    std::vector<Sample> runOnce(const cirrt::Problem &problem, int planner, std::uint_fast32_t seed,
                                const std::vector<double> &times)
    {
        const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
        auto p = std::make_shared<cirrt::CIRRTstar>(setup.si, planner == 0);
        p->setSeed(seed);
        p->setProblemDefinition(setup.pdef);
        p->setup();
        std::vector<Sample> out(times.size());
        std::size_t c = 0;
        const ompl::time::point start = ompl::time::now();
        p->solve(ompl::base::PlannerTerminationCondition(
            [&]
            {
                const double elapsed = ompl::time::seconds(ompl::time::now() - start);
                while (c < times.size() && elapsed >= times[c])
                    out[c++] = {p->getBestTime(), p->getNodeCount()};
                return c == times.size();
            }));
        while (c < times.size())
            out[c++] = {p->getBestTime(), p->getNodeCount()};
        return out;
    }

    /** Every run of the shard, both planners, \e jobs threads at a time, with a progress line on stderr.
        \throws std::runtime_error with the message of a run that failed. */
    Results runAll(const cirrt::Problem &problem, const Options &o)
    {
        Results r;
        r.times = checkpoints(o.budget);
        for (unsigned long run = o.shard; run < o.runs; run += o.shards)
            r.runs.push_back(run);
        r.samples.assign(2, std::vector<std::vector<Sample>>(r.runs.size()));
        std::atomic<std::size_t> next{0}, done{0};
        const std::size_t total = 2 * r.runs.size();
        const auto started = std::chrono::steady_clock::now();
        std::mutex errorMutex;
        std::string error;
        const auto worker = [&]
        {
            for (std::size_t job; (job = next.fetch_add(1)) < total;)
            {
                const int p = static_cast<int>(job % 2);
                const std::size_t k = job / 2;
                try
                {
                    const auto seed = static_cast<std::uint_fast32_t>(o.seedBase + r.runs[k]);
                    r.samples[p][k] = runOnce(problem, p, seed, r.times);
                }
                catch (const std::exception &e)
                {
                    std::lock_guard<std::mutex> lock(errorMutex);
                    error = e.what();
                }
                const std::size_t d = ++done;
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                std::fprintf(stderr, "\rmonte_carlo: %zu/%zu runs, %.0f s elapsed, about %.0f s left   ", d, total,
                             elapsed, elapsed / static_cast<double>(d) * static_cast<double>(total - d));
            }
        };
        std::vector<std::thread> pool;
        for (unsigned long j = 0; j < std::min<unsigned long>(o.jobs, total); ++j)
            pool.emplace_back(worker);
        for (auto &t : pool)
            t.join();
        std::fprintf(stderr, "\n");
        if (!error.empty())
            throw std::runtime_error(error);
        return r;
    }

    /** One row per planner, run and checkpoint (an unsolved run's best time is empty). */
    void writeRuns(const Results &r, unsigned long seedBase, std::ostream &csv)
    {
        csv << "planner,run,seed,time,best_trajectory_time,nodes\n";
        csv.precision(10);
        for (int p = 0; p < 2; ++p)
            for (std::size_t k = 0; k < r.runs.size(); ++k)
                for (std::size_t c = 0; c < r.times.size(); ++c)
                {
                    const Sample &s = r.samples[p][k][c];
                    csv << plannerNames[p] << ',' << r.runs[k] << ',' << seedBase + r.runs[k] << ',' << r.times[c]
                        << ',';
                    if (std::isfinite(s.best))
                        csv << s.best;
                    csv << ',' << s.nodes << '\n';
                }
    }

    /** Medians per planner and checkpoint; unsolved runs count as infinitely long (the median is then undefined
        until more than half of the runs have a solution). */
    void writeSummary(const Results &r, std::FILE *summary)
    {
        std::fprintf(summary, "planner,time,runs,solved_fraction,median_best_trajectory_time,median_nodes\n");
        for (int p = 0; p < 2; ++p)
            for (std::size_t c = 0; c < r.times.size(); ++c)
            {
                std::vector<double> best, nodes;
                std::size_t solved = 0;
                for (std::size_t k = 0; k < r.runs.size(); ++k)
                {
                    best.push_back(r.samples[p][k][c].best);
                    nodes.push_back(static_cast<double>(r.samples[p][k][c].nodes));
                    solved += std::isfinite(r.samples[p][k][c].best);
                }
                const double m = median(best);
                std::fprintf(summary, "%s,%.4g,%zu,%.4f,%s,%.1f\n", plannerNames[p], r.times[c], r.runs.size(),
                             static_cast<double>(solved) / static_cast<double>(r.runs.size()),
                             std::isfinite(m) ? std::to_string(m).c_str() : "", median(nodes));
            }
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options;
    try
    {
        options = readOptions(argc, argv);
    }
    catch (const cirrt_tools::BadInput &e)
    {
        std::cerr << "monte_carlo: " << e.what() << "\n" << usage;
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    try
    {
        const cirrt::Problem problem = cirrt::loadProblem(options.problemPath);
        cirrt::makeProblemSetup(problem);  // reject a bad start or goal before starting any thread
        const Results results = runAll(problem, options);
        if (!options.csvPath.empty())
        {
            std::ofstream csv(options.csvPath);
            if (!csv)
                throw std::runtime_error(options.csvPath + ": cannot write");
            writeRuns(results, options.seedBase, csv);
        }
        std::FILE *summary = options.summaryPath.empty() ? stdout : std::fopen(options.summaryPath.c_str(), "w");
        if (summary == nullptr)
            throw std::runtime_error(options.summaryPath + ": cannot write");
        writeSummary(results, summary);
        if (summary != stdout)
            std::fclose(summary);
    }
    catch (const std::exception &e)  // a bad problem file, a run that failed, an output that cannot be written
    {
        std::cerr << "monte_carlo: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
