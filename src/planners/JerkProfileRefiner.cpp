// JerkProfileRefiner: a profile's flight through its contacts to the goal, and the moves of the profile.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/JerkProfileRefiner.h"

#include "cirrt/planners/DurationSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** Pieces are never shorter than this (s), nor longer than this. */
    constexpr double shortestPiece = 0.02, longestPiece = 10.0;

    /** A simulation stops after this many contacts (a profile that bounces on and on is refused). */
    constexpr int mostContacts = 8;

    /** The base steps of improve(), times the step scale: jerk, as a share of the box's width; durations, as a
        factor exp(step N(0, 1)). */
    constexpr double jerkStep = 0.3, durationStep = 0.3;

    /** The share of improve()'s moves that reflect one axis's jerk over the window about the middle of its bounds:
        a bang-bang profile then switches between its extremes there, which carries the flight over to another
        sequence of contacts (a wall on the other side) that small steps do not reach. 1 s medians on hysst_tunnel
        (60 seeds): 4.37 s without, 4.17 / 4.15 / 4.20 s at 0.1 / 0.25 / 0.5. */
    constexpr double reflectionShare = 0.25;

    /** The 1/5 success rule (as TrajectoryRefiner). */
    constexpr double grow = 1.5, shrink = 0.9, smallestScale = 1e-3, largestScale = 2.0;

    /** Samples per piece of the search for the goal entry, and bisections after it. */
    constexpr int entrySamples = 24, mostEntrySamples = 2000, entryBisections = 30;

    /** The score of a profile that does not arrive: this plus its closest distance to the goal (m). */
    constexpr double missed = 1e6;

    /** The connection to a goal state (end of the last piece). */
    constexpr cirrt::DurationSearchSettings arrivalScan{12, 6};
}  // namespace

cirrt::JerkProfileRefiner::JerkProfileRefiner(const MulticopterMotionValidator *validator,
                                              const ReachabilityTest &reachability, const TimeBounds &bounds,
                                              const Eigen::Vector3d &jerkLow, const Eigen::Vector3d &jerkHigh,
                                              unsigned int dimension, const GoalSpecification &goal, bool contacts,
                                              double horizon, double minimumDuration)
  : validator_(validator)
  , reachability_(reachability)
  , bounds_(bounds)
  , jerkLow_(jerkLow + 1e-6 * (jerkHigh - jerkLow))
  , jerkHigh_(jerkHigh - 1e-6 * (jerkHigh - jerkLow))
  , dimension_(dimension)
  , goal_(goal)
  , freeEnd_(goal.tolerance > 0.0 && goal.constraint == EndStateConstraint::Position)
  , contacts_(contacts)
  , horizon_(horizon)
  , minimumDuration_(minimumDuration)
{
    for (unsigned int a = dimension_; a < 3; ++a)
        jerkLow_[a] = jerkHigh_[a] = 0.0;
}

cirrt::MinimumJerkPrimitive cirrt::JerkProfileRefiner::cubic(const KinematicState &from, const Eigen::Vector3d &jerk,
                                                             double T)
{
    const Eigen::Vector3d p = from.position + T * (from.velocity + T * (from.acceleration / 2 + T * jerk / 6));
    const Eigen::Vector3d v = from.velocity + T * (from.acceleration + T * jerk / 2);
    const Eigen::Vector3d a = from.acceleration + T * jerk;
    return MinimumJerkPrimitive(from.position, from.velocity, from.acceleration, p, v, a, T);
}

cirrt::JerkProfile cirrt::JerkProfileRefiner::profileOf(const std::vector<Waypoint> &chain, std::size_t pieces) const
{
    JerkProfile profile;
    if (chain.size() < 2)
        return profile;
    const double whole = chain.back().time - chain.front().time;
    const double longest = std::max(shortestPiece, whole / static_cast<double>(std::max<std::size_t>(pieces, 1)));
    for (std::size_t k = 1; k < chain.size(); ++k)
    {
        const MinimumJerkPrimitive p = segmentOf(chain, k);
        const double T = p.getDuration();
        const int n = std::max(1, static_cast<int>(std::ceil(T / longest - 1e-9)));
        for (int i = 0; i < n; ++i)
        {
            const double t0 = T * i / n, t1 = T * (i + 1) / n;
            Eigen::Vector3d j = (p.acceleration(t1) - p.acceleration(t0)) / (t1 - t0);
            profile.jerk.push_back(j.cwiseMax(jerkLow_).cwiseMin(jerkHigh_));
            profile.duration.push_back(std::max(shortestPiece, t1 - t0));
        }
    }
    return profile;
}

