// ConvexObstacle: a box, sphere or convex hull obstacle; closest point, containment, support function.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_CONVEX_OBSTACLE_
#define CIRRT_COLLISION_CONVEX_OBSTACLE_

#include "cirrt/collision/Proximity.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace fcl
{
    template <typename S>
    class CollisionGeometry;
}

namespace cirrt
{
    /** \brief One convex obstacle: a box (centre, size, roll-pitch-yaw), a sphere, or the convex hull of a set
        of vertices. Non-convex obstacles are unions of these (seed paper, Sec. II-B).

        It answers the geometric questions of the rapid collision detector of Bucki and Mueller (IROS 2019):
        the closest point to a position (exact for boxes and spheres, FCL's GJK distance query for hulls),
        whether a position is inside the obstacle inflated by the vehicle radius, and the support function
        \f$h(n) = \max_{x \in O} n \cdot x\f$, which places an exact separating plane for any normal. A plain
        value type; its FCL geometry is shared and immutable, so copies are cheap and const methods are
        thread-safe. */
    class ConvexObstacle
    {
    public:
        /** \brief The kind of shape. */
        enum class Shape
        {
            Box,
            Sphere,
            Hull
        };

        /** \brief A box with centre \e center and edge lengths \e size, rotated by roll, pitch and yaw
            (radians, R = Rz(yaw) Ry(pitch) Rx(roll)). \throws ompl::Exception on non-positive or non-finite
            sizes or non-finite values. */
        static ConvexObstacle box(const std::string &name, const Eigen::Vector3d &center, const Eigen::Vector3d &size,
                                  const Eigen::Vector3d &rpy = Eigen::Vector3d::Zero());

        /** \brief A sphere. \throws ompl::Exception on a non-positive radius or non-finite values. */
        static ConvexObstacle sphere(const std::string &name, const Eigen::Vector3d &center, double radius);

        /** \brief The convex hull of \e vertices (computed with Qhull). \throws ompl::Exception with fewer than 4
            vertices, non-finite values, or when all vertices are coplanar. */
        static ConvexObstacle hull(const std::string &name, const std::vector<Eigen::Vector3d> &vertices);

        /** \brief The obstacle surface nearest to a position. */
        using Proximity = cirrt::Proximity;

        /** \brief The surface point nearest to \e x (exact for boxes and spheres, FCL's GJK for hulls outside,
            the nearest facet plane for hulls inside). */
        Proximity closestPoint(const Eigen::Vector3d &x) const;

        /** \brief True when \e x is strictly inside the obstacle inflated by \e radius. */
        bool contains(const Eigen::Vector3d &x, double radius) const
        {
            return closestPoint(x).distance < radius;
        }

        /** \brief The support function \f$h(n) = \max_{x \in O} n \cdot x\f$ (exact for every shape). */
        double support(const Eigen::Vector3d &n) const;

        /** \brief Axis-aligned bounding box of the obstacle. */
        const Eigen::AlignedBox3d &getBoundingBox() const
        {
            return aabb_;
        }

        Shape getShape() const
        {
            return shape_;
        }

        const std::string &getName() const
        {
            return name_;
        }

        /** \brief Centre (box and sphere) or centroid of the vertices (hull). */
        const Eigen::Vector3d &getCenter() const
        {
            return center_;
        }

        /** \brief Half edge lengths of a box; (r, r, r) for a sphere of radius r. */
        const Eigen::Vector3d &getHalfExtents() const
        {
            return half_;
        }

        /** \brief Rotation of a box (identity otherwise). */
        const Eigen::Matrix3d &getRotation() const
        {
            return rotation_;
        }

        /** \brief Vertices of the hull (the box corners for boxes; empty for spheres). */
        const std::vector<Eigen::Vector3d> &getVertices() const
        {
            return vertices_;
        }

        /** \brief Outward facet planes (n, offset) with n . x <= offset inside (hulls and boxes). */
        const std::vector<Eigen::Vector4d> &getPlanes() const
        {
            return planes_;
        }

        /** \brief Triangles of the hull, as indices into getVertices(), counter-clockwise seen from outside. */
        const std::vector<Eigen::Vector3i> &getTriangles() const
        {
            return triangles_;
        }

        /** \brief The FCL geometry of the obstacle, in world coordinates together with getFclTransform(). */
        const std::shared_ptr<fcl::CollisionGeometry<double>> &getFclGeometry() const
        {
            return geometry_;
        }

        /** \brief Placement of the FCL geometry in the world. */
        Eigen::Isometry3d getFclTransform() const;

    private:
        ConvexObstacle() = default;

        Shape shape_{Shape::Sphere};
        std::string name_;
        Eigen::Vector3d center_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d half_{Eigen::Vector3d::Zero()};
        Eigen::Matrix3d rotation_{Eigen::Matrix3d::Identity()};
        std::vector<Eigen::Vector3d> vertices_;
        std::vector<Eigen::Vector4d> planes_;
        std::vector<Eigen::Vector3i> triangles_;
        Eigen::AlignedBox3d aabb_;
        std::shared_ptr<fcl::CollisionGeometry<double>> geometry_;
    };
}  // namespace cirrt

#endif
