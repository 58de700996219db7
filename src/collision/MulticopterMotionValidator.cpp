/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/collision/MulticopterMotionValidator.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <cmath>

cirrt::MulticopterMotionValidator::MulticopterMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                              std::shared_ptr<const RapidCollisionDetector> detector,
                                                              InputFeasibilityChecker inputs,
                                                              CollisionModelPtr collisionModel)
    : ompl::base::MotionValidator(si),
      space_(dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get())),
      detector_(std::move(detector)),
      inputs_(std::move(inputs)),
      model_(std::move(collisionModel))
{
    if (space_ == nullptr)
        throw ompl::Exception("MulticopterMotionValidator: the state space must be a MulticopterStateSpace");
    if (!detector_)
        throw ompl::Exception("MulticopterMotionValidator: a collision detector is required");
}

double cirrt::MulticopterMotionValidator::workspaceExitTime(const MinimumJerkPrimitive &primitive) const
{
    const auto &bounds = detector_->getWorld()->getBounds();
    if (!bounds)
        return std::numeric_limits<double>::infinity();
    const double r = detector_->getVehicleRadius();
    const Eigen::Vector3d lo = bounds->min().array() + r, hi = bounds->max().array() - r;
    const Eigen::AlignedBox3d box = RapidCollisionDetector::enclosingBox(primitive);
    if ((box.min().array() >= lo.array()).all() && (box.max().array() <= hi.array()).all())
        return std::numeric_limits<double>::infinity();  // the curve's hull is inside

    // Per face of the box: the first time d(t) = +-(p_i(t) - bound) becomes negative.
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    double exit = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        for (int side = 0; side < 2; ++side)
        {
            const double s = side == 0 ? 1.0 : -1.0;  // d = s (p_i - bound) >= 0 inside
            const double bound = side == 0 ? lo[i] : hi[i];
            double d[6];
            for (int k = 0; k < 6; ++k)
                d[k] = s * c(i, k);
            d[0] -= s * bound;
            if (d[0] < 0.0)
                return 0.0;
            double roots[5];
            const int n = realRootsInInterval(d, 5, 0.0, std::min(T, exit), roots);
            for (int k = 0; k < n; ++k)
            {
                const double next = k + 1 < n ? roots[k + 1] : std::min(T, exit);
                if (evaluatePolynomial(d, 5, 0.5 * (roots[k] + next)) < 0.0)
                {
                    exit = std::min(exit, roots[k]);
                    break;
                }
            }
        }
    return exit;
}

cirrt::MotionCheck cirrt::MulticopterMotionValidator::check(const MinimumJerkPrimitive &primitive) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    MotionCheck result;
    result.duration = primitive.getDuration();
    result.inputs = inputs_.check(primitive);
    result.workspaceExitTime = workspaceExitTime(primitive);
    result.collision = detector_->firstContact(primitive);
    if (result.collision.status == CollisionStatus::Contact && model_)
    {
        // a contact after leaving the workspace does not happen
        if (result.collision.contact.time < result.workspaceExitTime)
        {
            result.postCollision =
                model_->postCollisionState(result.collision.contact.preContact, result.collision.contact.normal);
            result.survivable = result.postCollision.has_value();
        }
    }
    result.valid = result.inputs == InputFeasibility::Feasible && std::isinf(result.workspaceExitTime) &&
                   result.collision.status == CollisionStatus::Free;
    return result;
}

cirrt::MotionCheck cirrt::MulticopterMotionValidator::check(const ompl::base::State *s1,
                                                            const ompl::base::State *s2) const
{
    const double duration =
        s2->as<MulticopterStateSpace::StateType>()->getTime() - s1->as<MulticopterStateSpace::StateType>()->getTime();
    if (!(duration > 0.0))
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        MotionCheck result;
        result.duration = duration;
        return result;  // no motion goes back in time
    }
    return check(space_->primitive(s1, s2));
}

bool cirrt::MulticopterMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    const bool valid = check(s1, s2).valid;
    if (valid)
        ++valid_;
    else
        ++invalid_;
    return valid;
}

bool cirrt::MulticopterMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                    std::pair<ompl::base::State *, double> &lastValid) const
{
    const MotionCheck result = check(s1, s2);
    if (result.valid)
    {
        ++valid_;
        return true;
    }
    ++invalid_;
    double time = 0.0;  // infeasible inputs (or no motion): nothing is known to be valid beyond s1
    if (result.duration > 0.0 && result.inputs == InputFeasibility::Feasible)
    {
        time = std::min(result.workspaceExitTime, result.duration);
        if (result.collision.status == CollisionStatus::Contact)
            time = std::min(time, result.collision.contact.time);
        else if (result.collision.status == CollisionStatus::Indeterminate)
            time = 0.0;
    }
    lastValid.second = result.duration > 0.0 ? time / result.duration : 0.0;
    if (lastValid.first != nullptr)
        space_->interpolate(s1, s2, lastValid.second, lastValid.first);
    return false;
}
