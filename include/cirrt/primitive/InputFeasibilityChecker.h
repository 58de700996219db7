// InputFeasibilityChecker: the recursive thrust and body-rate test of primitives (T-RO 2015), optional jerk bounds.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_INPUT_FEASIBILITY_CHECKER_
#define CIRRT_PRIMITIVE_INPUT_FEASIBILITY_CHECKER_

#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <limits>
#include <utility>

namespace cirrt
{
    /** \brief Verdict of the input feasibility test. */
    enum class InputFeasibility : unsigned char
    {
        /** \brief Thrust within [fmin, fmax] and body rate at most wmax over the whole primitive (proven). */
        Feasible,
        /** \brief The thrust exceeds fmax somewhere (proven). */
        ThrustTooHigh,
        /** \brief The thrust falls below fmin somewhere (proven). */
        ThrustTooLow,
        /** \brief The body rate exceeds wmax somewhere (proven at an evaluated time). */
        RateTooHigh,
        /** \brief Neither proven: a section shorter than the minimum section duration was reached. */
        Indeterminate,
        /** \brief A jerk component leaves its per-axis bounds somewhere (exact; see
            InputFeasibilityChecker::setJerkBounds()). */
        JerkOutOfBounds
    };

    /** \brief Return the name of a verdict ("feasible", "thrust too high", ...). */
    const char *toString(InputFeasibility result);

    /** \brief The input feasibility test \f$\mathrm{InputFeasible}(\pi)\f$ of the seed paper (Zha and Mueller,
        ICRA 2021, Sec. II-A), which is the recursive test of Mueller, Hehn and D'Andrea, IEEE T-RO 2015.

        The inputs of a multicopter are the mass-normalised thrust \f$f = \|a - g\|\f$, bounded to
        \f$[f_{min}, f_{max}]\f$, and the body rates, whose roll-pitch part is bounded by
        \f$\|j\| / f \le \omega_{max}\f$. A section \f$[t_1, t_2]\f$ of the primitive is tested thus:
        -# the thrust at \f$t_1\f$ and \f$t_2\f$ outside the bounds proves infeasibility;
        -# per axis, the extrema of \f$a_i\f$ (at the section ends and the roots of \f$j_i\f$) bound
           \f$u_i = a_i - g_i\f$; one axis alone with \f$u_i^2 > f_{max}^2\f$ proves too much thrust; summing
           the smallest and largest \f$u_i^2\f$ bounds \f$f^2\f$ from below and above, and the largest
           \f$j_i^2\f$ (at the ends or the vertex of the quadratic \f$j_i\f$) bounds \f$\|j\|^2\f$;
        -# an upper thrust bound below \f$f_{min}\f$ or a lower one above \f$f_{max}\f$ proves infeasibility;
        -# bounds inside \f$[f_{min}, f_{max}]\f$ and \f$\|j\|_{max} / f_{lower} \le \omega_{max}\f$ prove
           feasibility;
        -# otherwise the section is split at its midpoint and the earlier half tested first.
        A section that stays undecided while shorter than the minimum section duration is Indeterminate. The
        work is at most of the order of T / minimum section duration sections (when the bounds stay loose
        everywhere), so very small minimum durations can be slow; 1 to 2 ms is the usual choice.

        Two defects of the widely used reference implementation are avoided. It never reports a rate
        violation (such primitives end Indeterminate); here the exact body rate (MinimumJerkPrimitive::bodyRate)
        is evaluated wherever the rate bound fails, and a value above \f$\omega_{max}\f$ proves RateTooHigh.
        And it caches the times of the acceleration extrema inside the primitive object, so that they go stale
        when the object is regenerated; here the checker holds only its limits, the jerk roots are computed
        per call on the stack, and check() is \c const and thread-safe.

        When the earlier half is Indeterminate the later half is still tested, so that a violation proven
        anywhere on the primitive is reported rather than hidden behind an undecided section.

        Optional per-axis jerk bounds \f$j_{min,i} \le j_i(t) \le j_{max,i}\f$ (setJerkBounds(); none by
        default) are tested first and exactly: each component \f$j_i(t) = \gamma_i + \beta_i t + \alpha_i t^2/2\f$ is
        a quadratic, whose extrema over a section are at its ends or at the vertex \f$t = -\beta_i/\alpha_i\f$. With
        them, the thrust and rate limits switched off (\f$f_{min} = 0\f$, \f$f_{max} = \omega_{max} = \infty\f$)
        pose a pure jerk-bounded triple integrator (the dynamics of OMPL 2.0's multicopter demo). */
    class InputFeasibilityChecker
    {
    public:
        using Vector3 = MinimumJerkPrimitive::Vector3;

