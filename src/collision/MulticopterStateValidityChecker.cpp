// MulticopterStateValidityChecker's rules in order: the first one a state breaks, and its message.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/MulticopterStateValidityChecker.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>
#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>

cirrt::MulticopterStateValidityChecker::MulticopterStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                        WorldPtr world, double vehicleRadius,
                                                                        const InputFeasibilityChecker &inputs)
    : ompl::base::StateValidityChecker(si),
      world_(std::move(world)),
      radius_(vehicleRadius),
      fmin_(inputs.getMinThrust()),
      fmax_(inputs.getMaxThrust()),
      gravity_(inputs.getGravity())
{
    if (dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get()) == nullptr)
        throw ompl::Exception("MulticopterStateValidityChecker: the state space must be a MulticopterStateSpace");
    if (!world_)
        throw ompl::Exception("MulticopterStateValidityChecker: a world is required");
    if (!(vehicleRadius >= 0.0) || !std::isfinite(vehicleRadius))
        throw ompl::Exception("MulticopterStateValidityChecker: vehicle radius must be finite and non-negative, got " +
                              std::to_string(vehicleRadius));
}

bool cirrt::MulticopterStateValidityChecker::isValid(const ompl::base::State *state) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    return firstViolation(state, nullptr) == StateViolation::Rule::None;
}

cirrt::StateViolation::Rule cirrt::MulticopterStateValidityChecker::firstViolation(const ompl::base::State *state,
                                                                                   StateViolation *detail) const
{
    using Rule = StateViolation::Rule;
    const auto *s = state->as<MulticopterStateSpace::StateType>();
    const auto setAxis = [detail](unsigned int axis)
    {
        if (detail != nullptr)
            detail->axis = axis;
    };
    if (!si_->satisfiesBounds(state))
    {
        if (detail == nullptr)
            return Rule::PositionBounds;  // isValid() needs no reason
        // the first component whose subspace rejects it (OMPL's tolerances), and its first axis out of bounds
        const auto *space = si_->getStateSpace()->as<MulticopterStateSpace>();
        const unsigned int d = space->getSpatialDimension();
        const Rule rules[] = {Rule::PositionBounds, Rule::VelocityBounds, Rule::AccelerationBounds};
        const ompl::base::RealVectorBounds *bounds[] = {&space->getPositionBounds(), &space->getVelocityBounds(),
                                                        &space->getAccelerationBounds()};
        const Eigen::Vector3d values[] = {s->position3(), s->velocity3(), s->acceleration3()};
        for (unsigned int k = 0; k < 3; ++k)
        {
            if (space->getSubspace(k)->satisfiesBounds(s->components[k]))
                continue;
            for (unsigned int i = 0; i < d; ++i)
                if (!(values[k][i] >= bounds[k]->low[i] && values[k][i] <= bounds[k]->high[i]))
                {
                    setAxis(i);
                    break;
                }
            return rules[k];
        }
        return Rule::TimeBounds;
    }
    const Eigen::Vector3d x = s->position3();
    const double f = (s->acceleration3() - gravity_).norm();
    if (!(f >= fmin_ && f <= fmax_))
        return Rule::Thrust;
    if (const auto &bounds = world_->getBounds())
        for (unsigned int i = 0; i < 3; ++i)
            if (!(x[i] - radius_ >= bounds->min()[i] && x[i] + radius_ <= bounds->max()[i]))  // NaN too
            {
                setAxis(i);
                return Rule::Workspace;
            }
    boost::container::small_vector<std::size_t, 16> candidates;
    world_->queryBox(Eigen::AlignedBox3d(x.array() - radius_, x.array() + radius_), candidates);
    if (detail != nullptr)  // the obstacle of lowest index that contains the state, whatever the broad phase's order
        std::sort(candidates.begin(), candidates.end());
    for (const std::size_t i : candidates)
        if (world_->contains(i, x, radius_))
        {
            if (detail != nullptr)
                detail->obstacle = i;
            return Rule::Obstacle;
        }
    return Rule::None;
}

cirrt::StateViolation cirrt::MulticopterStateValidityChecker::explain(const ompl::base::State *state) const
{
    using Rule = StateViolation::Rule;
    StateViolation v;
    v.rule = firstViolation(state, &v);
    const auto *space = si_->getStateSpace()->as<MulticopterStateSpace>();
    const unsigned int d = space->getSpatialDimension();
    const auto *s = state->as<MulticopterStateSpace::StateType>();
    const char *const axis[] = {"x", "y", "z"};
    const auto range = [&v](const ompl::base::RealVectorBounds &b)
    { return "[" + formatNumber(b.low[v.axis]) + ", " + formatNumber(b.high[v.axis]) + "]"; };
    switch (v.rule)
    {
        case Rule::None:
            break;
        case Rule::PositionBounds:
            v.message = "position " + formatVector(s->position3(), d) + " outside the position bounds " +
                        range(space->getPositionBounds()) + " on axis " + axis[v.axis];
            break;
        case Rule::VelocityBounds:
            v.message = "velocity " + formatVector(s->velocity3(), d) + " outside the velocity bounds " +
                        range(space->getVelocityBounds()) + " on axis " + axis[v.axis];
            break;
        case Rule::AccelerationBounds:
            v.message = "acceleration " + formatVector(s->acceleration3(), d) + " outside the acceleration bounds " +
                        range(space->getAccelerationBounds()) + " on axis " + axis[v.axis];
            break;
        case Rule::TimeBounds:
            v.message = "time " + formatNumber(s->getTime()) + " outside [0, " + formatNumber(space->getTimeHorizon()) +
                        "]";
            break;
        case Rule::Thrust:
            v.message = "acceleration " + formatVector(s->acceleration3(), d) + " needs the thrust " +
                        formatNumber((s->acceleration3() - gravity_).norm()) + " m/s^2, outside the thrust limits [" +
                        formatNumber(fmin_) + ", " + formatNumber(fmax_) + "]";
            break;
        case Rule::Workspace:
        {
            const auto &bounds = *world_->getBounds();
            v.message = "outside the world's bounds, min " + formatVector(bounds.min(), 3) + " max " +
                        formatVector(bounds.max(), 3) + ", shrunk by the vehicle radius " + formatNumber(radius_) +
                        " (on axis " + axis[v.axis] + ")";
            break;
        }
        case Rule::Obstacle:
            v.message = "in collision with obstacle " + std::to_string(v.obstacle) + " (" +
                        world_->getObstacleName(v.obstacle) + ") inflated by the vehicle radius " +
                        formatNumber(radius_);
            break;
    }
    return v;
}
