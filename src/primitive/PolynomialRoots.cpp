// realRootsInInterval(): roots bracketed by the derivative's roots, then safeguarded Newton.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** The one root of a polynomial that is monotone on [a, b] and changes sign there (fa = p(a), fb = p(b)). */
    double solveBracketed(const double *c, int n, double a, double b, double fa, double fb)
    {
        double x = a + (b - a) * (fa / (fa - fb));  // regula falsi start: near the root when p is near linear
        if (!(x > a && x < b))
            x = 0.5 * (a + b);
        for (int iteration = 0; iteration < 100; ++iteration)
        {
            // p(x) and p'(x) by Horner's scheme
            double f = c[n];
            double df = 0.0;
            for (int k = n - 1; k >= 0; --k)
            {
                df = df * x + f;
                f = f * x + c[k];
            }
            if (f == 0.0)
                return x;
            if ((f < 0.0) == (fa < 0.0))
            {
                a = x;
                fa = f;
            }
            else
                b = x;
            double next = x - f / df;
            const double scale = std::max(1.0, std::abs(x));
            if (next > a && next < b)
            {
                // Newton converges quadratically: after a step below 1e-10 the error is of order 1e-20.
                if (std::abs(next - x) <= 1e-10 * scale)
                    return next;
            }
            else  // Newton left the bracket (or df = 0): bisect
                next = 0.5 * (a + b);
            if (b - a <= 4.0 * std::numeric_limits<double>::epsilon() * scale)
                return next;
            x = next;
        }
        return x;
    }
}  // namespace

int cirrt::realRootsInInterval(const double *c, int degree, double lo, double hi, double *roots)
{
    if (degree > 5)
        throw ompl::Exception("realRootsInInterval", "degree above 5 is not supported");
    int n = degree;
    while (n > 0 && c[n] == 0.0)
        --n;
    if (n <= 0 || !(lo < hi))
        return 0;

    if (n <= 2)
    {
        double all[2];
        const int found = quadraticRoots(c[0], c[1], n == 2 ? c[2] : 0.0, all);
        int count = 0;
        for (int k = 0; k < found; ++k)
            if (all[k] > lo && all[k] < hi)
                roots[count++] = all[k];
        return count;
    }

    // The critical points split (lo, hi) into intervals on which p is monotone.
    double derivative[5];
    for (int k = 0; k < n; ++k)
        derivative[k] = (k + 1) * c[k + 1];
    double points[7];
    points[0] = lo;
    const int criticalCount = realRootsInInterval(derivative, n - 1, lo, hi, points + 1);
    points[criticalCount + 1] = hi;

    int count = 0;
    double fa = evaluatePolynomial(c, n, lo);
    for (int i = 0; i <= criticalCount; ++i)
    {
        const double a = points[i];
        const double b = points[i + 1];
        const double fb = evaluatePolynomial(c, n, b);
        if (i > 0 && fa == 0.0)
            roots[count++] = a;  // an interior critical point that is itself a root
        else if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
        {
            // p(lo) or p(hi) may be a rounding-level value of a root at the interval end: keep it outside
            const double r = solveBracketed(c, n, a, b, fa, fb);
            if (r > lo && r < hi)
                roots[count++] = r;
        }
        fa = fb;
    }
    return count;
}
