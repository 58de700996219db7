// MotionCheck and MulticopterMotionValidator: OMPL motion checks of primitives (inputs, bounds, contacts).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_MULTICOPTER_MOTION_VALIDATOR_
#define CIRRT_COLLISION_MULTICOPTER_MOTION_VALIDATOR_

#include "cirrt/collision/CollisionModel.h"
#include "cirrt/collision/ContactRules.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/primitive/InputFeasibilityChecker.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <limits>
#include <memory>
#include <optional>

namespace cirrt
{
    /** \brief Everything a motion check found out (MulticopterMotionValidator::check()). */
    struct MotionCheck
    {
        /** \brief Input-feasible, inside the workspace and the state bounds, collision-free and keeping the
            clearance. */
        bool valid{false};
        /** \brief Duration of the primitive (t2 - t1); not positive means no motion exists. */
        double duration{0.0};
        /** \brief Verdict of the input feasibility test. */
        InputFeasibility inputs{InputFeasibility::Indeterminate};
        /** \brief Primitive time at which the vehicle first leaves the workspace (infinity if never). */
        double workspaceExitTime{std::numeric_limits<double>::infinity()};
        /** \brief Primitive time at which the state first leaves the state space's bounds of position, velocity
            or acceleration (infinity if never). */
        double boundsExitTime{std::numeric_limits<double>::infinity()};
        /** \brief First contact with an obstacle. */
        CollisionResult collision;
        /** \brief Whether the primitive keeps the clearance of the contact rules up to its first contact
            (MulticopterMotionValidator::keepsClearance(), with that contact as the arrival). */
        bool clear{true};
        /** \brief The post-collision state for a contact (MulticopterMotionValidator::postCollisionState(): empty
            when there is no contact, no model, the contact strikes slower than the contact rules' minimum normal
            speed, or the impact is not survivable). */
        std::optional<KinematicState> postCollision;
        /** \brief True when there is a contact, it is a real impact (ContactRules::minNormalSpeed) and the model
            says the vehicle survives it. */
        bool survivable{false};
    };

