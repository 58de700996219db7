// TripleIntegratorPropagator: the jerk-controlled triple integrator of OMPL's control planners, and steering.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SPACES_TRIPLE_INTEGRATOR_PROPAGATOR_
#define CIRRT_SPACES_TRIPLE_INTEGRATOR_PROPAGATOR_

#include <ompl/config.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

namespace cirrt
{
    class MulticopterStateSpace;

    /** \brief The state propagator of OMPL's control-based planners on the MulticopterStateSpace: the multicopter as
        a triple integrator whose control is the jerk.

        The control is the jerk \f$j\f$, a RealVectorControlSpace of the space's spatial dimension (2 or 3), held
        constant over the duration \f$d\f$. propagate() integrates the triple integrator exactly:
        \f[ p \leftarrow p + v d + a d^2/2 + j d^3/6, \quad v \leftarrow v + a d + j d^2/2, \quad a \leftarrow a + j d,
            \quad t \leftarrow t + d \f]
        (in planar spaces z stays 0). This is the seed paper's vehicle model, in which the minimum-jerk primitives are
        the optimal trajectories; the body rate and thrust limits enter through the jerk bounds of the control space
        (see makeControlSpaceInformation()) and the state validity checker.

        <b>Steering.</b> steer(from, to) is a receding-horizon steer: it builds the minimum-jerk primitive from
        \e from to \e to (duration \f$t_{to} - t_{from}\f$, which must be positive) and returns the one control step
        that follows its beginning: the primitive's mean jerk over the first propagation step
        (\f$(a(h) - a(0)) / h\f$ with \f$h\f$ the propagation step size, or the whole primitive if it is shorter),
        clipped to the control bounds, and the duration \f$h\f$. Propagating that control reaches the primitive's
        acceleration at \f$h\f$ exactly (when not clipped) and its position and velocity up to \f$O(h^4)\f$ and
        \f$O(h^3)\f$. Calling steer() again from the new state re-plans the primitive to the same target, so
        repeated steer and propagate calls follow the re-planned primitive and correct their own errors (the
        minimum-jerk primitive is time-consistent: re-planned from a state on it, it is its own remainder). One call
        only steers one step because a constant jerk cannot follow the primitive's quadratic jerk further;
        OMPL's SteeredControlSampler therefore extends a tree by one step per call. */
    class TripleIntegratorPropagator : public ompl::control::StatePropagator
    {
    public:
        /** \throws ompl::Exception unless the state space is a MulticopterStateSpace and the control space a
            RealVectorControlSpace of its spatial dimension. */
        explicit TripleIntegratorPropagator(ompl::control::SpaceInformation *si);

        /** \copydoc TripleIntegratorPropagator(ompl::control::SpaceInformation *) */
        explicit TripleIntegratorPropagator(const ompl::control::SpaceInformationPtr &si);

        ~TripleIntegratorPropagator() override = default;

        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override;

        /** \brief False: the planners only ever go forward in time. */
        bool canPropagateBackward() const override
        {
            return false;
        }

        bool canSteer() const override
        {
            return true;
        }

#if OMPL_VERSION_VALUE >= 2000000
        /** \brief One receding-horizon step along the minimum-jerk primitive from \e from to \e to (see the class
            description). \return the duration of the step (s), 0 on failure (time does not increase, or the
            primitive cannot be built). */
        double steer(const ompl::base::State *from, const ompl::base::State *to,
                     ompl::control::Control *result) const override;
#else
        /** \brief One receding-horizon step along the minimum-jerk primitive from \e from to \e to (see the class
            description): the control in \e result and its duration (s) in \e duration. \return false when time does
            not increase or the primitive cannot be built. */
        bool steer(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                   double &duration) const override;
#endif

        /** \brief The step of steer(): writes the control to \e result and returns its duration (s), or 0 when
            there is no step (then \e result is unchanged). */
        double steerStep(const ompl::base::State *from, const ompl::base::State *to,
                         ompl::control::Control *result) const;

    private:
        void init();

        const MulticopterStateSpace *space_{nullptr};
        unsigned int dimension_{0};
    };
}  // namespace cirrt

#endif
