// KinematicBox and MinimumJerkCostBound: lower bounds on the minimum-jerk cost between boxes of states.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_MINIMUM_JERK_COST_BOUND_
#define CIRRT_PRIMITIVE_MINIMUM_JERK_COST_BOUND_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <limits>

namespace cirrt
{
    /** \brief A box of (state, time) pairs: an interval per axis for the position, the velocity and the
        acceleration, and a time interval. A plain value type; empty() until a point is added. */
    struct KinematicBox
    {
        KinematicState low{infinite(1.0)};
        KinematicState high{infinite(-1.0)};
        double timeLow{std::numeric_limits<double>::infinity()};
        double timeHigh{-std::numeric_limits<double>::infinity()};

        /** \brief The box of one point. */
        static KinematicBox point(const KinematicState &state, double time)
        {
            KinematicBox box;
            box.extend(state, time);
            return box;
        }

        bool empty() const
        {
            return !(timeLow <= timeHigh);
        }

        /** \brief Grow the box to contain (state, time). */
        void extend(const KinematicState &state, double time);

        /** \brief Grow the box to contain \e other. */
        void extend(const KinematicBox &other);

    private:
        static KinematicState infinite(double sign)
        {
            const Eigen::Vector3d v = Eigen::Vector3d::Constant(sign * std::numeric_limits<double>::infinity());
            return {v, v, v};
        }
    };

    /** \brief Lower bounds on the minimum-jerk cost (the seed paper's Eq. 1) of every primitive between two
        boxes of (state, time) pairs: what lets a planner skip a whole group of tree nodes without computing the
        cost of each (CIRRTstar's neighbour index).

        Per axis, the cost of the primitive from \f$x_0\f$ to \f$x_f\f$ (position, velocity, acceleration) in time
        T is \f$J = d_F^T W_{FF}(T)^{-1} d_F\f$, with \f$d = x_f - e^{AT} x_0\f$ the end state minus the free flight
        of the start state, F the end components the constraint fixes and \f$W(T) = \int_0^T b(\tau) b(\tau)^T
        d\tau\f$, \f$b(\tau) = (\tau^2/2, \tau, 1)\f$, the controllability Gramian of the triple integrator (the
        inverse of the quadratic form of Mueller, Hehn and D'Andrea, IEEE T-RO 2015, Sec. III; for F = all three
        it is the closed form of MinimumJerkPrimitive::fullySpecifiedCost(); for F = {p} it is 20 dp^2 / T^5).
        By the Cauchy-Schwarz inequality in the metric of \f$W\f$, every direction w gives
        \f[ J \ge \frac{(w \cdot d_F)^2}{w^T W_{FF}(T) w}, \f]
        with equality for \f$w = W_{FF}^{-1} d_F\f$ (the optimal jerk is \f$j(t) = w \cdot b(T - t)\f$). Over the
        boxes and the interval of T the bound takes the smallest \f$|w \cdot d_F|\f$ (interval arithmetic, \f$w
        \cdot d_F\f$ being affine in the states for a fixed T and a quadratic in T for fixed states; the two
        enclosures are intersected) over the largest \f$w^T W_{FF} w\f$ (the Gramian grows with T, so at the
        longest duration). w is the optimal direction, at the centre duration, of a pair of the boxes that connects
        cheaply (the end state's back-propagation clamped into the start box and back, twice, from the centres), so
        the bound is exact for two points and degrades gracefully with the boxes' size. Summed over the axes.

        Admissible in floating point: the smallest \f$|w \cdot d|\f$ loses a relative slack of the sizes of its
        terms, and the sum a relative 1e-9, so that the bound stays below the cost that
        MinimumJerkPrimitive::cost() computes (tested on random pairs, degenerate ones included). */
    class MinimumJerkCostBound
    {
    public:
        /** \brief A lower bound on MinimumJerkPrimitive::cost() of every primitive from a state of \e from at a
            time in its interval to a state of \e to at a time in its interval, over a duration longer than \e
            minimumDuration (the first \e dimension axes; the constraint's free end components of \e to are
            ignored). Infinity when no duration in the boxes exceeds \e minimumDuration. */
        static double lowerBound(const KinematicBox &from, const KinematicBox &to, EndStateConstraint constraint,
                                 unsigned int dimension, double minimumDuration);

        /** \brief An interval [lo, hi] that contains \f$w \cdot d\f$ on axis \e axis for every start state in \e
            from, end state in \e to and duration T in [\e t0, \e t1] (0 < t0 <= t1), \f$d = x_f - e^{AT} x_0\f$ (the
            end state minus the free flight of the start state; w weighs position, velocity, acceleration), and the
            size of its terms (the scale of its rounding error). What the bounds here and ReachabilityTest are built
            on. */
        static Eigen::Vector3d freeFlightError(const KinematicBox &from, const KinematicBox &to, unsigned int axis,
                                               const Eigen::Vector3d &w, double t0, double t1);

        /** \brief The durations [\e t0, \e t1] between the boxes that exceed \e minimumDuration; false when there are
            none (or a box is empty). */
        static bool durations(const KinematicBox &from, const KinematicBox &to, double minimumDuration, double &t0,
                              double &t1);
    };
}  // namespace cirrt

#endif
