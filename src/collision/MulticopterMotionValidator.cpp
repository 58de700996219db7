// MulticopterMotionValidator's checks: Bernstein and root tests of bounds and workspace, inputs, contacts.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/MulticopterMotionValidator.h"

#include "cirrt/primitive/PolynomialRoots.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

cirrt::MulticopterMotionValidator::MulticopterMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                              std::shared_ptr<const RapidCollisionDetector> detector,
                                                              InputFeasibilityChecker inputs,
                                                              CollisionModelPtr collisionModel, ContactRules rules)
    : ompl::base::MotionValidator(si),
      space_(dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get())),
      detector_(std::move(detector)),
      inputs_(std::move(inputs)),
      model_(std::move(collisionModel)),
      rules_(rules)
{
    if (space_ == nullptr)
        throw ompl::Exception("MulticopterMotionValidator: the state space must be a MulticopterStateSpace");
    if (!detector_)
        throw ompl::Exception("MulticopterMotionValidator: a collision detector is required");
    if (!(rules_.minNormalSpeed >= 0.0) || !std::isfinite(rules_.minNormalSpeed))
        throw ompl::Exception("MulticopterMotionValidator: the minimum normal speed must be finite and >= 0, got " +
                              std::to_string(rules_.minNormalSpeed));
    if (!(rules_.clearance >= 0.0) || !std::isfinite(rules_.clearance))
        throw ompl::Exception("MulticopterMotionValidator: the clearance must be finite and >= 0, got " +
                              std::to_string(rules_.clearance));
    if (rules_.clearance > 0.0)
        clearanceDetector_ = std::make_shared<RapidCollisionDetector>(
            detector_->getWorld(), detector_->getVehicleRadius() + rules_.clearance, detector_->getTimeTolerance());
}

namespace
{
    /** True when the Bernstein coefficients of p(t) = sum_k c_k t^k (degree n <= 5) over [0, T] lie in [lo, hi]:
        then so does p on [0, T] (the convex hull property). */
    bool bernsteinInside(const double *c, int n, double lo, double hi, double T)
    {
        double a[6], power = 1.0;
        for (int k = 0; k <= n; ++k, power *= T)
            a[k] = c[k] * power;
        double binomial[6] = {1, 0, 0, 0, 0, 0};  // C(n, k)
        for (int m = 1; m <= n; ++m)
            for (int k = m; k > 0; --k)
                binomial[k] += binomial[k - 1];
        double row[6] = {1, 0, 0, 0, 0, 0};  // C(i, k)
        for (int i = 0; i <= n; ++i)
        {
            if (i > 0)
                for (int k = i; k > 0; --k)
                    row[k] += row[k - 1];
            double b = 0.0;
            for (int k = 0; k <= i; ++k)
                b += row[k] / binomial[k] * a[k];
            if (!(b >= lo && b <= hi))
                return false;
        }
        return true;
    }

    /** Whether p(t) = sum_k c_k t^k (degree n <= 5) stays in [lo, hi] on [0, T]: the Bernstein enclosure, else the
        values at the ends and at the roots of p' (what planners need: whether, not when). */
    bool staysWithin(const double *c, int n, double lo, double hi, double T)
    {
        if (bernsteinInside(c, n, lo, hi, T))
            return true;
        const auto inside = [&](double t)
        {
            const double x = cirrt::evaluatePolynomial(c, n, t);
            return x >= lo && x <= hi;
        };
        if (!inside(0.0) || !inside(T))
            return false;
        double d[5], roots[4];
        for (int k = 1; k <= n; ++k)
            d[k - 1] = k * c[k];
        const int m = n >= 1 ? cirrt::realRootsInInterval(d, n - 1, 0.0, T, roots) : 0;
        for (int k = 0; k < m; ++k)
            if (!inside(roots[k]))
                return false;
        return true;
    }

    /** The first time in [0, T] at which p(t) = sum_k c_k t^k (degree n <= 5) is outside [lo, hi], or infinity.
        A start on a bound that moves out at once exits at 0. */
    double firstExit(const double *c, int n, double lo, double hi, double T)
    {
        if (bernsteinInside(c, n, lo, hi, T))
            return std::numeric_limits<double>::infinity();

        // Per bound: d(t) = s (p(t) - bound) >= 0 inside; the first interval between roots of d where d < 0.
        double exit = std::numeric_limits<double>::infinity();
        for (int side = 0; side < 2; ++side)
        {
            const double s = side == 0 ? 1.0 : -1.0;
            const double bound = side == 0 ? lo : hi;
            if (!std::isfinite(bound))
                continue;
            double d[6];
            for (int k = 0; k <= n; ++k)
                d[k] = s * c[k];
            d[0] -= s * bound;
            if (d[0] < 0.0)
                return 0.0;
            const double end = std::min(T, exit);
            double breaks[7];
            breaks[0] = 0.0;
            const int roots = cirrt::realRootsInInterval(d, n, 0.0, end, breaks + 1);
            breaks[roots + 1] = end;
            for (int k = 0; k <= roots; ++k)
                if (breaks[k + 1] > breaks[k] &&
                    cirrt::evaluatePolynomial(d, n, 0.5 * (breaks[k] + breaks[k + 1])) < 0.0)
                {
                    exit = breaks[k];
                    break;
                }
        }
        return exit;
    }

