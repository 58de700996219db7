// jerkBound(), the jerk control space with TripleIntegratorPropagator, and goal-region definitions.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/setup/ControlSetup.h"

#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"
#include "cirrt/spaces/TripleIntegratorPropagator.h"

#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

double cirrt::jerkBound(unsigned int dimension, double minThrust, double maxBodyRate)
{
    const double bound = std::isinf(maxBodyRate) && maxBodyRate > 0.0
                             ? 100.0
                             : minThrust * maxBodyRate / std::sqrt(static_cast<double>(dimension));
    if (!(bound > 0.0) || !std::isfinite(bound))
    {
        std::ostringstream s;
        s << "jerkBound: minimum thrust " << minThrust << " and body rate limit " << maxBodyRate << " in dimension "
          << dimension << " give the jerk bound " << bound << "; it must be positive and finite";
        throw ompl::Exception(s.str());
    }
    return bound;
}

ompl::control::SpaceInformationPtr cirrt::makeControlSpaceInformation(const ProblemSetup &setup, const Problem &problem,
                                                                      double propagationStep, unsigned int minSteps,
                                                                      unsigned int maxSteps)
{
    if (!setup.space)
        throw ompl::Exception("makeControlSpaceInformation: the setup has no state space");
    if (!(propagationStep > 0.0) || !std::isfinite(propagationStep))
        throw ompl::Exception("makeControlSpaceInformation: the propagation step must be positive and finite, got " +
                              std::to_string(propagationStep));
    if (minSteps < 1 || minSteps > maxSteps)
        throw ompl::Exception(
            "makeControlSpaceInformation: control durations must satisfy 1 <= min <= max steps, got " +
            std::to_string(minSteps) + " and " + std::to_string(maxSteps));
    const unsigned int d = setup.space->getSpatialDimension();
    // the rate box (none when the rate is unbounded), intersected with the per-axis jerk bounds; a side that stays
    // unbounded gets the arbitrary finite 100 m/s^3 of jerkBound()
    const double inf = std::numeric_limits<double>::infinity();
    const double rate = std::isinf(setup.inputs.getMaxBodyRate())
                            ? inf
                            : jerkBound(d, setup.inputs.getMinThrust(), setup.inputs.getMaxBodyRate());
    auto controls = std::make_shared<ompl::control::RealVectorControlSpace>(setup.space, d);
    ompl::base::RealVectorBounds bounds(d);
    for (unsigned int i = 0; i < d; ++i)
    {
        const double low = std::max(-rate, setup.inputs.getMinJerk()[i]);
        const double high = std::min(rate, setup.inputs.getMaxJerk()[i]);
        bounds.setLow(i, std::isinf(low) ? -100.0 : low);
        bounds.setHigh(i, std::isinf(high) ? 100.0 : high);
    }
    controls->setBounds(bounds);

    auto si = std::make_shared<ompl::control::SpaceInformation>(setup.space, controls);
    si->setStatePropagator(std::make_shared<TripleIntegratorPropagator>(si));
    si->setStateValidityChecker(
        std::make_shared<MulticopterStateValidityChecker>(si, problem.world, problem.vehicleRadius, setup.inputs));
    si->setPropagationStepSize(propagationStep);
    si->setMinMaxControlDuration(minSteps, maxSteps);
    si->setup();
    return si;
}

ompl::base::ProblemDefinitionPtr cirrt::makeGoalRegionProblemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                                        const Problem &problem, double threshold)
{
    const auto space = std::dynamic_pointer_cast<MulticopterStateSpace>(si->getStateSpace());
    if (!space)
        throw ompl::Exception("makeGoalRegionProblemDefinition: the state space must be a MulticopterStateSpace");
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    ompl::base::ScopedState<MulticopterStateSpace> start(space);
    start->setFromVectors(problem.start.position, problem.start.velocity, problem.start.acceleration);
    start->setTime(0.0);
    pdef->addStartState(start);
    pdef->setGoal(makeGoalRegion(si, problem, threshold));
    pdef->setOptimizationObjective(std::make_shared<TrajectoryDurationObjective>(si));
    return pdef;
}

ompl::base::ProblemDefinitionPtr cirrt::makeGoalRegionProblemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                                        const Problem &problem)
{
    return makeGoalRegionProblemDefinition(si, problem, problem.goalThreshold);
}
