// Tests of the minimum-jerk primitive against independent truth: the boundary conditions it must meet,
// quadrature of the squared jerk, optimality under admissible perturbations, finite differences of the
// thrust direction, and dense sampling of the plane distance.
#include "TestUtilities.h"

#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <limits>

using cirrt::EndStateConstraint;
using cirrt::MinimumJerkPrimitive;
using cirrt_test::Vector3;

namespace
{
    const std::array<EndStateConstraint, 7> allConstraints = {EndStateConstraint::PositionVelocityAcceleration,
                                                              EndStateConstraint::PositionVelocity,
                                                              EndStateConstraint::PositionAcceleration,
                                                              EndStateConstraint::Position,
                                                              EndStateConstraint::VelocityAcceleration,
                                                              EndStateConstraint::Velocity,
                                                              EndStateConstraint::Acceleration};

    struct Fixed
    {
        bool p, v, a;
    };

    Fixed testFixedComponents(EndStateConstraint c)
    {
        using C = EndStateConstraint;
        switch (c)
        {
            case C::PositionVelocityAcceleration:
                return {true, true, true};
            case C::PositionVelocity:
                return {true, true, false};
            case C::PositionAcceleration:
                return {true, false, true};
            case C::Position:
                return {true, false, false};
            case C::VelocityAcceleration:
                return {false, true, true};
            case C::Velocity:
                return {false, true, false};
            case C::Acceleration:
                return {false, false, true};
        }
        return {false, false, false};
    }

    double relativeError(const Vector3 &actual, const Vector3 &expected)
    {
        return (actual - expected).lpNorm<Eigen::Infinity>() / std::max(1.0, expected.lpNorm<Eigen::Infinity>());
    }
}  // namespace

TEST(MinimumJerkPrimitive, BoundaryConditionsHoldOnRandomCases)
{
    std::mt19937_64 rng(1);
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        EXPECT_EQ(p.position(0.0), c.p0);
        EXPECT_EQ(p.velocity(0.0), c.v0);
        EXPECT_EQ(p.acceleration(0.0), c.a0);
        worst = std::max({worst, relativeError(p.position(c.T), c.pf), relativeError(p.velocity(c.T), c.vf),
                          relativeError(p.acceleration(c.T), c.af)});
        // stateAt and endState: the boundary values the primitive was built from
        const cirrt::KinematicState start = p.stateAt(0.0), end = p.endState();
        EXPECT_EQ(start.position, c.p0);
        EXPECT_EQ(start.velocity, c.v0);
        EXPECT_EQ(start.acceleration, c.a0);
        worst = std::max({worst, relativeError(end.position, c.pf), relativeError(end.velocity, c.vf),
                          relativeError(end.acceleration, c.af)});
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(MinimumJerkPrimitive, FixedEndComponentsHoldForEveryVariant)
{
    std::mt19937_64 rng(2);
    for (EndStateConstraint constraint : allConstraints)
    {
        const Fixed fixed = testFixedComponents(constraint);
        for (int i = 0; i < 2000; ++i)
        {
            auto c = cirrt_test::randomCase(rng);
            c.p0 = cirrt_test::uniformVector(rng, 4);
            const MinimumJerkPrimitive p = c.primitive(constraint);
            EXPECT_EQ(p.getEndStateConstraint(), constraint);
            EXPECT_EQ(p.position(0.0), c.p0);
            if (fixed.p)
            {
                EXPECT_LT(relativeError(p.position(c.T), c.pf), 1e-9) << toString(constraint);
            }
            if (fixed.v)
            {
                EXPECT_LT(relativeError(p.velocity(c.T), c.vf), 1e-9) << toString(constraint);
            }
            if (fixed.a)
            {
                EXPECT_LT(relativeError(p.acceleration(c.T), c.af), 1e-9) << toString(constraint);
            }
        }
    }
}

TEST(MinimumJerkPrimitive, FreeEndComponentsMayBeNaN)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Vector3 n(nan, nan, nan);
    const MinimumJerkPrimitive p(Vector3::Zero(), Vector3::Zero(), Vector3::Zero(), Vector3(1, 2, 3), n, n, 2.0,
                                 EndStateConstraint::Position);
    EXPECT_LT(relativeError(p.position(2.0), Vector3(1, 2, 3)), 1e-12);
    EXPECT_TRUE(std::isfinite(p.getCost()));
}

