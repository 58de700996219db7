// KinematicState: position, velocity and acceleration at one instant (the seed paper's state s, Sec. III-A).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_KINEMATIC_STATE_
#define CIRRT_PRIMITIVE_KINEMATIC_STATE_

#include <Eigen/Core>

namespace cirrt
{
    /** \brief The vehicle state \f$s = (x, \dot{x}, \ddot{x})\f$ of the seed paper (Zha and Mueller, ICRA 2021,
        Sec. III-A): position, velocity and acceleration at one instant, always in 3D (z = 0 in planar
        problems). A plain value type. */
    struct KinematicState
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
        Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
    };

    /** \brief Whether \e a and \e b hold the same numbers, bit for bit (no tolerance). */
    inline bool sameState(const KinematicState &a, const KinematicState &b)
    {
        return a.position == b.position && a.velocity == b.velocity && a.acceleration == b.acceleration;
    }
}  // namespace cirrt

#endif
