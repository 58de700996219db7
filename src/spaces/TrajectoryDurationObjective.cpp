// TrajectoryDurationObjective: identity state cost, duration motion cost.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/spaces/TrajectoryDurationObjective.h"

#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

cirrt::TrajectoryDurationObjective::TrajectoryDurationObjective(const ompl::base::SpaceInformationPtr &si)
    : ompl::base::OptimizationObjective(si)
{
    if (!si || dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get()) == nullptr)
        throw ompl::Exception("TrajectoryDurationObjective: the state space must be a MulticopterStateSpace");
    description_ = "Trajectory duration";
}

ompl::base::Cost cirrt::TrajectoryDurationObjective::stateCost(const ompl::base::State * /*s*/) const
{
    return identityCost();
}

ompl::base::Cost cirrt::TrajectoryDurationObjective::motionCost(const ompl::base::State *s1,
                                                                const ompl::base::State *s2) const
{
    const double duration =
        s2->as<MulticopterStateSpace::StateType>()->getTime() - s1->as<MulticopterStateSpace::StateType>()->getTime();
    return duration > 0.0 ? ompl::base::Cost(duration) : infiniteCost();
}
