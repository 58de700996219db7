// MulticopterStateSpace's bounds, distance, primitive interpolation, sampler and sanity checks.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace
{
    enum Subspace : unsigned int
    {
        POSITION = 0,
        VELOCITY = 1,
        ACCELERATION = 2,
        TIME = 3
    };

    /** The default projection: the position. */
    class PositionProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        explicit PositionProjection(const cirrt::MulticopterStateSpace *space)
            : ompl::base::ProjectionEvaluator(space), multicopterSpace_(space)
        {
        }

        unsigned int getDimension() const override
        {
            return multicopterSpace_->getSpatialDimension();
        }

        void defaultCellSizes() override
        {
            bounds_ = multicopterSpace_->getPositionBounds();
            const std::vector<double> extents = bounds_.getDifference();
            cellSizes_.resize(extents.size());
            for (std::size_t i = 0; i < extents.size(); ++i)
                cellSizes_[i] = extents[i] / ompl::magic::PROJECTION_DIMENSION_SPLITS;
        }

        void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
        {
            projection = state->as<cirrt::MulticopterStateSpace::StateType>()->position();
        }

    private:
        const cirrt::MulticopterStateSpace *multicopterSpace_;
    };

    void checkBounds(const char *what, const ompl::base::RealVectorBounds &bounds, unsigned int dimension)
    {
        std::ostringstream s;
        if (bounds.low.size() != dimension || bounds.high.size() != dimension)
            s << what << " bounds have " << bounds.low.size() << " lower and " << bounds.high.size()
              << " upper values, the space has dimension " << dimension;
        else
            for (unsigned int i = 0; i < dimension; ++i)
                if (!(bounds.low[i] <= bounds.high[i]) || !std::isfinite(bounds.low[i]) ||
                    !std::isfinite(bounds.high[i]))
                {
                    s << what << " bounds of axis " << i << " are [" << bounds.low[i] << ", " << bounds.high[i]
                      << "]: they must be finite with low <= high";
                    break;
                }
        if (!s.str().empty())
            throw ompl::Exception("MulticopterStateSpace: " + s.str());
    }
}  // namespace

cirrt::MulticopterStateSpace::MulticopterStateSpace(unsigned int dimension, double timeHorizon) : dimension_(dimension)
{
    if (dimension != 2 && dimension != 3)
        throw ompl::Exception("MulticopterStateSpace: dimension must be 2 (planar) or 3, got " +
                              std::to_string(dimension));
    setName("Multicopter" + getName());
    type_ = ompl::base::STATE_SPACE_TYPE_COUNT + 1;

    addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(dimension), 1.0);
    addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(dimension), 1.0);
    addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(dimension), 1.0);
    addSubspace(std::make_shared<ompl::base::TimeStateSpace>(), 1.0);
    lock();

    setVelocityBounds(-10.0, 10.0);
    setAccelerationBounds(-20.0, 20.0);
    setTimeHorizon(timeHorizon);
}

void cirrt::MulticopterStateSpace::setPositionBounds(const ompl::base::RealVectorBounds &bounds)
{
    checkBounds("position", bounds, dimension_);
    as<ompl::base::RealVectorStateSpace>(POSITION)->setBounds(bounds);
}

void cirrt::MulticopterStateSpace::setPositionSamplingBounds(const ompl::base::RealVectorBounds &bounds)
{
    checkBounds("position sampling", bounds, dimension_);
    for (unsigned int i = 0; i < dimension_; ++i)
        if (!(bounds.low[i] < bounds.high[i]))
            throw ompl::Exception("MulticopterStateSpace: the position sampling bounds of axis " + std::to_string(i) +
                                  " have no extent");
    samplingBounds_ = bounds;
    hasSamplingBounds_ = true;
}

void cirrt::MulticopterStateSpace::clearPositionSamplingBounds()
{
    hasSamplingBounds_ = false;
}

const ompl::base::RealVectorBounds &cirrt::MulticopterStateSpace::getPositionSamplingBounds() const
{
    return hasSamplingBounds_ ? samplingBounds_ : getPositionBounds();
}

void cirrt::MulticopterStateSpace::setVelocityBounds(const ompl::base::RealVectorBounds &bounds)
{
    checkBounds("velocity", bounds, dimension_);
    as<ompl::base::RealVectorStateSpace>(VELOCITY)->setBounds(bounds);
}

void cirrt::MulticopterStateSpace::setAccelerationBounds(const ompl::base::RealVectorBounds &bounds)
{
    checkBounds("acceleration", bounds, dimension_);
    as<ompl::base::RealVectorStateSpace>(ACCELERATION)->setBounds(bounds);
}

void cirrt::MulticopterStateSpace::setVelocityBounds(double low, double high)
{
    ompl::base::RealVectorBounds bounds(dimension_);
    bounds.setLow(low);
    bounds.setHigh(high);
    setVelocityBounds(bounds);
}

