/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_SPACES_MULTICOPTER_GOAL_REGION_
#define CIRRT_SPACES_MULTICOPTER_GOAL_REGION_

#include "cirrt/primitive/KinematicState.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>

namespace cirrt
{
    class MulticopterStateSpace;

    /** \brief A goal region around a multicopter state (position, velocity, acceleration) at any time, for the
        stock OMPL planners that cannot reach a goal state exactly (control-based planners, which only propagate,
        and geometric planners, whose states are sampled).

        The distance of a state to the goal is the sum of the Euclidean norms of the position, velocity and
        acceleration errors, \f$\|p - p_g\| + \|v - v_g\| + \|a - a_g\|\f$ (SI units summed, as the state space's
        distance with unit weights; the time is ignored: the planner chooses the arrival time). A state satisfies
        the goal when that distance is less than the threshold (GoalRegion::isSatisfied(), which is strict: a state
        exactly at the threshold is outside, and a threshold of 0 is never satisfied).

        sampleGoal() returns the goal's position, velocity and acceleration with a time drawn uniformly in
        [0, horizon] (the time bound of the MulticopterStateSpace), from the region's own random number generator.
        Those states have distance 0 to the goal, so a planner that connects one exactly has an exact solution. */
    class MulticopterGoalRegion : public ompl::base::GoalSampleableRegion
    {
    public:
        /** \brief The region of the states within \e threshold of \e goal (z components are ignored in planar
            spaces). \throws ompl::Exception unless the space is a MulticopterStateSpace, or if \e threshold is
            negative or NaN. */
        MulticopterGoalRegion(const ompl::base::SpaceInformationPtr &si, const KinematicState &goal, double threshold);

        ~MulticopterGoalRegion() override = default;

        /** \brief \f$\|p - p_g\| + \|v - v_g\| + \|a - a_g\|\f$; the time of \e st is ignored. */
        double distanceGoal(const ompl::base::State *st) const override;

        /** \brief The goal's position, velocity and acceleration at a time uniform in [0, horizon]. */
        void sampleGoal(ompl::base::State *st) const override;

        /** \brief Unbounded: every time gives another goal state. */
        unsigned int maxSampleCount() const override;

        /** \brief Seed the region's own random number generator (sampleGoal() draws the times from it). */
        void setSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
        }

        /** \brief The seed of the region's random number generator. */
        std::uint_fast32_t getSeed() const
        {
            return rng_.getLocalSeed();
        }

        /** \brief The goal's position, velocity and acceleration. */
        const KinematicState &getGoalState() const
        {
            return goal_;
        }

    private:
        const MulticopterStateSpace *space_;
        KinematicState goal_;
        mutable ompl::RNG rng_;
    };
}  // namespace cirrt

#endif
