// FlatOutputs, flatOutputs() and attitudeFromThrustAxis(): thrust, attitude and body rates by flatness.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_FLAT_OUTPUTS_
#define CIRRT_SIM_FLAT_OUTPUTS_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cirrt
{
    /** \brief The thrust, attitude and body rates a multicopter needs to fly a point of a trajectory: the
        differential flatness of the position (Mellinger and Kumar, ICRA 2011; for the minimum-jerk primitive,
        Mueller et al., T-RO 2015, Sec. II, the feasibility test's thrust and body rates). */
    struct FlatOutputs
    {
        /** \brief Mass-normalised collective thrust f = ||a - g|| (m/s^2). */
        double thrust{0.0};
        /** \brief Body to world: the body z axis along a - g, the body x axis toward the heading
            (attitudeFromThrustAxis()). */
        Eigen::Matrix3d attitude{Eigen::Matrix3d::Identity()};
        /** \brief Body rates (rad/s, body frame) that turn the thrust axis as the jerk requires, with zero yaw
            rate: with z = (a - g) / f, dz/dt = (j - (j . z) z) / f, and p = -dz/dt . y_b, q = dz/dt . x_b, r = 0.
            |(p, q)| is the exact rate of math-reference Sec. 2, ||j - (j . z) z|| / f. */
        Eigen::Vector3d bodyRates{Eigen::Vector3d::Zero()};
    };

    /** \brief The flat outputs of acceleration \e a and jerk \e j under \e gravity (a vector, e.g. (0, 0, -9.81)),
        with the body x axis toward \e heading (a world vector; world x is yaw 0). When a - g is shorter than
        1e-6 m/s^2 (free fall) the attitude is the heading's level attitude and the rates zero. */
    FlatOutputs flatOutputs(const Eigen::Vector3d &a, const Eigen::Vector3d &j, const Eigen::Vector3d &gravity,
                            const Eigen::Vector3d &heading = Eigen::Vector3d::UnitX());

    /** \brief The attitude with body z along the unit vector \e z and body x toward \e heading: body y = z x
        heading / |z x heading|, body x = y x z. When z is within 1e-6 of the heading, body y is the world axis
        least aligned with z made perpendicular to it. */
    Eigen::Matrix3d attitudeFromThrustAxis(const Eigen::Vector3d &z,
                                           const Eigen::Vector3d &heading = Eigen::Vector3d::UnitX());
}  // namespace cirrt

#endif