    /** The distance d(t) = n . (p(t) - p(at)) - c from the plane through p(at) moved by c along \e n, as a quintic. */
    void planeDistance(const cirrt::MinimumJerkPrimitive &primitive, const Eigen::Vector3d &normal, double at,
                       double c, double *d)
    {
        const cirrt::MinimumJerkPrimitive::Coefficients k = primitive.getPositionCoefficients();
        const Eigen::Vector3d n = normal.normalized();
        for (int i = 0; i <= 5; ++i)
            d[i] = n.dot(k.col(i));
        d[0] -= n.dot(primitive.position(at)) + c;
    }

    /** The first time in [0, end] at which the vehicle is \e c away from the plane it departs from with outward
        normal \e normal (\e end if never). */
    double departureEnd(const cirrt::MinimumJerkPrimitive &primitive, const Eigen::Vector3d &normal, double c,
                        double end)
    {
        double d[6], roots[5];
        planeDistance(primitive, normal, 0.0, c, d);
        if (d[0] >= 0.0)
            return 0.0;
        const int n = cirrt::realRootsInInterval(d, 5, 0.0, end, roots);
        return n > 0 ? *std::min_element(roots, roots + n) : end;
    }

    /** The last time in [from, end] at which the vehicle is \e c away from the plane it strikes at \e end with
        outward normal \e normal (\e from if never). */
    double arrivalStart(const cirrt::MinimumJerkPrimitive &primitive, const Eigen::Vector3d &normal, double c,
                        double from, double end)
    {
        double d[6], roots[5];
        planeDistance(primitive, normal, end, c, d);
        const int n = cirrt::realRootsInInterval(d, 5, from, end, roots);
        return n > 0 ? *std::max_element(roots, roots + n) : from;
    }

    /** Coefficients of the \e order-th derivative of the position polynomial of \e axis (degree 5 - order). */
    void derivative(const cirrt::MinimumJerkPrimitive::Coefficients &c, int axis, int order, double *out)
    {
        for (int k = order; k <= 5; ++k)
        {
            double factor = 1.0;
            for (int j = 0; j < order; ++j)
                factor *= k - j;
            out[k - order] = factor * c(axis, k);
        }
    }
}  // namespace

double cirrt::MulticopterMotionValidator::workspaceExitTime(const MinimumJerkPrimitive &primitive) const
{
    const auto &bounds = detector_->getWorld()->getBounds();
    if (!bounds)
        return std::numeric_limits<double>::infinity();
    const double r = detector_->getVehicleRadius();
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    double exit = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
    {
        double p[6];
        derivative(c, i, 0, p);
        exit = std::min(exit, firstExit(p, 5, bounds->min()[i] + r, bounds->max()[i] - r, std::min(T, exit)));
    }
    return exit;
}

double cirrt::MulticopterMotionValidator::boundsExitTime(const MinimumJerkPrimitive &primitive) const
{
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    const ompl::base::RealVectorBounds *bounds[3] = {&space_->getPositionBounds(), &space_->getVelocityBounds(),
                                                     &space_->getAccelerationBounds()};
    double exit = std::numeric_limits<double>::infinity();
    for (int order = 0; order < 3; ++order)
        for (unsigned int i = 0; i < space_->getSpatialDimension(); ++i)
        {
            double p[6];
            derivative(c, static_cast<int>(i), order, p);
            exit = std::min(exit,
                            firstExit(p, 5 - order, bounds[order]->low[i], bounds[order]->high[i], std::min(T, exit)));
        }
    return exit;
}

bool cirrt::MulticopterMotionValidator::staysInBounds(const MinimumJerkPrimitive &primitive) const
{
    const double T = primitive.getDuration();
    const MinimumJerkPrimitive::Coefficients c = primitive.getPositionCoefficients();
    const ompl::base::RealVectorBounds *bounds[3] = {&space_->getPositionBounds(), &space_->getVelocityBounds(),
                                                     &space_->getAccelerationBounds()};
    for (int order = 0; order < 3; ++order)
        for (unsigned int i = 0; i < space_->getSpatialDimension(); ++i)
        {
            double p[6];
            derivative(c, static_cast<int>(i), order, p);
            if (!staysWithin(p, 5 - order, bounds[order]->low[i], bounds[order]->high[i], T))
                return false;
        }
    if (const auto &box = detector_->getWorld()->getBounds())
    {
        const double r = detector_->getVehicleRadius();
        for (int i = 0; i < 3; ++i)
        {
            double p[6];
            derivative(c, i, 0, p);
            if (!staysWithin(p, 5, box->min()[i] + r, box->max()[i] - r, T))
                return false;
        }
    }
    return true;
}

