// TrajectoryRefiner: a trajectory's waypoints retimed, shortcut and moved with its contacts kept.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_TRAJECTORY_REFINER_
#define CIRRT_PLANNERS_TRAJECTORY_REFINER_

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/planners/DurationSearch.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/planners/Waypoint.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/primitive/ReachabilityTest.h"

#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <vector>

namespace cirrt
{
    /** \brief Local improvement of a trajectory's arrival time with its sequence of contacts kept (not in the seed
        paper, whose planner only refines by sampling): the trajectory is a chain of waypoints joined by
        minimum-jerk primitives whose durations are the differences of the waypoint times (Alg. 1 of the seed
        paper), so

        - retime(): with the states fixed, each segment's feasibility depends on its own duration only, and the
          arrival time, the sum of the durations, is least when each segment takes its earliest feasible duration
          (earliestFeasibleDuration(), from the TimeBounds lower bound up to its current duration);
        - perturb(): one waypoint between the ends moves (a regular one in position, velocity and acceleration; a
          collision node keeps its face and normal, its velocity and acceleration move and its
          post-collision state follows from the collision model; its contact point slides along its face), its two
          segments are retimed, and the change is
          kept only when their durations add up to less (a (1+1) evolution strategy with the 1/5 success rule on
          the step size: the feasibility of a segment is not differentiable in the states, so a gradient-based
          optimiser, NLopt's included, has nothing to follow, and its derivative-free ones restart their simplex
          on every call where this keeps one step size across calls);
        - shortcut(): a waypoint's departure joined directly to a later waypoint when that is feasible and earlier,
          dropping those between (their contacts too).

        Every segment a method keeps passes the motion validator's isValid() (the test of the planner's
        connections) and ReachabilityTest first; the caller checks the result with MulticopterTrajectory::check()
        before using it. The first waypoint (the start) never moves; the last keeps its constraint, its free
        components following the segment into it. Not thread-safe (counters and step size); one per planner. */
    class TrajectoryRefiner
    {
    public:
        TrajectoryRefiner() = default;

        /** \brief A refiner checking segments with \e validator (kept by pointer: it must outlive the refiner)
            in \e dimension axes, no segment shorter than \e minimumDuration. */
        TrajectoryRefiner(const MulticopterMotionValidator *validator, const ReachabilityTest &reachability,
                          const TimeBounds &bounds, unsigned int dimension, double minimumDuration,
                          DurationSearchSettings settings = {16, 10});

        /** \brief Every segment at its earliest feasible duration; true if the arrival is earlier. */
        bool retime(std::vector<Waypoint> &chain);

        /** \brief One random move of one intermediate waypoint (none for a chain of two); true if kept. */
        bool perturb(std::vector<Waypoint> &chain, ompl::RNG &rng);

        /** \brief Drop waypoints that a direct feasible connection makes unnecessary, where that is earlier; true
            if any was dropped. */
        bool shortcut(std::vector<Waypoint> &chain);

        /** \brief Split the longest segment at its middle (the trajectory stays the same; perturb() then has one more
            waypoint to move), if the chain has fewer than \e most waypoints; true if it did. */
        bool subdivide(std::vector<Waypoint> &chain, std::size_t most) const;

        /** \brief Whether perturb() has converged: its step scale at its smallest, or 64 moves in a row refused. */
        bool converged() const
        {
            return scale_ <= 1.0001e-3 || failures_ >= 64;
        }

        /** \brief Start perturb() again at its base step. */
        void resetStep()
        {
            scale_ = 1.0;
            failures_ = 0;
        }

        /** \brief The state of perturb()'s step adaptation (its scale and the moves refused in a row), so that
            another refiner can continue this one's search (CIRRTstar's threads). */
        struct Step
        {
            double scale{1.0};
            unsigned int failures{0};
        };
        Step getStep() const
        {
            return {scale_, failures_};
        }
        void setStep(const Step &step)
        {
            scale_ = step.scale;
            failures_ = step.failures;
        }

        /** \brief Primitives checked by the validator so far. */
        std::uint64_t getCheckCount() const
        {
            return checks_;
        }

        /** \brief The step size of perturb(), relative to its base steps (0.1 m, 0.2 m/s, 0.5 m/s^2). */
        double getStepScale() const
        {
            return scale_;
        }

    private:
        /** \brief Whether the primitive from \e from's departure to \e to's state over \e T with \e to's constraint
            is a valid connection (with the contacts of the two waypoints at its ends). */
        bool feasible(const Waypoint &from, const Waypoint &to, double T);

        /** \brief The earliest feasible duration from \e from to \e to at most \e high (empty if none). */
        std::optional<double> earliest(const Waypoint &from, const Waypoint &to, double high);

        /** \brief Move the collision waypoint \e w by \e move along its face (the normal component dropped), its
            point and post-collision state following; false if it is then no contact of the same face (off the face,
            too far from it for the detector's tolerance, moving away from it, or not survivable). */
        bool slideContact(Waypoint &w, const Eigen::Vector3d &move) const;

        /** \brief Set the free components of the last waypoint from the segment into it. */
        static void followFreeEnd(std::vector<Waypoint> &chain);

        const MulticopterMotionValidator *validator_{nullptr};
        ReachabilityTest reachability_;
        TimeBounds bounds_;
        unsigned int dimension_{3};
        double minimumDuration_{1e-6};
        DurationSearchSettings settings_;
        double scale_{1.0};
        unsigned int failures_{0};  // moves refused in a row
        std::uint64_t checks_{0};
    };
}  // namespace cirrt

#endif
