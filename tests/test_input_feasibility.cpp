// Tests of the input feasibility test against dense sampling (1e-4 s) of the thrust and the exact body rate,
// and against hand-built cases for every verdict.
#include "TestUtilities.h"

#include "cirrt/primitive/InputFeasibilityChecker.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <limits>
#include <thread>
#include <vector>

using cirrt::InputFeasibility;
using cirrt::InputFeasibilityChecker;
using cirrt::MinimumJerkPrimitive;
using cirrt_test::Vector3;

namespace
{
    /** The limits: thrust in [5, 30] m/s^2, body rate <= 20 rad/s, sections >= 2 ms. */
    InputFeasibilityChecker standardChecker()
    {
        return {5.0, 30.0, 20.0, 0.002};
    }

    struct Sampled
    {
        double minThrust{std::numeric_limits<double>::infinity()};
        double maxThrust{0.0};
        double maxRate{0.0};
        double maxJerk{0.0};
    };

    /** Dense sampling at step dt, both ends included. */
    Sampled sample(const MinimumJerkPrimitive &p, const Vector3 &g, double dt = 1e-4)
    {
        Sampled s;
        const int n = static_cast<int>(std::ceil(p.getDuration() / dt));
        for (int k = 0; k <= n; ++k)
        {
            const double t = std::min(p.getDuration(), k * dt);
            const double f = p.thrust(t, g);
            s.minThrust = std::min(s.minThrust, f);
            s.maxThrust = std::max(s.maxThrust, f);
            s.maxRate = std::max(s.maxRate, p.bodyRate(t, g));
            s.maxJerk = std::max(s.maxJerk, p.jerk(t).norm());
        }
        return s;
    }

}  // namespace

namespace
{
    /** True when dense sampling at step dt finds a thrust outside the limits or an exact body rate above
        wmax (beyond rounding). Squared quantities and Horner's scheme keep the 10^9 evaluations of the test
        affordable. */
    bool sampledViolation(const MinimumJerkPrimitive &p, const InputFeasibilityChecker &c, double dt = 1e-4)
    {
        const double tol = 1e-12;
        const double fminSq = c.getMinThrust() * c.getMinThrust() * (1 - tol);
        const double fmaxSq = c.getMaxThrust() * c.getMaxThrust() * (1 + tol);
        const double wmaxSq = c.getMaxBodyRate() * c.getMaxBodyRate() * (1 + tol);
        const Vector3 &alpha = p.alpha(), &beta = p.beta(), &gamma = p.gamma();
        const Vector3 base = p.getInitialAcceleration() - c.getGravity();
        const int n = static_cast<int>(std::ceil(p.getDuration() / dt));
        for (int k = 0; k <= n; ++k)
        {
            const double t = std::min(p.getDuration(), k * dt);
            const Vector3 u = base + t * (gamma + t * (beta / 2 + t * alpha / 6));
            const Vector3 j = gamma + t * (beta + t * alpha / 2);
            const double fSq = u.squaredNorm();
            if (fSq > fmaxSq || fSq < fminSq || j.cross(u).squaredNorm() > wmaxSq * fSq * fSq)
                return true;
        }
        return false;
    }
}  // namespace