std::optional<cirrt::KinematicState> cirrt::MulticopterMotionValidator::postCollisionState(
    const KinematicState &pre, const Eigen::Vector3d &normal) const
{
    if (!model_)
        return std::nullopt;
    const double length = normal.norm();
    if (length > 0.0 && std::isfinite(length) && !(-pre.velocity.dot(normal) / length >= rules_.minNormalSpeed))
        return std::nullopt;  // a touch, not an impact (a zero or non-finite normal: the model's error)
    return model_->postCollisionState(pre, normal);
}

bool cirrt::MulticopterMotionValidator::keepsClearance(const MinimumJerkPrimitive &primitive,
                                                       const ContactEnds &ends) const
{
    return keepsClearanceUpTo(primitive, ends, primitive.getDuration());
}

bool cirrt::MulticopterMotionValidator::keepsClearanceUpTo(const MinimumJerkPrimitive &primitive,
                                                           const ContactEnds &ends, double end) const
{
    if (!clearanceDetector_)
        return true;
    const double c = rules_.clearance;
    const double from = ends.departure ? departureEnd(primitive, *ends.departure, c, end) : 0.0;
    const double to = ends.arrival ? arrivalStart(primitive, *ends.arrival, c, from, end) : end;
    const auto free = [&](double a, double b, const PlaneFilter *behind) {
        return !(b > a) || clearanceDetector_->firstContact(primitive, a, b, behind).status == CollisionStatus::Free;
    };
    // near a contact (within the clearance of its wall's plane) every obstacle but that wall's, those behind the
    // plane of its surface, n . x <= n . p - r (the vehicle's centre p at the contact, r its radius)
    const auto wall = [&](const Eigen::Vector3d &normal, double at) {
        const Eigen::Vector3d n = normal.normalized();
        return PlaneFilter{n, n.dot(primitive.position(at)) - detector_->getVehicleRadius() + 1e-6};
    };
    if (ends.departure)
    {
        const PlaneFilter left = wall(*ends.departure, 0.0);
        if (!free(0.0, std::min(from, to), &left))
            return false;
    }
    if (ends.arrival)
    {
        const PlaneFilter struck = wall(*ends.arrival, end);
        if (!free(std::max(to, from), end, &struck))
            return false;
    }
    return free(from, to, nullptr);
}

bool cirrt::MulticopterMotionValidator::isValid(const MinimumJerkPrimitive &primitive, const ContactEnds &ends) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!(inputs_.check(primitive) == InputFeasibility::Feasible && staysInBounds(primitive)))
        return false;
    // without contacts at its ends, a primitive that keeps the clearance is collision-free: one search does
    if (clearanceDetector_ && !ends.departure && !ends.arrival)
        return clearanceDetector_->firstContact(primitive).status == CollisionStatus::Free;
    return detector_->firstContact(primitive).status == CollisionStatus::Free && keepsClearance(primitive, ends);
}

cirrt::MotionCheck cirrt::MulticopterMotionValidator::check(const MinimumJerkPrimitive &primitive,
                                                            const ContactEnds &ends) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    MotionCheck result;
    result.duration = primitive.getDuration();
    result.inputs = inputs_.check(primitive);
    result.workspaceExitTime = workspaceExitTime(primitive);
    result.boundsExitTime = boundsExitTime(primitive);
    result.collision = detector_->firstContact(primitive);
    if (result.collision.status == CollisionStatus::Contact && model_)
    {
        // a contact after leaving the workspace or the state bounds does not happen
        if (result.collision.contact.time < std::min(result.workspaceExitTime, result.boundsExitTime))
        {
            result.postCollision =
                postCollisionState(result.collision.contact.preContact, result.collision.contact.normal);
            result.survivable = result.postCollision.has_value();
        }
    }
    if (result.collision.status == CollisionStatus::Contact)  // the clearance up to the contact it arrives at
        result.clear = keepsClearanceUpTo(primitive, {ends.departure, result.collision.contact.normal},
                                          result.collision.contact.time);
    else
        result.clear = keepsClearanceUpTo(primitive, ends, primitive.getDuration());
    result.valid = result.inputs == InputFeasibility::Feasible && std::isinf(result.workspaceExitTime) &&
                   std::isinf(result.boundsExitTime) && result.collision.status == CollisionStatus::Free &&
                   result.clear;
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
        time = std::min({result.workspaceExitTime, result.boundsExitTime, result.duration});
        if (result.collision.status == CollisionStatus::Contact)
            time = std::min(time, result.collision.contact.time);
        else if (result.collision.status == CollisionStatus::Indeterminate)
            time = 0.0;
        if (!result.clear)
        {
            // where the vehicle first comes within the clearance of an obstacle
            const CollisionResult near = clearanceDetector_->firstContact(space_->primitive(s1, s2));
            time = std::min(time, near.status == CollisionStatus::Contact ? near.contact.time : 0.0);
        }
    }
    lastValid.second = result.duration > 0.0 ? time / result.duration : 0.0;
    if (lastValid.first != nullptr)
        space_->interpolate(s1, s2, lastValid.second, lastValid.first);
    return false;
}
