// makeProblemSetup(): space, detector, validators and problem definition; start and goal checked.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/setup/ProblemSetup.h"

#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/primitive/Format.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

namespace
{
    /** The problem file's keys that set the bound a state breaks, for the message. */
    std::string keysOf(cirrt::StateViolation::Rule rule)
    {
        using Rule = cirrt::StateViolation::Rule;
        switch (rule)
        {
            case Rule::PositionBounds:
                return " (keys volume.min.*, volume.max.*)";
            case Rule::VelocityBounds:
                return " (key velocity.max)";
            case Rule::AccelerationBounds:
                return " (key acceleration.max)";
            case Rule::Thrust:
                return " (keys vehicle.thrust.min, vehicle.thrust.max)";
            case Rule::Workspace:
                return " (key world)";
            default:
                return "";
        }
    }

    /** Throw a ProblemFileError naming \e which ("start" or "goal") unless the validity checker accepts
        \e state, with the checker's reason and the keys behind it. */
    void requireValid(const cirrt::Problem &p, const cirrt::MulticopterStateValidityChecker &checker,
                      const std::string &which, const ompl::base::State *state)
    {
        const cirrt::StateViolation violation = checker.explain(state);
        if (!violation)
            return;
        const cirrt::KinematicState &s = which == "start" ? p.start : p.goal;
        throw cirrt::ProblemFileError(p.source + ": " + which + " (position " +
                                      cirrt::formatVector(s.position, p.dimension) + "): " + violation.message +
                                      keysOf(violation.rule));
    }
}  // namespace

std::shared_ptr<cirrt::MulticopterGoalRegion> cirrt::makeGoalRegion(const ompl::base::SpaceInformationPtr &si,
                                                                    const Problem &problem, double threshold)
{
    auto region = std::make_shared<MulticopterGoalRegion>(si, problem.goal, threshold);
    region->setPositionTolerance(problem.goalTolerance);
    region->setVelocityFree(problem.goalVelocityFree);
    region->setAccelerationFree(problem.goalAccelerationFree);
    return region;
}

cirrt::ProblemSetup cirrt::makeProblemSetup(const Problem &problem)
{
    if (!problem.world)
        throw ProblemFileError(problem.source + ": the problem has no world");
    const unsigned int d = problem.dimension;
    auto space = std::make_shared<MulticopterStateSpace>(d, problem.timeHorizon);
    ompl::base::RealVectorBounds bounds(d);
    for (unsigned int i = 0; i < d; ++i)
    {
        bounds.setLow(i, problem.volumeMin[i]);
        bounds.setHigh(i, problem.volumeMax[i]);
    }
    space->setPositionBounds(bounds);
    space->setVelocityBounds(-problem.velocityMax, problem.velocityMax);
    space->setAccelerationBounds(-problem.accelerationMax, problem.accelerationMax);

    const bool samplingSet = problem.samplingMin.head(d) != problem.samplingMax.head(d);  // else the volume
    if (samplingSet && (problem.samplingMin.head(d) != problem.volumeMin.head(d) ||
                        problem.samplingMax.head(d) != problem.volumeMax.head(d)))
    {
        ompl::base::RealVectorBounds sampling(d);
        for (unsigned int i = 0; i < d; ++i)
        {
            sampling.setLow(i, problem.samplingMin[i]);
            sampling.setHigh(i, problem.samplingMax[i]);
        }
        space->setPositionSamplingBounds(sampling);
    }

    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    InputFeasibilityChecker inputs(problem.thrustMin, problem.thrustMax, problem.rateMax, 0.002,
                                   Eigen::Vector3d(0.0, 0.0, -problem.gravity));
    inputs.setJerkBounds(problem.jerkMin, problem.jerkMax);
    auto detector = std::make_shared<const RapidCollisionDetector>(problem.world, problem.vehicleRadius,
                                                                   problem.contactTimeTolerance);
    auto model =
        std::make_shared<const RestitutionCollisionModel>(problem.restitution, problem.kappa, problem.maxNormalSpeed);
    auto validityChecker =
        std::make_shared<MulticopterStateValidityChecker>(si, problem.world, problem.vehicleRadius, inputs);
    auto motionValidator = std::make_shared<MulticopterMotionValidator>(
        si, detector, inputs, model, ContactRules{problem.minNormalSpeed, problem.clearance});
    si->setStateValidityChecker(validityChecker);
    si->setMotionValidator(motionValidator);
    si->setup();

    ProblemSetup setup{
        space,  si,   std::make_shared<ompl::base::ProblemDefinition>(si), detector, motionValidator, validityChecker,
        inputs, model};

    ompl::base::ScopedState<MulticopterStateSpace> start(space), goal(space);
    start->setFromVectors(problem.start.position, problem.start.velocity, problem.start.acceleration);
    start->setTime(0.0);
    goal->setFromVectors(problem.goal.position, problem.goal.velocity, problem.goal.acceleration);
    goal->setTime(problem.timeHorizon);
    requireValid(problem, *validityChecker, "start", start.get());
    requireValid(problem, *validityChecker, "goal", goal.get());

    setup.pdef->addStartState(start);
    if (problem.goalTolerance == 0.0 && !problem.goalVelocityFree && !problem.goalAccelerationFree)
    {
        auto goalState = std::make_shared<ompl::base::GoalState>(si);
        goalState->setState(goal);
        setup.pdef->setGoal(goalState);
    }
    else
        setup.pdef->setGoal(makeGoalRegion(si, problem, 0.0));
    return setup;
}
