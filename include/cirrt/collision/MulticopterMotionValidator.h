// MotionCheck and MulticopterMotionValidator: OMPL motion checks of primitives (inputs, bounds, contacts).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_MULTICOPTER_MOTION_VALIDATOR_
#define CIRRT_COLLISION_MULTICOPTER_MOTION_VALIDATOR_

#include "cirrt/collision/CollisionModel.h"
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
        /** \brief Input-feasible, inside the workspace and the state bounds, and collision-free. */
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
        /** \brief The collision model's post-collision state for a contact (empty when there is no contact,
            no model, or the impact is not survivable). */
        std::optional<KinematicState> postCollision;
        /** \brief True when there is a contact and the model says the vehicle survives it. */
        bool survivable{false};
    };

    /** \brief The OMPL motion validator of the multicopter state space: a motion from s1 to s2 is the
        minimum-jerk primitive between them (duration t2 - t1), valid when it is input-feasible
        (InputFeasibilityChecker), stays inside the world's workspace box (shrunk by the vehicle radius), keeps every
        state inside the state space's bounds (position, velocity and acceleration per axis, checked exactly from
        the polynomials: the same bounds the state validity checker enforces), and is collision-free
        (RapidCollisionDetector). Indeterminate verdicts count as invalid.

        checkMotion(s1, s2, lastValid) reports, as OMPL documents, the last valid state and its fraction of the
        duration: the pre-contact state at a contact (seed paper, Sec. II-B), the state where the vehicle
        leaves the workspace or the state bounds, or s1 when the inputs are infeasible (the test does not say where).
       check() returns all of it, with the post-collision state of the collision model, which is what the
       collision-inclusive planner needs (Sec. III-C). */
    class MulticopterMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \throws ompl::Exception unless the space is a MulticopterStateSpace and a detector is given. */
        MulticopterMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const RapidCollisionDetector> detector,
                                   InputFeasibilityChecker inputs, CollisionModelPtr collisionModel = nullptr);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief The full check of the motion from \e s1 to \e s2. */
        MotionCheck check(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief The full check of a primitive. */
        MotionCheck check(const MinimumJerkPrimitive &primitive) const;

        /** \brief Whether the primitive is valid (as check().valid), stopping at the first test that fails: inputs,
            then state bounds, then workspace, then collisions. What planners call per candidate. */
        bool isValid(const MinimumJerkPrimitive &primitive) const;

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
        const MulticopterStateSpace *space_;
        std::shared_ptr<const RapidCollisionDetector> detector_;
        InputFeasibilityChecker inputs_;
        CollisionModelPtr model_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };
}  // namespace cirrt

#endif
