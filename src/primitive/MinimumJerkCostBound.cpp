// MinimumJerkCostBound's interval bounds (Gramian blocks, free-flight error) and KinematicBox.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/MinimumJerkCostBound.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
    using cirrt::EndStateConstraint;

    struct Interval
    {
        double lo, hi;
    };

    Interval scaled(double w, double lo, double hi)
    {
        return w >= 0 ? Interval{w * lo, w * hi} : Interval{w * hi, w * lo};
    }

    Interval product(Interval a, double lo, double hi)
    {
        const double c[4] = {a.lo * lo, a.lo * hi, a.hi * lo, a.hi * hi};
        return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
    }

    double maxAbs(double lo, double hi)
    {
        return std::max(std::abs(lo), std::abs(hi));
    }

    /** The range of c0 + c1 T + c2 T^2 over T in [t0, t1]: its ends and its vertex. */
    Interval quadraticRange(double c0, double c1, double c2, double t0, double t1)
    {
        const auto f = [&](double t) { return c0 + t * (c1 + t * c2); };
        double lo = std::min(f(t0), f(t1)), hi = std::max(f(t0), f(t1));
        if (c2 != 0.0)
        {
            const double v = -c1 / (2 * c2);
            if (v > t0 && v < t1)
            {
                lo = std::min(lo, f(v));
                hi = std::max(hi, f(v));
            }
        }
        return {lo, hi};
    }

    /** The Gramian is W(T) = T S M S with S = diag(T^2, T, 1) and the constant M = int_0^1 b b^T, b = (s^2/2, s,
        1); the inverse of M's block of the fixed components, zero elsewhere (per constraint). */
    Eigen::Matrix3d inverseGramianBlock(EndStateConstraint c)
    {
        Eigen::Matrix3d M;
        M << 1.0 / 20, 1.0 / 8, 1.0 / 6, 1.0 / 8, 1.0 / 3, 1.0 / 2, 1.0 / 6, 1.0 / 2, 1.0;
        const auto fixed = cirrt::fixedComponents(c);
        for (int k = 0; k < 3; ++k)
            if (!fixed[k])
            {
                M.row(k).setZero();
                M.col(k).setZero();
                M(k, k) = 1.0;
            }
        Eigen::Matrix3d inverse = M.inverse();
        for (int k = 0; k < 3; ++k)
            if (!fixed[k])
                inverse(k, k) = 0.0;
        return inverse;
    }

    const Eigen::Matrix3d &inverseGramian(EndStateConstraint c)
    {
        static const std::array<Eigen::Matrix3d, 7> blocks = [] {
            std::array<Eigen::Matrix3d, 7> b;
            for (int k = 0; k < 7; ++k)
                b[k] = inverseGramianBlock(static_cast<EndStateConstraint>(k));
            return b;
        }();
        return blocks[static_cast<int>(c)];
    }

    /** The boxes' components of one axis. */
    struct AxisBoxes
    {
        double lo0[3], hi0[3];  // start: position, velocity, acceleration
        double lof[3], hif[3];  // end
    };

    AxisBoxes axis(const cirrt::KinematicBox &from, const cirrt::KinematicBox &to, unsigned int i)
    {
        return {{from.low.position[i], from.low.velocity[i], from.low.acceleration[i]},
                {from.high.position[i], from.high.velocity[i], from.high.acceleration[i]},
                {to.low.position[i], to.low.velocity[i], to.low.acceleration[i]},
                {to.high.position[i], to.high.velocity[i], to.high.acceleration[i]}};
    }

    /** An enclosure of w . d over the boxes and T in [t0, t1] (0 < t0 <= t1), d = x_f - e^{AT} x_0, and the sizes
        of its terms (for the rounding slack). */
    struct Enclosure
    {
        double lo, hi, size;
    };

    Enclosure enclose(const AxisBoxes &b, const double w[3], double t0, double t1)
    {
        // w . x_f
        double flo = 0, fhi = 0, size = 0;
        for (int k = 0; k < 3; ++k)
        {
            const Interval s = scaled(w[k], b.lof[k], b.hif[k]);
            flo += s.lo;
            fhi += s.hi;
            size += std::abs(w[k]) * maxAbs(b.lof[k], b.hif[k]);
        }
        // w . e^{AT} x_0 = w_p p0 + (w_p T + w_v) v0 + (w_p T^2/2 + w_v T + w_a) a0.
        // (1) affine in the start state with coefficient intervals over T
        const Interval cv = quadraticRange(w[1], w[0], 0.0, t0, t1);
        const Interval ca = quadraticRange(w[2], w[1], w[0] / 2, t0, t1);
        const Interval sp = scaled(w[0], b.lo0[0], b.hi0[0]);
        const Interval sv = product(cv, b.lo0[1], b.hi0[1]);
        const Interval sa = product(ca, b.lo0[2], b.hi0[2]);
        const double lo1 = sp.lo + sv.lo + sa.lo, hi1 = sp.hi + sv.hi + sa.hi;
        size += std::abs(w[0]) * maxAbs(b.lo0[0], b.hi0[0]) + maxAbs(cv.lo, cv.hi) * maxAbs(b.lo0[1], b.hi0[1]) +
                maxAbs(ca.lo, ca.hi) * maxAbs(b.lo0[2], b.hi0[2]);
        // (2) a quadratic c0 + c1 T + c2 T^2 in T with coefficient intervals over the start box (T > 0: the lowest
        // coefficients give the lowest value at every T)
        Interval c0{0, 0}, c1{0, 0}, c2{0, 0};
        const auto add = [](Interval &to, Interval s) {
            to.lo += s.lo;
            to.hi += s.hi;
        };
        add(c0, scaled(w[0], b.lo0[0], b.hi0[0]));
        add(c0, scaled(w[1], b.lo0[1], b.hi0[1]));
        add(c0, scaled(w[2], b.lo0[2], b.hi0[2]));
        add(c1, scaled(w[0], b.lo0[1], b.hi0[1]));
        add(c1, scaled(w[1], b.lo0[2], b.hi0[2]));
        add(c2, scaled(w[0] / 2, b.lo0[2], b.hi0[2]));
        const double lo2 = c0.lo + quadraticRange(0.0, c1.lo, c2.lo, t0, t1).lo;
        const double hi2 = c0.hi + quadraticRange(0.0, c1.hi, c2.hi, t0, t1).hi;
        // both enclose the range: their intersection does (lo of one, hi of the other may cross only by rounding,
        // which the slack covers)
        return {flo - std::min(hi1, hi2), fhi - std::max(lo1, lo2), size};
    }

    /** The smallest |x| over [lo, hi], less a relative slack of the terms' sizes. */
    double smallestMagnitude(const Enclosure &e)
    {
        constexpr double slack = 1e-10;
        const double m = e.lo > 0 ? e.lo : (e.hi < 0 ? -e.hi : 0.0);
        return std::max(0.0, m - slack * e.size);
    }

    /** w^T W(T) w = int_0^T (w_p t^2/2 + w_v t + w_a)^2 dt by three-point Gauss-Legendre quadrature (exact for this
        quartic; every term positive, so no cancellation), enlarged by a relative 1e-12 for rounding. */
    double gramianForm(const double w[3], double T)
    {
        static const double x = std::sqrt(0.6);
        const double nodes[3] = {0.5 * T * (1 - x), 0.5 * T, 0.5 * T * (1 + x)};
        const double weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
        double q = 0;
        for (int k = 0; k < 3; ++k)
        {
            const double t = nodes[k];
            const double f = w[0] * t * t / 2 + w[1] * t + w[2];
            q += weights[k] * f * f;
        }
        return 0.5 * T * q * (1 + 1e-12);
    }

    /** The durations [t0, t1] between the boxes that exceed the minimum duration; false when there are none. */
    bool durationRange(const cirrt::KinematicBox &from, const cirrt::KinematicBox &to, double minimumDuration,
                       double &t0, double &t1)
    {
        if (from.empty() || to.empty())
            return false;
        t1 = to.timeHigh - from.timeLow;
        if (!(t1 > minimumDuration))
            return false;
        t0 = std::max(to.timeLow - from.timeHigh, minimumDuration);
        return true;
    }
}  // namespace

