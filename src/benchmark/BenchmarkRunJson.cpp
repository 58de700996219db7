// toJson() and benchmarkRunFromJson(), with its checks of a malformed record.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/benchmark/BenchmarkRunJson.h"

#include <ompl/util/Exception.h>

#include <string>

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