void cirrt::MulticopterStateSpace::setAccelerationBounds(double low, double high)
{
    ompl::base::RealVectorBounds bounds(dimension_);
    bounds.setLow(low);
    bounds.setHigh(high);
    setAccelerationBounds(bounds);
}

void cirrt::MulticopterStateSpace::setTimeHorizon(double horizon)
{
    if (!(horizon > 0.0) || !std::isfinite(horizon))
    {
        std::ostringstream s;
        s << "MulticopterStateSpace: time horizon must be positive and finite, got " << horizon;
        throw ompl::Exception(s.str());
    }
    as<ompl::base::TimeStateSpace>(TIME)->setBounds(0.0, horizon);
}

const ompl::base::RealVectorBounds &cirrt::MulticopterStateSpace::getPositionBounds() const
{
    return as<ompl::base::RealVectorStateSpace>(POSITION)->getBounds();
}

const ompl::base::RealVectorBounds &cirrt::MulticopterStateSpace::getVelocityBounds() const
{
    return as<ompl::base::RealVectorStateSpace>(VELOCITY)->getBounds();
}

const ompl::base::RealVectorBounds &cirrt::MulticopterStateSpace::getAccelerationBounds() const
{
    return as<ompl::base::RealVectorStateSpace>(ACCELERATION)->getBounds();
}

double cirrt::MulticopterStateSpace::getTimeHorizon() const
{
    return as<ompl::base::TimeStateSpace>(TIME)->getMaxTimeBound();
}

void cirrt::MulticopterStateSpace::setBackwardTimeFactor(double factor)
{
    if (!(factor >= 1.0) || !std::isfinite(factor))
    {
        std::ostringstream s;
        s << "MulticopterStateSpace: backward time factor must be finite and at least 1, got " << factor;
        throw ompl::Exception(s.str());
    }
    backwardTimeFactor_ = factor;
}

cirrt::MinimumJerkPrimitive cirrt::MulticopterStateSpace::primitive(const ompl::base::State *from,
                                                                    const ompl::base::State *to) const
{
    const auto *a = from->as<StateType>();
    const auto *b = to->as<StateType>();
    const double duration = b->getTime() - a->getTime();
    if (!(duration > 0.0))
    {
        std::ostringstream s;
        s << "MulticopterStateSpace::primitive: time must increase, got " << a->getTime() << " -> " << b->getTime();
        throw ompl::Exception(s.str());
    }
    return {a->position3(),     a->velocity3(), a->acceleration3(), b->position3(), b->velocity3(),
            b->acceleration3(), duration};
}

bool cirrt::MulticopterStateSpace::hasSymmetricDistance() const
{
    return backwardTimeFactor_ == 1.0;
}

double cirrt::MulticopterStateSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
{
    const auto *a = state1->as<StateType>();
    const auto *b = state2->as<StateType>();
    const double dt = b->getTime() - a->getTime();
    return weights_[POSITION] * (a->position() - b->position()).norm() +
           weights_[VELOCITY] * (a->velocity() - b->velocity()).norm() +
           weights_[ACCELERATION] * (a->acceleration() - b->acceleration()).norm() +
           weights_[TIME] * (dt >= 0.0 ? dt : -backwardTimeFactor_ * dt);
}

double cirrt::MulticopterStateSpace::getMaximumExtent() const
{
    double extent = 0.0;
    for (unsigned int i = POSITION; i <= ACCELERATION; ++i)
        if (weights_[i] > 0.0)  // avoid 0 * infinity
            extent += weights_[i] * components_[i]->getMaximumExtent();
    if (weights_[TIME] > 0.0)
        extent += weights_[TIME] * backwardTimeFactor_ * components_[TIME]->getMaximumExtent();
    return extent;
}

void cirrt::MulticopterStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                               ompl::base::State *state) const
{
    if (t == 0.0 || t == 1.0)
    {
        const ompl::base::State *end = t == 0.0 ? from : to;
        if (state != end)  // OMPL's copies use memcpy, which must not alias
            copyState(state, end);
        return;
    }
    const auto *a = from->as<StateType>();
    const auto *b = to->as<StateType>();
    if (b->getTime() > a->getTime())
    {
        // Along the minimum-jerk primitive; built before writing, so state may alias from or to.
        const MinimumJerkPrimitive p = primitive(from, to);
        const double tau = t * p.getDuration();
        const double time = a->getTime() + tau;
        auto *s = state->as<StateType>();
        const KinematicState at = p.stateAt(tau);
        s->setFromVectors(at.position, at.velocity, at.acceleration);
        s->setTime(time);
    }
    else
        CompoundStateSpace::interpolate(from, to, t, state);  // no motion goes back in time: linear
}

ompl::base::State *cirrt::MulticopterStateSpace::allocState() const
{
    auto *state = new StateType(dimension_);
    allocStateComponents(state);
    return state;
}

