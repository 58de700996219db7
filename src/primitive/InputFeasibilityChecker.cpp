// InputFeasibilityChecker's recursive section test: thrust and jerk bounds, exact body rate.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/InputFeasibilityChecker.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
        case InputFeasibility::JerkOutOfBounds:
            return "jerk out of bounds";
        case InputFeasibility::Indeterminate:
            return "indeterminate";
    }
    return "unknown";
}

/** What the recursion needs of the primitive, computed once per check() call and never stored in the
    primitive or the checker: the polynomials u(t) = a(t) - g and j(t), and the roots of each jerk component
    j_i(t) = gamma_i + beta_i t + alpha_i t^2 / 2 (the times of the interior extrema of a_i). */
struct cirrt::InputFeasibilityChecker::Context
{
    Vector3 u0, alpha, beta, gamma;  // u(t) = u0 + gamma t + beta t^2/2 + alpha t^3/6
    Vector3 halfBeta, sixthAlpha, halfAlpha;
    double roots[3][2];  // real roots of j_i, ascending (a section uses those inside it)
    double rootU[3][2];  // u_i at those roots
    int rootCount[3];
    double vertex[3];     // time of the extremum of j_i (NaN if j_i is not quadratic)
    double vertexJSq[3];  // j_i^2 there

    Sample sample(double t) const
    {
        Sample s;
        s.t = t;
        s.u = u0 + t * (gamma + t * (halfBeta + t * sixthAlpha));
        s.j = gamma + t * (beta + t * halfAlpha);
        s.fSq = s.u.squaredNorm();
        return s;
    }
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

void cirrt::InputFeasibilityChecker::setJerkBounds(const Vector3 &minJerk, const Vector3 &maxJerk)
{
    for (int i = 0; i < 3; ++i)
        if (!(minJerk[i] <= 0.0) || !(maxJerk[i] >= 0.0))
        {
            std::ostringstream s;
            s << "InputFeasibilityChecker: the jerk bounds of axis "
              << "xyz"[i] << " must contain 0, got [" << minJerk[i] << ", " << maxJerk[i] << "]";
            throw ompl::Exception(s.str());
        }
    jmin_ = minJerk;
    jmax_ = maxJerk;
    hasJerkBounds_ = jmin_.array().isFinite().any() || jmax_.array().isFinite().any();
}

std::pair<cirrt::InputFeasibilityChecker::Vector3, cirrt::InputFeasibilityChecker::Vector3>
cirrt::InputFeasibilityChecker::getJerkBox(unsigned int dimension) const
{
    const double rate = std::isinf(wmax_) ? std::numeric_limits<double>::infinity()
                                          : fmin_ * wmax_ / std::sqrt(static_cast<double>(dimension));
    Vector3 low = jmin_.cwiseMax(-rate), high = jmax_.cwiseMin(rate);
    return {low, high};
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::check(const MinimumJerkPrimitive &primitive) const
{
    return check(primitive, 0.0, primitive.getDuration());
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::thrustVerdict(const Sample &s) const
{
    if (s.fSq > fmax_ * fmax_)
        return InputFeasibility::ThrustTooHigh;
    if (s.fSq < fmin_ * fmin_)
        return InputFeasibility::ThrustTooLow;
    return InputFeasibility::Feasible;
}

bool cirrt::InputFeasibilityChecker::rateExceeded(const Sample &s) const
{
    // The exact roll-pitch rate ||j x u|| / ||u||^2 (MinimumJerkPrimitive::bodyRate) above wmax, squared.
    return s.j.cross(s.u).squaredNorm() > wmax_ * wmax_ * s.fSq * s.fSq;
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
    Context c;
    c.u0 = primitive.getInitialAcceleration() - gravity_;
    c.alpha = primitive.alpha();
    c.beta = primitive.beta();
    c.gamma = primitive.gamma();
    if (hasJerkBounds_)
    {
        // Per-axis jerk, exact: j_i(t) = gamma_i + beta_i t + alpha_i t^2 / 2 is extreme over [t1, t2] at the ends
        // or at its vertex t = -beta_i / alpha_i.
        for (int i = 0; i < 3; ++i)
        {
            const auto j = [&](double t) { return c.gamma[i] + t * (c.beta[i] + t * c.alpha[i] / 2); };
            double lo = std::min(j(t1), j(t2)), hi = std::max(j(t1), j(t2));
            if (c.alpha[i] != 0.0)
            {
                const double vertex = -c.beta[i] / c.alpha[i];
                if (vertex > t1 && vertex < t2)
                {
                    lo = std::min(lo, j(vertex));
                    hi = std::max(hi, j(vertex));
                }
            }
            if (lo < jmin_[i] || hi > jmax_[i])
                return InputFeasibility::JerkOutOfBounds;
        }
    }
    c.halfBeta = c.beta / 2;
    c.sixthAlpha = c.alpha / 6;
    c.halfAlpha = c.alpha / 2;
    // 1. Thrust and exact rate at the ends of the section (each later split point is checked once, in the
    // section it splits).
    const Sample s1 = c.sample(t1);
    const Sample s2 = c.sample(t2);
    for (const Sample *s : {&s1, &s2})
    {
        const InputFeasibility r = thrustVerdict(*s);
        if (r != InputFeasibility::Feasible)
            return r;
    }
    if (rateExceeded(s1) || rateExceeded(s2))
        return InputFeasibility::RateTooHigh;

    for (int i = 0; i < 3; ++i)
    {
        // extrema of a_i: the roots of j_i(t) = gamma + beta t + (alpha / 2) t^2 (those inside a section count)
        const int n = quadraticRoots(c.gamma[i], c.beta[i], c.halfAlpha[i], c.roots[i]);
        c.rootCount[i] = n;
        for (int r = 0; r < n; ++r)
        {
            const double t = c.roots[i][r];
            c.rootU[i][r] = c.u0[i] + t * (c.gamma[i] + t * (c.halfBeta[i] + t * c.sixthAlpha[i]));
        }
        if (c.alpha[i] != 0.0)
        {
            const double t = -c.beta[i] / c.alpha[i];
            const double j = c.gamma[i] + t * (c.beta[i] + t * c.halfAlpha[i]);
            c.vertex[i] = t;
            c.vertexJSq[i] = j * j;
        }
        else
        {
            c.vertex[i] = std::numeric_limits<double>::quiet_NaN();  // never inside a section
            c.vertexJSq[i] = 0.0;
        }
    }

    return checkSection(c, s1, s2);
}

cirrt::InputFeasibility cirrt::InputFeasibilityChecker::checkSection(const Context &c, const Sample &s1,
                                                                     const Sample &s2) const
{
    const double t1 = s1.t, t2 = s2.t;
    const double fminSq = fmin_ * fmin_;
    const double fmaxSq = fmax_ * fmax_;

    // 2. Per-axis bounds of u_i = a_i - g_i and of j_i over the section.
    double lowerSq = 0.0;  // lower bound of f^2
    double upperSq = 0.0;  // upper bound of f^2
    double jerkSq = 0.0;   // upper bound of ||j||^2
    for (int i = 0; i < 3; ++i)
    {
        double uMin = std::min(s1.u[i], s2.u[i]);
        double uMax = std::max(s1.u[i], s2.u[i]);
        for (int k = 0; k < c.rootCount[i]; ++k)
        {
            const double t = c.roots[i][k];
            if (t > t1 && t < t2)
            {
                uMin = std::min(uMin, c.rootU[i][k]);
                uMax = std::max(uMax, c.rootU[i][k]);
            }
        }
        const double sqMax = std::max(uMin * uMin, uMax * uMax);
        if (sqMax > fmaxSq)
            return InputFeasibility::ThrustTooHigh;  // this axis alone needs more than fmax
        if (uMin * uMax > 0.0)
            lowerSq += std::min(uMin * uMin, uMax * uMax);
        upperSq += sqMax;

        double jSq = std::max(s1.j[i] * s1.j[i], s2.j[i] * s2.j[i]);
        if (c.vertex[i] > t1 && c.vertex[i] < t2)
            jSq = std::max(jSq, c.vertexJSq[i]);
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

    // 5. Undecided: the split point may prove a violation (the exact rate there too, which the reference
    // code never reports); else test both halves, the earlier first.
    const Sample mid = c.sample(0.5 * (t1 + t2));
    const InputFeasibility atMid = thrustVerdict(mid);
    if (atMid != InputFeasibility::Feasible)
        return atMid;
    if (!rateInside && rateExceeded(mid))
        return InputFeasibility::RateTooHigh;
    if (t2 - t1 < minSection_ || !(mid.t > t1 && mid.t < t2))  // (the second: t1 and t2 adjacent doubles)
        return InputFeasibility::Indeterminate;
    const InputFeasibility first = checkSection(c, s1, mid);
    if (first != InputFeasibility::Feasible && first != InputFeasibility::Indeterminate)
        return first;
    const InputFeasibility second = checkSection(c, mid, s2);
    if (first == InputFeasibility::Indeterminate && second == InputFeasibility::Feasible)
        return InputFeasibility::Indeterminate;
    return second;
}
