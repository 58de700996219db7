// toJson() and benchmarkRunFromJson(): a BenchmarkRun as the JSON cirrt_benchmark's workers report.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_BENCHMARK_BENCHMARK_RUN_JSON_
#define CIRRT_BENCHMARK_BENCHMARK_RUN_JSON_

#include "cirrt/benchmark/BenchmarkRun.h"

#include <nlohmann/json.hpp>

namespace cirrt
{
    /** \brief A run as JSON (how cirrt_benchmark's worker processes report to the parent). */
    nlohmann::json toJson(const BenchmarkRun &run);

    /** \brief A run from toJson()'s JSON. \throws ompl::Exception for a malformed record. */
    BenchmarkRun benchmarkRunFromJson(const nlohmann::json &json);
}  // namespace cirrt

#endif
