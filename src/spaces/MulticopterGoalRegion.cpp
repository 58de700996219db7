/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/spaces/MulticopterGoalRegion.h"

#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <limits>
#include <sstream>

cirrt::MulticopterGoalRegion::MulticopterGoalRegion(const ompl::base::SpaceInformationPtr &si,
                                                    const KinematicState &goal, double threshold)
    : ompl::base::GoalSampleableRegion(si), space_(nullptr), goal_(goal)
{
    space_ = dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get());
    if (space_ == nullptr)
        throw ompl::Exception("MulticopterGoalRegion: the state space must be a MulticopterStateSpace");
    if (!(threshold >= 0.0))
    {
        std::ostringstream s;
        s << "MulticopterGoalRegion: the threshold must be non-negative, got " << threshold;
        throw ompl::Exception(s.str());
    }
    setThreshold(threshold);
}

double cirrt::MulticopterGoalRegion::distanceGoal(const ompl::base::State *st) const
{
    const auto *s = st->as<MulticopterStateSpace::StateType>();
    const unsigned int d = s->getDimension();
    return (s->position() - goal_.position.head(d)).norm() + (s->velocity() - goal_.velocity.head(d)).norm() +
           (s->acceleration() - goal_.acceleration.head(d)).norm();
}

void cirrt::MulticopterGoalRegion::sampleGoal(ompl::base::State *st) const
{
    auto *s = st->as<MulticopterStateSpace::StateType>();
    s->setFromVectors(goal_.position, goal_.velocity, goal_.acceleration);
    s->setTime(rng_.uniformReal(0.0, space_->getTimeHorizon()));
}

unsigned int cirrt::MulticopterGoalRegion::maxSampleCount() const
{
    return std::numeric_limits<unsigned int>::max();
}
