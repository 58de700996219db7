/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/collision/MulticopterStateValidityChecker.h"

#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>
#include <boost/container/small_vector.hpp>

#include <cmath>

cirrt::MulticopterStateValidityChecker::MulticopterStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                        WorldPtr world, double vehicleRadius,
                                                                        const InputFeasibilityChecker &inputs)
    : ompl::base::StateValidityChecker(si),
      world_(std::move(world)),
      radius_(vehicleRadius),
      fmin_(inputs.getMinThrust()),
      fmax_(inputs.getMaxThrust()),
      gravity_(inputs.getGravity())
{
    if (dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get()) == nullptr)
        throw ompl::Exception("MulticopterStateValidityChecker: the state space must be a MulticopterStateSpace");
    if (!world_)
        throw ompl::Exception("MulticopterStateValidityChecker: a world is required");
    if (!(vehicleRadius >= 0.0) || !std::isfinite(vehicleRadius))
        throw ompl::Exception("MulticopterStateValidityChecker: vehicle radius must be finite and non-negative, got " +
                              std::to_string(vehicleRadius));
}

bool cirrt::MulticopterStateValidityChecker::isValid(const ompl::base::State *state) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return false;
    const auto *s = state->as<MulticopterStateSpace::StateType>();
    const Eigen::Vector3d x = s->position3();
    const double f = (s->acceleration3() - gravity_).norm();
    if (f < fmin_ || f > fmax_)
        return false;
    if (const auto &bounds = world_->getBounds())
        if (((x.array() - radius_) < bounds->min().array()).any() ||
            ((x.array() + radius_) > bounds->max().array()).any())
            return false;
    boost::container::small_vector<std::size_t, 16> candidates;
    world_->queryBox(Eigen::AlignedBox3d(x.array() - radius_, x.array() + radius_), candidates);
    for (const std::size_t i : candidates)
        if (world_->getObstacle(i).contains(x, radius_))
            return false;
    return true;
}