TEST(InputFeasibility, AgreesWithDenseSamplingOnRandomPrimitives)
{
    const InputFeasibilityChecker checker = standardChecker();
    const Vector3 g = checker.getGravity();
    std::mt19937_64 rng(21);
#ifdef CIRRT_SANITIZED_BUILD
    const int cases = 2500;
#else
    const int cases = 100000;
#endif
    std::vector<cirrt_test::RandomCase> randomCases;
    std::vector<InputFeasibility> verdicts;
    int counts[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i < cases; ++i)
    {
        randomCases.push_back(cirrt_test::randomCase(rng));
        verdicts.push_back(checker.check(randomCases.back().primitive()));
        ++counts[static_cast<int>(verdicts.back())];
    }

    // Every Feasible verdict is checked by sampling (on two threads); every tenth proven violation is
    // confirmed by sampling too.
    std::atomic<int> falseFeasible{0}, unconfirmedInfeasible{0};
    auto verify = [&](int first, int stride)
    {
        for (int i = first; i < cases; i += stride)
        {
            const MinimumJerkPrimitive p = randomCases[i].primitive();
            const InputFeasibility r = verdicts[i];
            if (r == InputFeasibility::Feasible)
            {
                if (sampledViolation(p, checker))
                    ++falseFeasible;
            }
            else if (r != InputFeasibility::Indeterminate && i % 10 == 0)
            {
                // A proven violation happens at some time; the nearest sample is at most 5e-5 s away, over
                // which the thrust changes by at most 5e-5 max ||j||.
                const Sampled s = sample(p, g);
                const double margin = 5e-5 * s.maxJerk + 1e-9;
                bool confirmed = false;
                if (r == InputFeasibility::ThrustTooHigh)
                    confirmed = s.maxThrust > checker.getMaxThrust() - margin;
                else if (r == InputFeasibility::ThrustTooLow)
                    confirmed = s.minThrust < checker.getMinThrust() + margin;
                else if (r == InputFeasibility::RateTooHigh)
                    confirmed = s.maxRate > checker.getMaxBodyRate() * (1 - 1e-3);
                if (!confirmed)
                    ++unconfirmedInfeasible;
            }
        }
    };
    std::thread worker(verify, 1, 2);
    verify(0, 2);
    worker.join();

    EXPECT_EQ(falseFeasible.load(), 0);
    EXPECT_EQ(unconfirmedInfeasible.load(), 0);
    const double indeterminate = static_cast<double>(counts[4]) / cases;
    std::cout << "[ stats    ] " << cases << " random primitives: feasible " << counts[0] << ", thrust too high "
              << counts[1] << ", thrust too low " << counts[2] << ", rate too high " << counts[3] << ", indeterminate "
              << counts[4] << " (" << 100.0 * indeterminate << " %)" << std::endl;
    ::testing::Test::RecordProperty("indeterminate_fraction", std::to_string(indeterminate));
    // every verdict occurs in this distribution, and indeterminate ones are rare
    for (int k = 0; k < 4; ++k)
        EXPECT_GT(counts[k], 0) << toString(static_cast<InputFeasibility>(k));
    EXPECT_LT(indeterminate, 0.01);
}

TEST(InputFeasibility, HandBuiltVerdicts)
{
    const InputFeasibilityChecker checker = standardChecker();
    const Vector3 z = Vector3::Zero();
    // Hover: thrust 9.81 throughout.
    EXPECT_EQ(checker.check(MinimumJerkPrimitive(z, z, z, z, z, z, 1.0)), InputFeasibility::Feasible);
    // Free fall: a = g, zero thrust.
    const Vector3 g(0, 0, -9.81);
    const MinimumJerkPrimitive fall(z, z, g, g * 0.5, g, g, 1.0);
    EXPECT_EQ(checker.check(fall), InputFeasibility::ThrustTooLow);
    // Accelerating up at 30 m/s^2 needs 39.81 m/s^2.
    const Vector3 up(0, 0, 30);
    EXPECT_EQ(checker.check(MinimumJerkPrimitive(z, z, up, up * 0.5, up, up, 1.0)), InputFeasibility::ThrustTooHigh);
    // A rest-to-rest climb whose thrust peaks inside the primitive: both ends hover, so only the section
    // bounds and the splitting can find it.
    const MinimumJerkPrimitive climb(z, z, z, Vector3(0, 0, 2), z, z, 0.8);
    EXPECT_LT(climb.thrust(0.0), 20.0);
    EXPECT_LT(climb.thrust(0.8), 20.0);
    EXPECT_EQ(InputFeasibilityChecker(5.0, 20.0, 100.0, 0.002).check(climb), InputFeasibility::ThrustTooHigh);
    EXPECT_GT(sample(climb, g).maxThrust, 20.0);
    // The same climb with the bounds switched off (infinite maximum thrust and rate).
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(InputFeasibilityChecker(0.0, inf, inf, 0.002).check(climb), InputFeasibility::Feasible);
    // its deceleration passes through free fall (a_z = -g), so any positive minimum thrust is violated
    EXPECT_EQ(InputFeasibilityChecker(0.5, inf, inf, 0.002).check(climb), InputFeasibility::ThrustTooLow);
    EXPECT_LT(sample(climb, g).minThrust, 0.5);
}

TEST(InputFeasibility, ReportsProvenRateViolations)
{
    // A quick sideways hop near hover thrust: the thrust is fine, the body rate is not. The reference
    // implementation can only end such a case Indeterminate.
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive hop(z, z, z, Vector3(0.5, 0, 0), z, z, 0.6);
    const InputFeasibilityChecker checker(2.0, 30.0, 2.0, 0.002);
    const Sampled s = sample(hop, checker.getGravity());
    ASSERT_GT(s.minThrust, 2.0);
    ASSERT_LT(s.maxThrust, 30.0);
    ASSERT_GT(s.maxRate, 2.0);
    EXPECT_EQ(checker.check(hop), InputFeasibility::RateTooHigh);
}

