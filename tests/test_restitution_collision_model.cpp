// Tests of the seed paper's collision model (Sec. V-A) in vector form: values worked by hand, the paper's 1-D
// formula, invariants on random impacts, the edge cases and the impact-speed limit.
#include "TestUtilities.h"

#include "cirrt/collision/RestitutionCollisionModel.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>

using cirrt::KinematicState;
using cirrt::RestitutionCollisionModel;
using cirrt_test::Vector3;

namespace
{
    KinematicState state(const Vector3 &p, const Vector3 &v, const Vector3 &a)
    {
        KinematicState s;
        s.position = p;
        s.velocity = v;
        s.acceleration = a;
        return s;
    }
}  // namespace

TEST(RestitutionCollisionModel, HandWorkedImpact)
{
    // Into a floor (normal +z) at 3 m/s down and 4 m/s along x. Incidence angle atan(4/3) = 0.927295 rad;
    // tangential loss 0.2 * 1.43 * 0.927295 * 3 = 0.795619 m/s; normal speed after 0.43 * 3 = 1.29 m/s.
    const RestitutionCollisionModel model;
    const auto post =
        model.postCollisionState(state(Vector3(1, 2, 0), Vector3(4, 0, -3), Vector3(0, 0, 5)), Vector3(0, 0, 1));
    ASSERT_TRUE(post.has_value());
    EXPECT_EQ(post->position, Vector3(1, 2, 0));
    EXPECT_NEAR(post->velocity.x(), 4.0 - 0.2 * 1.43 * std::atan(4.0 / 3.0) * 3.0, 1e-12);
    EXPECT_NEAR(post->velocity.x(), 3.204381, 1e-6);
    EXPECT_NEAR(post->velocity.y(), 0.0, 1e-15);
    EXPECT_NEAR(post->velocity.z(), 1.29, 1e-12);
    EXPECT_EQ(post->acceleration, Vector3::Zero());
}

TEST(RestitutionCollisionModel, MatchesThePapersOneDimensionalForm)
{
    // x_t+ = x_t + kappa (-e - 1) atan(x_t / x_n) x_n, x_n+ = -e x_n, for signed tangential speeds.
    const double e = 0.43, kappa = 0.2;
    const RestitutionCollisionModel model(e, kappa, 100.0);
    for (double xt : {-5.0, -1.0, -0.1, 0.0, 0.3, 2.0, 6.0})
        for (double xn : {-0.2, -1.0, -4.0})
        {
            // wall with outward normal -x; tangential axis y
            const auto post = model.postCollisionState(state(Vector3::Zero(), Vector3(-xn, xt, 0), Vector3::Zero()),
                                                       Vector3(-1, 0, 0));
            ASSERT_TRUE(post.has_value());
            const double expectedT = xt + kappa * (-e - 1) * std::atan(xt / xn) * xn;
            // the paper's form can reverse x_t when it is small against x_n; the model stops it at zero
            if (std::abs(expectedT) > 0 && (expectedT > 0) == (xt > 0))
            {
                EXPECT_NEAR(post->velocity.y(), expectedT, 1e-12) << xt << " " << xn;
            }
            else
            {
                EXPECT_EQ(post->velocity.y(), 0.0) << xt << " " << xn;
            }
            EXPECT_NEAR(-post->velocity.x(), -e * xn, 1e-12);
        }
}

