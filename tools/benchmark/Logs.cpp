// writeLogs() (run results, or crash records, into OMPL's logs) and buildDatabase().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "Logs.h"

#include "Workers.h"

#include "cirrt/benchmark/BenchmarkRun.h"
#include "cirrt/benchmark/BenchmarkRunJson.h"
#include "cirrt/benchmark/MulticopterBenchmark.h"
#include "cirrt/setup/ProblemSetup.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace cirrt_benchmark
{
    namespace
    {
        /** The result of run \e job of \e c, read from its worker's file; a crash if its process failed
            (\e exitStatus not 0) or the file cannot be read, and then \e failed is set. */
        cirrt::BenchmarkRun readRun(const Config &c, const Job &job, int exitStatus, bool &failed)
        {
            cirrt::BenchmarkRun run;
            bool ok = exitStatus == 0;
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
                failed = true;
                run.plannerName = c.names[job.entry];
                run.properties["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
                run.properties["solved BOOLEAN"] = "0";
                run.properties["time REAL"] = std::to_string(c.time);
                run.properties["seed INTEGER"] = std::to_string(1 + job.run);
                run.progress.push_back({{"time REAL", "0"}, {"best cost REAL", "inf"}});
                std::cerr << "cirrt_benchmark: " << c.problem.source << ": run " << job.run << " of "
                          << c.names[job.entry] << " failed (exit status " << exitStatus << ")\n";
            }
            return run;
        }
    }  // namespace

    LogsWritten writeLogs(const std::vector<Config> &configs, const std::vector<Job> &work,
                          const std::vector<int> &exitStatus, const Options &options,
                          std::chrono::steady_clock::time_point started)
    {
        LogsWritten written;
        for (std::size_t k = 0; k < configs.size(); ++k)
        {
            const Config &c = configs[k];
            const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(c.problem);
            ompl::geometric::SimpleSetup ss(setup.si);
            cirrt::MulticopterBenchmark benchmark(ss, c.problem.name, c.time, c.problem.memLimit, c.runs);
            std::ostringstream info;
            info << "Problem file " << c.problem.source << " (cirrt_benchmark, shard " << options.shard << "/"
                 << options.shards << "):\n"
                 << std::ifstream(c.problem.source).rdbuf();
            benchmark.setSetupInfo(info.str());
            benchmark.addExperimentParameter("shard", "INTEGER", std::to_string(options.shard));
            benchmark.addExperimentParameter("shards", "INTEGER", std::to_string(options.shards));
            for (std::size_t j = 0; j < work.size(); ++j)
                if (work[j].config == k)
                    benchmark.addRun(readRun(c, work[j], exitStatus[j], written.failed));
            if (std::none_of(work.begin(), work.end(), [k](const Job &job) { return job.config == k; }))
            {
                std::cout << c.problem.source << ": no runs in shard " << options.shard << "/" << options.shards
                          << ", no log\n";
                continue;
            }
            benchmark.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1);
            std::error_code ec;
            std::filesystem::remove(c.log, ec);
            // OMPL's writer falls back to a file of its own naming when it cannot open the one given: check
            if (!benchmark.saveResultsToFile(c.log.c_str()) || !std::filesystem::exists(c.log))
            {
                std::cerr << "cirrt_benchmark: " << c.log << ": cannot write the log\n";
                written.failed = true;
                continue;
            }
            std::cout << "wrote " << c.log << "\n";
            written.logs.push_back(c.log);
        }
        return written;
    }

    bool buildDatabase(const std::string &db, const std::vector<std::string> &logs)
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
            return false;
        }
        std::cout << "wrote " << db << "\n";
        return true;
    }
}  // namespace cirrt_benchmark
