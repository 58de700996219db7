// MulticopterTrajectory: segments, contacts, states at a time, the check, and trajectories of other paths.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/MulticopterTrajectory.h"

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

namespace
{
    bool near(const cirrt::KinematicState &a, const cirrt::KinematicState &b, double tolerance)
    {
        return (a.position - b.position).norm() <= tolerance && (a.velocity - b.velocity).norm() <= tolerance &&
               (a.acceleration - b.acceleration).norm() <= tolerance;
    }

    /** A contact of a trajectory is one: the pre-collision position touches the named obstacle (within what
        the vehicle covers in twice the contact time tolerance), the vehicle moves into its surface, and the
        post-collision state is the collision model's. */
    bool realContact(const cirrt::MulticopterMotionValidator &validator, const cirrt::TrajectoryCollision &c)
    {
        const cirrt::RapidCollisionDetector &detector = validator.getDetector();
        const cirrt::World &world = *detector.getWorld();
        const std::optional<std::size_t> obstacle = world.findObstacle(c.obstacle);
        if (!obstacle)
            return false;
        const cirrt::Proximity closest = world.closestPoint(*obstacle, c.before.position);
        const double gap = closest.distance - detector.getVehicleRadius();
        const double reach = 2.0 * detector.getTimeTolerance() * c.before.velocity.norm() + 1e-6;
        if (!(gap >= -1e-6 && gap <= reach) || !(c.before.velocity.dot(c.normal) < 0.0))
            return false;
        if (validator.getCollisionModel())
        {
            // a real impact (the validator's minimum normal speed), with the model's post-collision state
            const std::optional<cirrt::KinematicState> after = validator.postCollisionState(c.before, c.normal);
            if (!after || !near(*after, c.after, 1e-9))
                return false;
        }
        return true;
    }

    void setState(ompl::base::State *state, const cirrt::KinematicState &k, double time)
    {
        auto *s = state->as<cirrt::MulticopterStateSpace::StateType>();
        s->setFromVectors(k.position, k.velocity, k.acceleration);
        s->setTime(time);
    }
}  // namespace

cirrt::MulticopterTrajectory::MulticopterTrajectory(const ompl::base::SpaceInformationPtr &si)
  : ompl::base::Path(si)
{
    if (dynamic_cast<const MulticopterStateSpace *>(si->getStateSpace().get()) == nullptr)
        throw ompl::Exception("MulticopterTrajectory: the state space must be a MulticopterStateSpace");
}

void cirrt::MulticopterTrajectory::append(double t0, const MinimumJerkPrimitive &primitive,
                                          const std::optional<TrajectoryCollision> &collision)
{
    if (!segments_.empty() && std::abs(t0 - segments_.back().t1()) > 1e-9 * std::max(1.0, std::abs(t0)))
        throw ompl::Exception("MulticopterTrajectory::append: segment starts at " + std::to_string(t0) +
                              " s, the trajectory ends at " + std::to_string(segments_.back().t1()) + " s");
    if (!(primitive.getDuration() > 0.0))
        throw ompl::Exception("MulticopterTrajectory::append: a segment needs a positive duration");
    TrajectorySegment segment{t0, primitive, collision.has_value(), collisions_.size()};
    if (collision)
        collisions_.push_back(*collision);
    segments_.push_back(segment);
}

double cirrt::MulticopterTrajectory::getStartTime() const
{
    return segments_.empty() ? 0.0 : segments_.front().t0;
}

double cirrt::MulticopterTrajectory::getEndTime() const
{
    return segments_.empty() ? 0.0 : segments_.back().t1();
}

double cirrt::MulticopterTrajectory::getDuration() const
{
    return getEndTime() - getStartTime();
}

double cirrt::MulticopterTrajectory::getJerkCost() const
{
    double cost = 0.0;
    for (const auto &s : segments_)
        cost += s.primitive.getCost();
    return cost;
}

std::size_t cirrt::MulticopterTrajectory::segmentAt(double t) const
{
    if (segments_.empty())
        throw ompl::Exception("MulticopterTrajectory: the trajectory is empty");
    // the first segment whose end is after t (the later one at a joint)
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                                     [](double time, const TrajectorySegment &s) { return time < s.t1(); });
    return it == segments_.end() ? segments_.size() - 1 : static_cast<std::size_t>(it - segments_.begin());
}

cirrt::KinematicState cirrt::MulticopterTrajectory::stateAt(double t) const
{
    const TrajectorySegment &s = segments_[segmentAt(t)];
    const double tau = std::clamp(t - s.t0, 0.0, s.primitive.getDuration());
    return s.primitive.stateAt(tau);
}

Eigen::Vector3d cirrt::MulticopterTrajectory::jerkAt(double t) const
{
    const TrajectorySegment &s = segments_[segmentAt(t)];
    return s.primitive.jerk(std::clamp(t - s.t0, 0.0, s.primitive.getDuration()));
}

double cirrt::MulticopterTrajectory::length() const
{
    return getDuration();
}

ompl::base::Cost cirrt::MulticopterTrajectory::cost(const ompl::base::OptimizationObjectivePtr &obj) const
{
    ompl::base::Cost total = obj->identityCost();
    ompl::base::State *a = si_->allocState(), *b = si_->allocState();
    for (const auto &s : segments_)
    {
        setState(a, s.primitive.stateAt(0.0), s.t0);
        setState(b, s.primitive.endState(), s.t1());
        total = obj->combineCosts(total, obj->motionCost(a, b));
    }
    si_->freeState(a);
    si_->freeState(b);
    return total;
}

