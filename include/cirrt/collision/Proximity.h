// Proximity: the nearest obstacle surface point, its outward normal and the signed distance.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_PROXIMITY_
#define CIRRT_COLLISION_PROXIMITY_

#include <Eigen/Core>

namespace cirrt
{
    /** \brief The surface of an obstacle nearest to a position: the answer of every obstacle kind's
        closestPoint(), from which the rapid collision detector places its separating planes (Bucki and Mueller,
        IROS 2019; seed paper, Sec. II-B). */
    struct Proximity
    {
        /** \brief The nearest point of the obstacle's surface. */
        Eigen::Vector3d point;
        /** \brief The outward unit normal there: towards the position when it is outside; for a position inside,
            the normal of the surface it is nearest to. */
        Eigen::Vector3d normal;
        /** \brief Signed distance from the surface: positive outside, negative (minus the penetration depth)
            inside. */
        double distance;
    };
}  // namespace cirrt

#endif
