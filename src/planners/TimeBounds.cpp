// TimeBounds: the per-axis distance over the velocity bound, to the goal region and from the start.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/TimeBounds.h"

#include <algorithm>
#include <limits>

cirrt::TimeBounds::TimeBounds(unsigned int dimension, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                              double tolerance, const Eigen::Vector3d &velocityLow,
                              const Eigen::Vector3d &velocityHigh)
  : dimension_(dimension)
  , start_(start)
  , goalLow_(goal.array() - tolerance)
  , goalHigh_(goal.array() + tolerance)
  , velocityLow_(velocityLow)
  , velocityHigh_(velocityHigh)
{
}

double cirrt::TimeBounds::toBox(const Eigen::Vector3d &from, const Eigen::Vector3d &low,
                                const Eigen::Vector3d &high) const
{
    const double inf = std::numeric_limits<double>::infinity();
    double t = 0.0;
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        // the displacement along +i needs a positive velocity bound, along -i a negative one
        const double up = low[i] - from[i], down = from[i] - high[i];
        if (up > 0.0)
            t = std::max(t, velocityHigh_[i] > 0.0 ? up / velocityHigh_[i] : inf);
        if (down > 0.0)
            t = std::max(t, velocityLow_[i] < 0.0 ? down / -velocityLow_[i] : inf);
    }
    return t;
}

double cirrt::TimeBounds::fromStart(const Eigen::Vector3d &p) const
{
    return toBox(start_, p, p);
}

double cirrt::TimeBounds::toGoal(const Eigen::Vector3d &p) const
{
    return toBox(p, goalLow_, goalHigh_);
}

double cirrt::TimeBounds::between(const Eigen::Vector3d &from, const Eigen::Vector3d &to) const
{
    return toBox(from, to, to);
}