bool cirrt::MulticopterTrajectory::check() const
{
    if (segments_.empty())
        return false;
    const auto *validator = dynamic_cast<const MulticopterMotionValidator *>(si_->getMotionValidator().get());
    for (std::size_t k = 0; k < segments_.size(); ++k)
    {
        const TrajectorySegment &s = segments_[k];
        if (k > 0)
        {
            const TrajectorySegment &previous = segments_[k - 1];
            const KinematicState joint = previous.endsInCollision ? collisions_[previous.collision].after
                                                                  : previous.primitive.endState();
            if (std::abs(s.t0 - previous.t1()) > 1e-9 || !near(joint, s.primitive.stateAt(0.0), 1e-6))
                return false;
        }
        if (s.endsInCollision && !near(collisions_[s.collision].before, s.primitive.endState(), 1e-6))
            return false;
        if (validator == nullptr)
            continue;  // no multicopter validator: only continuity can be checked
        if (s.endsInCollision && !realContact(*validator, collisions_[s.collision]))
            return false;
        ContactEnds ends;
        if (k > 0 && segments_[k - 1].endsInCollision)
            ends.departure = collisions_[segments_[k - 1].collision].normal;
        if (s.endsInCollision)
            ends.arrival = collisions_[s.collision].normal;
        const MotionCheck c = validator->check(s.primitive, ends);
        if (c.valid)
            continue;
        if (!c.clear)
            return false;
        // A segment that ends in collision may touch its obstacle only at its end, within the contact tolerance.
        if (!s.endsInCollision || c.inputs != InputFeasibility::Feasible || !std::isinf(c.workspaceExitTime) ||
            !std::isinf(c.boundsExitTime) || c.collision.status != CollisionStatus::Contact)
            return false;
        const double slack = 2.0 * validator->getDetector().getTimeTolerance();
        if (c.collision.contact.time < s.primitive.getDuration() - slack)
            return false;
    }
    return true;
}

void cirrt::MulticopterTrajectory::print(std::ostream &out) const
{
    out << "MulticopterTrajectory: " << segments_.size() << " segments, " << collisions_.size() << " contacts, "
        << getDuration() << " s, jerk cost " << getJerkCost() << "\n";
    for (const auto &s : segments_)
    {
        const KinematicState a = s.primitive.stateAt(0.0), b = s.primitive.endState();
        out << "  [" << s.t0 << ", " << s.t1() << "] s: p " << a.position.transpose() << " -> "
            << b.position.transpose() << (s.endsInCollision ? " (ends in collision with " +
                                                                  collisions_[s.collision].obstacle + ")"
                                                            : std::string())
            << "\n";
    }
}

ompl::geometric::PathGeometric cirrt::MulticopterTrajectory::toPathGeometric(double step) const
{
    if (!(step > 0.0) || !std::isfinite(step))
        throw ompl::Exception("MulticopterTrajectory::toPathGeometric: the step must be positive, got " +
                              std::to_string(step));
    ompl::geometric::PathGeometric path(si_);
    ompl::base::State *state = si_->allocState();
    for (const auto &s : segments_)
    {
        const double T = s.primitive.getDuration();
        const auto n = static_cast<std::size_t>(std::ceil(T / step));
        for (std::size_t i = 0; i <= n; ++i)
        {
            const double tau = std::min(T, static_cast<double>(i) * step);
            setState(state, s.primitive.stateAt(tau), s.t0 + tau);
            path.append(state);
        }
    }
    si_->freeState(state);
    return path;
}

std::shared_ptr<cirrt::MulticopterTrajectory>
cirrt::MulticopterTrajectory::fromPathGeometric(const ompl::geometric::PathGeometric &path)
{
    auto trajectory = std::make_shared<MulticopterTrajectory>(path.getSpaceInformation());
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const auto *a = path.getState(i)->as<MulticopterStateSpace::StateType>();
        const auto *b = path.getState(i + 1)->as<MulticopterStateSpace::StateType>();
        const double T = b->getTime() - a->getTime();
        if (!(T > 0.0))
            continue;
        trajectory->append(a->getTime(), MinimumJerkPrimitive(a->position3(), a->velocity3(), a->acceleration3(),
                                                              b->position3(), b->velocity3(), b->acceleration3(), T));
    }
    return trajectory;
}

std::shared_ptr<const cirrt::MulticopterTrajectory>
cirrt::MulticopterTrajectory::fromPath(const ompl::base::PathPtr &path)
{
    if (auto trajectory = std::dynamic_pointer_cast<const MulticopterTrajectory>(path))
        return trajectory;
    if (const auto *geometric = dynamic_cast<const ompl::geometric::PathGeometric *>(path.get()))
        return fromPathGeometric(*geometric);
    if (const auto *controls = dynamic_cast<const ompl::control::PathControl *>(path.get()))
        return fromPathGeometric(controls->asGeometric());
    return nullptr;
}

std::shared_ptr<cirrt::MulticopterTrajectory> cirrt::MulticopterTrajectory::fromChain(
    const ompl::base::SpaceInformationPtr &si, const std::vector<Waypoint> &chain, const World &world)
{
    auto trajectory = std::make_shared<MulticopterTrajectory>(si);
    for (std::size_t k = 1; k < chain.size(); ++k)
    {
        const Waypoint &w = chain[k];
        std::optional<TrajectoryCollision> collision;
        if (w.collision)
            collision =
                TrajectoryCollision{w.time, w.point, w.normal, w.state, w.post, world.getObstacleName(w.obstacle)};
        trajectory->append(chain[k - 1].time, segmentOf(chain, k), collision);
    }
    return trajectory;
}
