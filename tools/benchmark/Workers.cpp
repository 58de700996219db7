// runJobs() over forked children (spawn(), inChild()): results, timeouts, interruptions.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "Workers.h"

#include "cirrt/benchmark/BenchmarkRun.h"
#include "cirrt/benchmark/BenchmarkRunJson.h"

#include <ompl/util/Console.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace cirrt_benchmark
{
    namespace
    {
        /** Set by SIGINT and SIGTERM: stop the runs, clean up, exit. */
        volatile std::sig_atomic_t interrupted = 0;

        extern "C" void onSignal(int)
        {
            interrupted = 1;
        }

        /** In a child: SIGINT and SIGTERM end it (the parent's handler only sets its flag). */
        void defaultSignals()
        {
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
        }

        void progressBar(std::size_t done, std::size_t total, double elapsed)
        {
            const int width = 30;
            const int filled = total ? static_cast<int>(width * done / total) : width;
            const double left = done ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
            std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s elapsed, about %.0f s left ",
                         std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done, total,
                         elapsed, left);
            std::fflush(stderr);
        }

        /** In the child of \e job: run it, write its result, and end (0: written, 3: failed). */
        [[noreturn]] void runWorker(const Config &c, const Job &job)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // no per-run warnings over the progress bar
            try
            {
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
    }  // namespace

    void catchInterruptions()
    {
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
    }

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

    int inChild(const std::function<int()> &body)
    {
        const pid_t pid = spawn();
        if (pid == 0)
            std::_Exit(body());
        int status = 0;
        waitpid(pid, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }

    std::optional<std::vector<int>> runJobs(const std::vector<Config> &configs, const std::vector<Job> &work,
                                            unsigned long jobs, const std::filesystem::path &scratch,
                                            std::chrono::steady_clock::time_point started)
    {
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
                return std::nullopt;
            }
            while (running.size() < jobs && next < work.size())
            {
                const pid_t pid = spawn();
                if (pid == 0)
                    runWorker(configs[work[next].config], work[next]);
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
        return exitStatus;
    }
}  // namespace cirrt_benchmark
