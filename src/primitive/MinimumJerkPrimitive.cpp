// MinimumJerkPrimitive's coefficients per end-state variant, cost (seed Eq. 1), rates, half-space test.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
    bool allFinite(const Eigen::Vector3d &v)
    {
        return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
    }

    [[noreturn]] void throwBadInput(const char *what, const Eigen::Vector3d &value)
    {
        std::ostringstream s;
        s << "MinimumJerkPrimitive: " << what << " must be finite, got (" << value[0] << ", " << value[1] << ", "
          << value[2] << ")";
        throw ompl::Exception(s.str());
    }
}  // namespace

const char *cirrt::toString(EndStateConstraint constraint)
{
    switch (constraint)
    {
        case EndStateConstraint::PositionVelocityAcceleration:
            return "position-velocity-acceleration";
        case EndStateConstraint::PositionVelocity:
            return "position-velocity";
        case EndStateConstraint::PositionAcceleration:
            return "position-acceleration";
        case EndStateConstraint::Position:
            return "position";
        case EndStateConstraint::VelocityAcceleration:
            return "velocity-acceleration";
        case EndStateConstraint::Velocity:
            return "velocity";
        case EndStateConstraint::Acceleration:
            return "acceleration";
    }
    return "unknown";
}

cirrt::MinimumJerkPrimitive::MinimumJerkPrimitive(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0,
                                                  const Vector3 &pf, const Vector3 &vf, const Vector3 &af,
                                                  double duration, EndStateConstraint constraint)
    : p0_(p0), v0_(v0), a0_(a0), T_(duration), constraint_(constraint)
{
    using C = EndStateConstraint;
    const auto [usesPosition, usesVelocity, usesAcceleration] = fixedComponents(constraint);

    // One test for all inputs on the fast path: a NaN or infinity anywhere makes the sum non-finite.
    const double sum = p0.sum() + v0.sum() + a0.sum() + (usesPosition ? pf.sum() : 0.0) +
                       (usesVelocity ? vf.sum() : 0.0) + (usesAcceleration ? af.sum() : 0.0);
    if (!(duration > 0.0) || !std::isfinite(duration) || !std::isfinite(sum))
        validateInput(p0, v0, a0, usesPosition ? &pf : nullptr, usesVelocity ? &vf : nullptr,
                      usesAcceleration ? &af : nullptr, duration);

    // End-state error of the zero-jerk motion (T-RO 2015): what the jerk must make up.
    const double T = duration;
    const double T2 = T * T;
    const Vector3 dp = usesPosition ? Vector3(pf - p0 - v0 * T - a0 * (T2 / 2)) : Vector3::Zero();
    const Vector3 dv = usesVelocity ? Vector3(vf - v0 - a0 * T) : Vector3::Zero();
    const Vector3 da = usesAcceleration ? Vector3(af - a0) : Vector3::Zero();

    // alpha, beta, gamma per end-state variant (T-RO 2015, closed-form solutions; free end components have
    // vanishing costates at T). Written with powers of 1/T: one division instead of nine.
    const double i1 = 1.0 / T;
    const double i2 = i1 * i1, i3 = i2 * i1, i4 = i3 * i1, i5 = i4 * i1;
    switch (constraint)
    {
        case C::PositionVelocityAcceleration:
            alpha_ = 720 * i5 * dp - 360 * i4 * dv + 60 * i3 * da;
            beta_ = -360 * i4 * dp + 168 * i3 * dv - 24 * i2 * da;
            gamma_ = 60 * i3 * dp - 24 * i2 * dv + 3 * i1 * da;
            break;
        case C::PositionVelocity:
            alpha_ = 320 * i5 * dp - 120 * i4 * dv;
            beta_ = -200 * i4 * dp + 72 * i3 * dv;
            gamma_ = 40 * i3 * dp - 12 * i2 * dv;
            break;
        case C::PositionAcceleration:
            alpha_ = 45 * i5 * dp - 7.5 * i3 * da;
            beta_ = -45 * i4 * dp + 7.5 * i2 * da;
            gamma_ = 15 * i3 * dp - 1.5 * i1 * da;
            break;
        case C::Position:
            alpha_ = 20 * i5 * dp;
            beta_ = -20 * i4 * dp;
            gamma_ = 10 * i3 * dp;
            break;
        case C::VelocityAcceleration:
            alpha_.setZero();
            beta_ = 6 * i2 * da - 12 * i3 * dv;
            gamma_ = -2 * i1 * da + 6 * i2 * dv;
            break;
        case C::Velocity:
            alpha_.setZero();
            beta_ = -3 * i3 * dv;
            gamma_ = 3 * i2 * dv;
            break;
        case C::Acceleration:
            alpha_.setZero();
            beta_.setZero();
            gamma_ = i1 * da;
            break;
    }

    if (!std::isfinite(alpha_.sum() + beta_.sum() + gamma_.sum()))
    {
        std::ostringstream s;
        s << "MinimumJerkPrimitive: the coefficients overflow (duration " << duration
          << " s too short, or inputs too large)";
        throw ompl::Exception(s.str());
    }
}

