// MinimumJerkPrimitive: the closed-form minimum-jerk primitive (T-RO 2015), its end-state variants and cost.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_MINIMUM_JERK_PRIMITIVE_
#define CIRRT_PRIMITIVE_MINIMUM_JERK_PRIMITIVE_

#include "cirrt/primitive/KinematicState.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace cirrt
{
    /** \brief Which components of the end state a MinimumJerkPrimitive must reach.

        The components that are not named are free: the primitive chooses them to minimise the jerk cost
        (their costates vanish at the end time). The variants are those of Mueller, Hehn and D'Andrea,
        "A computationally efficient motion primitive for quadrocopter trajectory generation", IEEE T-RO
        2015 (its closed-form solutions for free end-state components). */
    enum class EndStateConstraint : unsigned char
    {
        /** \brief Position, velocity and acceleration fixed (the seed paper's primitive). */
        PositionVelocityAcceleration,
        /** \brief Position and velocity fixed, acceleration free. */
        PositionVelocity,
        /** \brief Position and acceleration fixed, velocity free. */
        PositionAcceleration,
        /** \brief Position fixed, velocity and acceleration free. */
        Position,
        /** \brief Velocity and acceleration fixed, position free. */
        VelocityAcceleration,
        /** \brief Velocity fixed, position and acceleration free. */
        Velocity,
        /** \brief Acceleration fixed, position and velocity free. */
        Acceleration
    };

    /** \brief Return the name of an end-state constraint ("position-velocity-acceleration", ...). */
    const char *toString(EndStateConstraint constraint);

    /** \brief Which end components (position, velocity, acceleration) \e constraint fixes. */
    inline std::array<bool, 3> fixedComponents(EndStateConstraint constraint)
    {
        switch (constraint)
        {
            case EndStateConstraint::PositionVelocityAcceleration:
                return {true, true, true};
            case EndStateConstraint::PositionVelocity:
                return {true, true, false};
            case EndStateConstraint::PositionAcceleration:
                return {true, false, true};
            case EndStateConstraint::Position:
                return {true, false, false};
            case EndStateConstraint::VelocityAcceleration:
                return {false, true, true};
            case EndStateConstraint::Velocity:
                return {false, true, false};
            case EndStateConstraint::Acceleration:
                break;
        }
        return {false, false, true};
    }

    /** \brief The minimum-jerk motion primitive between two multicopter states, per axis in closed form.

        This is the steering function of the planner: \f$\mathrm{MotionPrimitive}((s_0, t_0), (s_f, t_f))\f$
        of Zha and Mueller, "Exploiting collisions for sampling-based multicopter motion planning",
        ICRA 2021, Sec. II-A. It minimises the seed paper's cost, Eq. (1),
        \f$J = \int_0^T \|j(t)\|^2 dt\f$, among trajectories from the start state
        \f$(p_0, v_0, a_0)\f$ to the fixed components of the end state in duration \f$T\f$. The solution is the
        closed form of Mueller, Hehn and D'Andrea, IEEE T-RO 2015: per axis the jerk is a quadratic in time,

        \f[ j(t) = \gamma + \beta t + \tfrac{1}{2}\alpha t^2, \f]
        \f[ p(t) = p_0 + v_0 t + \tfrac{1}{2} a_0 t^2 + \tfrac{1}{6}\gamma t^3 + \tfrac{1}{24}\beta t^4
                   + \tfrac{1}{120}\alpha t^5, \f]

        which is the seed paper's Eq. (2) with \f$a_0 = \alpha/120\f$, \f$a_1 = \beta/24\f$,
        \f$a_2 = \gamma/6\f$. The coefficients \f$\alpha, \beta, \gamma\f$ are linear in the end-state error
        (see MinimumJerkPrimitive.cpp for the table of every end-state variant). The time \f$t\f$ of every method runs
       from 0 at the start of the primitive to \f$T\f$ at its end.

        The primitive is a small value type (about 200 bytes, no heap memory) that is cheap to copy and is
        immutable once built: all methods are \c const and thread-safe. It always has three axes; a planar
        problem simply leaves the z components at zero, and then z stays zero along the whole primitive.
        Gravity enters only the thrust and body-rate evaluations. */
    class MinimumJerkPrimitive
    {
    public:
        using Vector3 = Eigen::Vector3d;

        /** \brief Position polynomial coefficients: row i holds axis i, column k the coefficient of t^k. */
        using Coefficients = Eigen::Matrix<double, 3, 6>;

        /** \brief Standard gravity, (0, 0, -9.81) m/s^2. */
        static Vector3 defaultGravity()
        {
            return {0.0, 0.0, -9.81};
        }

        /** \brief Build the primitive from (p0, v0, a0) at time 0 to the end state (pf, vf, af) at time
            \e duration. End-state components that \e constraint leaves free are ignored (they may be NaN).

            \throws ompl::Exception if \e duration is not a positive finite number, if any used input is NaN
            or infinite, or if the duration is so short that the coefficients overflow. */
        MinimumJerkPrimitive(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0, const Vector3 &pf,
                             const Vector3 &vf, const Vector3 &af, double duration,
                             EndStateConstraint constraint = EndStateConstraint::PositionVelocityAcceleration);

        /** \brief The duration T. */
        double getDuration() const
        {
            return T_;
        }

        /** \brief The end-state constraint the primitive was built with. */
        EndStateConstraint getEndStateConstraint() const
        {
            return constraint_;
        }

        /** \brief Per-axis coefficient \f$\alpha\f$ of the jerk, \f$j = \gamma + \beta t + \alpha t^2/2\f$. */
        const Vector3 &alpha() const
        {
            return alpha_;
        }

        /** \brief Per-axis coefficient \f$\beta\f$ of the jerk. */
        const Vector3 &beta() const
        {
            return beta_;
        }

        /** \brief Per-axis coefficient \f$\gamma\f$ of the jerk. */
        const Vector3 &gamma() const
        {
            return gamma_;
        }

        /** \brief Start position p0. */
        const Vector3 &getInitialPosition() const
        {
            return p0_;
        }

        /** \brief Start velocity v0. */
        const Vector3 &getInitialVelocity() const
        {
            return v0_;
        }

        /** \brief Start acceleration a0. */
        const Vector3 &getInitialAcceleration() const
        {
            return a0_;
        }

        /** \brief Position at time t (seed paper Eq. (2)). */
        Vector3 position(double t) const
        {
            return p0_ + t * (v0_ + t * (a0_ / 2 + t * (gamma_ / 6 + t * (beta_ / 24 + t * alpha_ / 120))));
        }

        /** \brief Velocity at time t. */
        Vector3 velocity(double t) const
        {
            return v0_ + t * (a0_ + t * (gamma_ / 2 + t * (beta_ / 6 + t * alpha_ / 24)));
        }

        /** \brief Acceleration at time t. */
        Vector3 acceleration(double t) const
        {
            return a0_ + t * (gamma_ + t * (beta_ / 2 + t * alpha_ / 6));
        }

        /** \brief Jerk at time t. */
        Vector3 jerk(double t) const
        {
            return gamma_ + t * (beta_ + t * alpha_ / 2);
        }

        /** \brief The state (position, velocity, acceleration) at time t: position(t), velocity(t) and
            acceleration(t) in one value. */
        KinematicState stateAt(double t) const
        {
            return {position(t), velocity(t), acceleration(t)};
        }

        /** \brief stateAt(getDuration()): the state the primitive ends in. */
        KinematicState endState() const
        {
            return stateAt(T_);
        }

        /** \brief Position polynomial, \f$p_i(t) = \sum_{k=0}^{5} c_{ik} t^k\f$: the coefficients
            \f$(p_0, v_0, a_0/2, \gamma/6, \beta/24, \alpha/120)\f$ per axis, as the collision detector
            reads them. */
        Coefficients getPositionCoefficients() const;

        /** \brief The cost \f$J = \int_0^T \|j(t)\|^2 dt\f$ of the seed paper's Eq. (1), summed over the
            axes. This is the additive integral (so costs of consecutive primitives add up along a path), not
            the T-RO paper's cost J/T. */
        double getCost() const;

        /** \brief getCost() of the fully specified primitive from (p0, v0, a0) to (pf, vf, af) in time T, without
            building it: with the end-state errors of coasting at constant acceleration,
            \f$\Delta p = p_f - p_0 - v_0 T - a_0 T^2/2\f$, \f$\Delta v = v_f - v_0 - a_0 T\f$,
            \f$\Delta a = a_f - a_0\f$ (T-RO 2015, Sec. III),
            \f$J = (720 \Delta p^2 - 720 T \Delta p \cdot \Delta v + 192 T^2 \Delta v^2
            + 120 T^2 \Delta p \cdot \Delta a - 72 T^3 \Delta v \cdot \Delta a + 9 T^4 \Delta a^2) / T^5\f$
            (the seed paper's Eq. 1 integrated in closed form). What a planner ranks candidate connections by. */
        static double fullySpecifiedCost(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0, const Vector3 &pf,
                                         const Vector3 &vf, const Vector3 &af, double T)
        {
            const Vector3 dp = pf - p0 - v0 * T - a0 * (T * T / 2);
            const Vector3 dv = vf - v0 - a0 * T;
            const Vector3 da = af - a0;
            const double T2 = T * T;
            return (720 * dp.squaredNorm() - 720 * T * dp.dot(dv) + 192 * T2 * dv.squaredNorm() +
                    120 * T2 * dp.dot(da) - 72 * T2 * T * dv.dot(da) + 9 * T2 * T2 * da.squaredNorm()) /
                   (T2 * T2 * T);
        }

        /** \brief getCost() of the primitive from (p0, v0, a0) to the end position pf in time T with the end
            velocity and acceleration free (EndStateConstraint::Position), without building it: the jerk is
            \f$j(t) = 10 \Delta p (T - t)^2 / T^5\f$, so \f$J = 20 \Delta p^2 / T^5\f$ (T-RO 2015, Sec. V; \f$\Delta
           p\f$ as in fullySpecifiedCost()). */
        static double positionOnlyCost(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0, const Vector3 &pf,
                                       double T)
        {
            const Vector3 dp = pf - p0 - v0 * T - a0 * (T * T / 2);
            const double T2 = T * T;
            return 20 * dp.squaredNorm() / (T2 * T2 * T);
        }

        /** \brief getCost() of the primitive from \e from to \e to in time \e T with the end components \e
            constraint leaves free, in closed form for the fully specified and the position-only end state
            (fullySpecifiedCost(), positionOnlyCost()), else by building the primitive. What a planner ranks its
            candidate connections by. */
        static double cost(const KinematicState &from, const KinematicState &to, double T,
                           EndStateConstraint constraint = EndStateConstraint::PositionVelocityAcceleration);

        /** \brief The vector \f$a(t) - g\f$ that the thrust must produce, mass-normalised. */
        Vector3 thrustVector(double t, const Vector3 &gravity = defaultGravity()) const
        {
            return acceleration(t) - gravity;
        }

        /** \brief The mass-normalised thrust \f$f(t) = \|a(t) - g\|\f$ in m/s^2. */
        double thrust(double t, const Vector3 &gravity = defaultGravity()) const
        {
            return thrustVector(t, gravity).norm();
        }

        /** \brief The exact roll-pitch body-rate magnitude \f$\|j \times z\| / f\f$ at time t, with the thrust
            direction \f$z = (a - g)/f\f$ (T-RO 2015: the rate perpendicular to the thrust; the yaw rate is free
            and taken as zero).
            Infinite where the thrust vanishes. */
        double bodyRate(double t, const Vector3 &gravity = defaultGravity()) const;

        /** \brief The upper bound \f$\|j\| / f\f$ of the body rate used by the feasibility test
            (T-RO 2015). Infinite where the thrust vanishes. */
        double bodyRateBound(double t, const Vector3 &gravity = defaultGravity()) const;

        /** \brief Result of minimumPlaneDistance(): the smallest signed distance and when it occurs. */
        struct PlaneDistance
        {
            /** \brief The minimum of \f$n \cdot (p(t) - q)\f$ over the section. */
            double distance;
            /** \brief A time at which the minimum is attained. */
            double time;
        };

        /** \brief The minimum over \f$t \in [t_1, t_2]\f$ of the signed distance \f$d(t) = n \cdot (p(t) - q)\f$
            to the plane through \e point with unit normal \e normal. The candidates are the section ends and
            the real roots of the quartic \f$n \cdot v(t) = 0\f$ inside it, found by a robust root isolation
            (no sampling). \e normal need not be unit length; d then scales with its norm. */
        PlaneDistance minimumPlaneDistance(const Vector3 &point, const Vector3 &normal, double t1, double t2) const;

        /** \brief A box that contains the position over [\e t1, \e t2]: the box of the Bernstein control points
            of the position on that section (convex hull property; equal to the curve's box at the section ends,
            slightly larger in between). About 30 flops per axis, no root finding. */
        Eigen::AlignedBox3d enclosingBox(double t1, double t2) const;

        /** \brief The position feasibility test of T-RO 2015 (staying on one side of a plane): true when the
            primitive stays on the side \f$n \cdot (p(t) - q) \ge 0\f$ of the plane through \e point with normal
            \e normal for all \f$t \in [t_1, t_2]\f$ (by default the whole primitive).

            Same answer as minimumPlaneDistance() >= 0, found faster in the common cases: the quintic is written
            in the Bernstein basis of the section, whose coefficients bound it (convex hull property). All of
            them non-negative proves the answer true, a negative one at either end proves it false, and only
            the remaining cases need the roots of the quartic. */
        bool staysInHalfSpace(const Vector3 &point, const Vector3 &normal) const
        {
            return staysInHalfSpace(point, normal, 0.0, T_);
        }

        /** \copydoc staysInHalfSpace(const Vector3 &, const Vector3 &) const */
        bool staysInHalfSpace(const Vector3 &point, const Vector3 &normal, double t1, double t2) const;

    private:
        /** Throws the exception that names the offending input; returns if every input is in fact valid. */
        static void validateInput(const Vector3 &p0, const Vector3 &v0, const Vector3 &a0, const Vector3 *pf,
                                  const Vector3 *vf, const Vector3 *af, double duration);

        Vector3 p0_, v0_, a0_;
        Vector3 alpha_, beta_, gamma_;
        double T_;
        EndStateConstraint constraint_;
    };
}  // namespace cirrt

#endif
