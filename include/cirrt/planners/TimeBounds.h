// TimeBounds: lower bounds on the time from the start and to the goal that hold through contacts.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_TIME_BOUNDS_
#define CIRRT_PLANNERS_TIME_BOUNDS_

#include <Eigen/Core>

namespace cirrt
{
    /** \brief Lower bounds on time that hold for a vehicle that may bounce: the time from the start to a position,
        g(p), and from a position to the goal region, h(p) (shared/notes/math-reference.md, Sec. 8).

        A contact changes the velocity at once (it may turn it by up to 180 degrees: the U-turn of the seed paper's
        Sec. V uses a wall to turn faster than flying can), so no bound that assumes a continuous velocity, as a
        minimum time under acceleration limits does, is admissible for the collision-inclusive planner. What holds
        through any number of contacts, as long as the collision model keeps the position (x+ = x, as
        RestitutionCollisionModel does; CollisionModel::keepsPosition()) and every accepted primitive keeps the
        velocity bounds from its first instant on (MulticopterMotionValidator::staysInBounds() checks the whole
        primitive, its start included, so a departure from a post-contact state with a velocity component outside
        its bound is refused): the position is continuous and moves along axis i at most at the bound of the
        velocity in that direction. Per axis, with v_i in [low_i, high_i],

            g(p) = max_i  max((p_i - s_i)^+ / high_i, (s_i - p_i)^+ / -low_i)
            h(p) = max_i  max((gl_i - p_i)^+ / high_i, (p_i - gh_i)^+ / -low_i)

        with s the start position and [gl_i, gh_i] the goal region's extent on axis i (the goal position plus or
        minus its tolerance). A node (p, t) can lead to an arrival earlier than T* only if t + h(p) < T*, and a
        state at p is reachable only at t >= t0 + g(p). A velocity bound of the wrong sign for a needed direction
        gives an infinite bound. A plain value type; every method is const. */
    class TimeBounds
    {
    public:
        /** \brief No bounds (both 0 everywhere). */
        TimeBounds() = default;

        /** \brief Bounds on the first \e dimension axes, from the start position \e start, the goal position \e
            goal with the position tolerance \e tolerance, and the velocity bounds [\e velocityLow, \e
            velocityHigh] per axis. */
        TimeBounds(unsigned int dimension, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                   double tolerance, const Eigen::Vector3d &velocityLow, const Eigen::Vector3d &velocityHigh);

        /** \brief g(p): no trajectory from the start reaches \e p in less time. */
        double fromStart(const Eigen::Vector3d &p) const;

        /** \brief h(p): no trajectory from \e p reaches the goal region in less time. */
        double toGoal(const Eigen::Vector3d &p) const;

        /** \brief The least time between two positions (the same bound between any two points). */
        double between(const Eigen::Vector3d &from, const Eigen::Vector3d &to) const;

    private:
        /** \brief max over the axes of the time to cover the displacement from \e from to the box [\e low, \e
            high]. */
        double toBox(const Eigen::Vector3d &from, const Eigen::Vector3d &low, const Eigen::Vector3d &high) const;

        unsigned int dimension_{0};
        Eigen::Vector3d start_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d goalLow_{Eigen::Vector3d::Zero()}, goalHigh_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d velocityLow_{Eigen::Vector3d::Zero()}, velocityHigh_{Eigen::Vector3d::Zero()};
    };

    /** \brief The point of the goal ball (\e centre, radius \e tolerance) closest to \e from, just inside it; \e from
        itself when it is inside, the centre for a goal state (tolerance 0). Where arrivals at a goal region aim. */
    inline Eigen::Vector3d closestGoalPosition(const Eigen::Vector3d &centre, double tolerance,
                                               const Eigen::Vector3d &from)
    {
        const Eigen::Vector3d offset = from - centre;
        if (!(tolerance > 0.0) || offset.norm() <= tolerance)
            return centre;
        return centre + offset * (tolerance / offset.norm()) * (1 - 1e-9);
    }
}  // namespace cirrt

#endif