    /** \brief The OMPL motion validator of the multicopter state space: a motion from s1 to s2 is the
        minimum-jerk primitive between them (duration t2 - t1), valid when it is input-feasible
        (InputFeasibilityChecker), stays inside the world's workspace box (shrunk by the vehicle radius), keeps every
        state inside the state space's bounds (position, velocity and acceleration per axis, checked exactly from
        the polynomials: the same bounds the state validity checker enforces), and is collision-free
        (RapidCollisionDetector) and keeps the clearance of its ContactRules (keepsClearance()). Indeterminate
        verdicts count as invalid. Of contacts, it admits only real impacts (postCollisionState()).

        checkMotion(s1, s2, lastValid) reports, as OMPL documents, the last valid state and its fraction of the
        duration: the pre-contact state at a contact (seed paper, Sec. II-B), the state where the vehicle
        leaves the workspace or the state bounds or first comes within the clearance of an obstacle, or s1 when the
        inputs are infeasible (the test does not say where).
       check() returns all of it, with the post-collision state of the collision model, which is what the
       collision-inclusive planner needs (Sec. III-C). */
    class MulticopterMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \throws ompl::Exception unless the space is a MulticopterStateSpace and a detector is given, and the
            rules' minimum normal speed and clearance are finite and >= 0. */
        MulticopterMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const RapidCollisionDetector> detector,
                                   InputFeasibilityChecker inputs, CollisionModelPtr collisionModel = nullptr,
                                   ContactRules rules = {});

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief The full check of the motion from \e s1 to \e s2. */
        MotionCheck check(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief The full check of a primitive, one segment of a trajectory with the contacts \e ends at its ends
            (a first contact the detector finds is its arrival). */
        MotionCheck check(const MinimumJerkPrimitive &primitive, const ContactEnds &ends = {}) const;

        /** \brief Whether the primitive is valid (as check().valid), stopping at the first test that fails: inputs,
            then state bounds, then workspace, then collisions, then the clearance. What planners call per candidate:
            a primitive into a collision node (its pre-contact state, just outside the obstacle) names the contact's
            normal as \e ends.arrival, one out of a collision node the departure. */
        bool isValid(const MinimumJerkPrimitive &primitive, const ContactEnds &ends = {}) const;

        /** \brief The state right after a contact with outward surface normal \e normal in state \e pre: the
            collision model's, or empty when there is no model, the model says the impact is not survivable, or it
            is not a real impact: its normal speed \f$-v \cdot n\f$ (n normalised) below the rules' minimum. What
            every contact a plan contains passes (the planner's collision nodes, the refiners, the trajectory check).
            \throws ompl::Exception as the model does (a zero normal). */
        std::optional<KinematicState> postCollisionState(const KinematicState &pre, const Eigen::Vector3d &normal) const;

        /** \brief Whether the primitive, one segment of a trajectory, stays at least the rules' clearance away from
            every obstacle (the detector's test with the vehicle radius grown by the clearance), except from the wall
            of a contact at its ends while it is near it: after a departure with outward normal \f$n_0\f$ until
            the vehicle is first the clearance away from the plane it left, \f$n_0 \cdot (p(t) - p(0)) \ge c\f$,
            and before an arrival with normal \f$n_1\f$ after it is last that far from the plane it strikes,
            \f$n_1 \cdot (p(t) - p(T)) \ge c\f$ (roots of quintics: exact), the obstacles behind that wall's
            surface plane (the wall, and the voxels beside it) may come closer; every other obstacle may not. So a
            pass within the clearance of an obstacle it does not strike in that segment is refused, and so is a
            graze. True when the clearance is 0. */
        bool keepsClearance(const MinimumJerkPrimitive &primitive, const ContactEnds &ends = {}) const;

        /** \brief The contact rules (minimum normal speed and clearance). */
        const ContactRules &getContactRules() const
        {
            return rules_;
        }

        /** \brief Whether every state of the primitive satisfies the state space's bounds and stays in the
            workspace (the test of boundsExitTime() and workspaceExitTime() without the exit time: faster). */
        bool staysInBounds(const MinimumJerkPrimitive &primitive) const;

        /** \brief The primitive time at which the vehicle first leaves the workspace, or infinity. */
        double workspaceExitTime(const MinimumJerkPrimitive &primitive) const;

        /** \brief The primitive time at which the state first leaves the state space's bounds of position,
            velocity or acceleration, or infinity. */
        double boundsExitTime(const MinimumJerkPrimitive &primitive) const;

        const RapidCollisionDetector &getDetector() const
        {
            return *detector_;
        }

        const InputFeasibilityChecker &getInputFeasibilityChecker() const
        {
            return inputs_;
        }

        /** \brief The collision model (may be null). */
        const CollisionModelPtr &getCollisionModel() const
        {
            return model_;
        }

        std::shared_ptr<const RapidCollisionDetector> getDetectorPtr() const
        {
            return detector_;
        }

        /** \brief Number of motions checked (thread-safe, unlike OMPL's valid and invalid counts). */
        std::uint64_t getCheckCount() const
        {
            return checks_.load(std::memory_order_relaxed);
        }

    private:
        /** keepsClearance() of the section [0, \e end], with the arrival (if any) at \e end. */
        bool keepsClearanceUpTo(const MinimumJerkPrimitive &primitive, const ContactEnds &ends, double end) const;

        const MulticopterStateSpace *space_;
        std::shared_ptr<const RapidCollisionDetector> detector_;
        InputFeasibilityChecker inputs_;
        CollisionModelPtr model_;
        ContactRules rules_;
        /** The detector with the vehicle radius grown by the clearance (null when it is 0). */
        std::shared_ptr<const RapidCollisionDetector> clearanceDetector_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };
}  // namespace cirrt

#endif