double cirrt::JerkProfileRefiner::goalEntry(const MinimumJerkPrimitive &p, double &closest) const
{
    const double T = p.getDuration();
    auto distance = [&](double t) { return (p.position(t) - goal_.state.position).norm(); };
    if (!freeEnd_)
    {
        // (a goal state is reached by the connection after the last piece: only the distance matters here)
        closest = std::min({closest, distance(T / 2), distance(T)});
        return -1.0;
    }
    const double radius = goal_.tolerance * (1 - 1e-6);
    // samples no farther apart than half the tolerance (a bound of the speed over the piece: |v0| + |a0| T +
    // |j| T^2 / 2), up to mostEntrySamples: a pass through the region shorter than that may still fall between
    // them; the bisection then finds an entry, the earliest one unless the pass leaves and enters again in between
    const double speed = p.velocity(0).norm() + p.acceleration(0).norm() * T + p.gamma().norm() * T * T / 2;
    const int samples = static_cast<int>(
        std::clamp(std::ceil(T * speed / (goal_.tolerance / 2)), double(entrySamples), double(mostEntrySamples)));
    double before = 0.0;
    for (int i = 1; i <= samples; ++i)
    {
        const double t = T * i / samples;
        const double d = distance(t);
        closest = std::min(closest, d);
        if (d <= radius)
        {
            // the entry lies in (before, t]: bisection keeps t inside
            double low = before, high = t;
            for (int r = 0; r < entryBisections; ++r)
            {
                const double mid = (low + high) / 2;
                (distance(mid) <= radius ? high : low) = mid;
            }
            return high;
        }
        before = t;
    }
    return -1.0;
}

std::vector<cirrt::Waypoint> cirrt::JerkProfileRefiner::simulate(const Waypoint &start, const JerkProfile &profile,
                                                                 double &score)
{
    std::vector<Waypoint> chain{start};
    chain.front().constraint = EndStateConstraint::PositionVelocityAcceleration;
    double closest = (start.departure().position - goal_.state.position).norm();
    score = missed + closest;
    const RapidCollisionDetector &detector = validator_->getDetector();
    int contacts = 0;
    auto push = [&](const MinimumJerkPrimitive &p, double time) {
        Waypoint w;
        const double T = p.getDuration();
        w.state = p.stateAt(T);
        w.time = time;
        chain.push_back(w);
    };
    // the rest of isValid() for a piece that the first-contact search has shown collision-free (up to its contact
    // at its end, if any: the arrival of the clearance test)
    const auto keepsLimits = [&](const MinimumJerkPrimitive &q, const std::optional<Eigen::Vector3d> &arrival) {
        return validator_->getInputFeasibilityChecker().check(q) == InputFeasibility::Feasible &&
               validator_->staysInBounds(q) && validator_->keepsClearance(q, {departureOf(chain.back()), arrival});
    };
    flown_ = profile.jerk.size();
    for (std::size_t k = 0; k < profile.jerk.size(); ++k)
    {
        flown_ = k + 1;
        double remaining = profile.duration[k];
        while (remaining > minimumDuration_)
        {
            const KinematicState from = chain.back().departure();
            const double t = chain.back().time;
            const MinimumJerkPrimitive whole = cubic(from, profile.jerk[k], remaining);
            ++checks_;
            const CollisionResult hit = detector.firstContact(whole);
            if (hit.status == CollisionStatus::Indeterminate)
                return {};
            const double reach = hit.status == CollisionStatus::Contact ? hit.contact.time : remaining;
            if (!(reach > minimumDuration_))
                return {};  // in contact at once
            const MinimumJerkPrimitive piece = hit.status == CollisionStatus::Contact
                                                   ? cubic(from, profile.jerk[k], reach)
                                                   : whole;
            const double entry = goalEntry(piece, closest);
            score = missed + closest;
            if (entry > 0.0)
            {
                const MinimumJerkPrimitive last = cubic(from, profile.jerk[k], entry);
                if (!keepsLimits(last, std::nullopt))
                    return {};
                push(last, t + entry);
                score = chain.back().time;
                return chain;
            }
            if (!keepsLimits(piece, hit.status == CollisionStatus::Contact
                                        ? std::optional<Eigen::Vector3d>(hit.contact.normal)
                                        : std::nullopt))
                return {};
            push(piece, t + reach);
            remaining -= reach;
            if (remaining < shortestPiece)
                remaining = 0.0;  // (a sliver after a contact: its cubic, rebuilt from its end states, is too inexact)
            if (hit.status == CollisionStatus::Contact)
            {
                Waypoint &w = chain.back();
                const Contact &c = hit.contact;
                const std::optional<KinematicState> post = validator_->postCollisionState(w.state, c.normal);
                if (!contacts_ || !post || ++contacts > mostContacts)
                    return {};
                w.collision = true;
                w.post = *post;
                w.obstacle = c.obstacle;
                w.point = c.point;
                w.normal = c.normal;
            }
        }
    }
    return connectToGoal(chain, score) ? chain : std::vector<Waypoint>{};
}