TEST(InputFeasibility, IndeterminateWhenTheBoundIsTangent)
{
    // Two axes whose accelerations peak at different times: set fmax a hair above the true peak thrust.
    // The section bound adds the per-axis maxima and so exceeds fmax near the peak until the sections are far
    // shorter than the minimum duration, while no evaluated thrust exceeds it: neither verdict is provable.
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive p(z, Vector3(-1.5, 0, 0), z, Vector3(1.0, 0, 1.5), Vector3(0, 0, 0), Vector3(0, 0, 0),
                                 1.2);
    const Vector3 g(0, 0, -9.81);
    // true peak thrust by dense sampling refined with golden-section search
    double best = 0.0, bestT = 0.0;
    for (int k = 0; k <= 12000; ++k)
    {
        const double t = 1.2 * k / 12000;
        if (p.thrust(t, g) > best)
            best = p.thrust(t, g), bestT = t;
    }
    double a = std::max(0.0, bestT - 2e-4), b = std::min(1.2, bestT + 2e-4);
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    for (int k = 0; k < 200; ++k)
    {
        const double c = b - phi * (b - a), d = a + phi * (b - a);
        if (p.thrust(c, g) > p.thrust(d, g))
            b = d;
        else
            a = c;
    }
    const double peak = p.thrust(0.5 * (a + b), g);
    ASSERT_GT(peak, p.thrust(0.0, g) + 1.0);  // the peak is interior
    const InputFeasibilityChecker checker(1.0, peak * (1 + 1e-13), 1e3, 0.002);
    EXPECT_EQ(checker.check(p), InputFeasibility::Indeterminate);
    // A little more room and it is provably feasible; a little less and provably infeasible.
    EXPECT_EQ(InputFeasibilityChecker(1.0, peak * 1.05, 1e3, 0.002).check(p), InputFeasibility::Feasible);
    EXPECT_EQ(InputFeasibilityChecker(1.0, peak * 0.99, 1e3, 0.002).check(p), InputFeasibility::ThrustTooHigh);
}

TEST(InputFeasibility, VerdictDoesNotDependOnCallHistory)
{
    // The reference implementation caches extremum times in the primitive and reuses them after
    // regeneration. Here the verdict for a primitive must be the same from a fresh checker and from one that
    // has checked many others before.
    const InputFeasibilityChecker used = standardChecker();
    std::mt19937_64 rng(22);
    std::vector<cirrt_test::RandomCase> cases;
    for (int i = 0; i < 2000; ++i)
        cases.push_back(cirrt_test::randomCase(rng));
    std::vector<InputFeasibility> first;
    for (const auto &c : cases)
        first.push_back(used.check(c.primitive()));
    for (std::size_t i = cases.size(); i-- > 0;)
    {
        MinimumJerkPrimitive p = cases[i].primitive();
        EXPECT_EQ(used.check(p), first[i]);
        EXPECT_EQ(standardChecker().check(p), first[i]);
        p = cases[(i + 1) % cases.size()].primitive();  // regenerate in place
        EXPECT_EQ(used.check(p), first[(i + 1) % cases.size()]);
    }
}

TEST(InputFeasibility, SectionsOfAPrimitive)
{
    // The climb is infeasible overall but its first 5 ms hover-like part is feasible.
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive climb(z, z, z, Vector3(0, 0, 2), z, z, 0.8);
    const InputFeasibilityChecker checker(5.0, 20.0, 100.0, 0.002);
    EXPECT_EQ(checker.check(climb, 0.0, 0.005), InputFeasibility::Feasible);
    EXPECT_EQ(checker.check(climb, 0.2, 0.6), InputFeasibility::ThrustTooHigh);
    EXPECT_THROW(checker.check(climb, 0.5, 0.5), ompl::Exception);
    EXPECT_THROW(checker.check(climb, -0.1, 0.5), ompl::Exception);
    EXPECT_THROW(checker.check(climb, 0.1, 0.9), ompl::Exception);
}

TEST(InputFeasibility, RejectsBadLimits)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(InputFeasibilityChecker(30.0, 5.0, 20.0, 0.002), ompl::Exception);  // fmin > fmax
    EXPECT_THROW(InputFeasibilityChecker(-1.0, 5.0, 20.0, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(nan, 5.0, 20.0, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, nan, 20.0, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(inf, inf, 20.0, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, 5.0, 0.0, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, 5.0, nan, 0.002), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, 5.0, 20.0, 0.0), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, 5.0, 20.0, inf), ompl::Exception);
    EXPECT_THROW(InputFeasibilityChecker(1.0, 5.0, 20.0, 0.002, Vector3(0, nan, 0)), ompl::Exception);
    try
    {
        InputFeasibilityChecker(30.0, 5.0, 20.0, 0.002);
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("maximum thrust"), std::string::npos) << e.what();
    }
}

