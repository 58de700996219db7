// RapidCollisionDetector: first contact of primitives with the obstacles (Bucki & Mueller, IROS 2019).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_RAPID_COLLISION_DETECTOR_
#define CIRRT_COLLISION_RAPID_COLLISION_DETECTOR_

#include "cirrt/collision/World.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <atomic>
#include <cstdint>

namespace cirrt
{
    /** \brief Outcome of a first-contact query. */
    enum class CollisionStatus : unsigned char
    {
        /** \brief No contact with any obstacle over the primitive (proven). */
        Free,
        /** \brief A first contact was found (see Contact). */
        Contact,
        /** \brief Neither proven: the primitive grazes an obstacle closer than the resolution can decide. */
        Indeterminate
    };

    /** \brief Return the name of a status ("free", "contact", "indeterminate"). */
    const char *toString(CollisionStatus status);

    /** \brief The first contact of a primitive with the obstacles. */
    struct Contact
    {
        /** \brief Contact time t_c: the start of the last section, at most the time tolerance before the true
            first contact and never after it. */
        double time{0.0};
        /** \brief Index of the obstacle hit (World::getObstacle()). */
        std::size_t obstacle{0};
        /** \brief The point of the obstacle surface closest to the vehicle at t_c. */
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        /** \brief Outward unit surface normal there (from the obstacle towards the vehicle). */
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        /** \brief The primitive's state at t_c, just outside the obstacle inflated by the vehicle radius (inside
            only when the primitive starts in contact). */
        KinematicState preContact;
    };

    /** \brief The obstacles that lie behind a plane, \f$h(n) \le d\f$ (h the support function): those of a wall the
        vehicle strikes or leaves, whose surface is that plane (RapidCollisionDetector::firstContact()). */
    struct PlaneFilter
    {
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        double offset{0.0};
    };

    /** \brief Result of RapidCollisionDetector::firstContact(). */
    struct CollisionResult
    {
        CollisionStatus status{CollisionStatus::Free};
        /** \brief Valid when status is Contact. */
        Contact contact;
    };

    /** \brief Rapid collision detection of minimum-jerk primitives against convex obstacles, with the first
        contact in time: \f$\mathrm{CollisionFree}(\pi)\f$ and \f$\mathrm{CollisionTime}(\pi)\f$ of the seed paper
        (Zha and Mueller, ICRA 2021, Sec. II-B), built on Bucki and Mueller, "Rapid collision detection for
        multicopter trajectories", IROS 2019.

        The vehicle is a sphere of radius r; obstacles are inflated by r. For a section \f$[t_s, t_f]\f$ and one
        obstacle: the position at the midpoint \f$m\f$ inside the inflated obstacle means a contact no later than
        \f$m\f$; otherwise the closest obstacle point \f$c\f$ to \f$p(m)\f$ gives the normal
        \f$n = (p(m) - c) / \|p(m) - c\|\f$ of a separating plane \f$n \cdot x = h(n) + r\f$, with the obstacle's
        support function h (exact, so the plane separates even where the closest point is approximate). If the
        section stays on the free side (MinimumJerkPrimitive::staysInHalfSpace, no sampling) it is free;
        otherwise it is split and, unlike the original which searches the later half first and only
        classifies, the earlier half is searched first. The search stops at the first section whose midpoint
        is in contact once the section is shorter than twice the time tolerance (its start is the contact
        time: all earlier sections are proven free). A section shorter than the tolerance that dips through its
        plane by less than 1 nm is a graze, not a contact (free); one that dips deeper without a confirmed
        contact until it is shorter than 1/1000 of the tolerance is Indeterminate.

        Only obstacles whose bounding boxes meet the primitive's (enclosingBox(), a bound of the per-axis
        extrema of the position polynomial, grown by r) are searched, all of them together: each section is
        resolved against every obstacle that may meet it (filtered again by the section's own enclosing box)
        before any later section, so the first contact over all obstacles needs no obstacle searched to its
        end, and an undecided earlier section makes the answer Indeterminate rather than hiding a contact. A
        section that still meets many obstacles is split before they are tested. The detector holds no
        per-query state: firstContact() is const and
        thread-safe; its counters are atomic. */
    class RapidCollisionDetector
    {
    public:
        /** \throws ompl::Exception without a world, with a negative or non-finite vehicle radius, or a time
            tolerance outside [1e-9, 1e3] s (below it the bisection reaches sections shorter than the rounding of
            their times). */
        RapidCollisionDetector(WorldPtr world, double vehicleRadius = 0.0, double timeTolerance = 1e-3);

        /** \brief The first contact of the primitive over [0, T]. */
        CollisionResult firstContact(const MinimumJerkPrimitive &primitive) const;

        /** \brief The first contact of the primitive over the section [\e from, \e to] of [0, T] (the contact time
            is the primitive's). \throws ompl::Exception unless 0 <= from <= to <= T. */
        CollisionResult firstContact(const MinimumJerkPrimitive &primitive, double from, double to) const;

        /** \brief As firstContact(primitive, from, to), among the obstacles that do not lie behind the plane of
            \e behind (all of them when it is null). */
        CollisionResult firstContact(const MinimumJerkPrimitive &primitive, double from, double to,
                                     const PlaneFilter *behind) const;

        /** \brief The smallest axis-aligned box that contains the position over [0, T] (exact per-axis extrema,
            from the roots of the velocity). */
        static Eigen::AlignedBox3d boundingBox(const MinimumJerkPrimitive &primitive);

        /** \brief A box that contains the position over [0, T]: the box of the Bernstein control points of the
            position (convex hull property). Slightly larger than boundingBox() but about 20 times cheaper; the
            broad phase uses it. */
        static Eigen::AlignedBox3d enclosingBox(const MinimumJerkPrimitive &primitive);

        const WorldPtr &getWorld() const
        {
            return world_;
        }

        double getVehicleRadius() const
        {
            return radius_;
        }

        double getTimeTolerance() const
        {
            return tolerance_;
        }

        /** \brief Number of firstContact() calls. */
        std::uint64_t getPrimitiveCheckCount() const
        {
            return primitiveChecks_.load(std::memory_order_relaxed);
        }

        /** \brief Number of obstacle tests (closest point and plane test of one obstacle on one section). */
        std::uint64_t getObstacleCheckCount() const
        {
            return obstacleChecks_.load(std::memory_order_relaxed);
        }

        /** \brief Number of sections examined (closest-point queries). */
        std::uint64_t getSectionCount() const
        {
            return sections_.load(std::memory_order_relaxed);
        }

        /** \brief Set the counters to zero. */
        void resetCounters();

    private:
        struct Search;

        WorldPtr world_;
        double radius_;
        double tolerance_;
        mutable std::atomic<std::uint64_t> primitiveChecks_{0};
        mutable std::atomic<std::uint64_t> obstacleChecks_{0};
        mutable std::atomic<std::uint64_t> sections_{0};
    };
}  // namespace cirrt

#endif
