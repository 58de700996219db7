// ReachabilityTest's point and box tests: mean velocity and acceleration, midpoint state table, jerk integrals.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/ReachabilityTest.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
    /** Relative rounding slack of every test. */
    constexpr double eps = 1e-9;

    /** Whether x (of rounding scale \e size) can lie in [lo, hi] f(T) for some T in [t0, t1] (f >= 0 increasing). */
    bool within(double xlo, double xhi, double size, double lo, double hi, double f0, double f1)
    {
        const double slack = eps * (size + 1e-3);
        const double lowest = std::min(lo * f0, lo * f1), highest = std::max(hi * f0, hi * f1);
        return !(xhi + slack < lowest || xlo - slack > highest);
    }
}  // namespace

cirrt::ReachabilityTest::ReachabilityTest(unsigned int dimension, const KinematicState &low, const KinematicState &high,
                                          const Eigen::Vector3d &jerkMin, const Eigen::Vector3d &jerkMax)
  : dimension_(dimension)
  , low_{low.position, low.velocity, low.acceleration}
  , high_{high.position, high.velocity, high.acceleration}
  , jerkMin_(jerkMin)
  , jerkMax_(jerkMax)
{
    const auto finite = [&](const Eigen::Vector3d &v) { return v.head(dimension_).array().isFinite().any(); };
    jerkBounded_ = finite(jerkMin_) || finite(jerkMax_);
    bounded_ = jerkBounded_;
    for (int k = 0; k < 3; ++k)
        bounded_ = bounded_ || finite(low_[k]) || finite(high_[k]);
}

namespace
{
    /** Per constraint, the state at the midpoint (rows: position, velocity, acceleration) of the primitive of
        duration 1 from the unit start or end component j (columns: p0, v0, a0, pf, vf, af): the primitive is
        linear in them. (The midpoint alone finds 97 % of the state-bound violations that seven interior times
        find among the candidates of the tunnel.) */
    using Interior = Eigen::Matrix<double, 3, 6>;

    const Interior &interior(cirrt::EndStateConstraint c)
    {
        static const std::array<Interior, 7> table = [] {
            std::array<Interior, 7> t;
            for (int k = 0; k < 7; ++k)
                for (int j = 0; j < 6; ++j)
                {
                    Eigen::Vector3d x[6];
                    for (auto &v : x)
                        v.setZero();
                    x[j][0] = 1.0;
                    const cirrt::MinimumJerkPrimitive p(x[0], x[1], x[2], x[3], x[4], x[5], 1.0,
                                                        static_cast<cirrt::EndStateConstraint>(k));
                    t[k](0, j) = p.position(0.5)[0];
                    t[k](1, j) = p.velocity(0.5)[0];
                    t[k](2, j) = p.acceleration(0.5)[0];
                }
            return t;
        }();
        return table[static_cast<int>(c)];
    }

}  // namespace

bool cirrt::ReachabilityTest::interiorStates(const KinematicState &from, const KinematicState &to, double T,
                                             EndStateConstraint constraint) const
{
    // the coefficients at this duration: m_kj T^(o_j - o_k)
    const Interior &m = interior(constraint);
    const double scale[5] = {1 / (T * T), 1 / T, 1.0, T, T * T};
    double c[3][6];
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 6; ++j)
            c[k][j] = m(k, j) * scale[j % 3 - k + 2];
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        const double x[6] = {from.position[i], from.velocity[i], from.acceleration[i],
                             to.position[i],   to.velocity[i],   to.acceleration[i]};
        for (int k = 0; k < 3; ++k)
        {
            double value = 0.0, size = 0.0;
            for (int j = 0; j < 6; ++j)
            {
                const double term = c[k][j] * x[j];
                value += term;
                size += std::abs(term);
            }
            if (!within(value, value, size, low_[k][i], high_[k][i], 1.0, 1.0))
                return false;
        }
    }
    return true;
}

bool cirrt::ReachabilityTest::interiorStates(const KinematicBox &from, const KinematicBox &to, double t0, double t1,
                                             EndStateConstraint constraint) const
{
    const Interior &m = interior(constraint);
    // T^p over [t0, t1] for p = -2 ... 2 (0 < t0 <= t1)
    const std::pair<double, double> scale[5] = {
        {1 / (t1 * t1), 1 / (t0 * t0)}, {1 / t1, 1 / t0}, {1.0, 1.0}, {t0, t1}, {t0 * t0, t1 * t1}};
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        const double lo[6] = {from.low.position[i], from.low.velocity[i], from.low.acceleration[i],
                              to.low.position[i],   to.low.velocity[i],   to.low.acceleration[i]};
        const double hi[6] = {from.high.position[i], from.high.velocity[i], from.high.acceleration[i],
                              to.high.position[i],   to.high.velocity[i],   to.high.acceleration[i]};
        for (int k = 0; k < 3; ++k)
            {
                double vlo = 0.0, vhi = 0.0, size = 0.0;
                for (int j = 0; j < 6; ++j)
                {
                    const double c = m(k, j);
                    if (c == 0.0)
                        continue;
                    // c T^p x over the intervals of T^p (positive) and x
                    const auto s = scale[j % 3 - k + 2];
                    const double xl = c > 0 ? c * lo[j] : c * hi[j], xh = c > 0 ? c * hi[j] : c * lo[j];
                    vlo += std::min(xl * s.first, xl * s.second);
                    vhi += std::max(xh * s.first, xh * s.second);
                    size += std::max(std::abs(xl), std::abs(xh)) * s.second;
                }
                if (!within(vlo, vhi, size, low_[k][i], high_[k][i], 1.0, 1.0))
                    return false;
            }
    }
    return true;
}