TEST(MinimumJerkPrimitive, DerivativesAreConsistent)
{
    // velocity, acceleration and jerk are the derivatives of position: central differences.
    std::mt19937_64 rng(3);
    for (int i = 0; i < 200; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const double h = 1e-5;
        for (double s : {0.1, 0.37, 0.5, 0.81})
        {
            const double t = s * c.T;
            EXPECT_LT(relativeError((p.position(t + h) - p.position(t - h)) / (2 * h), p.velocity(t)), 1e-6);
            EXPECT_LT(relativeError((p.velocity(t + h) - p.velocity(t - h)) / (2 * h), p.acceleration(t)), 1e-6);
            EXPECT_LT(relativeError((p.acceleration(t + h) - p.acceleration(t - h)) / (2 * h), p.jerk(t)), 1e-5);
        }
    }
}

TEST(MinimumJerkPrimitive, PositionCoefficientsReproducePosition)
{
    std::mt19937_64 rng(4);
    for (int i = 0; i < 1000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const MinimumJerkPrimitive::Coefficients k = p.getPositionCoefficients();
        const double t = std::uniform_real_distribution<double>(0, c.T)(rng);
        Vector3 x = Vector3::Zero();
        for (int d = 5; d >= 0; --d)
            x = x * t + k.col(d);
        EXPECT_LT(relativeError(x, p.position(t)), 1e-12);
    }
}

TEST(MinimumJerkPrimitive, CostEqualsQuadratureOfSquaredJerk)
{
    std::mt19937_64 rng(5);
    for (EndStateConstraint constraint : allConstraints)
        for (int i = 0; i < 500; ++i)
        {
            const auto c = cirrt_test::randomCase(rng);
            const MinimumJerkPrimitive p = c.primitive(constraint);
            const double quadrature =
                cirrt_test::integrate([&](double t) { return p.jerk(t).squaredNorm(); }, 0.0, c.T);
            EXPECT_NEAR(p.getCost(), quadrature, 1e-10 * std::max(1.0, quadrature)) << toString(constraint);
        }
}

TEST(MinimumJerkPrimitive, CostIsAdditiveNotNormalised)
{
    // Splitting a primitive at its midpoint gives two primitives whose costs add up to the whole (the
    // T-RO paper's J/T would not), and each half is the same trajectory (principle of optimality).
    std::mt19937_64 rng(6);
    for (int i = 0; i < 1000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive whole = c.primitive();
        const double m = 0.5 * c.T;
        const MinimumJerkPrimitive first(c.p0, c.v0, c.a0, whole.position(m), whole.velocity(m), whole.acceleration(m),
                                         m);
        const MinimumJerkPrimitive second(whole.position(m), whole.velocity(m), whole.acceleration(m), c.pf, c.vf, c.af,
                                          c.T - m);
        EXPECT_NEAR(first.getCost() + second.getCost(), whole.getCost(), 1e-8 * std::max(1.0, whole.getCost()));
        EXPECT_LT(relativeError(second.position(0.25 * c.T), whole.position(0.75 * c.T)), 1e-9);
    }
}