        /** \brief Limits: thrust in [\e minThrust, \e maxThrust] m/s^2 (mass-normalised), body rate at most
            \e maxBodyRate rad/s, sections no shorter than \e minSectionDuration s.

            \e maxThrust and \e maxBodyRate may be infinite (no bound).
            \throws ompl::Exception if a value is NaN, \e minThrust is negative or infinite,
            \e minThrust > \e maxThrust, \e maxBodyRate is not positive, \e minSectionDuration is not positive
            and finite, or \e gravity is not finite. */
        InputFeasibilityChecker(double minThrust, double maxThrust, double maxBodyRate, double minSectionDuration,
                                const Vector3 &gravity = MinimumJerkPrimitive::defaultGravity());

        /** \brief Bound each jerk component to [\e minJerk[i], \e maxJerk[i]] m/s^3 (the z entries are ignored by
            planar problems, whose primitives have no z jerk). Infinite entries leave that side unbounded.
            \throws ompl::Exception if an entry is NaN, a lower bound is positive or an upper bound negative (a
            vehicle at rest must be feasible: 0 lies in every interval). */
        void setJerkBounds(const Vector3 &minJerk, const Vector3 &maxJerk);

        /** \brief True when some jerk bound is finite. */
        bool hasJerkBounds() const
        {
            return hasJerkBounds_;
        }

        /** \brief Lower jerk bounds per axis (m/s^3; -infinity: none). */
        const Vector3 &getMinJerk() const
        {
            return jmin_;
        }

        /** \brief Upper jerk bounds per axis (m/s^3; +infinity: none). */
        const Vector3 &getMaxJerk() const
        {
            return jmax_;
        }

        /** \brief A box [low, high] of jerks (per axis, the first \e dimension entries) such that every jerk in it
            satisfies the jerk bounds and, at every state whose thrust is at least f_min, the body-rate bound:
            the jerk bounds intersected with \f$[-j_r, j_r]\f$, \f$j_r = f_{min} \omega_{max} / \sqrt{n}\f$ (then
            \f$\|j\| / f \le \omega_{max}\f$), which is absent when \f$\omega_{max}\f$ is infinite. Sides left
            unbounded are infinite. */
        std::pair<Vector3, Vector3> getJerkBox(unsigned int dimension) const;

        /** \brief Test the whole primitive. */
        InputFeasibility check(const MinimumJerkPrimitive &primitive) const;

        /** \brief Test the section [\e t1, \e t2] of the primitive. \throws ompl::Exception unless
            0 <= t1 < t2 <= duration. */
        InputFeasibility check(const MinimumJerkPrimitive &primitive, double t1, double t2) const;

        double getMinThrust() const
        {
            return fmin_;
        }

        double getMaxThrust() const
        {
            return fmax_;
        }

        double getMaxBodyRate() const
        {
            return wmax_;
        }

        double getMinSectionDuration() const
        {
            return minSection_;
        }

        const Vector3 &getGravity() const
        {
            return gravity_;
        }

    private:
        /** \brief Thrust vector u = a - g, jerk and squared thrust at one time. */
        struct Sample
        {
            double t;
            Vector3 u;
            Vector3 j;
            double fSq;
        };
        struct Context;

        InputFeasibility thrustVerdict(const Sample &s) const;
        bool rateExceeded(const Sample &s) const;
        InputFeasibility checkSection(const Context &context, const Sample &s1, const Sample &s2) const;

        double fmin_;
        double fmax_;
        double wmax_;
        double minSection_;
        Vector3 gravity_;
        Vector3 jmin_{Vector3::Constant(-std::numeric_limits<double>::infinity())};
        Vector3 jmax_{Vector3::Constant(std::numeric_limits<double>::infinity())};
        bool hasJerkBounds_{false};
    };
}  // namespace cirrt

#endif
