// ConvexObstacle's box, sphere and Qhull hull construction, closest point (exact or GJK) and support.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/ConvexObstacle.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/util/Exception.h>

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <sstream>

namespace
{
    bool finite(const Eigen::Vector3d &v)
    {
        return v.allFinite();
    }

    std::string str(const Eigen::Vector3d &v)
    {
        std::ostringstream s;
        s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
        return s.str();
    }

    /** The closest point of triangle (a, b, c) to x (Ericson, Real-Time Collision Detection, Sec. 5.1.5). */
    Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                      const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
        const double d1 = ab.dot(ax), d2 = ac.dot(ax);
        if (d1 <= 0 && d2 <= 0)
            return a;
        const Eigen::Vector3d bx = x - b;
        const double d3 = ab.dot(bx), d4 = ac.dot(bx);
        if (d3 >= 0 && d4 <= d3)
            return b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
            return a + ab * (d1 / (d1 - d3));
        const Eigen::Vector3d cx = x - c;
        const double d5 = ab.dot(cx), d6 = ac.dot(cx);
        if (d6 >= 0 && d5 <= d6)
            return c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
            return a + ac * (d2 / (d2 - d6));
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
            return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
        const double denom = 1.0 / (va + vb + vc);
        return a + ab * (vb * denom) + ac * (vc * denom);
    }

    [[noreturn]] void fail(const std::string &name, const std::string &what)
    {
        throw ompl::Exception("obstacle '" + name + "': " + what);
    }
}  // namespace

