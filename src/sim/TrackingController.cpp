// TrackingController::compute() (thrust, SO(3) attitude, spin compensation) and allocate().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/TrackingController.h"

#include "ParameterChecks.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/sim/FlatOutputs.h"

#include <ompl/util/Exception.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <string>

namespace
{
    void requirePositive(double value, const char *name)
    {
        cirrt::sim_checks::requirePositive(value, "TrackingGains", name);
    }

    /** vee of a skew-symmetric matrix */
    Eigen::Vector3d vee(const Eigen::Matrix3d &m)
    {
        return {m(2, 1), m(0, 2), m(1, 0)};
    }
}  // namespace

void cirrt::TrackingGains::validate() const
{
    requirePositive(position, "position");
    requirePositive(velocity, "velocity");
    requirePositive(attitude, "attitude");
    requirePositive(rate, "rate");
    if (!std::isfinite(boostFactor) || boostFactor < 1.0)
        throw ompl::Exception("TrackingGains: boostFactor must be at least 1, got " + formatNumber(boostFactor));
    if (!std::isfinite(boostDuration) || boostDuration < 0.0)
        throw ompl::Exception("TrackingGains: boostDuration must be non-negative, got " +
                              formatNumber(boostDuration));
    if (!std::isfinite(boostThrustFraction) || boostThrustFraction < 0.0 || boostThrustFraction > 1.0)
        throw ompl::Exception("TrackingGains: boostThrustFraction must be in [0, 1], got " +
                              formatNumber(boostThrustFraction));
    if (!std::isfinite(maxTilt) || maxTilt <= 0.0 || maxTilt >= M_PI / 2)
        throw ompl::Exception("TrackingGains: maxTilt must be in (0, pi/2), got " + formatNumber(maxTilt));
}

cirrt::TrackingController::TrackingController(const VehicleParameters &vehicle, const TrackingGains &gains,
                                              double gravity)
  : vehicle_(vehicle), gains_(gains), gravity_(0.0, 0.0, -gravity)
{
    vehicle.validate();
    gains.validate();
    if (!std::isfinite(gravity) || gravity <= 0.0)
        throw ompl::Exception("TrackingController: gravity must be positive, got " + formatNumber(gravity));
    // rotor i at (x_i, y_i) pushing along body z with force f_i: total thrust sum f_i, moment sum (y_i f_i,
    // -x_i f_i, s_i k f_i) (SimulationModel's rotors: 0 and 2 give +yaw moments)
    const double a = vehicle.armLength / std::sqrt(2.0), k = vehicle.yawMomentRatio;
    const double x[4] = {a, -a, -a, a}, y[4] = {a, a, -a, -a}, s[4] = {1, -1, 1, -1};
    Eigen::Matrix4d mixer;
    for (int i = 0; i < 4; ++i)
        mixer.col(i) << 1.0, y[i], -x[i], s[i] * k;
    unmix_ = mixer.inverse();
}

std::array<double, 4> cirrt::TrackingController::allocate(double thrust, const Eigen::Vector3d &moment) const
{
    // the collective within the rotors' range, then as much of the roll and pitch moment as the range leaves
    // (scaled down together), then the yaw moment likewise: yaw has the least authority (the drag ratio) and
    // the least urgency
    const double lowest = vehicle_.rotorThrustMin(), highest = vehicle_.rotorThrustMax();
    const double each = std::clamp(thrust / 4.0, lowest, highest);
    Eigen::Vector4d f = Eigen::Vector4d::Constant(each);
    const auto addScaled = [&](const Eigen::Vector4d &delta)
    {
        double scale = 1.0;
        for (int i = 0; i < 4; ++i)
        {
            if (delta[i] > 1e-12)
                scale = std::min(scale, (highest - f[i]) / delta[i]);
            else if (delta[i] < -1e-12)
                scale = std::min(scale, (lowest - f[i]) / delta[i]);
        }
        f += std::max(scale, 0.0) * delta;
    };
    addScaled(unmix_ * Eigen::Vector4d(0.0, moment.x(), moment.y(), 0.0));
    addScaled(unmix_ * Eigen::Vector4d(0.0, 0.0, 0.0, moment.z()));
    return {f[0], f[1], f[2], f[3]};
}


cirrt::ControlOutput cirrt::TrackingController::compute(const TrackingReference &reference,
                                                        const VehicleEstimate &estimate, bool boosted) const
{
    ControlOutput out;
    const Eigen::Vector3d ep = estimate.position - reference.position;
    const Eigen::Vector3d ev = estimate.velocity - reference.velocity;

    // thrust vector: feed-forward a_r - g and the position loop, at least a tenth of gravity up and tilted by
    // at most maxTilt (the horizontal part is shortened)
    Eigen::Vector3d f = reference.acceleration - gravity_ - gains_.position * ep - gains_.velocity * ev;
    f.z() = std::max(f.z(), -0.1 * gravity_.z());
    const double horizontal = f.head<2>().norm(), largest = f.z() * std::tan(gains_.maxTilt);
    if (horizontal > largest)
        f.head<2>() *= largest / horizontal;
    out.thrustVector = f;
    const Eigen::Matrix3d &r = estimate.attitude;
    double collective = f.dot(r.col(2));
    if (boosted)
        collective = std::max(collective, gains_.boostThrustFraction * vehicle_.thrustMax);
    out.thrust = std::clamp(collective, vehicle_.thrustMin, vehicle_.thrustMax);

    // attitude: body z along f, the present heading; the reference's body rates from its jerk at that heading
    const Eigen::Vector3d heading = r.col(0);
    out.attitude = attitudeFromThrustAxis(f.normalized(), heading);
    const FlatOutputs flat = flatOutputs(reference.acceleration, reference.jerk, gravity_, heading);
    const Eigen::Matrix3d &rd = out.attitude;
    out.attitudeError = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
    const Eigen::Vector3d &w = estimate.bodyRates;
    const Eigen::Vector3d ew = w - r.transpose() * flat.attitude * flat.bodyRates;  // the reference frame's rates
    const double boost = boosted ? gains_.boostFactor : 1.0;
    const Eigen::Vector3d inertia = vehicle_.inertia;
    const Eigen::Vector3d angular = -boost * (gains_.attitude * out.attitudeError + gains_.rate * ew);
    Eigen::Vector3d moment = inertia.cwiseProduct(angular) + w.cross(inertia.cwiseProduct(w));
    // spin compensation: while the vehicle yaws at w_z, a roll and pitch moment fixed in the world turns at -w_z
    // in the body frame, and the rotors' first-order lag delays it by atan(w_z tau) and shrinks it by
    // 1 / sqrt(1 + (w_z tau)^2): command it turned back by that phase and scaled up by that gain (at most 2)
    const double spinLag = w.z() * vehicle_.motorTimeConstant;
    const Eigen::Vector2d rollPitch = moment.head<2>();
    moment.head<2>() = std::min(std::hypot(1.0, spinLag), 2.0) * (Eigen::Rotation2Dd(-std::atan(spinLag)) * rollPitch);
    out.rotorThrusts = allocate(vehicle_.mass * out.thrust, moment);
    return out;
}
