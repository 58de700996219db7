// GoalSpecification: the goal a planner reaches exactly: its state, position tolerance and end-state constraint.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_GOAL_SPECIFICATION_
#define CIRRT_PLANNERS_GOAL_SPECIFICATION_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/base/Goal.h>

#include <optional>

namespace cirrt
{
    /** \brief The goal of CIRRTstar and its refiners: \e state with the end components \e constraint fixes, its
        position within \e tolerance (0: exactly; an ompl::base::GoalState). The same goal as a
        MulticopterGoalRegion, without its threshold: the planner reaches it exactly. */
    struct GoalSpecification
    {
        KinematicState state;
        double tolerance{0.0};
        EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};

        bool operator==(const GoalSpecification &other) const
        {
            return sameState(state, other.state) && tolerance == other.tolerance && constraint == other.constraint;
        }
        bool operator!=(const GoalSpecification &other) const
        {
            return !(*this == other);
        }

        /** \brief Whether \e s (its first \e dimension axes) is in the goal region (the goal state itself without a
            tolerance and with every end component fixed). */
        bool contains(const KinematicState &s, unsigned int dimension) const;

        /** \brief Whether \e s moves toward the goal's position: its velocity has a positive component along the
            direction from its position to the goal's (CIRRTstar's goalward collision nodes). */
        bool isApproachedBy(const KinematicState &s) const
        {
            return s.velocity.dot(state.position - s.position) > 0.0;
        }

        /** \brief The goal of \e goal: an ompl::base::GoalState (its state; no tolerance, the whole end state fixed) or
            a MulticopterGoalRegion (the region itself, reached exactly: its threshold is for planners that cannot);
            nothing for another type. */
        static std::optional<GoalSpecification> of(const ompl::base::Goal &goal);
    };
}  // namespace cirrt

#endif
