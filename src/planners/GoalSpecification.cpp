// GoalSpecification: the goal of an OMPL problem definition as the planner reaches it, and its region test.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/GoalSpecification.h"

#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/goals/GoalState.h>

bool cirrt::GoalSpecification::contains(const KinematicState &s, unsigned int dimension) const
{
    return MulticopterGoalRegion::contains(state, tolerance, constraint, s, dimension);
}

std::optional<cirrt::GoalSpecification> cirrt::GoalSpecification::of(const ompl::base::Goal &goal)
{
    GoalSpecification g;
    if (const auto *s = dynamic_cast<const ompl::base::GoalState *>(&goal))
    {
        g.state = s->getState()->as<MulticopterStateSpace::StateType>()->kinematicState();
        return g;
    }
    if (const auto *region = dynamic_cast<const MulticopterGoalRegion *>(&goal))
    {
        g.state = region->getGoalState();
        g.tolerance = region->getPositionTolerance();
        g.constraint = region->getEndStateConstraint();
        return g;
    }
    return std::nullopt;
}
