// NodeSampler: goal, propagated, uniform and free-end samples, with uniform or informed times.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/NodeSampler.h"

#include "cirrt/spaces/MulticopterGoalRegion.h"

#include <algorithm>

cirrt::NodeSampler::NodeSampler(const MulticopterStateSpace *space, const GoalSpecification &goal,
                                const TimeBounds &bounds, bool boundsHold, const Eigen::Vector3d &jerkLow,
                                const Eigen::Vector3d &jerkHigh, double minimumDuration)
  : space_(space)
  , goal_(goal)
  , bounds_(bounds)
  , boundsHold_(boundsHold)
  , jerkLow_(jerkLow)
  , jerkHigh_(jerkHigh)
  , minimumDuration_(minimumDuration)
{
    const unsigned int n = space_->getSpatialDimension();
    haveJerkBox_ = jerkLow_.head(n).allFinite() && jerkHigh_.head(n).allFinite();
}

cirrt::NodeSampler::Sample cirrt::NodeSampler::sample(ompl::RNG &rng, const Settings &settings, double tEnd,
                                                      const Tree &tree) const
{
    Sample out;
    KinematicState &state = out.state;
    out.goal = rng.uniform01() < settings.goalBias;
    out.time = rng.uniformReal(0.0, tEnd);
    const unsigned int d = space_->getSpatialDimension();
    if (out.goal)
    {
        // a goal position uniform in the ball of the tolerance (the free components follow the parent)
        state = goal_.state;
        if (goal_.tolerance > 0.0)
            state.position += MulticopterGoalRegion::sampleBall(rng, d, goal_.tolerance);
        out.constraint = goal_.constraint;
        out.leaf = goal_.constraint != EndStateConstraint::PositionVelocityAcceleration;
        if (settings.informedFraction > 0.0 && boundsHold_ && rng.uniform01() < settings.informedFraction)
            out.time = rng.uniformReal(std::min(bounds_.fromStart(state.position), tEnd), tEnd);
        return out;
    }
    if (settings.propagationFraction > 0.0 && haveJerkBox_ && rng.uniform01() < settings.propagationFraction)
    {
        // (out of the bounds: a uniform sample instead, so that the mix of samples stays as set)
        if (propagated(rng, settings, tEnd, tree, out))
            return out;
    }
    const bool freeEnd = settings.freeEndFraction > 0.0 && rng.uniform01() < settings.freeEndFraction;
    // (drawn only with informed sampling on: the paper's samples draw exactly what they drew before it)
    const bool informed = settings.informedFraction > 0.0 && boundsHold_ && rng.uniform01() < settings.informedFraction;
    const ompl::base::RealVectorBounds *bounds[3] = {&space_->getPositionSamplingBounds(), &space_->getVelocityBounds(),
                                                     &space_->getAccelerationBounds()};
    Eigen::Vector3d *values[3] = {&state.position, &state.velocity, &state.acceleration};
    for (int attempt = 0;; ++attempt)
    {
        // a position and a time (free end: the velocity and acceleration, placeholders 0, follow the parent), or a
        // full state
        for (int c = 0; c < 3; ++c)
        {
            values[c]->setZero();
            if (c == 0 || !freeEnd)
                for (unsigned int i = 0; i < d; ++i)
                    (*values[c])[i] = rng.uniformReal(bounds[c]->low[i], bounds[c]->high[i]);
        }
        if (!informed || informedTime(rng, tEnd, out) || attempt == 7)
            break;
    }
    if (freeEnd)
        out.constraint = EndStateConstraint::Position;
    return out;
}

bool cirrt::NodeSampler::informedTime(ompl::RNG &rng, double tEnd, Sample &out) const
{
    const double low = bounds_.fromStart(out.state.position), high = tEnd - bounds_.toGoal(out.state.position);
    if (!(high > low))
        return false;
    out.time = rng.uniformReal(low, high);
    return true;
}

bool cirrt::NodeSampler::propagated(ompl::RNG &rng, const Settings &settings, double tEnd, const Tree &tree,
                                    Sample &out) const
{
    const unsigned int d = space_->getSpatialDimension();
    const double startTime = tree.startTime();
    Origin from;
    const std::size_t depth = tree.bestDepth();
    if (depth > 0 && rng.uniform01() < settings.propagationPathBias)
        // a node of the best trajectory (not its goal node): refines the best trajectory's neighbourhood
        from = tree.bestAncestor(static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(depth) - 1)));
    for (int attempt = 0; attempt < 8 && from.departure == nullptr; ++attempt)
    {
        Origin o;
        if (tree.origin(static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(tree.size()) - 1)), o) &&
            o.time - startTime < tEnd)
            from = o;
    }
    if (from.departure == nullptr)
        return false;
    Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
    for (unsigned int i = 0; i < d; ++i)
    {
        // inside the box by a hair, so that rounding keeps the arc within the bounds
        const double low = jerkLow_[i] * (1 - 1e-6), high = jerkHigh_[i] * (1 - 1e-6);
        jerk[i] = rng.uniform01() < 0.5 ? (rng.uniform01() < 0.5 ? low : high) : rng.uniformReal(low, high);
    }
    const double tau = rng.uniformReal(0.0, tEnd / 2);
    if (!(tau > minimumDuration_))
        return false;
    // the constant-jerk arc from the node
    const KinematicState &s = *from.departure;
    out.state.position = s.position + tau * (s.velocity + tau * (s.acceleration / 2 + tau * jerk / 6));
    out.state.velocity = s.velocity + tau * (s.acceleration + tau * jerk / 2);
    out.state.acceleration = s.acceleration + tau * jerk;
    out.time = from.time + tau - startTime;
    if (!(out.time <= tEnd))
        return false;  // too late to improve the best trajectory
    const ompl::base::RealVectorBounds *bounds[3] = {&space_->getPositionSamplingBounds(), &space_->getVelocityBounds(),
                                                     &space_->getAccelerationBounds()};
    const Eigen::Vector3d *values[3] = {&out.state.position, &out.state.velocity, &out.state.acceleration};
    for (int c = 0; c < 3; ++c)
        for (unsigned int i = 0; i < d; ++i)
            if (!((*values[c])[i] >= bounds[c]->low[i] && (*values[c])[i] <= bounds[c]->high[i]))
                return false;
    return true;
}
