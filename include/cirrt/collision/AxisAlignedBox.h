// AxisAlignedBox: the compact box obstacle of voxel maps and unrotated boxes (closest point, support).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_AXIS_ALIGNED_BOX_
#define CIRRT_COLLISION_AXIS_ALIGNED_BOX_

#include "cirrt/collision/Proximity.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cirrt
{
    /** \brief An axis-aligned box obstacle stored compactly: its centre and half extents (48 bytes), no name, no
        vertices, no FCL object. The obstacle kind of voxel maps (every merged box of an OctoMap) and of the YAML
        boxes without a rotation; World keeps millions of them (seed paper, Sec. II-B: the obstacles of the rapid
        collision detector are convex; a box is the simplest).

        It answers the questions of the rapid collision detector exactly as ConvexObstacle::box() with no
        rotation does: the closest surface point (clamping to the half extents outside, the face of the smallest
        gap inside) and the support function \f$h(n) = n \cdot c + |n| \cdot e\f$ for centre c and half extents
        e, which places the separating plane for any normal. A plain value; every method is const. */
    class AxisAlignedBox
    {
    public:
        AxisAlignedBox() = default;

        /** \brief The box with centre \e center and half extents \e half (positive, finite: World checks). */
        AxisAlignedBox(const Eigen::Vector3d &center, const Eigen::Vector3d &half) : center_(center), half_(half)
        {
        }

        /** \brief The box between two corners: centre (min + max) / 2, half extents (max - min) / 2. */
        static AxisAlignedBox fromBounds(const Eigen::AlignedBox3d &box)
        {
            return {box.center(), box.sizes() / 2};
        }

        /** \brief The surface point nearest to \e x, its outward normal and the signed distance. */
        Proximity closestPoint(const Eigen::Vector3d &x) const
        {
            const Eigen::Vector3d q = x - center_;
            const Eigen::Vector3d gap = half_ - q.cwiseAbs();
            if (gap.minCoeff() < 0.0)
            {
                // outside: the nearest point clamps each coordinate to the box
                const Eigen::Vector3d outside = q - q.cwiseMax(-half_).cwiseMin(half_);
                const double d = outside.norm();
                return {x - outside, outside / d, d};
            }
            // inside or on the surface: the face of the smallest gap
            int axis = 0;
            gap.minCoeff(&axis);
            Eigen::Vector3d face = q;
            face[axis] = q[axis] >= 0.0 ? half_[axis] : -half_[axis];
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = q[axis] >= 0.0 ? 1.0 : -1.0;
            return {center_ + face, n, -gap[axis]};
        }

        /** \brief True when \e x is strictly inside the box inflated by \e radius (a ball of that radius around
            \e x meets the box). */
        bool contains(const Eigen::Vector3d &x, double radius) const
        {
            return closestPoint(x).distance < radius;
        }

        /** \brief The support function \f$h(n) = \max_{x \in B} n \cdot x = n \cdot c + |n| \cdot e\f$. */
        double support(const Eigen::Vector3d &n) const
        {
            return n.dot(center_) + n.cwiseAbs().dot(half_);
        }

        /** \brief The box as two corners: c - e and c + e. */
        Eigen::AlignedBox3d getBoundingBox() const
        {
            return {center_ - half_, center_ + half_};
        }

        const Eigen::Vector3d &getCenter() const
        {
            return center_;
        }

        const Eigen::Vector3d &getHalfExtents() const
        {
            return half_;
        }

    private:
        Eigen::Vector3d center_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d half_{Eigen::Vector3d::Zero()};
    };
}  // namespace cirrt

#endif
