// flatOutputs() and attitudeFromThrustAxis(): thrust, attitude and zero-yaw-rate body rates.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/FlatOutputs.h"

#include <algorithm>

Eigen::Matrix3d cirrt::attitudeFromThrustAxis(const Eigen::Vector3d &z, const Eigen::Vector3d &heading)
{
    // y_b = z x x_c / |z x x_c| with the heading x_c; x_b = y_b x z
    Eigen::Vector3d y = z.cross(heading);
    if (y.norm() < 1e-6 * std::max(heading.norm(), 1e-300))
    {
        Eigen::Index axis = 0;
        z.cwiseAbs().minCoeff(&axis);
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        y = e - e.dot(z) * z;
    }
    y.normalize();
    Eigen::Matrix3d r;
    r.col(0) = y.cross(z);
    r.col(1) = y;
    r.col(2) = z;
    return r;
}

cirrt::FlatOutputs cirrt::flatOutputs(const Eigen::Vector3d &a, const Eigen::Vector3d &j,
                                      const Eigen::Vector3d &gravity, const Eigen::Vector3d &heading)
{
    FlatOutputs out;
    const Eigen::Vector3d f = a - gravity;
    out.thrust = f.norm();
    if (out.thrust < 1e-6)
    {
        out.attitude = attitudeFromThrustAxis(Eigen::Vector3d::UnitZ(), heading);
        return out;
    }
    const Eigen::Vector3d z = f / out.thrust;
    out.attitude = attitudeFromThrustAxis(z, heading);
    const Eigen::Vector3d zDot = (j - j.dot(z) * z) / out.thrust;
    out.bodyRates = {-zDot.dot(out.attitude.col(1)), zDot.dot(out.attitude.col(0)), 0.0};
    return out;
}
