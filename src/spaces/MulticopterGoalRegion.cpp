// MulticopterGoalRegion's membership, distance, ball sampling and goal sampling.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/spaces/MulticopterGoalRegion.h"

#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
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

void cirrt::MulticopterGoalRegion::setPositionTolerance(double tolerance)
{
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    {
        std::ostringstream s;
        s << "MulticopterGoalRegion: the position tolerance must be finite and non-negative, got " << tolerance;
        throw ompl::Exception(s.str());
    }
    tolerance_ = tolerance;
}

cirrt::EndStateConstraint cirrt::MulticopterGoalRegion::getEndStateConstraint() const
{
    if (velocityFree_)
        return accelerationFree_ ? EndStateConstraint::Position : EndStateConstraint::PositionAcceleration;
    return accelerationFree_ ? EndStateConstraint::PositionVelocity : EndStateConstraint::PositionVelocityAcceleration;
}

bool cirrt::MulticopterGoalRegion::contains(const KinematicState &state) const
{
    return contains(goal_, tolerance_, getEndStateConstraint(), state, space_->getSpatialDimension());
}

bool cirrt::MulticopterGoalRegion::contains(const KinematicState &goal, double tolerance, EndStateConstraint constraint,
                                            const KinematicState &state, unsigned int d)
{
    const auto fixed = fixedComponents(constraint);
    return (state.position - goal.position).head(d).norm() <= tolerance &&
           (!fixed[1] || state.velocity.head(d) == goal.velocity.head(d)) &&
           (!fixed[2] || state.acceleration.head(d) == goal.acceleration.head(d));
}

Eigen::Vector3d cirrt::MulticopterGoalRegion::sampleBall(ompl::RNG &rng, unsigned int d, double radius)
{
    // a uniform direction, and a distance with density proportional to r^(d-1)
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    do
        for (unsigned int i = 0; i < d; ++i)
            direction[i] = rng.gaussian01();
    while (!(direction.norm() > 1e-12));
    return direction * (radius * std::pow(rng.uniform01(), 1.0 / d) / direction.norm());
}

double cirrt::MulticopterGoalRegion::distanceGoal(const ompl::base::State *st) const
{
    const auto *s = st->as<MulticopterStateSpace::StateType>();
    const unsigned int d = s->getDimension();
    double distance = std::max(0.0, (s->position() - goal_.position.head(d)).norm() - tolerance_);
    if (!velocityFree_)
        distance += (s->velocity() - goal_.velocity.head(d)).norm();
    if (!accelerationFree_)
        distance += (s->acceleration() - goal_.acceleration.head(d)).norm();
    return distance;
}

bool cirrt::MulticopterGoalRegion::isSatisfied(const ompl::base::State *st, double *distance) const
{
    const double d = distanceGoal(st);
    if (distance != nullptr)
        *distance = d;
    return d == 0.0 || d < threshold_;
}

void cirrt::MulticopterGoalRegion::sampleGoal(ompl::base::State *st) const
{
    const unsigned int d = space_->getSpatialDimension();
    KinematicState g = goal_;
    if (tolerance_ > 0.0)
        g.position += sampleBall(rng_, d, tolerance_);
    const std::pair<bool, const ompl::base::RealVectorBounds *> free[2] = {
        {velocityFree_, &space_->getVelocityBounds()}, {accelerationFree_, &space_->getAccelerationBounds()}};
    Eigen::Vector3d *component[2] = {&g.velocity, &g.acceleration};
    for (int c = 0; c < 2; ++c)
        if (free[c].first)
            for (unsigned int i = 0; i < d; ++i)
                (*component[c])[i] = rng_.uniformReal(free[c].second->low[i], free[c].second->high[i]);
    auto *s = st->as<MulticopterStateSpace::StateType>();
    s->setFromVectors(g.position, g.velocity, g.acceleration);
    s->setTime(rng_.uniformReal(0.0, space_->getTimeHorizon()));
}

unsigned int cirrt::MulticopterGoalRegion::maxSampleCount() const
{
    return std::numeric_limits<unsigned int>::max();
}