namespace
{
    /** OMPL's compound sampler, with the position of uniform samples drawn from the sampling box. */
    class SamplingBoxSampler : public ompl::base::StateSampler
    {
    public:
        SamplingBoxSampler(const cirrt::MulticopterStateSpace *space, ompl::base::StateSamplerPtr compound)
            : ompl::base::StateSampler(space), multicopterSpace_(space), compound_(std::move(compound))
        {
        }

        void sampleUniform(ompl::base::State *state) override
        {
            compound_->sampleUniform(state);
            auto *s = state->as<cirrt::MulticopterStateSpace::StateType>();
            const ompl::base::RealVectorBounds &box = multicopterSpace_->getPositionSamplingBounds();
            for (unsigned int i = 0; i < multicopterSpace_->getSpatialDimension(); ++i)
                s->position()[i] = rng_.uniformReal(box.low[i], box.high[i]);
        }

        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override
        {
            compound_->sampleUniformNear(state, near, distance);
        }

        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override
        {
            compound_->sampleGaussian(state, mean, stdDev);
        }

    private:
        const cirrt::MulticopterStateSpace *multicopterSpace_;
        ompl::base::StateSamplerPtr compound_;
    };
}  // namespace

ompl::base::StateSamplerPtr cirrt::MulticopterStateSpace::allocDefaultStateSampler() const
{
    ompl::base::StateSamplerPtr compound = CompoundStateSpace::allocDefaultStateSampler();
    if (!hasSamplingBounds_)
        return compound;
    return std::make_shared<SamplingBoxSampler>(this, std::move(compound));
}

void cirrt::MulticopterStateSpace::registerProjections()
{
    registerDefaultProjection(std::make_shared<PositionProjection>(this));
}

void cirrt::MulticopterStateSpace::setup()
{
    const ompl::base::RealVectorBounds &bounds = getPositionBounds();
    for (unsigned int i = 0; i < dimension_; ++i)
        if (!(bounds.high[i] > bounds.low[i]))
            throw ompl::Exception("MulticopterStateSpace: position bounds are not set (axis " + std::to_string(i) +
                                  " has zero extent); call setPositionBounds() before setup()");
    if (hasSamplingBounds_)
        for (unsigned int i = 0; i < dimension_; ++i)
            if (samplingBounds_.low[i] < bounds.low[i] || samplingBounds_.high[i] > bounds.high[i])
            {
                std::ostringstream s;
                s << "MulticopterStateSpace: the position sampling bounds [" << samplingBounds_.low[i] << ", "
                  << samplingBounds_.high[i] << "] of axis " << i << " are not inside the position bounds ["
                  << bounds.low[i] << ", " << bounds.high[i] << "]";
                throw ompl::Exception(s.str());
            }
    CompoundStateSpace::setup();
}

void cirrt::MulticopterStateSpace::sanityChecks() const
{
    // OMPL's checks, less two. Symmetry only holds with a backward-time factor of 1. OMPL's interpolation
    // check composes interpolations between uniformly sampled states, including pairs microseconds apart
    // whose primitive needs accelerations of 1e10 m/s^2; there the rounding of the times alone (1 ulp of t)
    // moves the state by more than its tolerance. The same checks follow, on pairs at least 1 % of the
    // horizon apart, with OMPL's tolerance.
    unsigned int flags = ~0u & ~STATESPACE_INTERPOLATION;
    if (!hasSymmetricDistance())
        flags &= ~STATESPACE_DISTANCE_SYMMETRIC;
    StateSpace::sanityChecks(std::numeric_limits<double>::epsilon(), std::numeric_limits<float>::epsilon(), flags);

    ompl::base::State *s1 = allocState();
    ompl::base::State *s2 = allocState();
    ompl::base::State *s3 = allocState();
    ompl::base::StateSamplerPtr sampler = allocStateSampler();
    const double eps = std::numeric_limits<float>::epsilon();
    const double minDuration = 0.01 * getTimeHorizon();
    try
    {
        for (unsigned int i = 0; i < ompl::magic::TEST_STATE_COUNT; ++i)
        {
            sampler->sampleUniform(s1);
            sampler->sampleUniform(s2);
            if (std::abs(s2->as<StateType>()->getTime() - s1->as<StateType>()->getTime()) < minDuration)
                continue;
            interpolate(s1, s2, 0.0, s3);
            if (distance(s1, s3) > eps)
                throw ompl::Exception("MulticopterStateSpace: interpolation at 0 changed the start state");
            interpolate(s1, s2, 1.0, s3);
            if (distance(s2, s3) > eps)
                throw ompl::Exception("MulticopterStateSpace: interpolation at 1 is not the end state");
            interpolate(s1, s2, 0.5, s3);
            interpolate(s3, s2, 0.5, s3);  // continued, and with overlapping memory
            interpolate(s1, s2, 0.75, s2);
            if (distance(s2, s3) > eps)
                throw ompl::Exception("MulticopterStateSpace: continued interpolation does not follow the primitive");
        }
    }
    catch (...)
    {
        freeState(s1);
        freeState(s2);
        freeState(s3);
        throw;
    }
    freeState(s1);
    freeState(s2);
    freeState(s3);
}