TEST(RestitutionCollisionModel, InvariantsOnRandomImpacts)
{
    std::mt19937_64 rng(41);
    for (const double kappa : {0.2, 3.0})  // 3.0 would reverse v_t without the clamp
    {
        const RestitutionCollisionModel model(0.43, kappa, std::numeric_limits<double>::infinity());
        for (int i = 0; i < 20000; ++i)
        {
            const Vector3 n = cirrt_test::uniformVector(rng, 1).normalized();
            Vector3 v = cirrt_test::uniformVector(rng, 6);
            if (v.dot(n) >= 0)
                v -= 2 * v.dot(n) * n;  // make it an impact
            const double vn = v.dot(n);
            const Vector3 vt = v - vn * n;
            const auto post =
                model.postCollisionState(state(Vector3::Ones(), v, cirrt_test::uniformVector(rng, 5)), n * 2.0);
            ASSERT_TRUE(post.has_value());
            const double vnPost = post->velocity.dot(n);
            const Vector3 vtPost = post->velocity - vnPost * n;
            EXPECT_NEAR(vnPost, -0.43 * vn, 1e-12);                             // reversed, scaled by e
            EXPECT_GE(vtPost.dot(vt), -1e-12);                                  // tangential never reversed
            EXPECT_LE(vtPost.norm(), vt.norm() + 1e-12);                        // and never increased
            EXPECT_LT(vtPost.cross(vt).norm(), 1e-9 * (1 + vt.squaredNorm()));  // same direction
            if (kappa == 0.2)  // the paper's constants remove at most 0.29 |v_t|
            {
                EXPECT_GE(vtPost.norm(), 0.7 * vt.norm() - 1e-12);
            }
            EXPECT_EQ(post->position, Vector3::Ones());
            EXPECT_EQ(post->acceleration, Vector3::Zero());
            EXPECT_LE(post->velocity.norm(), v.norm() + 1e-12);  // no energy gained
        }
    }
}

TEST(RestitutionCollisionModel, EdgeCases)
{
    const RestitutionCollisionModel model;
    const Vector3 n(0, 1, 0);
    // head-on: no tangential velocity
    auto post = model.postCollisionState(state(Vector3::Zero(), Vector3(0, -2, 0), Vector3::Zero()), n);
    ASSERT_TRUE(post.has_value());
    EXPECT_NEAR((post->velocity - Vector3(0, 0.86, 0)).norm(), 0.0, 1e-15);
    // grazing (v_n = 0) and separating: no impact, unchanged
    const KinematicState grazing = state(Vector3(1, 1, 1), Vector3(3, 0, 0), Vector3(0, 0, 1));
    post = model.postCollisionState(grazing, n);
    ASSERT_TRUE(post.has_value());
    EXPECT_EQ(post->velocity, grazing.velocity);
    EXPECT_EQ(post->acceleration, grazing.acceleration);
    post = model.postCollisionState(state(Vector3::Zero(), Vector3(0, 1, 0), Vector3::Zero()), n);
    ASSERT_TRUE(post.has_value());
    EXPECT_EQ(post->velocity, Vector3(0, 1, 0));
    // at rest
    post = model.postCollisionState(KinematicState{}, n);
    ASSERT_TRUE(post.has_value());
    EXPECT_EQ(post->velocity, Vector3::Zero());
}

TEST(RestitutionCollisionModel, ImpactSpeedLimit)
{
    const RestitutionCollisionModel model;  // survives 6.5 m/s normal to the wall
    const Vector3 n(1, 0, 0);
    EXPECT_TRUE(model.postCollisionState(state(Vector3::Zero(), Vector3(-6.5, 20, 0), Vector3::Zero()), n));
    EXPECT_FALSE(model.postCollisionState(state(Vector3::Zero(), Vector3(-6.51, 0, 0), Vector3::Zero()), n));
    // the tangential component does not count
    EXPECT_TRUE(model.postCollisionState(state(Vector3::Zero(), Vector3(-1, 0, 30), Vector3::Zero()), n));
    EXPECT_FALSE(RestitutionCollisionModel(0.43, 0.2, 1.0)
                     .postCollisionState(state(Vector3::Zero(), Vector3(-1.5, 0, 0), Vector3::Zero()), n));
}

TEST(RestitutionCollisionModel, RejectsBadParameters)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW((RestitutionCollisionModel{-0.1}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{1.1}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{nan}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{0.4, -1.0}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{0.4, inf}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{0.4, 0.2, 0.0}), ompl::Exception);
    EXPECT_THROW((RestitutionCollisionModel{0.4, 0.2, nan}), ompl::Exception);
    EXPECT_NO_THROW((RestitutionCollisionModel{0.4, 0.2, inf}));
    const RestitutionCollisionModel model;
    EXPECT_THROW(model.postCollisionState(KinematicState{}, Vector3::Zero()), ompl::Exception);
    EXPECT_THROW(model.postCollisionState(KinematicState{}, Vector3(nan, 0, 1)), ompl::Exception);
    EXPECT_THROW(
        model.postCollisionState(state(Vector3::Zero(), Vector3(nan, -1, 0), Vector3::Zero()), Vector3(0, 1, 0)),
        ompl::Exception);
}