TEST(InputFeasibility, TerminatesWithTinyMinimumSections)
{
    // A body-rate bound tangent at t = 0: with a minimum section far below the spacing of doubles the
    // bisection reaches adjacent doubles, where the midpoint equals an end; it must stop there.
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive p(z, z, z, Vector3(0, 0, 0.3), z, z, 1.0);
    const double w = p.jerk(0.0).norm() / p.thrust(0.0);
    for (double minSection : {1e-15, 1e-16, 1e-20})
    {
        const InputFeasibilityChecker checker(1.0, 100.0, w, minSection);
        const InputFeasibility r = checker.check(p, 0.5, 1.0);
        EXPECT_NE(r, InputFeasibility::Feasible) << minSection;  // the rate at t = 1 equals w (tangent)
        EXPECT_NO_THROW(checker.check(p));
    }
}

namespace
{
    /** Largest violation of the jerk bounds found by sampling at step dt (0 if none). */
    double sampledJerkViolation(const MinimumJerkPrimitive &p, const Vector3 &jmin, const Vector3 &jmax,
                                double dt = 1e-4)
    {
        const Vector3 &alpha = p.alpha(), &beta = p.beta(), &gamma = p.gamma();
        const Vector3 halfAlpha = alpha / 2;
        const int n = static_cast<int>(std::ceil(p.getDuration() / dt));
        double worst = 0.0;
        for (int k = 0; k <= n; ++k)
        {
            const double t = std::min(p.getDuration(), k * dt);
            const Vector3 j = gamma + t * (beta + t * halfAlpha);
            worst = std::max({worst, (jmin - j).maxCoeff(), (j - jmax).maxCoeff()});
        }
        return worst;
    }
}  // namespace

TEST(InputFeasibility, JerkBoundsAgreeWithDenseSampling)
{
    // Thrust and rate limits off (a pure triple integrator), random asymmetric per-axis jerk bounds per case:
    // every Feasible verdict must show no sampled violation, every JerkOutOfBounds one a sampled violation
    // (up to what the jerk can change between samples, half a step times max |dj/dt|).
    const double inf = std::numeric_limits<double>::infinity();
    std::mt19937_64 rng(61);
    std::uniform_real_distribution<double> factor(0.5, 1.5);
#ifdef CIRRT_SANITIZED_BUILD
    const int cases = 2500;
#else
    const int cases = 100000;
#endif
    struct Case
    {
        cirrt_test::RandomCase c;
        Vector3 jmin, jmax;
        InputFeasibility verdict;
    };
    std::vector<Case> all(cases);
    int feasibleCount = 0;
    for (Case &k : all)
    {
        k.c = cirrt_test::randomCase(rng);
        // bounds near the jerk's own scale (its size at the ends and the middle), so both verdicts and many
        // near-tangent cases occur
        const MinimumJerkPrimitive p = k.c.primitive();
        for (int i = 0; i < 3; ++i)
        {
            const double scale =
                std::max({std::abs(p.jerk(0)[i]), std::abs(p.jerk(k.c.T / 2)[i]), std::abs(p.jerk(k.c.T)[i])});
            k.jmin[i] = -scale * factor(rng);
            k.jmax[i] = scale * factor(rng);
        }
        InputFeasibilityChecker checker(0.0, inf, inf, 0.002);
        checker.setJerkBounds(k.jmin, k.jmax);
        EXPECT_TRUE(checker.hasJerkBounds());
        k.verdict = checker.check(k.c.primitive());
        ASSERT_TRUE(k.verdict == InputFeasibility::Feasible || k.verdict == InputFeasibility::JerkOutOfBounds)
            << toString(k.verdict);
        feasibleCount += k.verdict == InputFeasibility::Feasible;
    }
    std::atomic<int> falseFeasible{0}, unconfirmed{0};
    auto verify = [&](int first, int stride)
    {
        for (int i = first; i < cases; i += stride)
        {
            const MinimumJerkPrimitive p = all[i].c.primitive();
            const double violation = sampledJerkViolation(p, all[i].jmin, all[i].jmax);
            // |dj/dt| = |beta + alpha t| is largest at an end
            const double slope = std::max((p.beta()).cwiseAbs().maxCoeff(),
                                          (p.beta() + p.alpha() * p.getDuration()).cwiseAbs().maxCoeff());
            if (all[i].verdict == InputFeasibility::Feasible && violation > 1e-9)
                ++falseFeasible;
            if (all[i].verdict == InputFeasibility::JerkOutOfBounds && violation < -(5e-5 * slope + 1e-9))
                ++unconfirmed;
        }
    };
    std::thread worker(verify, 1, 2);
    verify(0, 2);
    worker.join();
    std::cout << "[ stats    ] " << cases << " random primitives under random jerk bounds: " << feasibleCount
              << " feasible, " << cases - feasibleCount << " out of bounds" << std::endl;
    EXPECT_EQ(falseFeasible.load(), 0);
    EXPECT_EQ(unconfirmed.load(), 0);
    // both verdicts are common in this distribution
    EXPECT_GT(feasibleCount, cases / 20);
    EXPECT_LT(feasibleCount, cases * 19 / 20);
}

