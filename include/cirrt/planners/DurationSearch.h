// earliestFeasibleDuration(): the earliest feasible duration of a connection, by a grid scan and bisection.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_DURATION_SEARCH_
#define CIRRT_PLANNERS_DURATION_SEARCH_

#include <optional>

namespace cirrt
{
    /** \brief How finely earliestFeasibleDuration() looks: a grid of \e steps durations, then \e refinements
        bisections. */
    struct DurationSearchSettings
    {
        unsigned int steps{16};
        unsigned int refinements{6};
    };

    /** \brief The earliest duration in (\e low, \e high] at which \e feasible (a predicate on the duration) holds, as
        far as a scan finds it: the feasibility of a primitive between two fixed states is not monotone in its
        duration (a short one may clear an obstacle that a longer one, bulging the other way, hits; input limits
        bound it from below), so the durations low + (high - low) k / steps, k = 1 ... steps, are tried in
        increasing order and the first feasible one is refined by bisection against the grid point before it
        (feasible at the returned duration, infeasible just before it within (high - low) / (steps 2^refinements)
        unless the window between two grid points holds more than one switch). Empty when no grid point is
        feasible. \e feasible is called at most steps + refinements times. */
    template <typename Feasible>
    std::optional<double> earliestFeasibleDuration(double low, double high, const DurationSearchSettings &settings,
                                                   Feasible &&feasible)
    {
        if (!(high > low) || settings.steps == 0)
            return std::nullopt;
        const double step = (high - low) / settings.steps;
        double below = low;
        for (unsigned int k = 1; k <= settings.steps; ++k)
        {
            const double T = k == settings.steps ? high : low + step * k;
            if (!feasible(T))
            {
                below = T;
                continue;
            }
            double above = T;
            for (unsigned int r = 0; r < settings.refinements; ++r)
            {
                const double mid = 0.5 * (below + above);
                if (feasible(mid))
                    above = mid;
                else
                    below = mid;
            }
            return above;
        }
        return std::nullopt;
    }
}  // namespace cirrt

#endif
