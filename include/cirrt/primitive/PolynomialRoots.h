// Polynomial evaluation, the stable quadratic formula and real-root isolation up to degree 5.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_POLYNOMIAL_ROOTS_
#define CIRRT_PRIMITIVE_POLYNOMIAL_ROOTS_

#include <cmath>
#include <utility>

namespace cirrt
{
    /** \brief Value of the polynomial \f$\sum_{k=0}^{n} c_k t^k\f$ (Horner's scheme). */
    inline double evaluatePolynomial(const double *c, int degree, double t)
    {
        double r = c[degree];
        for (int k = degree - 1; k >= 0; --k)
            r = r * t + c[k];
        return r;
    }

    /** \brief All real roots of \f$c_0 + c_1 t + c_2 t^2\f$ in ascending order (a double root once); returns
        how many (0 to 2). Linear when \f$c_2 = 0\f$; none when the polynomial is constant. Uses the
        numerically stable form of the quadratic formula (no cancellation). Inline: the feasibility test calls
        it on its hot path. */
    inline int quadraticRoots(double c0, double c1, double c2, double *roots)
    {
        if (c2 == 0.0)
        {
            if (c1 == 0.0)
                return 0;
            roots[0] = -c0 / c1;
            return 1;
        }
        const double disc = c1 * c1 - 4.0 * c2 * c0;
        if (disc < 0.0)
            return 0;
        const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
        if (q == 0.0)  // c1 = 0 and c0 = 0: double root at zero
        {
            roots[0] = 0.0;
            return 1;
        }
        double r1 = q / c2, r2 = c0 / q;
        if (r1 > r2)
            std::swap(r1, r2);
        roots[0] = r1;
        if (r2 == r1)
            return 1;
        roots[1] = r2;
        return 2;
    }

    /** \brief The real roots of \f$p(t) = \sum_{k=0}^{n} c_k t^k\f$, \f$n \le 5\f$, that lie strictly
        inside (\e lo, \e hi), written to \e roots in ascending order; returns how many there are.

        Used for the quartic \f$n \cdot v(t) = 0\f$ of critical points in the half-space and collision tests
        (T-RO 2015; Bucki and Mueller, IROS 2019). It isolates the roots by the roots of the derivative,
        found recursively (closed form for degree 2): between two consecutive critical points the polynomial
        is monotone, so a sign change brackets exactly one root, which safeguarded Newton iteration then
        finds to within 1e-10 max(1, |t|)
        (after the last Newton step the error is far smaller where the root is simple). Unlike the closed-form quartic
       it loses no accuracy on clustered roots, and unlike sampling it misses no sign change. Leading zero coefficients
       lower the degree. Roots of even multiplicity that are not exactly representable (the polynomial touches zero
       without changing sign) are not reported; they are never extrema of the antiderivative, which is what callers look
        for. \e roots must have room for \e degree values. */
    int realRootsInInterval(const double *c, int degree, double lo, double hi, double *roots);
}  // namespace cirrt

#endif
