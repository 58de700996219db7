// ReachabilityTest: end-state conditions a primitive must meet to keep velocity, acceleration, jerk bounds.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_REACHABILITY_TEST_
#define CIRRT_PRIMITIVE_REACHABILITY_TEST_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkCostBound.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <Eigen/Core>

#include <limits>

namespace cirrt
{
    /** \brief Necessary conditions for a primitive to keep velocity, acceleration and jerk bounds, from its end
        states alone: what a planner tests before building and checking a candidate connection, and what lets the
        neighbour index skip whole groups of nodes (the reachable set of a state in time T, the "useful fact" of
        kinodynamic RRT* that velocity bounds limit how far a node reaches).

        Per axis, for a primitive from \f$(p_0, v_0, a_0)\f$ over the duration T:
        - the mean velocity \f$(p_f - p_0) / T\f$ is the mean of \f$v(t)\f$, so it lies in the velocity bounds when
          \f$v(t)\f$ does (position fixed by the end constraint);
        - likewise the mean acceleration \f$(v_f - v_0) / T\f$ in the acceleration bounds (velocity fixed);
        - the state at half the duration lies in the state bounds: for a fixed T and constraint the primitive is
          linear in its end states, so that state is \f$\sum_j m_{kj}
          T^{o_j - o_k} x_j\f$ over the six end components \f$x_j\f$ (of order \f$o_j\f$: 0 position, 1 velocity,
          2 acceleration), with the constants m of the unit primitives of duration 1 (dimensional analysis);
        - the end components minus their free flight are integrals of the jerk with the kernels \f$(T - s)^2/2\f$,
          \f$T - s\f$ and 1 (\f$d = x_f - e^{AT} x_0\f$, Mueller, Hehn and D'Andrea, IEEE T-RO 2015, Sec. III), so
          with the jerk in \f$[j_{min}, j_{max}]\f$: \f$\Delta p \in [j_{min}, j_{max}] T^3/6\f$, \f$\Delta v \in
          [j_{min}, j_{max}] T^2/2\f$, \f$\Delta a \in [j_{min}, j_{max}] T\f$ (each for a fixed component).
        A primitive that fails any of them leaves the bounds (MulticopterMotionValidator::staysInBounds() or the jerk
        test of InputFeasibilityChecker would reject it); one that passes them all may still be infeasible. Each test
        keeps a rounding slack relative to the sizes of its terms, so that a primitive feasible at a bound passes.

        The box version is the same conditions over boxes of start and end states and durations (interval
        arithmetic): false only when no pair in the boxes passes. A plain value type. */
    class ReachabilityTest
    {
    public:
        /** \brief No bounds: everything is reachable. */
        ReachabilityTest() = default;

        /** \brief Bounds per axis (the first \e dimension): the state (position, velocity, acceleration) in [\e low,
            \e high], the jerk in [\e jerkMin, \e jerkMax]; infinite entries are no bound. */
        ReachabilityTest(unsigned int dimension, const KinematicState &low, const KinematicState &high,
                         const Eigen::Vector3d &jerkMin, const Eigen::Vector3d &jerkMax);

        /** \brief Whether the primitive from \e from to \e to over \e T with \e constraint can keep the bounds (the
            conditions above). */
        bool reachable(const KinematicState &from, const KinematicState &to, double T,
                       EndStateConstraint constraint) const;

        /** \brief Whether some primitive from a state of \e from to a state of \e to, over a duration between their
            times longer than \e minimumDuration, can keep the bounds. */
        bool reachable(const KinematicBox &from, const KinematicBox &to, EndStateConstraint constraint,
                       double minimumDuration) const;

        /** \brief Whether any bound is finite (else every test is true). */
        bool bounded() const
        {
            return bounded_;
        }

    private:
        static Eigen::Vector3d infinite(double sign)
        {
            return Eigen::Vector3d::Constant(sign * std::numeric_limits<double>::infinity());
        }

        /** Whether the state at the midpoint keeps the bounds (point version). */
        bool interiorStates(const KinematicState &from, const KinematicState &to, double T,
                            EndStateConstraint constraint) const;
        /** The box version. */
        bool interiorStates(const KinematicBox &from, const KinematicBox &to, double t0, double t1,
                            EndStateConstraint constraint) const;

        unsigned int dimension_{3};
        // state bounds: position, velocity, acceleration
        Eigen::Vector3d low_[3]{infinite(-1), infinite(-1), infinite(-1)};
        Eigen::Vector3d high_[3]{infinite(1), infinite(1), infinite(1)};
        Eigen::Vector3d jerkMin_{infinite(-1)};
        Eigen::Vector3d jerkMax_{infinite(1)};
        bool jerkBounded_{false};
        bool bounded_{false};
    };
}  // namespace cirrt

#endif