TEST(InputFeasibility, JerkBoundsByHand)
{
    // From rest to (1, 0, 0) at rest in 1 s: j_x(t) = 60 - 360 t + 360 t^2, extremes 60 at the ends and -30 at
    // the vertex t = 0.5; j_y = j_z = 0.
    const double inf = std::numeric_limits<double>::infinity();
    const Vector3 z = Vector3::Zero();
    const MinimumJerkPrimitive p(z, z, z, Vector3(1, 0, 0), z, z, 1.0);
    ASSERT_NEAR(p.jerk(0.0)[0], 60.0, 1e-9);
    ASSERT_NEAR(p.jerk(0.5)[0], -30.0, 1e-9);
    const auto verdict = [&](double lo, double hi, double t1 = 0.0, double t2 = 1.0)
    {
        InputFeasibilityChecker checker(0.0, inf, inf, 0.002);
        checker.setJerkBounds(Vector3(lo, -1, -1), Vector3(hi, 1, 1));
        return checker.check(p, t1, t2);
    };
    EXPECT_EQ(verdict(-30.001, 60.001), InputFeasibility::Feasible);
    EXPECT_EQ(verdict(-29.999, 60.001), InputFeasibility::JerkOutOfBounds);  // only the vertex violates
    EXPECT_EQ(verdict(-30.001, 59.999), InputFeasibility::JerkOutOfBounds);  // only the ends violate
    // a section without the vertex: on [0.6, 0.9] j_x runs from -26.4 to 27.6
    EXPECT_EQ(verdict(-26.5, 27.7, 0.6, 0.9), InputFeasibility::Feasible);
    EXPECT_EQ(verdict(-26.3, 27.7, 0.6, 0.9), InputFeasibility::JerkOutOfBounds);
    EXPECT_EQ(verdict(-26.5, 27.5, 0.6, 0.9), InputFeasibility::JerkOutOfBounds);
    // the jerk bounds add to the thrust and rate limits, which this primitive satisfies
    InputFeasibilityChecker both(5.0, 30.0, 20.0, 0.002);
    EXPECT_FALSE(both.hasJerkBounds());
    EXPECT_EQ(both.check(p), InputFeasibility::Feasible);
    both.setJerkBounds(Vector3::Constant(-10), Vector3::Constant(10));
    EXPECT_EQ(both.check(p), InputFeasibility::JerkOutOfBounds);
    EXPECT_STREQ(toString(InputFeasibility::JerkOutOfBounds), "jerk out of bounds");
    // bad bounds: NaN, or an interval without 0
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(both.setJerkBounds(Vector3(nan, -1, -1), Vector3::Ones()), ompl::Exception);
    EXPECT_THROW(both.setJerkBounds(Vector3(0.5, -1, -1), Vector3::Ones()), ompl::Exception);
    EXPECT_THROW(both.setJerkBounds(-Vector3::Ones(), Vector3(1, -0.5, 1)), ompl::Exception);
    both.setJerkBounds(Vector3::Constant(-inf), Vector3::Constant(inf));
    EXPECT_FALSE(both.hasJerkBounds());
    // one finite bound is enough (a planar problem leaves z unbounded)
    both.setJerkBounds(Vector3(-inf, -inf, -inf), Vector3(inf, 59.0, inf));
    EXPECT_TRUE(both.hasJerkBounds());
    both.setJerkBounds(Vector3(-1, -inf, -inf), Vector3::Constant(inf));
    EXPECT_TRUE(both.hasJerkBounds());
    EXPECT_EQ(both.check(p), InputFeasibility::JerkOutOfBounds);
}