bool cirrt::ReachabilityTest::reachable(const KinematicState &from, const KinematicState &to, double T,
                                        EndStateConstraint constraint) const
{
    if (!bounded_)
        return true;
    const auto fixed = fixedComponents(constraint);
    const double T2 = T * T;
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        const double p0 = from.position[i], v0 = from.velocity[i], a0 = from.acceleration[i];
        const double pf = to.position[i], vf = to.velocity[i], af = to.acceleration[i];
        if (fixed[0])
        {
            // the mean velocity, and the position's free-flight error against the jerk
            const double size = std::abs(pf) + std::abs(p0);
            if (!within(pf - p0, pf - p0, size, low_[1][i], high_[1][i], T, T))
                return false;
            const double dp = pf - p0 - T * (v0 + T * a0 / 2);
            if (jerkBounded_ && !within(dp, dp, size + std::abs(v0) * T + std::abs(a0) * T2, jerkMin_[i],
                                        jerkMax_[i], T2 * T / 6, T2 * T / 6))
                return false;
        }
        if (fixed[1])
        {
            const double size = std::abs(vf) + std::abs(v0);
            if (!within(vf - v0, vf - v0, size, low_[2][i], high_[2][i], T, T))
                return false;
            const double dv = vf - v0 - T * a0;
            if (jerkBounded_ &&
                !within(dv, dv, size + std::abs(a0) * T, jerkMin_[i], jerkMax_[i], T2 / 2, T2 / 2))
                return false;
        }
        if (fixed[2] && jerkBounded_)
        {
            const double da = af - a0;
            if (!within(da, da, std::abs(af) + std::abs(a0), jerkMin_[i], jerkMax_[i], T, T))
                return false;
        }
    }
    return interiorStates(from, to, T, constraint);
}

bool cirrt::ReachabilityTest::reachable(const KinematicBox &from, const KinematicBox &to,
                                        EndStateConstraint constraint, double minimumDuration) const
{
    double t0, t1;
    if (!MinimumJerkCostBound::durations(from, to, minimumDuration, t0, t1))
        return false;
    if (!bounded_)
        return true;
    const auto fixed = fixedComponents(constraint);
    const auto magnitude = [](double lo, double hi) { return std::max(std::abs(lo), std::abs(hi)); };
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        // the position's mean velocity and the velocity's mean acceleration, and their free-flight errors
        for (int k = 0; k < 2; ++k)
        {
            if (!fixed[k])
                continue;
            const double toLow = k == 0 ? to.low.position[i] : to.low.velocity[i];
            const double toHigh = k == 0 ? to.high.position[i] : to.high.velocity[i];
            const double fromLow = k == 0 ? from.low.position[i] : from.low.velocity[i];
            const double fromHigh = k == 0 ? from.high.position[i] : from.high.velocity[i];
            const double size = magnitude(toLow, toHigh) + magnitude(fromLow, fromHigh);
            if (!within(toLow - fromHigh, toHigh - fromLow, 2 * size, low_[k + 1][i], high_[k + 1][i], t0, t1))
                return false;
            if (jerkBounded_)
            {
                const Eigen::Vector3d e =
                    MinimumJerkCostBound::freeFlightError(from, to, i, Eigen::Vector3d::Unit(k), t0, t1);
                const double f0 = k == 0 ? t0 * t0 * t0 / 6 : t0 * t0 / 2, f1 = k == 0 ? t1 * t1 * t1 / 6 : t1 * t1 / 2;
                if (!within(e[0], e[1], 10 * e[2], jerkMin_[i], jerkMax_[i], f0, f1))
                    return false;
            }
        }
        if (fixed[2] && jerkBounded_)
        {
            const Eigen::Vector3d e = MinimumJerkCostBound::freeFlightError(from, to, i, {0, 0, 1}, t0, t1);
            if (!within(e[0], e[1], 10 * e[2], jerkMin_[i], jerkMax_[i], t0, t1))
                return false;
        }
    }
    return interiorStates(from, to, t0, t1, constraint);
}
