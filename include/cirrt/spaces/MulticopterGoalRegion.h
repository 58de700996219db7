// MulticopterGoalRegion: goal position within a tolerance, velocity and acceleration fixed or free.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SPACES_MULTICOPTER_GOAL_REGION_
#define CIRRT_SPACES_MULTICOPTER_GOAL_REGION_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>

namespace cirrt
{
    class MulticopterStateSpace;

    /** \brief A goal region of multicopter states (position, velocity, acceleration) at any time: the goal
        position within a tolerance, and the goal velocity and acceleration each either fixed or free. This is
        the goal type for every planner of a multicopter problem: CIRRTstar reaches the region exactly
        (it connects to goal samples with the minimum-jerk primitive that leaves the free components free), and
        OMPL's stock planners, which cannot reach a fixed component exactly, get the region widened by a
        threshold.

        The region \f$G\f$ is the set of states with \f$\|p - p_g\| \le r\f$ (r: the position tolerance,
        default 0), \f$v = v_g\f$ unless the velocity is free and \f$a = a_g\f$ unless the acceleration is free.
        The distance of a state to it is
        \f[ d = \max(0, \|p - p_g\| - r) + [v\ \mathrm{fixed}]\,\|v - v_g\| + [a\ \mathrm{fixed}]\,\|a - a_g\| \f]
        (SI units summed, as the state space's distance with unit weights; the time is ignored: the planner
        chooses the arrival time), which is 0 exactly on \f$G\f$. A state satisfies the goal when it is in
        \f$G\f$ or its distance is below the threshold (OMPL's GoalRegion convention, strict). With a threshold of
        0 the goal is \f$G\f$ itself; with the default all-fixed goal and r = 0, \f$G\f$ is one state and the
        threshold alone makes a region of it.

        sampleGoal() returns states of \f$G\f$: a position uniform in the ball of radius r around the goal's
        (the disc in planar spaces), the fixed components at the goal's values, the free ones uniform in the
        state space's velocity or acceleration bounds, and a time uniform in [0, horizon], all from the region's
        own random number generator. */
    class MulticopterGoalRegion : public ompl::base::GoalSampleableRegion
    {
    public:
        /** \brief The goal state \e goal (z components are ignored in planar spaces) with every component fixed
            and no position tolerance, widened by \e threshold. \throws ompl::Exception unless the space is a
            MulticopterStateSpace, or if \e threshold is negative or NaN. */
        MulticopterGoalRegion(const ompl::base::SpaceInformationPtr &si, const KinematicState &goal, double threshold);

        ~MulticopterGoalRegion() override = default;

        /** \brief Any position within \e tolerance (m) of the goal's is in the region (default 0).
            \throws ompl::Exception if \e tolerance is negative, NaN or infinite. */
        void setPositionTolerance(double tolerance);
        double getPositionTolerance() const
        {
            return tolerance_;
        }

        /** \brief Leave the velocity free (default false: fixed at the goal's). */
        void setVelocityFree(bool free)
        {
            velocityFree_ = free;
        }
        bool isVelocityFree() const
        {
            return velocityFree_;
        }

        /** \brief Leave the acceleration free (default false: fixed at the goal's). */
        void setAccelerationFree(bool free)
        {
            accelerationFree_ = free;
        }
        bool isAccelerationFree() const
        {
            return accelerationFree_;
        }

        /** \brief The end-state constraint of a minimum-jerk primitive that ends in the region: the position
            and the fixed components fixed, the free ones free. */
        EndStateConstraint getEndStateConstraint() const;

        /** \brief Whether \e state is in the region \f$G\f$ (exact; no threshold). */
        bool contains(const KinematicState &state) const;

        /** \brief Whether \e state is in the region of the goal state \e goal with position tolerance
            \e tolerance whose fixed components are those \e constraint fixes (the first \e dimension axes). */
        static bool contains(const KinematicState &goal, double tolerance, EndStateConstraint constraint,
                             const KinematicState &state, unsigned int dimension);

        /** \brief A point uniform in the ball of radius \e radius around the origin in the first \e dimension axes
            (the disc in 2D; the other entries are 0), drawn from \e rng. */
        static Eigen::Vector3d sampleBall(ompl::RNG &rng, unsigned int dimension, double radius);

        /** \brief The distance d of the class description; the time of \e st is ignored. */
        double distanceGoal(const ompl::base::State *st) const override;

        /** \brief In \f$G\f$, or closer than the threshold. */
        bool isSatisfied(const ompl::base::State *st, double *distance) const override;
        using ompl::base::GoalRegion::isSatisfied;

        /** \brief A state of \f$G\f$ at a time uniform in [0, horizon] (see the class description). */
        void sampleGoal(ompl::base::State *st) const override;

        /** \brief Unbounded: every time gives another goal state. */
        unsigned int maxSampleCount() const override;

        /** \brief Seed the region's own random number generator (sampleGoal() draws from it). */
        void setSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
        }

        /** \brief The seed of the region's random number generator. */
        std::uint_fast32_t getSeed() const
        {
            return rng_.getLocalSeed();
        }

        /** \brief The goal's position, velocity and acceleration (the free components' values are unused). */
        const KinematicState &getGoalState() const
        {
            return goal_;
        }

    private:
        const MulticopterStateSpace *space_;
        KinematicState goal_;
        double tolerance_{0.0};
        bool velocityFree_{false};
        bool accelerationFree_{false};
        mutable ompl::RNG rng_;
    };
}  // namespace cirrt

#endif
