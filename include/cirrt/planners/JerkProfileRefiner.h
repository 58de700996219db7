// JerkProfileRefiner: a trajectory refined in its input, a piecewise-constant jerk within the jerk box.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_JERK_PROFILE_REFINER_
#define CIRRT_PLANNERS_JERK_PROFILE_REFINER_

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/planners/GoalSpecification.h"
#include "cirrt/planners/TrajectoryRefiner.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <vector>

namespace cirrt
{
    /** \brief A trajectory as its input: a constant jerk (within the per-axis jerk box) on each of a sequence of
        pieces with their durations. */
    struct JerkProfile
    {
        std::vector<Eigen::Vector3d> jerk;
        std::vector<double> duration;
    };

    /** \brief Refinement of the best trajectory of a jerk-bounded vehicle in the space of its inputs (for problems
        with an explicit jerk box; IncumbentRefiner uses it there).

        Under a jerk box the fastest trajectories are bang-bang in the jerk, and a chain of minimum-jerk
        primitives between fixed states (TrajectoryRefiner) is a poor basis for them: every segment that already
        touches the jerk bound refuses almost every move of its end states, so the waypoint moves stall well above
        the best arrival. Here the
        variables are the input itself, a JerkProfile, whose every value is feasible for the jerk box:

        - simulate(): the trajectory the profile flies from the start, each piece a cubic (the minimum-jerk
          primitive between its own end states, Alg. 1, so the result is an ordinary chain of waypoints). A piece
          that meets an obstacle ends at the first contact (RapidCollisionDetector, Sec. II-B); the collision model
          gives the state after it and the piece goes on from there: contacts come and go with the profile, so the
          contact sequence is not fixed (the rest of a piece shorter than 0.02 s after a contact is dropped). The
          trajectory ends where it enters the goal region (a region that leaves velocity and acceleration free;
          sampled at half its tolerance), or with the earliest feasible connection to the goal (the closest point of
          the region) from the end of the last piece. Every piece passes the tests of the motion validator's
          isValid(), the first-contact search being its collision test (one check per piece).
        - improve(): a (1+1) evolution strategy with the 1/5 success rule on a window of pieces (their jerks and
          durations, or, in a quarter of the moves, one axis's jerk reflected about the middle of its bounds, which
          turns a bang-bang profile over and so reaches other sequences of contacts); kept when the score is lower:
          an earlier arrival, or, for a profile that does not arrive, a closer approach to the goal. As in
          TrajectoryRefiner, no NLopt: the arrival jumps where a contact appears or goes, so there is no gradient,
          and a derivative-free method that restarts its simplex on every call loses what the step size keeps.

        The caller checks the chain with MulticopterTrajectory::check() before using it. Not thread-safe (counters,
        step size); one per planner. */
    class JerkProfileRefiner
    {
    public:
        JerkProfileRefiner() = default;

        /** \brief A refiner for the jerk box [\e jerkLow, \e jerkHigh] (finite in the first \e dimension axes),
            checking with \e validator (kept by pointer: it must outlive the refiner). */
        JerkProfileRefiner(const MulticopterMotionValidator *validator, const ReachabilityTest &reachability,
                           const TimeBounds &bounds, const Eigen::Vector3d &jerkLow, const Eigen::Vector3d &jerkHigh,
                           unsigned int dimension, const GoalSpecification &goal, bool contacts, double horizon,
                           double minimumDuration);

        /** \brief The profile of \e chain: each segment in pieces of at most a \e pieces-th of the whole duration,
            each piece at the segment's mean jerk over it, clamped to the box. */
        JerkProfile profileOf(const std::vector<Waypoint> &chain, std::size_t pieces) const;

        /** \brief The chain \e profile flies from \e start (its departure state and time) to the goal; empty if
            it does not reach it. \e score is the arrival time, or, when it does not arrive, a large number growing
            with its closest distance to the goal (so that improve() first moves it there). */
            std::vector<Waypoint> simulate(const Waypoint &start, const JerkProfile &profile, double &score);

        /** \brief One move of \e profile, whose simulate() score is \e score; true (and both updated) if the move
            scores lower. */
        bool improve(const Waypoint &start, JerkProfile &profile, double &score, ompl::RNG &rng);

        /** \brief Primitives checked so far (validator and detector calls). */
        std::uint64_t getCheckCount() const
        {
            return checks_;
        }

        void resetStep()
        {
            scale_ = 1.0;
        }

        /** \brief The step size of improve(), relative to the jerk box, so that another refiner can continue this
            one's search (CIRRTstar's threads). */
        double getStepScale() const
        {
            return scale_;
        }
        void setStepScale(double scale)
        {
            scale_ = scale;
        }

    private:
        /** \brief The cubic of constant \e jerk from \e from over \e T, as a primitive between its end states. */
        static MinimumJerkPrimitive cubic(const KinematicState &from, const Eigen::Vector3d &jerk, double T);

        /** \brief \e chain (a profile flown to its end) joined to the goal by the earliest feasible connection,
            \e score its arrival time; false if there is none. */
        bool connectToGoal(std::vector<Waypoint> &chain, double &score);

        /** \brief The earliest time in (0, T] at which \e p is in the goal region, or a negative number. */
        double goalEntry(const MinimumJerkPrimitive &p, double &closest) const;

        const MulticopterMotionValidator *validator_{nullptr};
        ReachabilityTest reachability_;
        TimeBounds bounds_;
        Eigen::Vector3d jerkLow_{Eigen::Vector3d::Zero()}, jerkHigh_{Eigen::Vector3d::Zero()};
        unsigned int dimension_{3};
        GoalSpecification goal_;
        bool freeEnd_{false};  // the goal is a region with velocity and acceleration free
        bool contacts_{true};  // a contact is a collision node (false: the profile is refused)
        double horizon_{0.0};  // the longest connection to a goal state
        double minimumDuration_{1e-6};
        double scale_{1.0};
        std::size_t flown_{0};  // the pieces the last simulate() flew (to the goal entry)
        std::uint64_t checks_{0};
    };
}  // namespace cirrt

#endif
