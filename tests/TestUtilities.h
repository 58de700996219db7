// Shared helpers of the test suites: seeded random primitives as in the issue's benchmark distribution,
// and Gauss-Legendre quadrature.
#ifndef CIRRT_TESTS_TEST_UTILITIES_
#define CIRRT_TESTS_TEST_UTILITIES_

#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <Eigen/Core>

#include <cmath>
#include <exception>
#include <functional>
#include <random>
#include <string>

namespace cirrt_test
{
    using Vector3 = Eigen::Vector3d;

    /** The tunnel of the seed paper (Sec. IV) as a world file: its three walls, tall in z, in a 6 m square. */
    inline constexpr const char *tunnelWorld = R"(
bounds: {min: [0, 0, -1], max: [6, 6, 1]}
obstacles:
  - name: back_wall
    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0]}
  - name: top_wall
    box: {center: [2.5, 2.75, 0.0], size: [4.0, 0.5, 2.0]}
  - name: bottom_wall
    box: {center: [2.5, 1.25, 0.0], size: [4.0, 0.5, 2.0]}
)";

    /** Uniform random 3-vector in [-r, r]^3. */
    /** \brief The message of the exception \e f throws, or "(no error)". */
    inline std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "(no error)";
    }

    inline Vector3 uniformVector(std::mt19937_64 &rng, double r)
    {
        std::uniform_real_distribution<double> u(-r, r);
        return {u(rng), u(rng), u(rng)};
    }

    /** The random case of the issue: start at the origin, start velocity and acceleration and the whole end
        state uniform in [-4, 4] per axis, T uniform in [0.2, 4] s. */
    struct RandomCase
    {
        Vector3 p0, v0, a0, pf, vf, af;
        double T;

        cirrt::MinimumJerkPrimitive primitive(
            cirrt::EndStateConstraint c = cirrt::EndStateConstraint::PositionVelocityAcceleration) const
        {
            return {p0, v0, a0, pf, vf, af, T, c};
        }
    };

    inline RandomCase randomCase(std::mt19937_64 &rng)
    {
        RandomCase c;
        c.p0 = Vector3::Zero();
        c.v0 = uniformVector(rng, 4);
        c.a0 = uniformVector(rng, 4);
        c.pf = uniformVector(rng, 4);
        c.vf = uniformVector(rng, 4);
        c.af = uniformVector(rng, 4);
        c.T = std::uniform_real_distribution<double>(0.2, 4.0)(rng);
        return c;
    }

    /** Composite 5-point Gauss-Legendre quadrature of f over [a, b] with n panels (exact for polynomials of
        degree 9 on each panel). */
    inline double integrate(const std::function<double(double)> &f, double a, double b, int n = 8)
    {
        static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                    0.9061798459386640};
        static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                    0.2369268850561891};
        const double h = (b - a) / n;
        double sum = 0.0;
        for (int p = 0; p < n; ++p)
        {
            const double mid = a + (p + 0.5) * h;
            for (int k = 0; k < 5; ++k)
                sum += w[k] * f(mid + 0.5 * h * x[k]);
        }
        return 0.5 * h * sum;
    }
}  // namespace cirrt_test

#endif
