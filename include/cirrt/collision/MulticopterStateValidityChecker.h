// StateViolation and MulticopterStateValidityChecker: OMPL state checks (bounds, thrust, obstacles).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_MULTICOPTER_STATE_VALIDITY_CHECKER_
#define CIRRT_COLLISION_MULTICOPTER_STATE_VALIDITY_CHECKER_

#include "cirrt/collision/World.h"
#include "cirrt/primitive/InputFeasibilityChecker.h"

#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace cirrt
{
    /** \brief Why a state is invalid: the first rule of MulticopterStateValidityChecker::isValid() it breaks. */
    struct StateViolation
    {
        /** \brief The rules, in the order they are checked. */
        enum class Rule
        {
            None,               ///< the state is valid
            PositionBounds,     ///< a position component outside the state space's position bounds
            VelocityBounds,     ///< a velocity component outside the velocity bounds
            AccelerationBounds, ///< an acceleration component outside the acceleration bounds
            TimeBounds,         ///< the time outside [0, time horizon]
            Thrust,             ///< the thrust \f$\|a - g\|\f$ outside the thrust limits
            Workspace,          ///< the vehicle (position +- radius) leaves the world's bounds
            Obstacle            ///< the position inside an obstacle inflated by the vehicle radius
        };
        Rule rule{Rule::None};
        /** \brief The axis (0, 1, 2) of a bounds or workspace rule. */
        unsigned int axis{0};
        /** \brief The lowest index of an obstacle that contains the state (Rule::Obstacle). */
        std::size_t obstacle{0};
        /** \brief What is wrong, with the values, e.g. "velocity (0, -12) outside the velocity bounds [-10, 10]
            on axis y"; empty for a valid state. */
        std::string message;
        explicit operator bool() const
        {
            return rule != Rule::None;
        }
    };

    /** \brief The OMPL state validity checker of the multicopter state space. A state is valid when it lies
        inside the state space's bounds (position, velocity, acceleration, time), its position is inside the
        world's workspace box shrunk by the vehicle radius and outside every obstacle inflated by it, and the
        thrust its acceleration needs, \f$\|a - g\|\f$, is within the thrust limits of the feasibility checker. */
    class MulticopterStateValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \throws ompl::Exception without a world, with a negative radius, or if the space is not a
            MulticopterStateSpace. */
        MulticopterStateValidityChecker(const ompl::base::SpaceInformationPtr &si, WorldPtr world, double vehicleRadius,
                                        const InputFeasibilityChecker &inputs);

        bool isValid(const ompl::base::State *state) const override;

        /** \brief Why \e state is invalid (the first rule it breaks, with a message naming the values), or a
            StateViolation with Rule::None when isValid() accepts it: the one source of the reasons that
            messages about invalid states give. Does not count as a check. */
        StateViolation explain(const ompl::base::State *state) const;

        /** \brief Number of states checked. */
        std::uint64_t getCheckCount() const
        {
            return checks_.load(std::memory_order_relaxed);
        }

    private:
        /** \brief The first rule \e state breaks; fills \e detail's axis and obstacle when not null. */
        StateViolation::Rule firstViolation(const ompl::base::State *state, StateViolation *detail) const;

        WorldPtr world_;
        double radius_;
        double fmin_, fmax_;
        Eigen::Vector3d gravity_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };
}  // namespace cirrt

#endif
