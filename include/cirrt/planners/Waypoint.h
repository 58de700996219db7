// Waypoint: one (state, time) node of a trajectory chain with its contact, and the primitive into it (seed Alg. 1).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_WAYPOINT_
#define CIRRT_PLANNERS_WAYPOINT_

#include "cirrt/collision/ContactRules.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace cirrt
{
    /** \brief One node of a trajectory (seed paper Sec. III-A): a (state, time) pair, for a collision node with its
        contact and post-collision state PC(n), and the end-state constraint of the primitive into it. A chain of
        waypoints joined by minimum-jerk primitives over their time differences (Alg. 1) is a trajectory; CIRRTstar's
        tree nodes are waypoints too. */
    struct Waypoint
    {
        KinematicState state;
        double time{0.0};
        /** \brief The end components the primitive into this waypoint leaves free (they were taken from it). */
        EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
        bool collision{false};
        KinematicState post;  // the departure state of a collision node
        std::size_t obstacle{0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};

        /** \brief The state the next primitive leaves from (Alg. 1: a collision node's post-collision state). */
        const KinematicState &departure() const
        {
            return collision ? post : state;
        }
    };

    /** \brief Connect(n1, n2) of Alg. 1: the primitive from \e from's departure to \e to's state over their time
        difference, with the end components \e to's constraint leaves free. */
    inline MinimumJerkPrimitive connect(const Waypoint &from, const Waypoint &to)
    {
        const KinematicState &a = from.departure(), &b = to.state;
        return MinimumJerkPrimitive(a.position, a.velocity, a.acceleration, b.position, b.velocity, b.acceleration,
                                    to.time - from.time, to.constraint);
    }

    /** \brief The normal of \e w's contact if it is a collision node: the departure of the primitive out of it. */
    inline std::optional<Eigen::Vector3d> departureOf(const Waypoint &w)
    {
        return w.collision ? std::optional<Eigen::Vector3d>(w.normal) : std::nullopt;
    }

    /** \brief The contacts at the ends of the primitive from \e from to \e to (MulticopterMotionValidator's
        clearance test): the normal of \e from's contact if it is a collision node, and of \e to's. */
    inline ContactEnds endsOf(const Waypoint &from, const Waypoint &to)
    {
        return {departureOf(from), to.collision ? std::optional<Eigen::Vector3d>(to.normal) : std::nullopt};
    }

    /** \brief The primitive into \e chain[k] from \e chain[k - 1]. */
    inline MinimumJerkPrimitive segmentOf(const std::vector<Waypoint> &chain, std::size_t k)
    {
        return connect(chain[k - 1], chain[k]);
    }
}  // namespace cirrt

#endif
