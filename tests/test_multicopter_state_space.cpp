// Tests of MulticopterStateSpace: OMPL's own sanity checks, sampling, serialization, the distance and the
// interpolation along the minimum-jerk primitive.
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <memory>
#include <random>
#include <vector>

using cirrt::MulticopterStateSpace;
using State = MulticopterStateSpace::StateType;

namespace
{
    std::shared_ptr<MulticopterStateSpace> makeSpace(unsigned int dimension)
    {
        auto space = std::make_shared<MulticopterStateSpace>(dimension, 8.0);
        ompl::base::RealVectorBounds bounds(dimension);
        bounds.setLow(0, 0.0);
        bounds.setHigh(0, 6.0);
        bounds.setLow(1, -1.0);
        bounds.setHigh(1, 5.0);
        if (dimension == 3)
        {
            bounds.setLow(2, -2.0);
            bounds.setHigh(2, 2.0);
        }
        space->setPositionBounds(bounds);
        space->setVelocityBounds(-4.0, 4.0);
        space->setAccelerationBounds(-6.0, 6.0);
        space->setup();
        return space;
    }

    class MulticopterStateSpaceTest : public ::testing::TestWithParam<unsigned int>
    {
    };
}  // namespace

TEST_P(MulticopterStateSpaceTest, PassesOmplSanityChecks)
{
    const auto space = makeSpace(GetParam());
    EXPECT_NO_THROW(space->sanityChecks());
    EXPECT_EQ(space->getDimension(), 3 * GetParam() + 1);
    EXPECT_EQ(space->getSubspaceCount(), 4u);
    EXPECT_FALSE(space->isMetricSpace());
    EXPECT_FALSE(space->hasSymmetricDistance());
    EXPECT_FALSE(space->hasSymmetricInterpolate());
}

TEST_P(MulticopterStateSpaceTest, SamplesStayInsideTheBounds)
{
    const unsigned int dim = GetParam();
    const auto space = makeSpace(dim);
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<MulticopterStateSpace> s(space);
    for (int i = 0; i < 2000; ++i)
    {
        sampler->sampleUniform(s.get());
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
        const auto &b = space->getPositionBounds();
        for (unsigned int k = 0; k < dim; ++k)
        {
            EXPECT_GE(s->position()[k], b.low[k]);
            EXPECT_LE(s->position()[k], b.high[k]);
            EXPECT_LE(std::abs(s->velocity()[k]), 4.0);
            EXPECT_LE(std::abs(s->acceleration()[k]), 6.0);
        }
        EXPECT_GE(s->getTime(), 0.0);
        EXPECT_LE(s->getTime(), 8.0);
    }
}

TEST_P(MulticopterStateSpaceTest, SerializationRoundTrip)
{
    const auto space = makeSpace(GetParam());
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<MulticopterStateSpace> a(space), b(space);
    std::vector<char> buffer(space->getSerializationLength());
    EXPECT_EQ(buffer.size(), (3 * GetParam() + 1) * sizeof(double));
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        space->serialize(buffer.data(), a.get());
        space->deserialize(b.get(), buffer.data());
        EXPECT_TRUE(space->equalStates(a.get(), b.get()));
        EXPECT_EQ(a->position(), b->position());
        EXPECT_EQ(a->getTime(), b->getTime());
    }
}

TEST_P(MulticopterStateSpaceTest, AccessorsWriteTheComponents)
{
    const unsigned int dim = GetParam();
    const auto space = makeSpace(dim);
    ompl::base::ScopedState<MulticopterStateSpace> s(space);
    s->setFromVectors(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9));
    s->setTime(1.5);
    EXPECT_EQ(s->getDimension(), dim);
    EXPECT_EQ(s->position().size(), dim);
    EXPECT_EQ(s[0], 1.0);  // OMPL's flat index view sees the same memory
    EXPECT_EQ(s[dim], 4.0);
    EXPECT_EQ(s[2 * dim], 7.0);
    EXPECT_EQ(s[3 * dim], 1.5);
    s->velocity()[1] = -2.0;
    EXPECT_EQ(s->as<ompl::base::RealVectorStateSpace::StateType>(1)->values[1], -2.0);
    EXPECT_EQ(s->position3().z(), dim == 3 ? 3.0 : 0.0);
    // default projection: the position
    Eigen::VectorXd projection(dim);
    space->getDefaultProjection()->project(s.get(), projection);
    EXPECT_EQ(projection, s->position());
    EXPECT_EQ(space->getDefaultProjection()->getDimension(), dim);
}

TEST_P(MulticopterStateSpaceTest, InterpolationFollowsThePrimitive)
{
    const auto space = makeSpace(GetParam());
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<MulticopterStateSpace> a(space), b(space), s(space), prev(space);
    std::mt19937_64 rng(31);
    for (int i = 0; i < 300; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        if (b->getTime() <= a->getTime())
            std::swap(a, b);
        if (b->getTime() - a->getTime() < 1e-3)
            continue;
        space->interpolate(a.get(), b.get(), 0.0, s.get());
        EXPECT_TRUE(space->equalStates(s.get(), a.get()));
        space->interpolate(a.get(), b.get(), 1.0, s.get());
        EXPECT_TRUE(space->equalStates(s.get(), b.get()));
        space->copyState(prev.get(), a.get());
        space->interpolate(a.get(), b.get(), 0.0, a.get());  // output aliases the start
        EXPECT_TRUE(space->equalStates(prev.get(), a.get()));
        const cirrt::MinimumJerkPrimitive p = space->primitive(a.get(), b.get());
        double lastTime = a->getTime();
        for (double t : {0.1, 0.25, 0.5, 0.75, 0.9})
        {
            space->interpolate(a.get(), b.get(), t, s.get());
            EXPECT_GT(s->getTime(), lastTime);  // time increases monotonically with t
            lastTime = s->getTime();
            const double tau = t * p.getDuration();
            EXPECT_NEAR(s->getTime(), a->getTime() + tau, 1e-12);
            EXPECT_LT((s->position3() - p.position(tau)).norm(), 1e-9);
            EXPECT_LT((s->velocity3() - p.velocity(tau)).norm(), 1e-9);
            EXPECT_LT((s->acceleration3() - p.acceleration(tau)).norm(), 1e-9);
        }
        // a state from the interpolation continues the same trajectory (principle of optimality)
        space->interpolate(a.get(), b.get(), 0.5, s.get());
        space->interpolate(s.get(), b.get(), 0.5, s.get());  // aliasing output and input
        space->interpolate(a.get(), b.get(), 0.75, prev.get());
        EXPECT_LT((s->position3() - prev->position3()).norm(), 1e-8 * (1 + prev->position3().norm()));
    }
}

