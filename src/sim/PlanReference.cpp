// PlanReference: the re-timed plan time, sensed contacts matched within the window, the hover.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/PlanReference.h"

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <utility>

cirrt::PlanReference::PlanReference(std::shared_ptr<const MulticopterTrajectory> plan, double startTime,
                                    double window)
  : plan_(std::move(plan)), offset_(0.0), window_(window)
{
    if (!plan_ || plan_->getSegments().empty())
        throw ompl::Exception("PlanReference: the plan has no segments");
    if (!std::isfinite(window) || window <= 0.0)
        throw ompl::Exception("PlanReference: the contact window must be positive, got " + formatNumber(window));
    if (!std::isfinite(startTime))
        throw ompl::Exception("PlanReference: the start time must be finite");
    offset_ = plan_->getStartTime() - startTime;
}

cirrt::TrackingReference cirrt::PlanReference::planned(double planTime) const
{
    TrackingReference r;
    if (planTime >= plan_->getEndTime())
    {
        r.position = plan_->stateAt(plan_->getEndTime()).position;
        return r;  // hover at the end
    }
    const KinematicState s = plan_->stateAt(planTime);
    r.position = s.position;
    r.velocity = s.velocity;
    r.acceleration = s.acceleration;
    r.jerk = plan_->jerkAt(planTime);
    return r;
}

cirrt::TrackingReference cirrt::PlanReference::update(double t)
{
    const auto &collisions = plan_->getCollisions();
    const double tau = planTime(t);
    if (next_ < collisions.size() && tau >= collisions[next_].time)
    {
        const double tc = collisions[next_].time;
        if (tau - tc >= window_)
            ++next_;  // the contact did not come: follow the post-collision segment as planned
        else
        {
            // late: continue the segment that ends in the contact past its end
            const TrajectorySegment *segment = &plan_->getSegments().front();
            for (const TrajectorySegment &candidate : plan_->getSegments())
                if (candidate.endsInCollision && candidate.collision == next_)
                    segment = &candidate;
            const double s = tau - segment->t0;
            TrackingReference r;
            r.position = segment->primitive.position(s);
            r.velocity = segment->primitive.velocity(s);
            r.acceleration = segment->primitive.acceleration(s);
            r.jerk = segment->primitive.jerk(s);
            return r;
        }
    }
    return planned(tau);
}

std::optional<std::size_t> cirrt::PlanReference::onContact(double t)
{
    const auto &collisions = plan_->getCollisions();
    if (next_ >= collisions.size() || std::abs(planTime(t) - collisions[next_].time) > window_)
        return std::nullopt;
    offset_ = collisions[next_].time - t;
    return next_++;
}