void cirrt::MinimumJerkPrimitive::validateInput(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0,
                                                const Vector3 *pf, const Vector3 *vf, const Vector3 *af,
                                                double duration)
{
    if (!(duration > 0.0) || !std::isfinite(duration))
    {
        std::ostringstream s;
        s << "MinimumJerkPrimitive: duration must be positive and finite, got " << duration;
        throw ompl::Exception(s.str());
    }
    if (!allFinite(p0))
        throwBadInput("start position", p0);
    if (!allFinite(v0))
        throwBadInput("start velocity", v0);
    if (!allFinite(a0))
        throwBadInput("start acceleration", a0);
    if (pf && !allFinite(*pf))
        throwBadInput("end position", *pf);
    if (vf && !allFinite(*vf))
        throwBadInput("end velocity", *vf);
    if (af && !allFinite(*af))
        throwBadInput("end acceleration", *af);
    // all finite: only their sum overflowed, which the coefficient check below catches if it matters
}

cirrt::MinimumJerkPrimitive::Coefficients cirrt::MinimumJerkPrimitive::getPositionCoefficients() const
{
    Coefficients c;
    c.col(0) = p0_;
    c.col(1) = v0_;
    c.col(2) = a0_ / 2;
    c.col(3) = gamma_ / 6;
    c.col(4) = beta_ / 24;
    c.col(5) = alpha_ / 120;
    return c;
}

double cirrt::MinimumJerkPrimitive::getCost() const
{
    // Seed paper Eq. (1): J = int_0^T ||j||^2 dt with j = gamma + beta t + alpha t^2 / 2, per axis
    // T (gamma^2 + beta gamma T + beta^2 T^2/3 + alpha gamma T^2/3 + alpha beta T^3/4 + alpha^2 T^4/20).
    const double T = T_;
    const double T2 = T * T;
    return T * (gamma_.squaredNorm() + beta_.dot(gamma_) * T + (beta_.squaredNorm() + alpha_.dot(gamma_)) * T2 / 3 +
                alpha_.dot(beta_) * T2 * T / 4 + alpha_.squaredNorm() * T2 * T2 / 20);
}

double cirrt::MinimumJerkPrimitive::cost(const KinematicState &from, const KinematicState &to, double T,
                                         EndStateConstraint constraint)
{
    if (constraint == EndStateConstraint::PositionVelocityAcceleration)
        return fullySpecifiedCost(from.position, from.velocity, from.acceleration, to.position, to.velocity,
                                  to.acceleration, T);
    if (constraint == EndStateConstraint::Position)
        return positionOnlyCost(from.position, from.velocity, from.acceleration, to.position, T);
    return MinimumJerkPrimitive(from.position, from.velocity, from.acceleration, to.position, to.velocity,
                                to.acceleration, T, constraint)
        .getCost();
}

double cirrt::MinimumJerkPrimitive::bodyRate(double t, const Vector3 &gravity) const
{
    // omega = ||j x z|| / f with z = u / f, u = a - g, f = ||u||: ||j x u|| / ||u||^2.
    const Vector3 u = thrustVector(t, gravity);
    const double f2 = u.squaredNorm();
    if (f2 == 0.0)
        return std::numeric_limits<double>::infinity();
    return jerk(t).cross(u).norm() / f2;
}

double cirrt::MinimumJerkPrimitive::bodyRateBound(double t, const Vector3 &gravity) const
{
    const double f = thrust(t, gravity);
    if (f == 0.0)
        return std::numeric_limits<double>::infinity();
    return jerk(t).norm() / f;
}

cirrt::MinimumJerkPrimitive::PlaneDistance cirrt::MinimumJerkPrimitive::minimumPlaneDistance(const Vector3 &point,
                                                                                             const Vector3 &normal,
                                                                                             double t1, double t2) const
{
    if (!(t1 <= t2))
    {
        std::ostringstream s;
        s << "MinimumJerkPrimitive::minimumPlaneDistance: section [" << t1 << ", " << t2 << "] is empty";
        throw ompl::Exception(s.str());
    }
    // d(t) = n . (p(t) - q), a quintic; its critical points are the roots of the quartic n . v(t) = 0.
    const double d[6] = {normal.dot(p0_ - point), normal.dot(v0_),        normal.dot(a0_) / 2,
                         normal.dot(gamma_) / 6,  normal.dot(beta_) / 24, normal.dot(alpha_) / 120};
    const double dDot[5] = {d[1], 2 * d[2], 3 * d[3], 4 * d[4], 5 * d[5]};

    PlaneDistance best{evaluatePolynomial(d, 5, t1), t1};
    const double atEnd = evaluatePolynomial(d, 5, t2);
    if (atEnd < best.distance)
        best = {atEnd, t2};
    double critical[4];
    const int count = realRootsInInterval(dDot, 4, t1, t2, critical);
    for (int i = 0; i < count; ++i)
    {
        const double value = evaluatePolynomial(d, 5, critical[i]);
        if (value < best.distance)
            best = {value, critical[i]};
    }
    return best;
}

