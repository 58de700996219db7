/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_PRIMITIVE_POLYNOMIAL_ROOTS_
#define CIRRT_PRIMITIVE_POLYNOMIAL_ROOTS_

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

    /** \brief The real roots of \f$p(t) = \sum_{k=0}^{n} c_k t^k\f$, \f$n \le 5\f$, that lie strictly
        inside (\e lo, \e hi), written to \e roots in ascending order; returns how many there are.

        Used for the quartic \f$n \cdot v(t) = 0\f$ of critical points in the half-space and collision tests
        (T-RO 2015; Bucki and Mueller, IROS 2019). It isolates the roots by the roots of the derivative,
        found recursively (closed form for degree 2): between two consecutive critical points the polynomial
        is monotone, so a sign change brackets exactly one root, which safeguarded Newton iteration then
        finds to machine precision. Unlike the closed-form quartic it loses no accuracy on clustered roots,
        and unlike sampling it misses no sign change. Leading zero coefficients lower the degree. Roots of
        even multiplicity that are not exactly representable (the polynomial touches zero without changing
        sign) are not reported; they are never extrema of the antiderivative, which is what callers look
        for. \e roots must have room for \e degree values. */
    int realRootsInInterval(const double *c, int degree, double lo, double hi, double *roots);
}  // namespace cirrt

#endif
