// RapidCollisionDetector's earliest-first section search over all candidate obstacles; bounding boxes.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/RapidCollisionDetector.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

const char *cirrt::toString(CollisionStatus status)
{
    switch (status)
    {
        case CollisionStatus::Free:
            return "free";
        case CollisionStatus::Contact:
            return "contact";
        case CollisionStatus::Indeterminate:
            return "indeterminate";
    }
    return "unknown";
}

cirrt::RapidCollisionDetector::RapidCollisionDetector(WorldPtr world, double vehicleRadius, double timeTolerance)
    : world_(std::move(world)), radius_(vehicleRadius), tolerance_(timeTolerance)
{
    std::ostringstream s;
    if (!world_)
        s << "a world is required";
    else if (!(vehicleRadius >= 0.0) || !std::isfinite(vehicleRadius))
        s << "vehicle radius must be finite and non-negative, got " << vehicleRadius;
    else if (!(timeTolerance >= 1e-9 && timeTolerance <= 1e3))
        s << "time tolerance must be in [1e-9, 1e3] s, got " << timeTolerance;
    if (!s.str().empty())
        throw ompl::Exception("RapidCollisionDetector: " + s.str());
}

void cirrt::RapidCollisionDetector::resetCounters()
{
    primitiveChecks_ = 0;
    obstacleChecks_ = 0;
    sections_ = 0;
}

Eigen::AlignedBox3d cirrt::RapidCollisionDetector::boundingBox(const MinimumJerkPrimitive &primitive)
{
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    Eigen::AlignedBox3d box(primitive.position(0.0));
    box.extend(primitive.position(T));
    for (int i = 0; i < 3; ++i)
    {
        // extrema of p_i: roots of v_i(t) = sum_k k c_k t^(k-1) inside (0, T)
        const double p[6] = {c(i, 0), c(i, 1), c(i, 2), c(i, 3), c(i, 4), c(i, 5)};
        const double v[5] = {p[1], 2 * p[2], 3 * p[3], 4 * p[4], 5 * p[5]};
        double roots[4];
        const int n = realRootsInInterval(v, 4, 0.0, T, roots);
        for (int k = 0; k < n; ++k)
        {
            const double x = evaluatePolynomial(p, 5, roots[k]);
            box.min()[i] = std::min(box.min()[i], x);
            box.max()[i] = std::max(box.max()[i], x);
        }
    }
    return box;
}

namespace
{
    /** Penetrations of the inflated obstacle shallower than this are grazes, not contacts (1 nm). */
    constexpr double contactDepth = 1e-9;
}  // namespace

Eigen::AlignedBox3d cirrt::RapidCollisionDetector::enclosingBox(const MinimumJerkPrimitive &primitive)
{
    return primitive.enclosingBox(0.0, primitive.getDuration());
}

/** The search of one primitive against all candidate obstacles at once, earliest section first: every section
    is resolved against every obstacle that may meet it before any later section is looked at, so the first
    contact over all obstacles is found without searching each obstacle to the end. */
struct cirrt::RapidCollisionDetector::Search
{
    using Candidates = boost::container::small_vector<std::size_t, 16>;

    const MinimumJerkPrimitive &primitive;
    const World &world;
    double radius;
    double tolerance;
    const PlaneFilter *behind{nullptr};  // obstacles behind this plane are not searched
    std::uint64_t sections{0};
    std::uint64_t tests{0};

    /** At most this many candidates are gathered for one section; a section that meets more is split. */
    static constexpr std::size_t maxCandidates = 16;

    /** The obstacles whose boxes meet \e box, or false when there are more than maxCandidates. */
    bool gather(const Eigen::AlignedBox3d &box, Candidates &out) const
    {
        out.clear();
        return world.visitBoxUpTo(box, maxCandidates,
                                  [&](std::size_t i)
                                  {
                                      if (!hidden(i))
                                          out.push_back(i);
                                      return true;
                                  });
    }

    /** Whether obstacle \e i lies behind the filter's plane (not searched). */
    bool hidden(std::size_t i) const
    {
        return behind != nullptr && world.support(i, behind->normal) <= behind->offset;
    }

