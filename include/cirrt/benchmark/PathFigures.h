// PathFigures and pathFigures(): a solution path's duration, jerk cost (seed Eq. 1) and contact count.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_BENCHMARK_PATH_FIGURES_
#define CIRRT_BENCHMARK_PATH_FIGURES_

#include <ompl/base/Path.h>

#include <cstddef>
#include <limits>

namespace cirrt
{
    /** \brief Duration, jerk cost (seed paper Eq. 1) and contact count of a solution path of any planner. */
    struct PathFigures
    {
        double duration{std::numeric_limits<double>::infinity()};
        double jerkCost{std::numeric_limits<double>::quiet_NaN()};
        std::size_t contacts{0};
    };

    /** \brief The figures of the trajectory of \e path (MulticopterTrajectory::fromPath()); for a path that is
        none of a multicopter planner's, its length as the duration and no jerk cost (NaN). */
    PathFigures pathFigures(const ompl::base::PathPtr &path);
}  // namespace cirrt

#endif
