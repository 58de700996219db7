// jerkBound(), makeControlSpaceInformation() (jerk as the control) and makeGoalRegionProblemDefinition().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SETUP_CONTROL_SETUP_
#define CIRRT_SETUP_CONTROL_SETUP_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/setup/ProblemSetup.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/control/SpaceInformation.h>

namespace cirrt
{
    /** \brief The jerk bound per axis of makeControlSpaceInformation(): \f$j_{max} = f_{min} \omega_{max} /
        \sqrt{n}\f$ for \e dimension \f$n\f$, minimum thrust \f$f_{min}\f$ and body rate limit \f$\omega_{max}\f$,
        or 100 m/s^3 when \f$\omega_{max}\f$ is infinite. \throws ompl::Exception unless the result is positive and
        finite (a minimum thrust of 0 bounds no body rate). */
    double jerkBound(unsigned int dimension, double minThrust, double maxBodyRate);

    /** \brief The space information of OMPL's control-based planners for \e problem: jerk as the control.

        It is an ompl::control::SpaceInformation on the same MulticopterStateSpace as \e setup (setup.space) with
        - a RealVectorControlSpace of the jerk, of the spatial dimension n, bounded per axis to
          \f$[-j_{max}, j_{max}]\f$ (jerkBound(); no such box when the body rate is unbounded) intersected with the
          problem's per-axis jerk bounds (setup.inputs); a side left unbounded by both gets 100 m/s^3;
        - the TripleIntegratorPropagator;
        - a MulticopterStateValidityChecker (the problem's world and vehicle radius, setup.inputs for the thrust
          limits and gravity), which also applies the state space's bounds, including the time horizon;
        - the propagation step \e propagationStep (s) and control durations of \e minSteps to \e maxSteps steps;

        and setup() called.

        <b>Why that jerk bound.</b> The body rate of a multicopter is bounded by \f$\|j\| / f\f$ (T-RO 2015, the
        bound InputFeasibilityChecker tests). With every jerk component in \f$[-j_{max}, j_{max}]\f$,
        \f$\|j\| \le \sqrt{n} j_{max} = f_{min} \omega_{max}\f$, and every valid state has thrust
        \f$f = \|a - g\| \ge f_{min}\f$ (the validity checker rejects the others), so
        \f$\|j\| / f \le f_{min}\omega_{max} / f_{min} = \omega_{max}\f$ whatever the state: no control violates the
        body rate limit. The bound is conservative (a box inside the ball, and \f$f_{min}\f$ for the thrust). With
        an infinite rate limit no jerk violates it, and 100 m/s^3 is an arbitrary finite box for the control sampler.

        Control-based planners check states only, every propagation step (the motion validator is not used): the
        thrust limits and collisions are checked at that resolution. At the default step of 0.02 s and 3 m/s the
        vehicle moves 6 cm per step; the tunnel's walls are 0.5 m thick.

        \throws ompl::Exception for a bad step or durations, or from jerkBound(). */
    ompl::control::SpaceInformationPtr makeControlSpaceInformation(const ProblemSetup &setup, const Problem &problem,
                                                                   double propagationStep = 0.02,
                                                                   unsigned int minSteps = 1,
                                                                   unsigned int maxSteps = 10);

    /** \brief A problem definition of \e problem for the stock OMPL planners on \e si (the geometric setup.si or the
        control space information of makeControlSpaceInformation()): the start state at time 0, the problem's
        MulticopterGoalRegion (makeGoalRegion()) widened by \e threshold (satisfied in the region or strictly below
        the threshold from it), and the TrajectoryDurationObjective.
        \throws ompl::Exception unless the space is a MulticopterStateSpace, or for a negative or NaN threshold. */
    ompl::base::ProblemDefinitionPtr makeGoalRegionProblemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                                     const Problem &problem, double threshold);

    /** \brief makeGoalRegionProblemDefinition() with the problem's own threshold, problem.goalThreshold (key
        goal.threshold, default 0.5). */
    ompl::base::ProblemDefinitionPtr makeGoalRegionProblemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                                     const Problem &problem);
}  // namespace cirrt

#endif
