// makeScratchDirectory(), loadConfigs() and planRuns(): scratch directory, configs and this shard's jobs.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "RunPlan.h"

#include "Workers.h"

#include "cirrt/setup/PlannerSetup.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

namespace cirrt_benchmark
{
    namespace
    {
        /** The scratch directory and the process that made it: removed when that process exits by any path
            (return from main(), std::exit() through bad(); the runs' children leave by std::_Exit()). */
        std::filesystem::path scratchDirectory;
        pid_t scratchOwner = 0;

        void removeScratchDirectory()
        {
            if (getpid() == scratchOwner && !scratchDirectory.empty())
            {
                std::error_code error;
                std::filesystem::remove_all(scratchDirectory, error);
            }
        }

        /** Bad input in a config: remove the scratch directory, then exit with status 2 (no usage). */
        [[noreturn]] void badConfig(const std::filesystem::path &scratch, const std::string &message)
        {
            std::filesystem::remove_all(scratch);
            bad(message, false);
        }

        /** The log names of \e problem's planner entries, checked by checkPlannerEntries() in a child process
            (which reports what is wrong); exits with status 2 if they are not all right. */
        std::vector<std::string> checkedPlannerNames(const cirrt::Problem &problem,
                                                     const std::filesystem::path &scratch)
        {
            const std::filesystem::path namesFile = scratch / "names.txt";
            const int status = inChild(
                [&]
                {
                    try
                    {
                        std::ofstream out(namesFile);
                        for (const auto &n : cirrt::checkPlannerEntries(problem))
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
            std::vector<std::string> names;
            std::ifstream in(namesFile);
            for (std::string line; std::getline(in, line);)
                names.push_back(line);
            return names;
        }

        /** The directory of \e problem's log: --output, else its [benchmark] output (beside the file), else the
            working directory; made, and checked to be writable. */
        std::filesystem::path outputDirectory(const cirrt::Problem &problem, const Options &options,
                                              const std::filesystem::path &scratch)
        {
            const std::filesystem::path dir =
                options.output           ? std::filesystem::path(*options.output)
                : problem.output.empty() ? std::filesystem::current_path()
                                         : std::filesystem::path(problem.source).parent_path() / problem.output;
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            const std::filesystem::path probe = dir / (".cirrt_benchmark." + std::to_string(getpid()));
            if (ec || !std::filesystem::is_directory(dir) || !std::ofstream(probe))
                badConfig(scratch, dir.string() + ": cannot create or write the output directory");
            std::filesystem::remove(probe, ec);
            return dir;
        }
    }  // namespace

    std::filesystem::path makeScratchDirectory()
    {
        std::string pattern = (std::filesystem::temp_directory_path() /
                               ("cirrt_benchmark." + std::to_string(getpid()) + ".XXXXXX"))
                                  .string();
        if (mkdtemp(pattern.data()) == nullptr)
            bad("cannot create a scratch directory in " + std::filesystem::temp_directory_path().string(), false);
        scratchDirectory = pattern;
        scratchOwner = getpid();
        std::atexit(removeScratchDirectory);
        return pattern;
    }

    std::vector<Config> loadConfigs(const Options &options, const std::filesystem::path &scratch)
    {
        std::vector<Config> configs;
        for (const auto &path : options.configPaths)
        {
            Config c;
            try
            {
                c.problem = cirrt::loadProblem(path);
            }
            catch (const std::exception &e)
            {
                badConfig(scratch, e.what());
            }
            if (c.problem.planners.empty())
                badConfig(scratch, path + ": [planner]: no planner listed");
            c.names = checkedPlannerNames(c.problem, scratch);
            c.runs = static_cast<unsigned int>(options.runs ? *options.runs : c.problem.runCount);
            c.time = options.time ? *options.time : c.problem.timeLimit;
            const std::filesystem::path dir = outputDirectory(c.problem, options, scratch);
            // every planner of a config needs its own name in the log, or their runs would be merged
            for (std::size_t a = 0; a < c.names.size(); ++a)
                for (std::size_t b = a + 1; b < c.names.size(); ++b)
                    if (c.names[a] == c.names[b])
                        badConfig(scratch, path + ": lines " + std::to_string(c.problem.planners[a].line) + " and " +
                                               std::to_string(c.problem.planners[b].line) + ": two planners named '" +
                                               c.names[a] + "' (give one a different '" +
                                               c.problem.planners[b].type + ".name')");
            for (const auto &other : configs)
                if (other.problem.name == c.problem.name)
                    badConfig(scratch, path + " and " + other.problem.source + ": both are problem '" +
                                           c.problem.name +
                                           "' (their logs would overwrite each other; set a different [problem] name)");
            const std::string shardSuffix =
                options.shards > 1
                    ? ".shard-" + std::to_string(options.shard) + "-of-" + std::to_string(options.shards)
                    : std::string();
            c.log = (dir / (c.problem.name + shardSuffix + ".log")).string();
            configs.push_back(std::move(c));
        }
        return configs;
    }

    std::vector<Job> planRuns(const std::vector<Config> &configs, const Options &options,
                              const std::filesystem::path &scratch)
    {
        std::vector<Job> work;
        for (std::size_t k = 0; k < configs.size(); ++k)
            for (std::size_t e = 0; e < configs[k].problem.planners.size(); ++e)
                for (unsigned int r = 0; r < configs[k].runs; ++r)
                    if ((e * configs[k].runs + r) % options.shards == options.shard)
                        work.push_back({k, e, r,
                                        (scratch / ("run-" + std::to_string(k) + "-" + std::to_string(e) + "-" +
                                                    std::to_string(r) + ".json"))
                                            .string()});
        return work;
    }
}  // namespace cirrt_benchmark
