// Tests of the real-root isolation against polynomials built from known roots and against sign changes found
// by dense sampling.
#include "cirrt/primitive/PolynomialRoots.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <random>
#include <vector>

namespace
{
    /** Coefficients (ascending) of scale * prod (t - r_i). */
    std::vector<double> fromRoots(const std::vector<double> &roots, double scale)
    {
        std::vector<double> c{scale};
        for (double r : roots)
        {
            std::vector<double> next(c.size() + 1, 0.0);
            for (std::size_t k = 0; k < c.size(); ++k)
            {
                next[k + 1] += c[k];
                next[k] -= r * c[k];
            }
            c = next;
        }
        return c;
    }
}  // namespace

TEST(PolynomialRoots, FindsKnownRootsOfRandomQuartics)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int i = 0; i < 20000; ++i)
    {
        std::vector<double> roots(4);
        for (double &r : roots)
            r = u(rng);
        std::sort(roots.begin(), roots.end());
        // keep the roots apart so that each is simple and inside
        bool distinct = true;
        for (int k = 0; k < 3; ++k)
            distinct = distinct && roots[k + 1] - roots[k] > 1e-3;
        if (!distinct)
            continue;
        const auto c = fromRoots(roots, u(rng) + 4.0);
        double found[5];
        const int n = cirrt::realRootsInInterval(c.data(), 4, -3.5, 3.5, found);
        ASSERT_EQ(n, 4);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(found[k], roots[k], 1e-9);
    }
}

TEST(PolynomialRoots, OnlyRootsInsideTheOpenInterval)
{
    const auto c = fromRoots({-2.0, -0.5, 1.0, 3.0}, 1.0);
    double found[5];
    ASSERT_EQ(cirrt::realRootsInInterval(c.data(), 4, -1.0, 2.0, found), 2);
    EXPECT_NEAR(found[0], -0.5, 1e-14);
    EXPECT_NEAR(found[1], 1.0, 1e-14);
    // an interval end that is a root is not inside
    EXPECT_EQ(cirrt::realRootsInInterval(c.data(), 4, 1.0, 2.9, found), 0);
}

TEST(PolynomialRoots, ComplexRootsAndDegenerateDegrees)
{
    double found[5];
    const double noReal[5] = {1.0, 0.0, 1.0, 0.0, 1.0};  // t^4 + t^2 + 1 > 0
    EXPECT_EQ(cirrt::realRootsInInterval(noReal, 4, -10, 10, found), 0);
    const double linear[5] = {-1.0, 2.0, 0.0, 0.0, 0.0};  // leading zeros lower the degree
    ASSERT_EQ(cirrt::realRootsInInterval(linear, 4, 0, 1, found), 1);
    EXPECT_DOUBLE_EQ(found[0], 0.5);
    const double constant[3] = {2.0, 0.0, 0.0};
    EXPECT_EQ(cirrt::realRootsInInterval(constant, 2, -1, 1, found), 0);
    const double doubleRoot[3] = {1.0, -2.0, 1.0};  // (t - 1)^2: exactly representable double root
    ASSERT_EQ(cirrt::realRootsInInterval(doubleRoot, 2, 0, 2, found), 1);
    EXPECT_DOUBLE_EQ(found[0], 1.0);
    const double quintic[6] = {0.0, 4.0, 0.0, -5.0, 0.0, 1.0};  // t (t^2-1)(t^2-4)
    ASSERT_EQ(cirrt::realRootsInInterval(quintic, 5, -3, 3, found), 5);
    const double expected[5] = {-2, -1, 0, 1, 2};
    for (int k = 0; k < 5; ++k)
        EXPECT_NEAR(found[k], expected[k], 1e-12);
    const double sextic[7] = {1, 0, 0, 0, 0, 0, 1};
    EXPECT_THROW(cirrt::realRootsInInterval(sextic, 6, 0, 1, found), ompl::Exception);
}

TEST(PolynomialRoots, ClusteredRootsStaySeparated)
{
    // Roots 1e-4 apart: the closed-form quartic loses them; isolation does not.
    const auto c = fromRoots({0.5, 0.5001, 0.5002, 2.0}, 1.0);
    double found[5];
    ASSERT_EQ(cirrt::realRootsInInterval(c.data(), 4, 0, 3, found), 4);
    EXPECT_NEAR(found[0], 0.5, 1e-8);
    EXPECT_NEAR(found[1], 0.5001, 1e-8);
    EXPECT_NEAR(found[2], 0.5002, 1e-8);
    EXPECT_NEAR(found[3], 2.0, 1e-10);
}

TEST(PolynomialRoots, EverySampledSignChangeIsFound)
{
    std::mt19937_64 rng(12);
    std::normal_distribution<double> normal(0, 1);
    for (int i = 0; i < 5000; ++i)
    {
        double c[5];
        for (double &x : c)
            x = normal(rng);
        double found[5];
        const int n = cirrt::realRootsInInterval(c, 4, -2, 2, found);
        // every sign change between samples brackets a reported root
        const int samples = 4000;
        double previous = cirrt::evaluatePolynomial(c, 4, -2);
        for (int k = 1; k <= samples; ++k)
        {
            const double a = -2 + 4.0 * (k - 1) / samples, b = -2 + 4.0 * k / samples;
            const double value = cirrt::evaluatePolynomial(c, 4, b);
            if ((previous < 0) != (value < 0))
            {
                bool bracketed = false;
                for (int r = 0; r < n; ++r)
                    bracketed = bracketed || (found[r] >= a - 1e-12 && found[r] <= b + 1e-12);
                EXPECT_TRUE(bracketed) << "sign change in [" << a << ", " << b << "]";
            }
            previous = value;
        }
        for (int r = 0; r < n; ++r)
        {
            EXPECT_NEAR(cirrt::evaluatePolynomial(c, 4, found[r]), 0.0, 1e-12);
            if (r > 0)
            {
                EXPECT_LT(found[r - 1], found[r]);
            }
        }
    }
}

TEST(PolynomialRoots, ARootAtTheIntervalEndIsNotInside)
{
    // p(lo) is then zero only up to rounding, and its sign may bracket a "root" at lo itself.
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 20000; ++i)
    {
        const double r = u(rng);
        const auto c = fromRoots({r, u(rng) + 3.0, u(rng) - 3.0, u(rng) + 6.0}, 1.0 + u(rng) * 0.5);
        double found[5];
        const int n = cirrt::realRootsInInterval(c.data(), 4, r, r + 1.0, found);
        for (int k = 0; k < n; ++k)
        {
            EXPECT_GT(found[k], r);
            EXPECT_LT(found[k], r + 1.0);
        }
        const int m = cirrt::realRootsInInterval(c.data(), 4, r - 1.0, r, found);
        for (int k = 0; k < m; ++k)
            EXPECT_LT(found[k], r);
    }
}