TEST(MinimumJerkPrimitive, NoAdmissiblePerturbationLowersTheCost)
{
    // delta(t) = sum_k c_k s^(k+3), s = t / T, keeps p, v, a at 0; projecting c onto the null space of the
    // end constraints of the fixed components keeps those at T. The primitive is optimal iff the first
    // variation int j . delta''' dt vanishes, so J(p + eps delta) >= J(p) for every eps.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (EndStateConstraint constraint : allConstraints)
    {
        const Fixed fixed = testFixedComponents(constraint);
        Eigen::MatrixXd A(3, 6);
        int rows = 0;
        for (int k = 0; k < 6; ++k)
        {
            A(0, k) = 1.0;                  // delta(T) in units of the basis
            A(1, k) = k + 3.0;              // T delta'(T)
            A(2, k) = (k + 3.0) * (k + 2);  // T^2 delta''(T)
        }
        Eigen::MatrixXd constraints(3, 6);
        if (fixed.p)
            constraints.row(rows++) = A.row(0);
        if (fixed.v)
            constraints.row(rows++) = A.row(1);
        if (fixed.a)
            constraints.row(rows++) = A.row(2);
        const Eigen::MatrixXd C = constraints.topRows(rows);
        const Eigen::MatrixXd projector =
            Eigen::MatrixXd::Identity(6, 6) - C.transpose() * (C * C.transpose()).inverse() * C;

        for (int i = 0; i < 300; ++i)
        {
            const auto c = cirrt_test::randomCase(rng);
            const MinimumJerkPrimitive p = c.primitive(constraint);
            Eigen::Matrix<double, 3, 6> coefficients;
            for (int axis = 0; axis < 3; ++axis)
            {
                Eigen::VectorXd r(6);
                for (int k = 0; k < 6; ++k)
                    r[k] = normal(rng);
                coefficients.row(axis) = (projector * r).transpose();
            }
            const double T = c.T;
            auto deltaJerk = [&](double t)
            {
                const double s = t / T;
                Vector3 d = Vector3::Zero();
                for (int k = 5; k >= 0; --k)
                    d = d * s + coefficients.col(k) * ((k + 3.0) * (k + 2) * (k + 1));
                return Vector3(d / (T * T * T));
            };
            const double J0 = p.getCost();
            const double first = cirrt_test::integrate([&](double t) { return p.jerk(t).dot(deltaJerk(t)); }, 0, T, 16);
            const double second = cirrt_test::integrate([&](double t) { return deltaJerk(t).squaredNorm(); }, 0, T, 16);
            EXPECT_LE(std::abs(first), 1e-9 * std::sqrt(J0 * second) + 1e-12) << toString(constraint);
            for (double eps : {-1.0, -1e-2, -1e-4, 1e-4, 1e-2, 1.0})
            {
                const double scaled = eps * std::sqrt(std::max(J0, 1e-6) / second);
                const double perturbed = cirrt_test::integrate(
                    [&](double t) { return (p.jerk(t) + scaled * deltaJerk(t)).squaredNorm(); }, 0, T, 16);
                EXPECT_GE(perturbed, J0 * (1 - 1e-10) - 1e-12) << toString(constraint) << " eps " << eps;
            }
        }
    }
}

TEST(MinimumJerkPrimitive, ThrustAndBodyRate)
{
    // Hover: thrust g, no rotation.
    const MinimumJerkPrimitive hover(Vector3(1, 2, 3), Vector3::Zero(), Vector3::Zero(), Vector3(1, 2, 3),
                                     Vector3::Zero(), Vector3::Zero(), 1.0);
    EXPECT_DOUBLE_EQ(hover.thrust(0.5), 9.81);
    EXPECT_DOUBLE_EQ(hover.bodyRate(0.5), 0.0);
    EXPECT_DOUBLE_EQ(hover.thrust(0.5, Vector3(0, 0, -3.71)), 3.71);  // configurable gravity (Mars)
    EXPECT_EQ(hover.getCost(), 0.0);

    // The exact body rate is the rate of turn of the thrust direction z = (a - g)/f (yaw rate zero): compare
    // with central differences of z. The bound ||j||/f is never below it.
    std::mt19937_64 rng(8);
    for (int i = 0; i < 500; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const double t = std::uniform_real_distribution<double>(0.1, 0.9)(rng) * c.T;
        const double h = 1e-6;
        const Vector3 zPlus = p.thrustVector(t + h).normalized();
        const Vector3 zMinus = p.thrustVector(t - h).normalized();
        const double rateByDifferences = ((zPlus - zMinus) / (2 * h)).norm();
        EXPECT_NEAR(p.bodyRate(t), rateByDifferences, 1e-5 * std::max(1.0, rateByDifferences));
        EXPECT_LE(p.bodyRate(t), p.bodyRateBound(t) * (1 + 1e-12));
        EXPECT_NEAR(p.thrust(t), (p.acceleration(t) - Vector3(0, 0, -9.81)).norm(), 1e-12);
    }
}

TEST(MinimumJerkPrimitive, PlanarProblemsStayInThePlane)
{
    const MinimumJerkPrimitive p(Vector3(0, 0, 0), Vector3(1, -1, 0), Vector3(0, 2, 0), Vector3(3, 1, 0),
                                 Vector3(0, 1, 0), Vector3(1, 0, 0), 2.0);
    for (double t = 0; t <= 2.0; t += 0.01)
    {
        EXPECT_EQ(p.position(t).z(), 0.0);
        EXPECT_EQ(p.acceleration(t).z(), 0.0);
    }
}