cirrt::ConvexObstacle cirrt::ConvexObstacle::box(const std::string &name, const Eigen::Vector3d &center,
                                                 const Eigen::Vector3d &size, const Eigen::Vector3d &rpy)
{
    if (!finite(center))
        fail(name, "box center must be finite, got " + str(center));
    if (!finite(size) || !(size.minCoeff() > 0.0))
        fail(name, "box size must be positive and finite, got " + str(size));
    if (!finite(rpy))
        fail(name, "box rpy must be finite, got " + str(rpy));
    ConvexObstacle o;
    o.shape_ = Shape::Box;
    o.name_ = name;
    o.center_ = center;
    o.half_ = size / 2;
    o.rotation_ =
        (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    for (int i = 0; i < 8; ++i)
    {
        const Eigen::Vector3d corner((i & 1) ? o.half_[0] : -o.half_[0], (i & 2) ? o.half_[1] : -o.half_[1],
                                     (i & 4) ? o.half_[2] : -o.half_[2]);
        o.vertices_.push_back(center + o.rotation_ * corner);
        o.aabb_.extend(o.vertices_.back());
    }
    for (int i = 0; i < 3; ++i)
        for (double s : {-1.0, 1.0})
        {
            const Eigen::Vector3d n = s * o.rotation_.col(i);
            o.planes_.emplace_back(n[0], n[1], n[2], n.dot(center) + o.half_[i]);
        }
    o.geometry_ = std::make_shared<fcl::Boxd>(size);
    return o;
}

cirrt::ConvexObstacle cirrt::ConvexObstacle::sphere(const std::string &name, const Eigen::Vector3d &center,
                                                    double radius)
{
    if (!finite(center))
        fail(name, "sphere center must be finite, got " + str(center));
    if (!(radius > 0.0) || !std::isfinite(radius))
        fail(name, "sphere radius must be positive and finite, got " + std::to_string(radius));
    ConvexObstacle o;
    o.shape_ = Shape::Sphere;
    o.name_ = name;
    o.center_ = center;
    o.half_ = Eigen::Vector3d::Constant(radius);
    o.aabb_ = Eigen::AlignedBox3d(center - o.half_, center + o.half_);
    o.geometry_ = std::make_shared<fcl::Sphered>(radius);
    return o;
}

cirrt::ConvexObstacle cirrt::ConvexObstacle::hull(const std::string &name, const std::vector<Eigen::Vector3d> &vertices)
{
    if (vertices.size() < 4)
        fail(name, "a convex hull needs at least 4 non-coplanar vertices, got " + std::to_string(vertices.size()));
    std::vector<coordT> points;
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
        if (!finite(vertices[i]))
            fail(name, "vertex " + std::to_string(i) + " must be finite, got " + str(vertices[i]));
        points.insert(points.end(), {vertices[i][0], vertices[i][1], vertices[i][2]});
    }

    // Qhull, reentrant C API; its messages go to a memory buffer that becomes the exception text.
    char *message = nullptr;
    std::size_t messageSize = 0;
    FILE *errors = open_memstream(&message, &messageSize);
    if (errors == nullptr)
        fail(name, "cannot open a buffer for Qhull's messages");
    qhT qhStorage;
    qhT *qh = &qhStorage;
    qh_zero(qh, errors);
    char options[] = "qhull Qt";
    const int exitCode =
        qh_new_qhull(qh, 3, static_cast<int>(vertices.size()), points.data(), False, options, nullptr, errors);
    ConvexObstacle o;
    // Qhull's memory is released below however the facet loop ends (it only allocates through std::vector).
    bool copied = exitCode == 0;
    if (exitCode == 0)
        try
        {
            std::vector<int> remap(vertices.size(), -1);
            facetT *facet;
            vertexT *vertex, **vertexp;
            FORALLfacets
            {
                const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
                o.planes_.emplace_back(n[0], n[1], n[2], -facet->offset);
                int corner[3], k = 0;
                FOREACHvertex_(facet->vertices)
                {
                    const int id = qh_pointid(qh, vertex->point);
                    if (remap[id] < 0)
                    {
                        remap[id] = static_cast<int>(o.vertices_.size());
                        o.vertices_.push_back(vertices[id]);
                    }
                    if (k < 3)
                        corner[k++] = remap[id];
                }
                Eigen::Vector3i t(corner[0], corner[1], corner[2]);
                const Eigen::Vector3d e1 = o.vertices_[t[1]] - o.vertices_[t[0]];
                const Eigen::Vector3d e2 = o.vertices_[t[2]] - o.vertices_[t[0]];
                if (e1.cross(e2).dot(n) < 0.0)
                    std::swap(t[1], t[2]);
                o.triangles_.push_back(t);
            }
        }
        catch (const std::bad_alloc &)
        {
            copied = false;
        }
    qh_freeqhull(qh, !qh_ALL);
    int currentLong, totalLong;
    qh_memfreeshort(qh, &currentLong, &totalLong);
    std::fclose(errors);
    const std::string qhullMessage = message ? message : "";
    std::free(message);
    if (exitCode == 0 && !copied)
        throw std::bad_alloc();
    if (exitCode != 0)
        fail(name, "the vertices do not span a 3D convex hull (fewer than 4 non-coplanar vertices?): " +
                       qhullMessage.substr(0, qhullMessage.find('\n')));

    o.shape_ = Shape::Hull;
    o.name_ = name;
    for (const auto &v : o.vertices_)
    {
        o.center_ += v;
        o.aabb_.extend(v);
    }
    o.center_ /= static_cast<double>(o.vertices_.size());
    o.half_ = o.aabb_.sizes() / 2;
    auto fclVertices = std::make_shared<std::vector<fcl::Vector3d>>(o.vertices_.begin(), o.vertices_.end());
    auto faces = std::make_shared<std::vector<int>>();
    for (const auto &t : o.triangles_)
        faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    o.geometry_ = std::make_shared<fcl::Convexd>(fclVertices, static_cast<int>(o.triangles_.size()), faces);
    return o;
}

Eigen::Isometry3d cirrt::ConvexObstacle::getFclTransform() const
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    if (shape_ != Shape::Hull)  // hull vertices are in world coordinates
    {
        tf.linear() = rotation_;
        tf.translation() = center_;
    }
    return tf;
}