TEST_P(MulticopterStateSpaceTest, InterpolationBackInTimeIsLinear)
{
    const auto space = makeSpace(GetParam());
    ompl::base::ScopedState<MulticopterStateSpace> a(space), b(space), s(space);
    a->setFromVectors(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0));
    a->setTime(3.0);
    b->setFromVectors(Eigen::Vector3d(3, 2, 1), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 4, 0));
    b->setTime(1.0);
    space->interpolate(a.get(), b.get(), 0.25, s.get());
    EXPECT_DOUBLE_EQ(s->getTime(), 2.5);
    EXPECT_DOUBLE_EQ(s->position()[0], 1.5);
    EXPECT_DOUBLE_EQ(s->velocity()[0], 0.5);
    EXPECT_DOUBLE_EQ(s->acceleration()[1], 1.0);
    EXPECT_THROW(space->primitive(a.get(), b.get()), ompl::Exception);
}

TEST_P(MulticopterStateSpaceTest, DistanceIsADirectedQuasiMetric)
{
    const auto space = makeSpace(GetParam());
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<MulticopterStateSpace> a(space), b(space), c(space);
    for (int i = 0; i < 1000; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        sampler->sampleUniform(c.get());
        EXPECT_EQ(space->distance(a.get(), a.get()), 0.0);
        const double ab = space->distance(a.get(), b.get());
        const double ba = space->distance(b.get(), a.get());
        EXPECT_GT(ab, 0.0);
        EXPECT_LE(ab, space->distance(a.get(), c.get()) + space->distance(c.get(), b.get()) + 1e-12);
        EXPECT_LE(ab, space->getMaximumExtent());
        // the two directions differ exactly by the backward-time penalty
        const double dt = b->getTime() - a->getTime();
        EXPECT_NEAR(ab - ba, (dt >= 0 ? 1.0 - 10.0 : 10.0 - 1.0) * std::abs(dt), 1e-9);
    }
    ompl::base::ScopedState<MulticopterStateSpace> x(space), y(space);
    x->setFromVectors(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0));
    y->setFromVectors(Eigen::Vector3d(3, 4, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 2, 0));
    x->setTime(1.0);
    y->setTime(3.0);
    EXPECT_DOUBLE_EQ(space->distance(x.get(), y.get()), 5.0 + 1.0 + 2.0 + 2.0);
    EXPECT_DOUBLE_EQ(space->distance(y.get(), x.get()), 5.0 + 1.0 + 2.0 + 20.0);
    space->setBackwardTimeFactor(1.0);
    EXPECT_TRUE(space->hasSymmetricDistance());
    EXPECT_DOUBLE_EQ(space->distance(y.get(), x.get()), space->distance(x.get(), y.get()));
    space->setSubspaceWeight(3, 0.5);
    EXPECT_DOUBLE_EQ(space->distance(x.get(), y.get()), 5.0 + 1.0 + 2.0 + 1.0);
}

INSTANTIATE_TEST_SUITE_P(PlanarAnd3D, MulticopterStateSpaceTest, ::testing::Values(2u, 3u),
                         [](const ::testing::TestParamInfo<unsigned int> &info)
                         { return info.param == 2 ? std::string("Planar") : std::string("Spatial"); });

TEST(MulticopterStateSpace, RejectsBadConfiguration)
{
    EXPECT_THROW(MulticopterStateSpace(1), ompl::Exception);
    EXPECT_THROW(MulticopterStateSpace(4), ompl::Exception);
    EXPECT_THROW(MulticopterStateSpace(3, 0.0), ompl::Exception);
    EXPECT_THROW(MulticopterStateSpace(3, std::numeric_limits<double>::infinity()), ompl::Exception);
    MulticopterStateSpace space(3);
    EXPECT_THROW(space.setup(), ompl::Exception);                                             // no position bounds yet
    EXPECT_THROW(space.setPositionBounds(ompl::base::RealVectorBounds(2)), ompl::Exception);  // wrong size
    ompl::base::RealVectorBounds reversed(3);
    reversed.setLow(1.0);
    reversed.setHigh(-1.0);
    EXPECT_THROW(space.setPositionBounds(reversed), ompl::Exception);
    ompl::base::RealVectorBounds nan(3);
    nan.setLow(0.0);
    nan.setHigh(std::numeric_limits<double>::quiet_NaN());
    EXPECT_THROW(space.setVelocityBounds(nan), ompl::Exception);
    EXPECT_THROW(space.setBackwardTimeFactor(0.5), ompl::Exception);
    EXPECT_THROW(space.setTimeHorizon(-1.0), ompl::Exception);
}
