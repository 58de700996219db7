// TrajectoryRefiner: retiming, shortcuts, waypoint moves (contacts sliding on their face) and subdivision.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/TrajectoryRefiner.h"

#include <algorithm>
#include <cmath>

namespace
{
    /** The base steps of perturb(): position (m), velocity (m/s), acceleration (m/s^2), times the step scale. */
    constexpr double positionStep = 0.1, velocityStep = 0.2, accelerationStep = 0.5;

    /** The 1/5 success rule: the scale grows by this on a success and shrinks on a failure, stationary at a success
        rate of 1/5 (0.2 ln 1.5 + 0.8 ln 0.9 = 0). */
    constexpr double grow = 1.5, shrink = 0.9, smallestScale = 1e-3, largestScale = 4.0;
}  // namespace

cirrt::TrajectoryRefiner::TrajectoryRefiner(const MulticopterMotionValidator *validator,
                                            const ReachabilityTest &reachability, const TimeBounds &bounds,
                                            unsigned int dimension, double minimumDuration,
                                            DurationSearchSettings settings)
  : validator_(validator)
  , reachability_(reachability)
  , bounds_(bounds)
  , dimension_(dimension)
  , minimumDuration_(minimumDuration)
  , settings_(settings)
{
}

bool cirrt::TrajectoryRefiner::feasible(const Waypoint &from, const Waypoint &to, double T)
{
    const KinematicState &a = from.departure(), &b = to.state;
    if (!(T > minimumDuration_) || !reachability_.reachable(a, b, T, to.constraint))
        return false;
    ++checks_;
    return validator_->isValid(MinimumJerkPrimitive(a.position, a.velocity, a.acceleration, b.position, b.velocity,
                                                    b.acceleration, T, to.constraint),
                               endsOf(from, to));
}

std::optional<double> cirrt::TrajectoryRefiner::earliest(const Waypoint &from, const Waypoint &to, double high)
{
    const double low = std::max(minimumDuration_, bounds_.between(from.departure().position, to.state.position));
    return earliestFeasibleDuration(low, high, settings_, [&](double T) { return feasible(from, to, T); });
}

void cirrt::TrajectoryRefiner::followFreeEnd(std::vector<Waypoint> &chain)
{
    Waypoint &last = chain.back();
    if (chain.size() < 2 || last.constraint == EndStateConstraint::PositionVelocityAcceleration)
        return;
    const MinimumJerkPrimitive p = segmentOf(chain, chain.size() - 1);
    last.state.velocity = p.velocity(p.getDuration());
    last.state.acceleration = p.acceleration(p.getDuration());
}

bool cirrt::TrajectoryRefiner::retime(std::vector<Waypoint> &chain)
{
    bool earlier = false;
    for (std::size_t k = 1; k < chain.size(); ++k)
    {
        const double T = chain[k].time - chain[k - 1].time;
        const std::optional<double> e = earliest(chain[k - 1], chain[k], T);
        if (!e || !(*e < T))
            continue;
        for (std::size_t j = k; j < chain.size(); ++j)
            chain[j].time += *e - T;
        earlier = true;
    }
    if (earlier)
        followFreeEnd(chain);
    return earlier;
}

bool cirrt::TrajectoryRefiner::perturb(std::vector<Waypoint> &chain, ompl::RNG &rng)
{
    if (chain.size() < 3)
        return false;
    const std::size_t i = static_cast<std::size_t>(rng.uniformInt(1, static_cast<int>(chain.size()) - 2));
    Waypoint w = chain[i];
    Eigen::Vector3d move = Eigen::Vector3d::Zero();
    for (unsigned int a = 0; a < dimension_; ++a)
    {
        move[a] = positionStep * scale_ * rng.gaussian01();
        w.state.velocity[a] += velocityStep * scale_ * rng.gaussian01();
        w.state.acceleration[a] += accelerationStep * scale_ * rng.gaussian01();
    }
    bool kept = false;
    bool valid = true;
    if (w.collision)
        valid = slideContact(w, move);
    else
        w.state.position += move;
    if (valid)
    {
        const Waypoint &before = chain[i - 1], &after = chain[i + 1];
        const double total = after.time - before.time;
        const double lowAfter =
            std::max(minimumDuration_, bounds_.between(w.departure().position, after.state.position));
        const std::optional<double> into = earliest(before, w, total - lowAfter);
        const std::optional<double> out = into ? earliest(w, after, total - *into) : std::nullopt;
        if (out && *into + *out < total)
        {
            w.time = before.time + *into;
            chain[i] = w;
            const double shift = *into + *out - total;
            for (std::size_t j = i + 1; j < chain.size(); ++j)
                chain[j].time += shift;
            if (i + 2 == chain.size())
                followFreeEnd(chain);
            kept = true;
        }
    }
    scale_ = std::clamp(scale_ * (kept ? grow : shrink), smallestScale, largestScale);
    failures_ = kept ? 0 : failures_ + 1;
    return kept;
}

bool cirrt::TrajectoryRefiner::slideContact(Waypoint &w, const Eigen::Vector3d &move) const
{
    // along the face: the move without its normal component, the same face (normal) still the nearest, the vehicle
    // still at contact distance (within what the detector's time tolerance allows at its speed) and moving into it
    w.state.position += move - move.dot(w.normal) * w.normal;
    const RapidCollisionDetector &detector = validator_->getDetector();
    const Proximity closest = detector.getWorld()->closestPoint(w.obstacle, w.state.position);
    const double gap = closest.distance - detector.getVehicleRadius();
    if (!(gap >= 0.0 && gap <= detector.getTimeTolerance() * w.state.velocity.norm()) ||
        !((closest.normal - w.normal).norm() < 1e-9) || !(w.state.velocity.dot(w.normal) < 0.0))
        return false;
    w.point = closest.point;
    // the collision model gives the state after it (a real impact still)
    const std::optional<KinematicState> post = validator_->postCollisionState(w.state, w.normal);
    if (!post)
        return false;
    w.post = *post;
    return true;
}

bool cirrt::TrajectoryRefiner::shortcut(std::vector<Waypoint> &chain)
{
    bool dropped = false;
    for (std::size_t i = 0; i + 2 < chain.size(); ++i)
        for (std::size_t j = chain.size() - 1; j >= i + 2; --j)
        {
            const double T = chain[j].time - chain[i].time;
            const std::optional<double> e = earliest(chain[i], chain[j], T);
            if (!e || !(*e < T))
                continue;
            for (std::size_t k = j; k < chain.size(); ++k)
                chain[k].time += *e - T;
            chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(i + 1),
                        chain.begin() + static_cast<std::ptrdiff_t>(j));
            followFreeEnd(chain);
            dropped = true;
            break;
        }
    return dropped;
}

bool cirrt::TrajectoryRefiner::subdivide(std::vector<Waypoint> &chain, std::size_t most) const
{
    if (chain.size() < 2 || chain.size() >= most)
        return false;
    std::size_t longest = 1;
    for (std::size_t k = 2; k < chain.size(); ++k)
        if (chain[k].time - chain[k - 1].time > chain[longest].time - chain[longest - 1].time)
            longest = k;
    const MinimumJerkPrimitive p = segmentOf(chain, longest);
    const double half = p.getDuration() / 2;
    Waypoint middle;
    middle.state = p.stateAt(half);
    middle.time = chain[longest - 1].time + half;
    // the segment into the old end is the rest of the same primitive only if that end's state is fixed whole
    if (chain[longest].constraint != EndStateConstraint::PositionVelocityAcceleration)
        chain[longest].state = p.endState();
    chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(longest), middle);
    return true;
}
