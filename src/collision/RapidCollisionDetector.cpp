/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/collision/RapidCollisionDetector.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <boost/container/small_vector.hpp>

#include <cmath>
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
    else if (!(timeTolerance > 0.0) || !std::isfinite(timeTolerance))
        s << "time tolerance must be positive and finite, got " << timeTolerance;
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
    // Bernstein coefficients of p on [0, T]: b_i = sum_{k <= i} C(i, k) / C(5, k) c_k T^k, with the Taylor
    // coefficients c_k of the position. The curve lies in their convex hull.
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    const Eigen::Vector3d e1 = c.col(1) * T, e2 = c.col(2) * (T * T), e3 = c.col(3) * (T * T * T),
                          e4 = c.col(4) * (T * T * T * T), e5 = c.col(5) * (T * T * T * T * T);
    const Eigen::Vector3d &b0 = c.col(0);
    Eigen::AlignedBox3d box(b0);
    box.extend(Eigen::Vector3d(b0 + e1 / 5));
    box.extend(Eigen::Vector3d(b0 + 2 * e1 / 5 + e2 / 10));
    box.extend(Eigen::Vector3d(b0 + 3 * e1 / 5 + 3 * e2 / 10 + e3 / 10));
    box.extend(Eigen::Vector3d(b0 + 4 * e1 / 5 + 6 * e2 / 10 + 4 * e3 / 10 + e4 / 5));
    box.extend(Eigen::Vector3d(b0 + e1 + e2 + e3 + e4 + e5));
    return box;
}

/** The search of one primitive against one obstacle, earliest section first. */
struct cirrt::RapidCollisionDetector::Search
{
    const MinimumJerkPrimitive &primitive;
    const ConvexObstacle &obstacle;
    double radius;
    double tolerance;
    double limit;         // sections starting at or after this time need no search (an earlier contact is known)
    double contactDepth;  // penetrations shallower than this (m) are not contacts
    std::uint64_t sections{0};

    bool inContact(const ConvexObstacle::Proximity &p) const
    {
        return p.distance < radius;
    }

    /** Free, or Contact with the contact time in \e time, or Indeterminate. */
    CollisionStatus run(double ts, double tf, double &time)
    {
        if (ts >= limit)
            return CollisionStatus::Free;
        ++sections;
        const double m = 0.5 * (ts + tf);
        const Eigen::Vector3d x = primitive.position(m);
        const ConvexObstacle::Proximity closest = obstacle.closestPoint(x);
        if (inContact(closest))
        {
            // A contact no later than m; everything before ts is proven free.
            if (m - ts <= tolerance)
            {
                time = ts;
                return CollisionStatus::Contact;
            }
            const CollisionStatus first = run(ts, m, time);
            if (first == CollisionStatus::Free)  // only by rounding at the plane through p(m)
            {
                time = m;
                return CollisionStatus::Contact;
            }
            return first;
        }
        // Separating plane n . y = h(n) + r with the normal towards p(m).
        const Eigen::Vector3d &n = closest.normal;
        const double offset = obstacle.support(n) + radius;
        if (primitive.staysInHalfSpace(offset * n, n, ts, tf))
            return CollisionStatus::Free;
        if (tf - ts < tolerance)
        {
            // A short section that dips through its plane by less than the contact depth tolerance touches
            // the inflated obstacle by less than that too: not a contact.
            const auto lowest = primitive.minimumPlaneDistance(offset * n, n, ts, tf);
            if (lowest.distance >= -contactDepth)
                return CollisionStatus::Free;
            if (tf - ts < 1e-3 * tolerance)
                return CollisionStatus::Indeterminate;
        }
        const CollisionStatus first = run(ts, m, time);
        if (first != CollisionStatus::Free)
            return first;
        return run(m, tf, time);
    }
};

cirrt::CollisionResult cirrt::RapidCollisionDetector::firstContact(const MinimumJerkPrimitive &primitive) const
{
    primitiveChecks_.fetch_add(1, std::memory_order_relaxed);
    CollisionResult result;
    const double T = primitive.getDuration();

    Eigen::AlignedBox3d box = enclosingBox(primitive);
    box.min().array() -= radius_;
    box.max().array() += radius_;
    boost::container::small_vector<std::size_t, 16> candidates;
    world_->queryBox(box, candidates);

    double best = T + 1.0;  // later than any contact
    bool indeterminate = false;
    std::uint64_t sections = 0;
    for (const std::size_t index : candidates)
    {
        const ConvexObstacle &obstacle = world_->getObstacle(index);
        Search search{primitive, obstacle, radius_, tolerance_, best, contactDepth};
        double time = 0.0;
        const CollisionStatus status = search.run(0.0, T, time);
        sections += search.sections;
        if (status == CollisionStatus::Contact && time < best)
        {
            best = time;
            result.contact.obstacle = index;
        }
        else if (status == CollisionStatus::Indeterminate)
            indeterminate = true;
    }
    obstacleChecks_.fetch_add(candidates.size(), std::memory_order_relaxed);
    sections_.fetch_add(sections, std::memory_order_relaxed);

    if (best <= T)
    {
        Contact &c = result.contact;
        c.time = best;
        c.preContact.position = primitive.position(best);
        c.preContact.velocity = primitive.velocity(best);
        c.preContact.acceleration = primitive.acceleration(best);
        const ConvexObstacle &obstacle = world_->getObstacle(c.obstacle);
        const ConvexObstacle::Proximity closest = obstacle.closestPoint(c.preContact.position);
        c.point = closest.point;
        c.normal = closest.normal;
        // An Indeterminate obstacle search may hide an earlier contact only before its own stop; a contact
        // found is still reported (the planner treats it as a contact no later than reported).
        result.status = CollisionStatus::Contact;
    }
    else
        result.status = indeterminate ? CollisionStatus::Indeterminate : CollisionStatus::Free;
    return result;
}
