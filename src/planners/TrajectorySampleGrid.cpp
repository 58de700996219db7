// TrajectorySampleGrid: the sample times of a trajectory every step, with its segment ends.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/TrajectorySampleGrid.h"

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
    /** Grid times this close to the end or to a segment boundary are taken at it. */
    constexpr double sampleSnap = 1e-9;
}  // namespace

cirrt::TrajectorySampleGrid::TrajectorySampleGrid(const MulticopterTrajectory &trajectory, double step,
                                                  const Eigen::Vector3d &gravity)
  : trajectory_(&trajectory), step_(step), gravity_(gravity)
{
    if (!(step > 0.0) || !std::isfinite(step))
        throw ompl::Exception("TrajectorySampleGrid: the step must be positive and finite, got " +
                              formatNumber(step, 17));
    if (trajectory.getSegments().empty())
        return;
    const double start = trajectory.getStartTime(), end = trajectory.getEndTime();
    if ((end - start) / step > 1e15)
        throw ompl::Exception("TrajectorySampleGrid: a step of " + formatNumber(step, 17) + " s of " +
                              formatNumber(end - start, 17) + " s gives more than 10^15 samples");
    // the grid times before the end (less the snap), then the end: the first grid index at or beyond it, found
    // from an estimate with the exact test (the same rounding as the times the iterator computes)
    const auto beyond = [&](std::size_t i) { return start + static_cast<double>(i) * step > end - sampleSnap; };
    const double estimate = std::floor((end - sampleSnap - start) / step) + 1.0;
    std::size_t first = estimate > 0.0 ? static_cast<std::size_t>(estimate) : 0;
    while (first > 0 && beyond(first - 1))
        --first;
    while (!beyond(first))
        ++first;
    size_ = first + 1;
}

cirrt::TrajectorySampleGrid::Iterator::Iterator(const TrajectorySampleGrid &grid, std::size_t index)
  : grid_(&grid), index_(index)
{
    if (index_ < grid_->size_)
        compute();
}

cirrt::TrajectorySampleGrid::Iterator &cirrt::TrajectorySampleGrid::Iterator::operator++()
{
    ++index_;
    if (index_ < grid_->size_)
        compute();
    return *this;
}

void cirrt::TrajectorySampleGrid::Iterator::compute()
{
    const MulticopterTrajectory &trajectory = *grid_->trajectory_;
    const auto &segments = trajectory.getSegments();
    const auto &collisions = trajectory.getCollisions();
    const bool last = index_ + 1 == grid_->size_;
    double t = last ? trajectory.getEndTime()
                    : trajectory.getStartTime() + static_cast<double>(index_) * grid_->step_;
    std::size_t k = trajectory.segmentAt(t);
    // next to a segment boundary: at it (the later segment's start at a joint)
    if (std::abs(t - segments[k].t0) <= sampleSnap)
        t = segments[k].t0;
    else if (std::abs(t - segments[k].t1()) <= sampleSnap)
    {
        t = segments[k].t1();
        k = trajectory.segmentAt(t);
    }
    const TrajectorySegment &s = segments[k];
    const double tau = std::clamp(t - s.t0, 0.0, s.primitive.getDuration());
    sample_.t = t;
    sample_.state = s.primitive.stateAt(tau);
    sample_.jerk = s.primitive.jerk(tau);
    sample_.thrust = (sample_.state.acceleration - grid_->gravity_).norm();
    sample_.bodyRateBound = s.primitive.bodyRateBound(tau, grid_->gravity_);
    sample_.segment = k;
    sample_.contacts = 0;
    while (nextCollision_ < collisions.size() && (last || collisions[nextCollision_].time <= t + sampleSnap))
    {
        ++sample_.contacts;
        ++nextCollision_;
    }
}