bool cirrt::MinimumJerkPrimitive::staysInHalfSpace(const Vector3 &point, const Vector3 &normal, double t1,
                                                   double t2) const
{
    if (!(t1 <= t2))
    {
        std::ostringstream s;
        s << "MinimumJerkPrimitive::staysInHalfSpace: section [" << t1 << ", " << t2 << "] is empty";
        throw ompl::Exception(s.str());
    }
    // The scalar quintic d(t) = n . (p(t) - q) = sum_k d_k t^k, shifted to the section: d(t1 + h s) =
    // sum_k e_k s^k with e_k = h^k d^(k)(t1) / k! (Taylor shift by repeated synthetic division).
    const double h = t2 - t1;
    double d[6] = {normal.dot(p0_ - point), normal.dot(v0_),        normal.dot(a0_) / 2,
                   normal.dot(gamma_) / 6,  normal.dot(beta_) / 24, normal.dot(alpha_) / 120};
    for (int k = 0; k < 5; ++k)
        for (int j = 4; j >= k; --j)
            d[j] += t1 * d[j + 1];
    const double e0 = d[0], e1 = d[1] * h, e2 = d[2] * h * h, e3 = d[3] * h * h * h, e4 = d[4] * h * h * h * h,
                 e5 = d[5] * h * h * h * h * h;
    // Bernstein coefficients on [0, 1]: b_i = sum_{k <= i} C(i, k) / C(5, k) e_k. They decide only with a
    // margin above their rounding error, so that the answer is always that of minimumPlaneDistance() >= 0
    // (which decides the close cases, e.g. a plane through an end of the section).
    const double margin =
        1e-12 * (std::abs(e0) + std::abs(e1) + std::abs(e2) + std::abs(e3) + std::abs(e4) + std::abs(e5));
    const double b0 = e0;
    const double b5 = e0 + e1 + e2 + e3 + e4 + e5;
    if (b0 < -margin || b5 < -margin)
        return false;  // an end of the section is on the wrong side
    const double b1 = e0 + e1 / 5;
    const double b2 = e0 + 2 * e1 / 5 + e2 / 10;
    const double b3 = e0 + 3 * e1 / 5 + 3 * e2 / 10 + e3 / 10;
    const double b4 = e0 + 4 * e1 / 5 + 6 * e2 / 10 + 4 * e3 / 10 + e4 / 5;
    if (std::min({b0, b1, b2, b3, b4, b5}) > margin)
        return true;  // the curve lies in the convex hull of its positive control points
    return minimumPlaneDistance(point, normal, t1, t2).distance >= 0.0;
}

Eigen::AlignedBox3d cirrt::MinimumJerkPrimitive::enclosingBox(double t1, double t2) const
{
    // Taylor coefficients at t1 (the state there and the jerk polynomial), scaled to s in [0, 1] by h^k / k!,
    // then Bernstein coefficients b_i = sum_{k <= i} C(i, k) / C(5, k) e_k.
    const double h = t2 - t1;
    const Vector3 e0 = position(t1);
    const Vector3 e1 = h * velocity(t1);
    const Vector3 e2 = (h * h / 2) * acceleration(t1);
    const Vector3 e3 = (h * h * h / 6) * jerk(t1);
    const Vector3 e4 = (h * h * h * h / 24) * (beta_ + t1 * alpha_);
    const Vector3 e5 = (h * h * h * h * h / 120) * alpha_;
    Eigen::AlignedBox3d box(e0);
    box.extend(Vector3(e0 + e1 / 5));
    box.extend(Vector3(e0 + 2 * e1 / 5 + e2 / 10));
    box.extend(Vector3(e0 + 3 * e1 / 5 + 3 * e2 / 10 + e3 / 10));
    box.extend(Vector3(e0 + 4 * e1 / 5 + 6 * e2 / 10 + 4 * e3 / 10 + e4 / 5));
    box.extend(Vector3(e0 + e1 + e2 + e3 + e4 + e5));
    return box;
}