    /** Free, or Contact (time and obstacle set), or Indeterminate, over [ts, tf] against \e candidates (null:
        not gathered yet, the section met too many obstacles). */
    CollisionStatus run(double ts, double tf, const Candidates *candidates, double &time, std::size_t &obstacle)
    {
        ++sections;
        const double m = 0.5 * (ts + tf);
        const Eigen::Vector3d x = primitive.position(m);
        // Sections shrink: keep only the obstacles whose boxes meet this one's (not worth it for one or two).
        Candidates open;  // obstacles that this section may touch
        bool gathered = true;
        Eigen::AlignedBox3d box;
        if (candidates == nullptr || candidates->size() > 2)
        {
            box = primitive.enclosingBox(ts, tf);
            box.min().array() -= radius;
            box.max().array() += radius;
            if (candidates == nullptr)
                gathered = gather(box, open);  // from the broad phase
            else
                for (const std::size_t i : *candidates)
                    if (world.getBoundingBox(i).intersects(box))
                        open.push_back(i);
        }
        else
            open = *candidates;
        if (gathered && open.size() > 2 && tf - ts > tolerance)
        {
            // An obstacle whose box covers the section's box stays a candidate of every part of it however
            // finely it is split, although it may be far away (a long wall at an angle): test it now, keep it
            // only if its separating plane does not clear the whole section.
            std::size_t kept = 0;
            for (const std::size_t i : open)
            {
                if (world.getBoundingBox(i).contains(box) && clears(i, x, ts, tf))
                    continue;
                open[kept++] = i;
            }
            open.resize(kept);
        }
        if ((!gathered || open.size() > 2) && tf - ts > tolerance)
        {
            // In clutter, split before testing: the halves meet fewer obstacles, and the later half is not
            // needed at all if the earlier one has a contact.
            const Candidates *pass = gathered ? &open : nullptr;
            const CollisionStatus first = run(ts, m, pass, time, obstacle);
            if (first != CollisionStatus::Free)
                return first;
            return run(m, tf, pass, time, obstacle);
        }
        if (!gathered)  // a short section among very many obstacles: test them all
        {
            open.clear();
            world.queryBox(box, open);
            open.erase(std::remove_if(open.begin(), open.end(), [&](std::size_t i) { return hidden(i); }), open.end());
        }
        const Candidates inBox = open;
        open.clear();
        Candidates touching;  // obstacles in contact at m
        for (const std::size_t i : inBox)
        {
            ++tests;
            const Proximity closest = world.closestPoint(i, x);
            if (closest.distance < radius)
            {
                touching.push_back(i);  // a contact no later than m
                open.push_back(i);
                continue;
            }
            // Separating plane n . y = h(n) + r with the normal towards p(m).
            const Eigen::Vector3d &n = closest.normal;
            const double offset = world.support(i, n) + radius;
            if (primitive.staysInHalfSpace(offset * n, n, ts, tf))
                continue;
            // A short section that dips through its plane by less than the contact depth touches the inflated
            // obstacle by less than that too: a graze, not a contact.
            if (tf - ts < tolerance && primitive.minimumPlaneDistance(offset * n, n, ts, tf).distance >= -contactDepth)
                continue;
            open.push_back(i);
        }
        if (!touching.empty())
        {
            // Everything before ts is proven free.
            if (m - ts <= tolerance)
            {
                time = ts;
                // of the obstacles certainly hit by m, the one nearest to the pre-contact position
                obstacle = nearest(touching, primitive.position(ts));
                return CollisionStatus::Contact;
            }
            const CollisionStatus first = run(ts, m, &open, time, obstacle);
            if (first == CollisionStatus::Free)  // only by rounding at a plane through p(m)
            {
                time = m;
                obstacle = nearest(touching, x);
                return CollisionStatus::Contact;
            }
            // Indeterminate: the earlier half has a section it could not resolve, free before its start (time);
            // the contact at m is proven, so the first contact is no earlier than that start: report it there.
            return CollisionStatus::Contact;
        }
        if (open.empty())
            return CollisionStatus::Free;
        if (tf - ts < 1e-3 * tolerance)
        {
            // Everything before ts is free; a caller that has proven a contact later reports it from here.
            time = ts;
            obstacle = nearest(open, primitive.position(ts));
            return CollisionStatus::Indeterminate;
        }
        const CollisionStatus first = run(ts, m, &open, time, obstacle);
        if (first == CollisionStatus::Contact)
            return first;
        if (first == CollisionStatus::Free)
            return run(m, tf, &open, time, obstacle);
        // The earlier half is free up to an unresolved section, closer to an obstacle than the search can tell
        // apart from touching it. If a contact is proven later, the vehicle touches no later than there: report
        // the contact at that section's start, the last state proven free. Otherwise it stays indeterminate.
        const double unresolvedTime = time;
        const std::size_t unresolvedObstacle = obstacle;
        const CollisionStatus second = run(m, tf, &open, time, obstacle);
        time = unresolvedTime;
        obstacle = unresolvedObstacle;
        return second == CollisionStatus::Contact ? CollisionStatus::Contact : CollisionStatus::Indeterminate;
    }