TEST(MinimumJerkPrimitive, MinimumPlaneDistanceAgreesWithDenseSampling)
{
    std::mt19937_64 rng(9);
    int crossings = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const Vector3 q = cirrt_test::uniformVector(rng, 3);
        const Vector3 n = cirrt_test::uniformVector(rng, 1).normalized();
        const double t1 = std::uniform_real_distribution<double>(0, 0.5)(rng) * c.T;
        const double t2 = std::uniform_real_distribution<double>(0.5, 1)(rng) * c.T;
        const auto result = p.minimumPlaneDistance(q, n, t1, t2);
        ASSERT_GE(result.time, t1);
        ASSERT_LE(result.time, t2);
        EXPECT_NEAR(result.distance, n.dot(p.position(result.time) - q), 1e-12);
        double sampled = std::numeric_limits<double>::infinity();
        const int samples = 20000;
        for (int k = 0; k <= samples; ++k)
        {
            const double t = t1 + (t2 - t1) * k / samples;
            sampled = std::min(sampled, n.dot(p.position(t) - q));
        }
        EXPECT_GE(sampled, result.distance - 1e-12);  // nothing sampled below the minimum found
        EXPECT_LE(sampled, result.distance + 1e-6);   // and the minimum found is where sampling converges
        const bool free = p.staysInHalfSpace(q, n, t1, t2);
        EXPECT_EQ(free, result.distance >= 0.0);
        EXPECT_EQ(p.staysInHalfSpace(q, n), p.minimumPlaneDistance(q, n, 0.0, c.T).distance >= 0.0);
        if (!free)
            ++crossings;
    }
    EXPECT_GT(crossings, 100);  // both outcomes exercised
    EXPECT_LT(crossings, 1900);
}

TEST(MinimumJerkPrimitive, RejectsBadInput)
{
    const Vector3 z = Vector3::Zero();
    const Vector3 one(1, 1, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, z, 0.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, z, -1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, z, nan), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, z, inf), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, z, 1e-300), ompl::Exception);  // overflow
    EXPECT_THROW(MinimumJerkPrimitive(Vector3(nan, 0, 0), z, z, one, z, z, 1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, Vector3(0, inf, 0), z, one, z, z, 1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, Vector3(0, 0, nan), one, z, z, 1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, Vector3(inf, 0, 0), z, z, 1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, Vector3(nan, 0, 0), z, 1.0), ompl::Exception);
    EXPECT_THROW(MinimumJerkPrimitive(z, z, z, one, z, Vector3(0, 0, -inf), 1.0), ompl::Exception);
    const MinimumJerkPrimitive p(z, z, z, one, z, z, 1.0);
    EXPECT_THROW(p.minimumPlaneDistance(z, one, 0.8, 0.2), ompl::Exception);
    EXPECT_THROW(p.staysInHalfSpace(z, one, 0.8, 0.2), ompl::Exception);
    try
    {
        MinimumJerkPrimitive(z, z, z, one, z, z, -2.0);
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("duration"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos) << e.what();
    }
}

TEST(MinimumJerkPrimitive, HalfSpaceTestNearATangentPlane)
{
    // A dip below z = 0 and back: the lowest point is interior, so both ends are far above a plane just
    // under (or over) it and only the exact minimum decides.
    const MinimumJerkPrimitive p(Vector3(0, 0, 1), Vector3(1, 0, -3), Vector3::Zero(), Vector3(2, 0, 1),
                                 Vector3(1, 0, 3), Vector3::Zero(), 2.0);
    const auto lowest = p.minimumPlaneDistance(Vector3::Zero(), Vector3(0, 0, 1), 0.0, 2.0);
    ASSERT_GT(lowest.time, 0.1);
    ASSERT_LT(lowest.time, 1.9);
    const Vector3 up(0, 0, 1);
    EXPECT_TRUE(p.staysInHalfSpace(Vector3(0, 0, lowest.distance - 1e-9), up));
    EXPECT_FALSE(p.staysInHalfSpace(Vector3(0, 0, lowest.distance + 1e-9), up));
    EXPECT_TRUE(p.staysInHalfSpace(Vector3(0, 0, lowest.distance - 1.0), up));  // far below
    EXPECT_FALSE(p.staysInHalfSpace(Vector3(0, 0, 1.5), up));                   // an end is below
    // and the lower side of the plane, seen from below
    EXPECT_FALSE(p.staysInHalfSpace(Vector3(0, 0, lowest.distance + 0.5), -up));
}

