// TripleIntegratorPropagator's exact propagation and receding-horizon steer().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/spaces/TripleIntegratorPropagator.h"

#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <Eigen/Core>

#include <algorithm>
#include <string>

cirrt::TripleIntegratorPropagator::TripleIntegratorPropagator(ompl::control::SpaceInformation *si)
    : ompl::control::StatePropagator(si)
{
    init();
}

cirrt::TripleIntegratorPropagator::TripleIntegratorPropagator(const ompl::control::SpaceInformationPtr &si)
    : ompl::control::StatePropagator(si)
{
    init();
}

void cirrt::TripleIntegratorPropagator::init()
{
    if (si_ == nullptr)
        throw ompl::Exception("TripleIntegratorPropagator: no space information");
    space_ = dynamic_cast<const MulticopterStateSpace *>(si_->getStateSpace().get());
    if (space_ == nullptr)
        throw ompl::Exception("TripleIntegratorPropagator: the state space must be a MulticopterStateSpace");
    dimension_ = space_->getSpatialDimension();
    const auto *controls = dynamic_cast<const ompl::control::RealVectorControlSpace *>(si_->getControlSpace().get());
    if (controls == nullptr || controls->getDimension() != dimension_)
        throw ompl::Exception(
            "TripleIntegratorPropagator: the control space must be a RealVectorControlSpace of "
            "dimension " +
            std::to_string(dimension_) + " (the jerk)");
}

void cirrt::TripleIntegratorPropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                                  double duration, ompl::base::State *result) const
{
    const auto *s = state->as<MulticopterStateSpace::StateType>();
    const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    const Eigen::Vector3d j(u[0], u[1], dimension_ == 3 ? u[2] : 0.0);
    const double d = duration;
    // Fixed-size copies first (no heap memory): state and result may be the same.
    const Eigen::Vector3d p = s->position3(), v = s->velocity3(), a = s->acceleration3();
    const double t = s->getTime();
    auto *r = result->as<MulticopterStateSpace::StateType>();
    r->setFromVectors(p + d * (v + d * (a / 2.0 + d * j / 6.0)), v + d * (a + d * j / 2.0), a + d * j);
    r->setTime(t + d);
}

double cirrt::TripleIntegratorPropagator::steerStep(const ompl::base::State *from, const ompl::base::State *to,
                                                    ompl::control::Control *result) const
{
    const double T =
        to->as<MulticopterStateSpace::StateType>()->getTime() - from->as<MulticopterStateSpace::StateType>()->getTime();
    if (!(T > 0.0))
        return 0.0;
    const double step = si_->getPropagationStepSize();
    const double h = step > 0.0 ? std::min(step, T) : T;
    Eigen::Vector3d jerk;
    try
    {
        const MinimumJerkPrimitive primitive = space_->primitive(from, to);
        jerk = (primitive.acceleration(h) - primitive.getInitialAcceleration()) / h;  // mean jerk over [0, h]
    }
    catch (const ompl::Exception &)
    {
        return 0.0;  // non-finite states, or a primitive too short to be built
    }
    if (!jerk.allFinite())
        return 0.0;
    const ompl::base::RealVectorBounds &bounds =
        si_->getControlSpace()->as<ompl::control::RealVectorControlSpace>()->getBounds();
    double *values = result->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    for (unsigned int i = 0; i < dimension_; ++i)
        values[i] = std::clamp(jerk[i], bounds.low[i], bounds.high[i]);
    return h;
}

#if OMPL_VERSION_VALUE >= 2000000
double cirrt::TripleIntegratorPropagator::steer(const ompl::base::State *from, const ompl::base::State *to,
                                                ompl::control::Control *result) const
{
    return steerStep(from, to, result);
}
#else
bool cirrt::TripleIntegratorPropagator::steer(const ompl::base::State *from, const ompl::base::State *to,
                                              ompl::control::Control *result, double &duration) const
{
    duration = steerStep(from, to, result);
    return duration > 0.0;
}
#endif
