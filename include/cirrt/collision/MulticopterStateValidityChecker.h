/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_COLLISION_MULTICOPTER_STATE_VALIDITY_CHECKER_
#define CIRRT_COLLISION_MULTICOPTER_STATE_VALIDITY_CHECKER_

#include "cirrt/collision/World.h"
#include "cirrt/primitive/InputFeasibilityChecker.h"

#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstdint>

namespace cirrt
{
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

        /** \brief Number of states checked. */
        std::uint64_t getCheckCount() const
        {
            return checks_.load(std::memory_order_relaxed);
        }

    private:
        WorldPtr world_;
        double radius_;
        double fmin_, fmax_;
        Eigen::Vector3d gravity_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };
}  // namespace cirrt

#endif
