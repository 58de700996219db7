// ContactRules and ContactEnds: which contacts a plan may contain and how close it may pass without one.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_CONTACT_RULES_
#define CIRRT_COLLISION_CONTACT_RULES_

#include <Eigen/Core>

#include <optional>

namespace cirrt
{
    /** \brief What makes a planned contact a real impact, and how far a trajectory stays from what it does not hit.

        The seed paper's collision model sets the acceleration to zero after a contact because an impact's torque
        leaves the attitude unknown (Zha and Mueller, ICRA 2021, Sec. V-A). A touch at a low normal speed has no such
        torque: planned, it would buy an instantaneous attitude change that no vehicle flies, and its contact time is
        as uncertain as the tracking error divided by the normal speed. So a planned contact must strike with a
        normal speed \f$-v \cdot n\f$ of at least minNormalSpeed, and a segment of a trajectory may not come closer
        than clearance to an obstacle except where it departs from or arrives at a contact (see
        MulticopterMotionValidator::keepsClearance()). Both 0 (the defaults here) give the paper's rules; the problem
        files' defaults are 1 m/s and 0.05 m (`collision.min_normal_speed`, `vehicle.clearance`). */
    struct ContactRules
    {
        /** \brief Smallest normal speed of a planned contact (m/s); >= 0, finite. */
        double minNormalSpeed{0.0};
        /** \brief Smallest distance between the vehicle's sphere and an obstacle away from contacts (m); >= 0,
            finite. */
        double clearance{0.0};
    };

    /** \brief The contacts at the ends of one segment of a trajectory: the outward surface normal of the contact it
        departs from (the segment starts at a collision node's post-collision state) and of the one it strikes at
        its end. Near them, and only there, the segment may come closer than the clearance. */
    struct ContactEnds
    {
        std::optional<Eigen::Vector3d> departure;
        std::optional<Eigen::Vector3d> arrival;
    };
}  // namespace cirrt

#endif
