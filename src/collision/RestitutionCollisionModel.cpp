// RestitutionCollisionModel's checks and post-collision state (seed paper Eqs. 3 and 4 in vector form).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/RestitutionCollisionModel.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <sstream>

cirrt::RestitutionCollisionModel::RestitutionCollisionModel(double restitution, double kappa, double maxImpactSpeed)
    : e_(restitution), kappa_(kappa), maxImpactSpeed_(maxImpactSpeed)
{
    std::ostringstream s;
    if (!(restitution >= 0.0 && restitution <= 1.0))
        s << "coefficient of restitution must be in [0, 1], got " << restitution;
    else if (!(kappa >= 0.0) || !std::isfinite(kappa))
        s << "kappa must be finite and non-negative, got " << kappa;
    else if (!(maxImpactSpeed > 0.0))
        s << "maximum impact speed must be positive, got " << maxImpactSpeed;
    if (!s.str().empty())
        throw ompl::Exception("RestitutionCollisionModel: " + s.str());
}

std::optional<cirrt::KinematicState> cirrt::RestitutionCollisionModel::postCollisionState(
    const KinematicState &pre, const Eigen::Vector3d &normal) const
{
    const double length = normal.norm();
    if (!(length > 0.0) || !std::isfinite(length))
    {
        std::ostringstream s;
        s << "RestitutionCollisionModel: the surface normal must be non-zero and finite, got (" << normal[0] << ", "
          << normal[1] << ", " << normal[2] << ")";
        throw ompl::Exception(s.str());
    }
    if (!pre.position.allFinite() || !pre.velocity.allFinite() || !pre.acceleration.allFinite())
        throw ompl::Exception("RestitutionCollisionModel: the pre-collision state must be finite");
    const Eigen::Vector3d n = normal / length;
    const Eigen::Vector3d &v = pre.velocity;
    const double vn = v.dot(n);  // negative when moving into the surface
    if (vn >= 0.0)
        return pre;  // no impact: nothing pushes the vehicle
    if (-vn > maxImpactSpeed_)
        return std::nullopt;

    const Eigen::Vector3d vt = v - vn * n;
    const double speedT = vt.norm();
    // Seed paper Eq. (4) in vector form: |v_t+| = |v_t| - kappa (1 + e) atan(|v_t| / |v_n|) |v_n|, not below 0.
    const double theta = std::atan2(speedT, -vn);  // incidence angle
    const double reduced = std::max(0.0, speedT - kappa_ * (1.0 + e_) * theta * (-vn));

    KinematicState post;
    post.position = pre.position;
    post.velocity = -e_ * vn * n;  // Eq. (3)
    if (speedT > 0.0)
        post.velocity += (reduced / speedT) * vt;
    post.acceleration.setZero();
    return post;
}