    /** True when the separating plane of obstacle \e i at p(m) = \e x proves the section [ts, tf] free of it. */
    bool clears(std::size_t i, const Eigen::Vector3d &x, double ts, double tf)
    {
        ++tests;
        const Proximity closest = world.closestPoint(i, x);
        if (!(closest.distance >= radius))
            return false;
        return primitive.staysInHalfSpace((world.support(i, closest.normal) + radius) * closest.normal,
                                          closest.normal, ts, tf);
    }

    /** The obstacle of \e candidates nearest to \e x (the one the vehicle hits first at a contact); of
        obstacles at the same distance (touching voxels), the lowest index, whatever the broad phase's order. */
    std::size_t nearest(const Candidates &candidates, const Eigen::Vector3d &x) const
    {
        std::size_t best = candidates.front();
        double distance = std::numeric_limits<double>::infinity();
        for (const std::size_t i : candidates)
        {
            const double d = world.closestPoint(i, x).distance;
            if (d < distance || (d == distance && i < best))
            {
                distance = d;
                best = i;
            }
        }
        return best;
    }
};

cirrt::CollisionResult cirrt::RapidCollisionDetector::firstContact(const MinimumJerkPrimitive &primitive) const
{
    return firstContact(primitive, 0.0, primitive.getDuration());
}

cirrt::CollisionResult cirrt::RapidCollisionDetector::firstContact(const MinimumJerkPrimitive &primitive, double from,
                                                                   double to) const
{
    return firstContact(primitive, from, to, nullptr);
}

cirrt::CollisionResult cirrt::RapidCollisionDetector::firstContact(const MinimumJerkPrimitive &primitive, double from,
                                                                   double to, const PlaneFilter *behind) const
{
    if (!(from >= 0.0 && from <= to && to <= primitive.getDuration()))
        throw ompl::Exception("RapidCollisionDetector::firstContact: the section [" + std::to_string(from) + ", " +
                              std::to_string(to) + "] is not within [0, " + std::to_string(primitive.getDuration()) +
                              "]");
    primitiveChecks_.fetch_add(1, std::memory_order_relaxed);
    CollisionResult result;
    Search search{primitive, *world_, radius_, tolerance_, behind};
    double time = 0.0;
    std::size_t obstacle = 0;
    result.status = search.run(from, to, nullptr, time, obstacle);
    obstacleChecks_.fetch_add(search.tests, std::memory_order_relaxed);
    sections_.fetch_add(search.sections, std::memory_order_relaxed);
    if (result.status == CollisionStatus::Contact)
    {
        Contact &c = result.contact;
        c.time = time;
        c.obstacle = obstacle;
        c.preContact.position = primitive.position(time);
        c.preContact.velocity = primitive.velocity(time);
        c.preContact.acceleration = primitive.acceleration(time);
        const Proximity closest = world_->closestPoint(obstacle, c.preContact.position);
        c.point = closest.point;
        c.normal = closest.normal;
    }
    return result;
}