void cirrt::KinematicBox::extend(const KinematicState &state, double time)
{
    low.position = low.position.cwiseMin(state.position);
    low.velocity = low.velocity.cwiseMin(state.velocity);
    low.acceleration = low.acceleration.cwiseMin(state.acceleration);
    high.position = high.position.cwiseMax(state.position);
    high.velocity = high.velocity.cwiseMax(state.velocity);
    high.acceleration = high.acceleration.cwiseMax(state.acceleration);
    timeLow = std::min(timeLow, time);
    timeHigh = std::max(timeHigh, time);
}

void cirrt::KinematicBox::extend(const KinematicBox &other)
{
    if (other.empty())
        return;
    extend(other.low, other.timeLow);
    extend(other.high, other.timeHigh);
}

double cirrt::MinimumJerkCostBound::lowerBound(const KinematicBox &from, const KinematicBox &to,
                                               EndStateConstraint constraint, unsigned int dimension,
                                               double minimumDuration)
{
    double t0, t1;
    if (!durationRange(from, to, minimumDuration, t0, t1))
        return std::numeric_limits<double>::infinity();
    // the direction w at the centre duration
    const double tc = std::clamp(0.5 * (to.timeLow + to.timeHigh) - 0.5 * (from.timeLow + from.timeHigh), t0, t1);
    const Eigen::Matrix3d &inverse = inverseGramian(constraint);
    const Eigen::Vector3d s(tc * tc, tc, 1.0);
    double bound = 0.0;
    for (unsigned int i = 0; i < dimension; ++i)
    {
        const AxisBoxes b = axis(from, to, i);
        // the pair of the boxes that connect at the least cost, approximately: from the centres, the start state
        // whose free flight reaches the end state, clamped to its box, and back (twice)
        double c0[3], cf[3];
        for (int k = 0; k < 3; ++k)
        {
            c0[k] = 0.5 * (b.lo0[k] + b.hi0[k]);
            cf[k] = 0.5 * (b.lof[k] + b.hif[k]);
        }
        for (int pass = 0; pass < 2; ++pass)
        {
            const double back[3] = {cf[0] - tc * (cf[1] - tc * cf[2] / 2), cf[1] - tc * cf[2], cf[2]};
            for (int k = 0; k < 3; ++k)
                c0[k] = std::clamp(back[k], b.lo0[k], b.hi0[k]);
            const double ahead[3] = {c0[0] + tc * (c0[1] + tc * c0[2] / 2), c0[1] + tc * c0[2], c0[2]};
            for (int k = 0; k < 3; ++k)
                cf[k] = std::clamp(ahead[k], b.lof[k], b.hif[k]);
        }
        // d = x_f - e^{AT} x_0 of that pair; w = W^{-1} d = S^{-1} M^{-1} S^{-1} d / T (the scale of w does not
        // matter)
        const Eigen::Vector3d d(cf[0] - c0[0] - tc * (c0[1] + tc * c0[2] / 2), cf[1] - c0[1] - tc * c0[2],
                                cf[2] - c0[2]);
        const Eigen::Vector3d ws = inverse * d.cwiseQuotient(s);
        if (!ws.allFinite() || ws.isZero(0.0))
            continue;
        const double w[3] = {ws[0] / s[0], ws[1] / s[1], ws[2]};
        const double m = smallestMagnitude(enclose(b, w, t0, t1));
        if (m > 0.0)
            bound += m * m / gramianForm(w, t1);
    }
    return bound * (1 - 1e-9);
}

Eigen::Vector3d cirrt::MinimumJerkCostBound::freeFlightError(const KinematicBox &from, const KinematicBox &to,
                                                             unsigned int i, const Eigen::Vector3d &w, double t0,
                                                             double t1)
{
    const double weights[3] = {w[0], w[1], w[2]};
    const Enclosure e = enclose(axis(from, to, i), weights, t0, t1);
    return {e.lo, e.hi, e.size};
}

bool cirrt::MinimumJerkCostBound::durations(const KinematicBox &from, const KinematicBox &to, double minimumDuration,
                                            double &t0, double &t1)
{
    return durationRange(from, to, minimumDuration, t0, t1);
}