bool cirrt::JerkProfileRefiner::connectToGoal(std::vector<Waypoint> &chain, double &score)
{
    // the goal (the closest point of a region), by the earliest feasible connection from the end of the last piece
    const KinematicState from = chain.back().departure();
    KinematicState to = goal_.state;
    to.position = closestGoalPosition(goal_.state.position, goal_.tolerance, from.position);
    const double low = std::max(minimumDuration_, bounds_.between(from.position, to.position));
    const std::optional<double> T =
        earliestFeasibleDuration(low, std::max(low, horizon_), arrivalScan, [&](double duration) {
            if (!reachability_.reachable(from, to, duration, goal_.constraint))
                return false;
            ++checks_;
            return validator_->isValid(MinimumJerkPrimitive(from.position, from.velocity, from.acceleration,
                                                            to.position, to.velocity, to.acceleration, duration,
                                                            goal_.constraint),
                                       {departureOf(chain.back()), std::nullopt});
        });
    if (!T)
        return false;
    const MinimumJerkPrimitive p(from.position, from.velocity, from.acceleration, to.position, to.velocity,
                                 to.acceleration, *T, goal_.constraint);
    Waypoint w;
    w.state = {to.position, p.velocity(*T), p.acceleration(*T)};
    w.time = chain.back().time + *T;
    w.constraint = goal_.constraint;
    chain.push_back(w);
    score = w.time;
    return true;
}

bool cirrt::JerkProfileRefiner::improve(const Waypoint &start, JerkProfile &profile, double &score, ompl::RNG &rng)
{
    // (the pieces after the goal entry are not flown: moves there change nothing)
    const int n = static_cast<int>(std::min(profile.jerk.size(), flown_ + 1));
    if (n == 0)
        return false;
    JerkProfile moved = profile;
    // a window of one to four pieces
    const int width = std::min(n, rng.uniformInt(1, 4));
    const int first = rng.uniformInt(0, n - width);
    if (rng.uniform01() < reflectionShare)
    {
        // one axis's jerk over the window reflected about the middle of its bounds
        const unsigned int a = static_cast<unsigned int>(rng.uniformInt(0, static_cast<int>(dimension_) - 1));
        const double middle = (jerkLow_[a] + jerkHigh_[a]) / 2;
        for (int k = first; k < first + width; ++k)
            moved.jerk[k][a] = std::clamp(2 * middle - moved.jerk[k][a], jerkLow_[a], jerkHigh_[a]);
    }
    else
        for (int k = first; k < first + width; ++k)
        {
            for (unsigned int a = 0; a < dimension_; ++a)
            {
                const double j = moved.jerk[k][a] + jerkStep * scale_ * (jerkHigh_[a] - jerkLow_[a]) * rng.gaussian01();
                moved.jerk[k][a] = std::clamp(j, jerkLow_[a], jerkHigh_[a]);
            }
            moved.duration[k] =
                std::clamp(moved.duration[k] * std::exp(durationStep * scale_ * rng.gaussian01()), shortestPiece,
                           longestPiece);
        }
    double movedScore = 0.0;
    const std::size_t flown = flown_;
    simulate(start, moved, movedScore);
    const bool kept = movedScore < score;
    if (!kept)
        flown_ = flown;
    else
    {
        profile = std::move(moved);
        score = movedScore;
    }
    scale_ = std::clamp(scale_ * (kept ? grow : shrink), smallestScale, largestScale);
    if (scale_ <= smallestScale * 1.0001)
        scale_ = 1.0;  // converged: start again with large moves (the arrival is not a smooth function of the input)
    return kept;
}
