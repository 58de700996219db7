// cirrt_benchmark's usage text and parseOptions().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "Options.h"

#include "../CommandLine.h"

#include <cstdlib>
#include <iostream>

namespace cirrt_benchmark
{
    const char *const usage =
        "usage: cirrt_benchmark CONFIG.cfg... [--output DIR] [--runs N] [--time SEC] [--jobs N] [--shard I/N]\n"
        "                       [--db FILE]\n"
        "  --output DIR  where the logs go (default: the config's [benchmark] output, else the working directory)\n"
        "  --runs N      runs per planner (default: [benchmark] run_count)\n"
        "  --time SEC    time per run (default: [benchmark] time_limit)\n"
        "  --jobs N      runs at a time, each in its own process (default 1)\n"
        "  --shard I/N   only the I-th of N disjoint slices of the runs (0 <= I < N)\n"
        "  --db FILE     also build Planner Arena's database from the logs (ompl_benchmark_statistics)\n"
        "exit status: 0 done, 1 a run or the database failed, 2 bad input\n";

    void bad(const std::string &message, bool showUsage)
    {
        std::cerr << "cirrt_benchmark: " << message << "\n";
        if (showUsage)
            std::cerr << usage;
        std::exit(2);
    }

    namespace
    {
        /** The options of \e argv; throws cirrt_tools::BadInput on a bad one. */
        Options readOptions(int argc, char **argv)
        {
            Options options;
            for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
            {
                const std::string &arg = args.current();
                if (arg == "--help" || arg == "-h")
                {
                    options.help = true;
                    return options;
                }
                if (arg == "--output")
                    options.output = args.value();
                else if (arg == "--runs")
                {
                    options.runs = args.count();
                    if (*options.runs > 10000000)
                        throw cirrt_tools::BadInput(
                            "--runs: at most 10^7 runs per planner and call (shard larger experiments), got " +
                            std::to_string(*options.runs));
                }
                else if (arg == "--time")
                {
                    const std::string text = args.value();
                    options.time = cirrt_tools::parseFinite(text);
                    if (!options.time || !(*options.time > 0.0))
                        throw cirrt_tools::BadInput("--time: expected a positive number of seconds, got '" + text +
                                                    "'");
                }
                else if (arg == "--jobs")
                    options.jobs = args.jobs();
                else if (arg == "--shard")
                {
                    const cirrt_tools::Shard shard = cirrt_tools::parseShard(arg, args.value(), 1);
                    options.shard = shard.index;
                    options.shards = shard.count;
                }
                else if (arg == "--db")
                    options.db = args.value();
                else if (args.isOption())
                    throw args.unknownOption();
                else
                    options.configPaths.push_back(arg);
            }
            if (options.configPaths.empty())
                throw cirrt_tools::BadInput("no config file given");
            return options;
        }
    }  // namespace

    Options parseOptions(int argc, char **argv)
    {
        try
        {
            return readOptions(argc, argv);
        }
        catch (const cirrt_tools::BadInput &e)
        {
            bad(e.what());
        }
    }
}  // namespace cirrt_benchmark
