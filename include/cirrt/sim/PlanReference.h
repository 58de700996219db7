// PlanReference: the tracking reference along a collision-inclusive plan, re-timed at each sensed contact.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_PLAN_REFERENCE_
#define CIRRT_SIM_PLAN_REFERENCE_

#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/sim/TrackingController.h"

#include <memory>
#include <optional>

namespace cirrt
{
    /** \brief The reference a tracking controller follows along a collision-inclusive plan: the plan's state at
        the present time, re-timed at each contact so that the reference leaves the wall when the vehicle does.

        The plan time is the simulated time plus an offset (at first the plan's start time minus the simulated
        start time). Contacts of the plan are taken in order; for the next one, at plan time t_c:
        - before t_c the reference is the pre-collision segment;
        - a contact sensed while the plan time is within \e window of t_c (early or late) re-times the plan so
          that the plan time is t_c at that moment: the reference continues from the post-collision segment
          (seed paper, Sec. V: after the contact the vehicle tracks the trajectory piece that starts from the
          collision model's post-collision state);
        - while the contact is late, the pre-collision segment's polynomial is continued past t_c (the vehicle
          keeps flying into the wall) for up to \e window; then the reference gives up waiting and follows the
          post-collision segment without re-timing.
        After the plan's end the reference is the plan's final position at rest (a hover). */
    class PlanReference
    {
    public:
        /** \brief Follow \e plan from simulated time \e startTime (plan time getStartTime() then).
            \throws ompl::Exception for an empty or null plan, or a non-positive or non-finite window. */
        PlanReference(std::shared_ptr<const MulticopterTrajectory> plan, double startTime, double window = 0.15);

        /** \brief Advance to simulated time \e t (non-decreasing) and return the reference there. */
        TrackingReference update(double t);

        /** \brief A contact was sensed at simulated time \e t: the index of the planned contact it is matched to
            (the plan is re-timed to it), or none when no planned contact is within the window. */
        std::optional<std::size_t> onContact(double t);

        /** \brief The plan's state at plan time \e planTime as a reference (jerk included), without re-timing. */
        TrackingReference planned(double planTime) const;

        /** \brief Plan time at simulated time \e t. */
        double planTime(double t) const
        {
            return t + offset_;
        }

        /** \brief Simulated time at which the plan ends, with the present re-timing. */
        double endTime() const
        {
            return plan_->getEndTime() - offset_;
        }

        const MulticopterTrajectory &getPlan() const
        {
            return *plan_;
        }

    private:
        std::shared_ptr<const MulticopterTrajectory> plan_;
        double offset_;
        double window_;
        /** \brief Index of the next planned contact not yet reached or given up. */
        std::size_t next_{0};
    };
}  // namespace cirrt

#endif
