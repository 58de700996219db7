// ProblemSetup, makeProblemSetup() and makeGoalRegion(): the OMPL space, validators and goal of a Problem.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SETUP_PROBLEM_SETUP_
#define CIRRT_SETUP_PROBLEM_SETUP_

#include "cirrt/collision/CollisionModel.h"
#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/collision/MulticopterStateValidityChecker.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/primitive/InputFeasibilityChecker.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>

namespace cirrt
{
    /** \brief Everything an OMPL planner needs, built from a Problem by makeProblemSetup(). */
    struct ProblemSetup
    {
        /** \brief The state space: position bounds from the volume, velocity and acceleration bounds, time in
            [0, time horizon]. */
        std::shared_ptr<MulticopterStateSpace> space;
        /** \brief With the motion validator and the state validity checker set; setup() done. */
        ompl::base::SpaceInformationPtr si;
        /** \brief The start state at time 0 and the goal: an ompl::base::GoalState (an exact goal) whose time is
            the time horizon when the goal has no tolerance and no free component (the planner chooses the
            arrival time; CIRRTstar ignores the goal's time), else the MulticopterGoalRegion of makeGoalRegion()
            with threshold 0 (the goal region itself). */
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<const RapidCollisionDetector> detector;
        std::shared_ptr<MulticopterMotionValidator> motionValidator;
        std::shared_ptr<MulticopterStateValidityChecker> validityChecker;
        /** \brief Thrust and body rate limits, jerk bounds, minimum section duration 0.002 s, gravity
            (0, 0, -gravity). */
        InputFeasibilityChecker inputs;
        /** \brief RestitutionCollisionModel(restitution, kappa, maxNormalSpeed). */
        std::shared_ptr<const CollisionModel> collisionModel;
    };

    /** \brief Build the state space, the validators and the problem definition of \e problem.
        \throws ProblemFileError naming \e start or \e goal when that state is invalid: out of the volume or
        the world's bounds (shrunk by the vehicle radius), velocity or acceleration above the bounds, thrust
        outside the limits, or in collision with an obstacle (inflated by the vehicle radius).
        \throws ompl::Exception when the components reject the problem's values (for a Problem not read from
        a file). */
    ProblemSetup makeProblemSetup(const Problem &problem);

    /** \brief The goal region of \e problem (its goal, goal.tolerance, goal.velocity, goal.acceleration) widened
        by \e threshold (see MulticopterGoalRegion). */
    std::shared_ptr<MulticopterGoalRegion> makeGoalRegion(const ompl::base::SpaceInformationPtr &si,
                                                          const Problem &problem, double threshold);
}  // namespace cirrt

#endif
