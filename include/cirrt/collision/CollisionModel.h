// CollisionModel: the interface of the post-collision state s+ = CollisionModel(s) (seed paper Sec. III-A).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_COLLISION_MODEL_
#define CIRRT_COLLISION_COLLISION_MODEL_

#include "cirrt/primitive/KinematicState.h"

#include <memory>
#include <optional>

namespace cirrt
{
    /** \brief The function \f$s^+ = \mathrm{CollisionModel}(s)\f$ of the seed paper (Zha and Mueller, ICRA 2021,
        Sec. III-A): the state right after a collision, predicted from the state right before it and the
        surface hit.

        The model depends on the vehicle's design and the surface material, so it is an interface: the
        planner uses whatever model it is given. RestitutionCollisionModel is the paper's model of its
        tensegrity vehicle (Sec. V-A). Implementations must be thread-safe in postCollisionState(). */
    class CollisionModel
    {
    public:
        virtual ~CollisionModel() = default;

        /** \brief The post-collision state for a contact in state \e pre with a surface whose outward unit
            normal at the contact point is \e normal; empty when the vehicle does not survive the impact. */
        virtual std::optional<KinematicState> postCollisionState(const KinematicState &pre,
                                                                 const Eigen::Vector3d &normal) const = 0;

        /** \brief Whether the post-collision state always has the position of the pre-collision state (x+ = x).
            The planner's bounds on time (TimeBounds) hold only then; the default, false, switches them off for a
            model that does not say so. */
        virtual bool keepsPosition() const
        {
            return false;
        }
    };

    /** \brief Shared pointer to a constant collision model. */
    using CollisionModelPtr = std::shared_ptr<const CollisionModel>;
}  // namespace cirrt

#endif
