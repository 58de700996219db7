// RestitutionCollisionModel: the seed paper's restitution and tangential-impulse model (Eqs. 3, 4) in 3D.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_RESTITUTION_COLLISION_MODEL_
#define CIRRT_COLLISION_RESTITUTION_COLLISION_MODEL_

#include "cirrt/collision/CollisionModel.h"

#include <limits>

namespace cirrt
{
    /** \brief The collision model of the seed paper's test vehicle (Zha and Mueller, ICRA 2021, Sec. V-A),
        written for 3D vectors.

        With the outward unit normal \f$n\f$, the normal velocity \f$v_n = v \cdot n\f$ (negative when moving
        into the surface) and the tangential velocity \f$v_t = v - v_n n\f$:
        - the position is unchanged, \f$x^+ = x\f$;
        - the normal velocity is reversed and scaled by the coefficient of restitution,
          \f$v_n^+ = -e\, v_n\f$ (the paper's Eq. (3));
        - the tangential velocity is reduced, against its direction, by
          \f$\kappa (1 + e) \arctan(|v_t| / |v_n|)\, |v_n|\f$ (Eq. (4): the tangential impulse is proportional to
          the normal impulse and to the incidence angle), and never reversed: if the reduction exceeds
          \f$|v_t|\f$ the tangential velocity stops at zero;
        - the acceleration is zero, \f$\ddot{x}^+ = 0\f$ (the vehicle is assumed to resume hovering attitude).

        Impacts with a normal speed \f$|v_n|\f$ above the maximum impact speed are not survivable. A state
        that does not move into the surface (\f$v_n \ge 0\f$) receives no impulse and is returned unchanged.
        Defaults: e = 0.43, kappa = 0.20 and 6.5 m/s, the values identified for the paper's vehicle. */
    class RestitutionCollisionModel : public CollisionModel
    {
    public:
        /** \throws ompl::Exception unless 0 <= \e restitution <= 1, \e kappa >= 0 finite and
            \e maxImpactSpeed > 0 (infinity allowed: every impact survivable). */
        explicit RestitutionCollisionModel(double restitution = 0.43, double kappa = 0.20, double maxImpactSpeed = 6.5);

        /** \copydoc CollisionModel::postCollisionState()
            \throws ompl::Exception if \e normal is zero or not finite (it is normalised otherwise), or if the
            state is not finite. */
        std::optional<KinematicState> postCollisionState(const KinematicState &pre,
                                                         const Eigen::Vector3d &normal) const override;

        /** \brief True: the position is kept (x+ = x). */
        bool keepsPosition() const override
        {
            return true;
        }

        /** \brief Coefficient of restitution e. */
        double getRestitution() const
        {
            return e_;
        }

        /** \brief Tangential impulse constant kappa. */
        double getKappa() const
        {
            return kappa_;
        }

        /** \brief Largest survivable normal impact speed (m/s). */
        double getMaxImpactSpeed() const
        {
            return maxImpactSpeed_;
        }

    private:
        double e_;
        double kappa_;
        double maxImpactSpeed_;
    };
}  // namespace cirrt

#endif
