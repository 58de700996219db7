/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/primitive/InputFeasibilityChecker.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <sstream>

const char *cirrt::toString(InputFeasibility result)
{
    switch (result)
    {
        case InputFeasibility::Feasible:
            return "feasible";
        case InputFeasibility::ThrustTooHigh:
            return "thrust too high";
        case InputFeasibility::ThrustTooLow:
            return "thrust too low";
        case InputFeasibility::RateTooHigh:
            return "rate too high";
        case InputFeasibility::Indeterminate:
            return "indeterminate";
    }
    return "unknown";
}

/** The roots of each jerk component j_i(t) = gamma_i + beta_i t + alpha_i t^2 / 2 in (0, T): the times of
    the interior extrema of a_i. Computed once per check() call, never stored in the primitive. */
struct cirrt::InputFeasibilityChecker::Roots
{
    double t[3][2];
    int count[3];
};

cirrt::InputFeasibilityChecker::InputFeasibilityChecker(double minThrust, double maxThrust, double maxBodyRate,
                                                        double minSectionDuration, const Vector3 &gravity)
    : fmin_(minThrust), fmax_(maxThrust), wmax_(maxBodyRate), minSection_(minSectionDuration), gravity_(gravity)
{
    std::ostringstream s;
    if (!(minThrust >= 0.0) || !std::isfinite(minThrust))
        s << "minimum thrust must be finite and non-negative, got " << minThrust;
    else if (std::isnan(maxThrust) || minThrust > maxThrust)
        s << "maximum thrust must be at least the minimum thrust " << minThrust << ", got " << maxThrust;
    else if (!(maxBodyRate > 0.0))
        s << "maximum body rate must be positive, got " << maxBodyRate;
    else if (!(minSectionDuration > 0.0) || !std::isfinite(minSectionDuration))
        s << "minimum section duration must be positive and finite, got " << minSectionDuration;
    else if (!std::isfinite(gravity[0]) || !std::isfinite(gravity[1]) || !std::isfinite(gravity[2]))
        s << "gravity must be finite, got (" << gravity[0] << ", " << gravity[1] << ", " << gravity[2] << ")";
    if (!s.str().empty())
        throw ompl::Exception("InputFeasibilityChecker: " + s.str());
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::check(const MinimumJerkPrimitive &primitive) const
{
    return check(primitive, 0.0, primitive.getDuration());
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::check(const MinimumJerkPrimitive &primitive, double t1,
                                                              double t2) const
{
    if (!(t1 >= 0.0 && t1 < t2 && t2 <= primitive.getDuration()))
    {
        std::ostringstream s;
        s << "InputFeasibilityChecker::check: section [" << t1 << ", " << t2 << "] is not inside [0, "
          << primitive.getDuration() << "]";
        throw ompl::Exception(s.str());
    }
    Roots roots;
    const Vector3 &alpha = primitive.alpha();
    const Vector3 &beta = primitive.beta();
    const Vector3 &gamma = primitive.gamma();
    for (int i = 0; i < 3; ++i)
    {
        // j_i(t) = gamma + beta t + (alpha / 2) t^2 = 0
        const double c[3] = {gamma[i], beta[i], alpha[i] / 2};
        int n = 0;
        if (c[2] != 0.0)
        {
            const double disc = c[1] * c[1] - 4 * c[2] * c[0];
            if (disc >= 0.0)
            {
                const double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
                if (q != 0.0)
                {
                    roots.t[i][n++] = q / c[2];
                    roots.t[i][n++] = c[0] / q;
                }
                else
                    roots.t[i][n++] = 0.0;
            }
        }
        else if (c[1] != 0.0)
            roots.t[i][n++] = -c[0] / c[1];
        roots.count[i] = n;
    }
    return checkSection(primitive, roots, t1, t2);
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::checkSection(const MinimumJerkPrimitive &primitive,
                                                                     const Roots &roots, double t1, double t2) const
{
    // 1. Thrust at the section ends.
    const Vector3 u1 = primitive.thrustVector(t1, gravity_);
    const Vector3 u2 = primitive.thrustVector(t2, gravity_);
    const double f1Sq = u1.squaredNorm();
    const double f2Sq = u2.squaredNorm();
    const double fminSq = fmin_ * fmin_;
    const double fmaxSq = fmax_ * fmax_;
    if (f1Sq > fmaxSq)
        return InputFeasibility::ThrustTooHigh;
    if (f1Sq < fminSq)
        return InputFeasibility::ThrustTooLow;
    if (f2Sq > fmaxSq)
        return InputFeasibility::ThrustTooHigh;
    if (f2Sq < fminSq)
        return InputFeasibility::ThrustTooLow;

    // 2. Per-axis bounds of u_i = a_i - g_i and of j_i over the section.
    const Vector3 &alpha = primitive.alpha();
    const Vector3 &beta = primitive.beta();
    const Vector3 &gamma = primitive.gamma();
    const Vector3 j1 = primitive.jerk(t1);
    const Vector3 j2 = primitive.jerk(t2);
    double lowerSq = 0.0;  // lower bound of f^2
    double upperSq = 0.0;  // upper bound of f^2
    double jerkSq = 0.0;   // upper bound of ||j||^2
    for (int i = 0; i < 3; ++i)
    {
        double uMin = std::min(u1[i], u2[i]);
        double uMax = std::max(u1[i], u2[i]);
        for (int k = 0; k < roots.count[i]; ++k)
        {
            const double t = roots.t[i][k];
            if (t > t1 && t < t2)
            {
                const double u = primitive.getInitialAcceleration()[i] +
                                 t * (gamma[i] + t * (beta[i] / 2 + t * alpha[i] / 6)) - gravity_[i];
                uMin = std::min(uMin, u);
                uMax = std::max(uMax, u);
            }
        }
        const double sqMax = std::max(uMin * uMin, uMax * uMax);
        if (sqMax > fmaxSq)
            return InputFeasibility::ThrustTooHigh;  // this axis alone needs more than fmax
        if (uMin * uMax > 0.0)
            lowerSq += std::min(uMin * uMin, uMax * uMax);
        upperSq += sqMax;

        double jSq = std::max(j1[i] * j1[i], j2[i] * j2[i]);
        if (alpha[i] != 0.0)
        {
            const double tVertex = -beta[i] / alpha[i];
            if (tVertex > t1 && tVertex < t2)
            {
                const double j = gamma[i] + tVertex * (beta[i] + tVertex * alpha[i] / 2);
                jSq = std::max(jSq, j * j);
            }
        }
        jerkSq += jSq;
    }

    // 3. Thrust bounds entirely outside the limits.
    if (upperSq < fminSq)
        return InputFeasibility::ThrustTooLow;
    if (lowerSq > fmaxSq)
        return InputFeasibility::ThrustTooHigh;

    // 4. Proven feasible: ||j||_max / f_lower <= wmax, written without division.
    const bool thrustInside = lowerSq >= fminSq && upperSq <= fmaxSq;
    const bool rateInside = std::isinf(wmax_) || jerkSq <= wmax_ * wmax_ * lowerSq;
    if (thrustInside && rateInside)
        return InputFeasibility::Feasible;

    const double tMid = 0.5 * (t1 + t2);
    if (!rateInside)
    {
        // The bound failed: the exact rate where it is known proves a violation (the reference code never
        // reports one).
        if (primitive.bodyRate(t1, gravity_) > wmax_ || primitive.bodyRate(tMid, gravity_) > wmax_ ||
            primitive.bodyRate(t2, gravity_) > wmax_)
            return InputFeasibility::RateTooHigh;
    }

    // 5. Split, earlier half first.
    if (t2 - t1 < minSection_)
        return InputFeasibility::Indeterminate;
    const InputFeasibility first = checkSection(primitive, roots, t1, tMid);
    if (first != InputFeasibility::Feasible && first != InputFeasibility::Indeterminate)
        return first;
    const InputFeasibility second = checkSection(primitive, roots, tMid, t2);
    if (first == InputFeasibility::Indeterminate && second == InputFeasibility::Feasible)
        return InputFeasibility::Indeterminate;
    return second;
}
