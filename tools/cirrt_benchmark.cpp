/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// cirrt_benchmark CONFIG.cfg... [--output DIR] [--runs N] [--time SEC] [--jobs N] [--shard I/N] [--db FILE]
//
// Benchmarks the planners of each problem file's [planner] section and writes OMPL's benchmark log, one per
// config (per shard): DIR/NAME.log, or DIR/NAME.shard-I-of-N.log. --db builds the SQLite database of Planner
// Arena from the logs with Debian's ompl_benchmark_statistics.
//
// Each run is a fresh process (fork) that seeds OMPL's random numbers with 1 + the run's index before anything
// else, so a run's result depends on its index alone: shards I/N (the runs whose index over the config, planner by
// planner, is I modulo N) partition the benchmark reproducibly, and --jobs N runs N of them at a time.
// Exit status: 0 done, 1 a run or the database failed, 2 bad input.

#include "cirrt/benchmark/BenchmarkRun.h"
#include "cirrt/benchmark/BenchmarkRunJson.h"
#include "cirrt/benchmark/MulticopterBenchmark.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/ProblemSetup.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    /** Set by SIGINT and SIGTERM: stop the runs, clean up, exit. */
    volatile std::sig_atomic_t interrupted = 0;

    extern "C" void onSignal(int)
    {
        interrupted = 1;
    }

    const char *usage =
        "usage: cirrt_benchmark CONFIG.cfg... [--output DIR] [--runs N] [--time SEC] [--jobs N] [--shard I/N]\n"
        "                       [--db FILE]\n"
        "  --output DIR  where the logs go (default: the config's [benchmark] output, else the working directory)\n"
        "  --runs N      runs per planner (default: [benchmark] run_count)\n"
        "  --time SEC    time per run (default: [benchmark] time_limit)\n"
        "  --jobs N      runs at a time, each in its own process (default 1)\n"
        "  --shard I/N   only the I-th of N disjoint slices of the runs (0 <= I < N)\n"
        "  --db FILE     also build Planner Arena's database from the logs (ompl_benchmark_statistics)\n"
        "exit status: 0 done, 1 a run or the database failed, 2 bad input\n";

    [[noreturn]] void bad(const std::string &message, bool showUsage = true)
    {
        std::cerr << "cirrt_benchmark: " << message << "\n";
        if (showUsage)
            std::cerr << usage;
        std::exit(2);
    }

    unsigned long integer(const std::string &option, const std::string &text, unsigned long minimum)
    {
        if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(text) < minimum)
            bad(option + ": expected an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
        return std::stoul(text);
    }

    struct Config
    {
        cirrt::Problem problem;
        std::vector<std::string> names;  // log name of each planner entry
        unsigned int runs;
        double time;
        std::string log;
    };

    struct Job
    {
        std::size_t config, entry;
        unsigned int run;
        std::string result;  // file the worker writes
    };

    /** In a child: SIGINT and SIGTERM end it (the parent's handler only sets its flag). */
    void defaultSignals()
    {
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
    }

    /** fork() with the streams flushed (or they are written twice); the child ends on SIGINT and SIGTERM. */
    pid_t spawn()
    {
        std::cout.flush();
        std::cerr.flush();
        const pid_t pid = fork();
        if (pid < 0)
            bad("cannot fork", false);
        if (pid == 0)
            defaultSignals();
        return pid;
    }

    /** Run \e body in a child process; its exit status (or 128 + signal). */
    int inChild(const std::function<int()> &body)
    {
        const pid_t pid = spawn();
        if (pid == 0)
            std::_Exit(body());
        int status = 0;
        waitpid(pid, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }

    void progressBar(std::size_t done, std::size_t total, double elapsed)
    {
        const int width = 30;
        const int filled = total ? static_cast<int>(width * done / total) : width;
        const double left = done ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
        std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s elapsed, about %.0f s left ",
                     std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done, total, elapsed,
                     left);
        std::fflush(stderr);
    }
}  // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> configPaths;
    std::string output, db;
    bool haveOutput = false, haveRuns = false, haveTime = false;
    unsigned long runs = 0, jobs = 1, shard = 0, shards = 1;
    double time = 0.0;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string
        {
            if (i + 1 >= argc)
                bad(arg + ": missing value");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h")
        {
            std::cout << usage;
            return 0;
        }
        if (arg == "--output")
        {
            output = value();
            haveOutput = true;
        }
        else if (arg == "--runs")
        {
            runs = integer(arg, value(), 1);
            if (runs > 10000000)
                bad("--runs: at most 10^7 runs per planner and call (shard larger experiments), got " +
                    std::to_string(runs));
            haveRuns = true;
        }
        else if (arg == "--time")
        {
            const std::string text = value();
            char *end = nullptr;
            time = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !(time > 0.0) || !std::isfinite(time))
                bad("--time: expected a positive number of seconds, got '" + text + "'");
            haveTime = true;
        }
        else if (arg == "--jobs")
            jobs = integer(arg, value(), 1);
        else if (arg == "--shard")
        {
            const std::string text = value();
            const auto slash = text.find('/');
            if (slash == std::string::npos)
                bad("--shard: expected I/N, got '" + text + "'");
            shard = integer(arg, text.substr(0, slash), 0);
            shards = integer(arg, text.substr(slash + 1), 1);
            if (shard >= shards)
                bad("--shard: expected 0 <= I < N, got '" + text + "'");
        }
        else if (arg == "--db")
            db = value();
        else if (!arg.empty() && arg[0] == '-')
            bad(arg + ": unknown option");
        else
            configPaths.push_back(arg);
    }
    if (configPaths.empty())
        bad("no config file given");
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    // Read and check every config before running anything. The planners are tried in a child process: the
    // parent must not draw a random number before it forks the runs (their seeds would not take).
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("cirrt_benchmark." + std::to_string(getpid()) + ".XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr)
        bad("cannot create a scratch directory in " + std::filesystem::temp_directory_path().string(), false);
    const std::filesystem::path scratch = pattern;
    std::vector<Config> configs;
    for (const auto &path : configPaths)
    {
        Config c;
        try
        {
            c.problem = cirrt::loadProblem(path);
        }
        catch (const std::exception &e)
        {
            std::filesystem::remove_all(scratch);
            bad(e.what(), false);
        }
        if (c.problem.planners.empty())
        {
            std::filesystem::remove_all(scratch);
            bad(path + ": [planner]: no planner listed", false);
        }
        const std::filesystem::path namesFile = scratch / "names.txt";
        const int status = inChild(
            [&]
            {
                try
                {
                    std::ofstream out(namesFile);
                    for (const auto &n : cirrt::checkPlannerEntries(c.problem))
                        out << n << "\n";
                    out.close();  // _Exit runs no destructor
                    return out ? 0 : 3;
                }
                catch (const std::exception &e)
                {
                    std::cerr << "cirrt_benchmark: " << e.what() << "\n";
                    return 2;
                }
            });
        if (status != 0)
        {
            std::filesystem::remove_all(scratch);
            std::exit(2);
        }
        std::ifstream in(namesFile);
        for (std::string line; std::getline(in, line);)
            c.names.push_back(line);
        c.runs = static_cast<unsigned int>(haveRuns ? runs : c.problem.runCount);
        c.time = haveTime ? time : c.problem.timeLimit;
        const std::filesystem::path dir =
            haveOutput                 ? std::filesystem::path(output)
            : c.problem.output.empty() ? std::filesystem::current_path()
                                       : std::filesystem::path(c.problem.source).parent_path() / c.problem.output;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        const std::filesystem::path probe = dir / (".cirrt_benchmark." + std::to_string(getpid()));
        if (ec || !std::filesystem::is_directory(dir) || !std::ofstream(probe))
        {
            std::filesystem::remove_all(scratch);
            bad(dir.string() + ": cannot create or write the output directory", false);
        }
        std::filesystem::remove(probe, ec);
        // every planner of a config needs its own name in the log, or their runs would be merged
        for (std::size_t a = 0; a < c.names.size(); ++a)
            for (std::size_t b = a + 1; b < c.names.size(); ++b)
                if (c.names[a] == c.names[b])
                {
                    std::filesystem::remove_all(scratch);
                    bad(path + ": lines " + std::to_string(c.problem.planners[a].line) + " and " +
                            std::to_string(c.problem.planners[b].line) + ": two planners named '" + c.names[a] +
                            "' (give one a different '" + c.problem.planners[b].type + ".name')",
                        false);
                }
        for (const auto &other : configs)
            if (other.problem.name == c.problem.name)
            {
                std::filesystem::remove_all(scratch);
                bad(path + " and " + other.problem.source + ": both are problem '" + c.problem.name +
                        "' (their logs would overwrite each other; set a different [problem] name)",
                    false);
            }
        c.log =
            (dir / (c.problem.name +
                    (shards > 1 ? ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) : std::string()) +
                    ".log"))
                .string();
        configs.push_back(std::move(c));
    }

    // the runs of this shard
    std::vector<Job> work;
    for (std::size_t k = 0; k < configs.size(); ++k)
        for (std::size_t e = 0; e < configs[k].problem.planners.size(); ++e)
            for (unsigned int r = 0; r < configs[k].runs; ++r)
                if ((e * configs[k].runs + r) % shards == shard)
                    work.push_back({k, e, r,
                                    (scratch / ("run-" + std::to_string(k) + "-" + std::to_string(e) + "-" +
                                                std::to_string(r) + ".json"))
                                        .string()});

    // run them, jobs at a time, each in a fresh process
    const auto started = std::chrono::steady_clock::now();
    const auto elapsed = [&]
    { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
    std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
    std::vector<int> exitStatus(work.size(), -1);
    std::size_t next = 0, done = 0;
    progressBar(0, work.size(), 0.0);
    while (done < work.size())
    {
        if (interrupted)
        {
            // stop the runs in flight, wait for them, and leave nothing behind
            for (const auto &entry : running)
                kill(entry.first, SIGTERM);
            for (const auto &entry : running)
                waitpid(entry.first, nullptr, 0);
            std::filesystem::remove_all(scratch);
            std::fprintf(stderr, "\ncirrt_benchmark: interrupted after %zu of %zu runs; no log written\n", done,
                         work.size());
            return 130;
        }
        while (running.size() < jobs && next < work.size())
        {
            const Job &job = work[next];
            const pid_t pid = spawn();
            if (pid == 0)
            {
                ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // no per-run warnings over the progress bar
                try
                {
                    const Config &c = configs[job.config];
                    const cirrt::BenchmarkRun run = cirrt::runBenchmarkOnce(c.problem, c.problem.planners[job.entry],
                                                                            c.time, c.problem.memLimit, 1 + job.run);
                    std::ofstream out(job.result);
                    out << cirrt::toJson(run).dump();
                    out.close();  // _Exit runs no destructor
                    std::_Exit(out ? 0 : 3);
                }
                catch (const std::exception &e)
                {
                    std::cerr << "\ncirrt_benchmark: " << e.what() << "\n";
                    std::_Exit(3);
                }
            }
            running[pid] = {next++, std::chrono::steady_clock::now()};
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid <= 0)
        {
            // a run that takes far longer than its time limit has hung: stop it
            for (const auto &[child, info] : running)
            {
                const double age =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - info.second).count();
                if (age > 2.0 * configs[work[info.first].config].time + 30.0)
                    kill(child, SIGKILL);
            }
            usleep(2000);
            continue;
        }
        const auto it = running.find(pid);
        if (it == running.end())
            continue;
        exitStatus[it->second.first] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        running.erase(it);
        progressBar(++done, work.size(), elapsed());
    }
    std::fprintf(stderr, "\n");

    // the logs, written by OMPL's writer
    int result = 0;
    std::vector<std::string> logs;
    for (std::size_t k = 0; k < configs.size(); ++k)
    {
        const Config &c = configs[k];
        const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(c.problem);
        ompl::geometric::SimpleSetup ss(setup.si);
        cirrt::MulticopterBenchmark benchmark(ss, c.problem.name, c.time, c.problem.memLimit, c.runs);
        std::ostringstream info;
        info << "Problem file " << c.problem.source << " (cirrt_benchmark, shard " << shard << "/" << shards << "):\n"
             << std::ifstream(c.problem.source).rdbuf();
        benchmark.setSetupInfo(info.str());
        benchmark.addExperimentParameter("shard", "INTEGER", std::to_string(shard));
        benchmark.addExperimentParameter("shards", "INTEGER", std::to_string(shards));
        for (std::size_t j = 0; j < work.size(); ++j)
        {
            const Job &job = work[j];
            if (job.config != k)
                continue;
            cirrt::BenchmarkRun run;
            bool ok = exitStatus[j] == 0;
            if (ok)
            {
                try
                {
                    std::ifstream in(job.result);
                    run = cirrt::benchmarkRunFromJson(nlohmann::json::parse(in));
                }
                catch (const std::exception &e)
                {
                    std::cerr << "cirrt_benchmark: " << job.result << ": " << e.what() << "\n";
                    ok = false;
                }
            }
            if (!ok)
            {
                // the run's process failed: OMPL's crash status, so the database keeps the run
                result = 1;
                run.plannerName = c.names[job.entry];
                run.properties["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
                run.properties["solved BOOLEAN"] = "0";
                run.properties["time REAL"] = std::to_string(c.time);
                run.properties["seed INTEGER"] = std::to_string(1 + job.run);
                run.progress.push_back({{"time REAL", "0"}, {"best cost REAL", "inf"}});
                std::cerr << "cirrt_benchmark: " << c.problem.source << ": run " << job.run << " of "
                          << c.names[job.entry] << " failed (exit status " << exitStatus[j] << ")\n";
            }
            benchmark.addRun(run);
        }
        if (std::none_of(work.begin(), work.end(), [k](const Job &job) { return job.config == k; }))
        {
            std::cout << c.problem.source << ": no runs in shard " << shard << "/" << shards << ", no log\n";
            continue;
        }
        benchmark.finish(elapsed(), 1);
        std::error_code ec;
        std::filesystem::remove(c.log, ec);
        // OMPL's writer falls back to a file of its own naming when it cannot open the one given: check
        if (!benchmark.saveResultsToFile(c.log.c_str()) || !std::filesystem::exists(c.log))
        {
            std::cerr << "cirrt_benchmark: " << c.log << ": cannot write the log\n";
            result = 1;
            continue;
        }
        std::cout << "wrote " << c.log << "\n";
        logs.push_back(c.log);
    }
    std::filesystem::remove_all(scratch);

    if (!db.empty() && !logs.empty())
    {
        // Debian's ompl_benchmark_statistics LOG... -d DB, run directly (no shell: any file name works)
        std::vector<std::string> args = {"ompl_benchmark_statistics"};
        args.insert(args.end(), logs.begin(), logs.end());
        args.insert(args.end(), {"-d", db});
        const int status = inChild(
            [&]
            {
                std::vector<char *> argv;
                for (auto &a : args)
                    argv.push_back(a.data());
                argv.push_back(nullptr);
                if (std::freopen("/dev/null", "w", stdout) == nullptr)
                    return 127;
                execvp(argv[0], argv.data());
                std::perror("cirrt_benchmark: ompl_benchmark_statistics (Debian's ompl-demos)");
                return 127;
            });
        if (status != 0)
        {
            std::cerr << "cirrt_benchmark: building the database " << db << " failed (exit status " << status << ")\n";
            return 1;
        }
        std::cout << "wrote " << db << "\n";
    }
    return result;
}