cirrt::ConvexObstacle::Proximity cirrt::ConvexObstacle::closestPoint(const Eigen::Vector3d &x) const
{
    switch (shape_)
    {
        case Shape::Box:
        {
            // In box coordinates the nearest outside point clamps each coordinate to the half extents; from
            // inside (or on the surface) the nearest face is that of the smallest gap h_i - |q_i|.
            const Eigen::Vector3d q = rotation_.transpose() * (x - center_);
            const Eigen::Vector3d gap = half_ - q.cwiseAbs();
            if (gap.minCoeff() < 0.0)
            {
                const Eigen::Vector3d outside = q - q.cwiseMax(-half_).cwiseMin(half_);  // in box coordinates
                const double d = outside.norm();
                return {x - rotation_ * outside, rotation_ * (outside / d), d};
            }
            int axis = 0;
            gap.minCoeff(&axis);
            Eigen::Vector3d face = q;
            face[axis] = q[axis] >= 0.0 ? half_[axis] : -half_[axis];
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = q[axis] >= 0.0 ? 1.0 : -1.0;
            return {center_ + rotation_ * face, rotation_ * n, -gap[axis]};
        }
        case Shape::Sphere:
        {
            const Eigen::Vector3d d = x - center_;
            const double r = d.norm();
            const Eigen::Vector3d n = r > 0.0 ? Eigen::Vector3d(d / r) : Eigen::Vector3d::UnitZ();
            return {center_ + half_[0] * n, n, r - half_[0]};
        }
        case Shape::Hull:
        default:
        {
            // Inside (or on the surface): the nearest facet plane, which is the nearest surface.
            int nearest = 0;
            double value = -std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < planes_.size(); ++i)
            {
                const double v = planes_[i].head<3>().dot(x) - planes_[i][3];
                if (v > value)
                {
                    value = v;
                    nearest = static_cast<int>(i);
                }
            }
            const Eigen::Vector3d facetNormal = planes_[nearest].head<3>();
            if (value <= 0.0)
                return {x - value * facetNormal, facetNormal, value};
            // Outside: FCL's GJK distance between the hull and the point (a sphere of radius 0).
            const fcl::Sphered point(0.0);
            fcl::DistanceRequestd request;
            request.enable_nearest_points = true;
            request.enable_signed_distance = false;
            fcl::DistanceResultd result;
            fcl::Transform3d pointPose = fcl::Transform3d::Identity();
            pointPose.translation() = x;
            fcl::distance(geometry_.get(), fcl::Transform3d::Identity(), &point, pointPose, request, result);
            Eigen::Vector3d c = result.nearest_points[0];
            double d = (x - c).norm();
            // GJK is iterative and can stop short. The true closest point c maximises n . y over the hull for
            // n = (x - c) / |x - c| (so n . c = h(n)); where that fails, search the triangles exactly.
            const double scale = 1.0 + aabb_.sizes().norm() + d;
            if (!(d > 0.0) || std::abs(support((x - c) / d) - (x - c).dot(c) / d) > 1e-9 * scale)
            {
                d = std::numeric_limits<double>::infinity();
                for (const auto &t : triangles_)
                {
                    const Eigen::Vector3d q = closestOnTriangle(x, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
                    const double dq = (x - q).norm();
                    if (dq < d)
                    {
                        d = dq;
                        c = q;
                    }
                }
            }
            if (d > 0.0)
                return {c, (x - c) / d, d};
            return {x, facetNormal, 0.0};
        }
    }
}

double cirrt::ConvexObstacle::support(const Eigen::Vector3d &n) const
{
    switch (shape_)
    {
        case Shape::Box:
            return n.dot(center_) + (rotation_.transpose() * n).cwiseAbs().dot(half_);
        case Shape::Sphere:
            return n.dot(center_) + half_[0] * n.norm();
        case Shape::Hull:
        default:
        {
            double h = -std::numeric_limits<double>::infinity();
            for (const auto &v : vertices_)
                h = std::max(h, n.dot(v));
            return h;
        }
    }
}