TEST(MinimumJerkPrimitive, HalfSpaceTestAgreesWithTheMinimumOnTouchingPlanes)
{
    // Planes through an end of the section or tangent at the minimum: the Bernstein shortcut must give the
    // same answer as minimumPlaneDistance() >= 0 although the distance is zero up to rounding.
    std::mt19937_64 rng(10);
    int disagreements = 0;
    for (int i = 0; i < 30000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const MinimumJerkPrimitive p = c.primitive();
        const Vector3 n = cirrt_test::uniformVector(rng, 1).normalized();
        const double t1 = std::uniform_real_distribution<double>(0, 0.5)(rng) * c.T;
        const double t2 = std::uniform_real_distribution<double>(0.5, 1)(rng) * c.T;
        Vector3 q;
        switch (i % 3)
        {
            case 0:
                q = p.position(t1);
                break;
            case 1:
                q = p.position(t2);
                break;
            default:
                q = p.position(p.minimumPlaneDistance(Vector3::Zero(), n, t1, t2).time);
                break;
        }
        if (p.staysInHalfSpace(q, n, t1, t2) != (p.minimumPlaneDistance(q, n, t1, t2).distance >= 0.0))
            ++disagreements;
    }
    EXPECT_EQ(disagreements, 0);
}

TEST(MinimumJerkPrimitive, ClosedFormCostOfTheFullySpecifiedPrimitive)
{
    std::mt19937_64 rng(66);
    for (int i = 0; i < 10000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const cirrt::MinimumJerkPrimitive p = c.primitive();
        const double T = p.getDuration();
        const double closed = cirrt::MinimumJerkPrimitive::fullySpecifiedCost(
            p.position(0), p.velocity(0), p.acceleration(0), p.position(T), p.velocity(T), p.acceleration(T), T);
        EXPECT_NEAR(closed, p.getCost(), 1e-9 * std::max(1.0, p.getCost())) << i;
    }
}

TEST(MinimumJerkPrimitive, ClosedFormCostOfThePositionOnlyPrimitive)
{
    std::mt19937_64 rng(67);
    for (int i = 0; i < 10000; ++i)
    {
        const auto c = cirrt_test::randomCase(rng);
        const cirrt::MinimumJerkPrimitive p = c.primitive(EndStateConstraint::Position);
        const double closed = cirrt::MinimumJerkPrimitive::positionOnlyCost(c.p0, c.v0, c.a0, c.pf, c.T);
        const double quadrature = cirrt_test::integrate([&](double t) { return p.jerk(t).squaredNorm(); }, 0.0, c.T);
        EXPECT_NEAR(closed, quadrature, 1e-9 * std::max(1.0, quadrature)) << i;
    }
}

TEST(MinimumJerkPrimitive, FreeEndComponentsAreOptimalAmongNearbyEndStates)
{
    // A primitive that leaves end components free is the cheapest of all primitives to its fixed end components:
    // the fully specified primitive to the same fixed components and any nearby values of the free ones (its own
    // end values moved by up to 1 %, 10 % and 100 % of their scale) costs at least as much, and exactly as much at
    // its own end values. The fixed components hold at T.
    std::mt19937_64 rng(68);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (EndStateConstraint constraint :
         {EndStateConstraint::Position, EndStateConstraint::PositionVelocity, EndStateConstraint::PositionAcceleration})
    {
        const Fixed fixed = testFixedComponents(constraint);
        for (int i = 0; i < 2000; ++i)
        {
            const auto c = cirrt_test::randomCase(rng);
            const MinimumJerkPrimitive p = c.primitive(constraint);
            const double T = c.T;
            const Vector3 pT = p.position(T), vT = p.velocity(T), aT = p.acceleration(T);
            EXPECT_LT(relativeError(pT, c.pf), 1e-9);
            if (fixed.v)
            {
                EXPECT_LT(relativeError(vT, c.vf), 1e-9);
            }
            if (fixed.a)
            {
                EXPECT_LT(relativeError(aT, c.af), 1e-9);
            }
            const double J = p.getCost();
            EXPECT_NEAR(MinimumJerkPrimitive::fullySpecifiedCost(c.p0, c.v0, c.a0, pT, vT, aT, T), J,
                        1e-9 * std::max(1.0, J));
            for (double scale : {0.01, 0.1, 1.0})
                for (int k = 0; k < 5; ++k)
                {
                    Vector3 v = vT, a = aT;
                    if (!fixed.v)
                        v += scale * (1.0 + vT.norm()) * Vector3(normal(rng), normal(rng), normal(rng));
                    if (!fixed.a)
                        a += scale * (1.0 + aT.norm()) * Vector3(normal(rng), normal(rng), normal(rng));
                    const double other = MinimumJerkPrimitive::fullySpecifiedCost(c.p0, c.v0, c.a0, pT, v, a, T);
                    EXPECT_GE(other, J * (1 - 1e-9) - 1e-12) << toString(constraint) << " scale " << scale;
                }
        }
    }
}
