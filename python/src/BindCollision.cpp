// bindCollision(): the nanobind bindings of the collision layer.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt.World, cirrt.RapidCollisionDetector (with cirrt.Contact) and cirrt.RestitutionCollisionModel
// (include/cirrt/collision/).

#include "Bindings.h"
#include "Conversions.h"

#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/collision/World.h"

#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace nanobind::literals;

namespace cirrt_python
{
    namespace
    {
        /** The world's obstacles as dicts, as cirrt_plan's plan file lists them. */
        nb::dict obstacleDict(const cirrt::ConvexObstacle &o)
        {
            nb::dict d;
            d["name"] = o.getName();
            switch (o.getShape())
            {
                case cirrt::ConvexObstacle::Shape::Box:
                {
                    d["type"] = "box";
                    d["center"] = toArray(o.getCenter());
                    d["size"] = toArray(Eigen::Vector3d(2.0 * o.getHalfExtents()));
                    std::vector<double> r(9);
                    for (int i = 0; i < 3; ++i)
                        for (int j = 0; j < 3; ++j)
                            r[3 * i + j] = o.getRotation()(i, j);
                    d["rotation"] = toArray(std::move(r), {3, 3});
                    break;
                }
                case cirrt::ConvexObstacle::Shape::Sphere:
                    d["type"] = "sphere";
                    d["center"] = toArray(o.getCenter());
                    d["radius"] = o.getHalfExtents().x();
                    break;
                case cirrt::ConvexObstacle::Shape::Hull:
                    d["type"] = "convex";
                    d["vertices"] = toArray(o.getVertices());
                    break;
            }
            return d;
        }
    }  // namespace

    void bindCollision(nb::module_ &m)
    {
        nb::class_<cirrt::World>(m, "World", nb::dynamic_attr(),
                                 "The obstacles a multicopter flies among (convex boxes, spheres and hulls, and "
                                 "OctoMap occupancy maps as merged boxes) and an optional workspace box. Boxes that are "
                                 "not rotated are stored compactly; queries go through a bounding-volume hierarchy "
                                 "of all of them. A world is built, then read: once "
                                 "a RapidCollisionDetector holds it, or it is a Problem's, it cannot change.")
            .def(nb::init<>(), "An empty world.")
            .def_static("load", &cirrt::World::load, "path"_a,
                        "Read a world file: YAML (README 'World files') or an OctoMap (.bt, .ot). Raises "
                        "ValueError naming the file, the obstacle and the key.")
            .def_static("parse", &cirrt::World::parse, "text"_a, "name"_a = "<string>",
                        "Read a world from YAML text; name names it in error messages.")
            .def(
                "add_box",
                [](cirrt::World &w, const nb::handle &center, const nb::handle &size, const nb::handle &rpy,
                   const std::string &name)
                {
                    requireMutable(w);
                    const Eigen::Vector3d c = toVector(center, "center"), e = toVector(size, "size"),
                                          r = toVector(rpy, "rpy");
                    // checked as every box is, then kept compact when it is not rotated (as in world files)
                    cirrt::ConvexObstacle box = cirrt::ConvexObstacle::box(
                        name.empty() ? "obstacle_" + std::to_string(w.getObstacleCount()) : name, c, e, r);
                    if (r.isZero(0.0))
                        return w.addBox(cirrt::AxisAlignedBox(c, e / 2), name);
                    return w.addObstacle(std::move(box));
                },
                "center"_a, "size"_a, "rpy"_a = nb::make_tuple(0.0, 0.0, 0.0), "name"_a = "",
                nb::sig("def add_box(self, center: numpy.typing.ArrayLike, size: numpy.typing.ArrayLike, rpy: numpy.typing.ArrayLike = (0.0, 0.0, 0.0), name: str = '') -> int"),
                "Add a box (edge lengths size, rotated by roll, pitch, yaw); returns its index.")
            .def(
                "add_sphere",
                [](cirrt::World &w, const nb::handle &center, double radius, const std::string &name)
                {
                    requireMutable(w);
                    return w.addObstacle(cirrt::ConvexObstacle::sphere(
                        name.empty() ? "obstacle_" + std::to_string(w.getObstacleCount()) : name,
                        toVector(center, "center"), radius));
                },
                "center"_a, "radius"_a, "name"_a = "",
                nb::sig("def add_sphere(self, center: numpy.typing.ArrayLike, radius: float, name: str = '') -> int"), "Add a sphere; returns its index.")
            .def(
                "add_convex",
                [](cirrt::World &w, const nb::handle &vertices, const std::string &name)
                {
                    requireMutable(w);
                    return w.addObstacle(cirrt::ConvexObstacle::hull(
                        name.empty() ? "obstacle_" + std::to_string(w.getObstacleCount()) : name,
                        toVectors(vertices, "vertices")));
                },
                "vertices"_a, "name"_a = "",
                nb::sig("def add_convex(self, vertices: numpy.typing.ArrayLike, name: str = '') -> int"),
                "Add the convex hull of an (N, 3) array of vertices (N >= 4, not coplanar); returns its index.")
            .def(
                "set_bounds",
                [](cirrt::World &w, const nb::handle &low, const nb::handle &high)
                {
                    requireMutable(w);
                    w.setBounds(Eigen::AlignedBox3d(toVector(low, "low"), toVector(high, "high")));
                },
                "low"_a, "high"_a,
                nb::sig("def set_bounds(self, low: numpy.typing.ArrayLike, high: numpy.typing.ArrayLike) -> None"), "Set the workspace box.")
            .def_prop_ro(
                "bounds",
                [](const cirrt::World &w) -> nb::object
                {
                    if (!w.getBounds())
                        return nb::none();
                    return nb::make_tuple(toArray(Eigen::Vector3d(w.getBounds()->min())),
                                          toArray(Eigen::Vector3d(w.getBounds()->max())));
                },
                "The workspace box as (low, high) arrays, or None.", nb::rv_policy::move)
            .def("__len__", &cirrt::World::getObstacleCount, "The number of obstacles.")
            .def_prop_ro(
                "obstacles",
                [](const cirrt::World &w)
                {
                    nb::list list;
                    for (std::size_t i = 0; i < w.getObstacleCount(); ++i)
                        list.append(obstacleDict(w.getObstacle(i)));
                    return list;
                },
                "The obstacles as dicts: name, type ('box', 'sphere', 'convex') and the shape's values.")
            .def(
                "obstacle_name", [](const cirrt::World &w, long long i)
                {
                    if (i < 0 || static_cast<unsigned long long>(i) >= w.getObstacleCount())
                        throw nb::index_error(("obstacle index " + std::to_string(i) + " out of range (" +
                                               std::to_string(w.getObstacleCount()) + " obstacles)")
                                                  .c_str());
                    return w.getObstacleName(static_cast<std::size_t>(i));
                },
                "index"_a, "The name of obstacle index.");

        nb::class_<cirrt::Contact>(m, "Contact", "The first contact of a primitive with the obstacles.")
            .def_ro("time", &cirrt::Contact::time,
                    "Contact time t_c (s): at most the time tolerance before the true first contact, never after it.")
            .def_ro("obstacle", &cirrt::Contact::obstacle, "Index of the obstacle hit (World.obstacle_name()).")
            .def_prop_ro(
                "point", [](const cirrt::Contact &c) { return toArray(c.point); },
                "The obstacle surface point closest to the vehicle at t_c.", nb::rv_policy::move)
            .def_prop_ro(
                "normal", [](const cirrt::Contact &c) { return toArray(c.normal); },
                "Outward unit surface normal there.", nb::rv_policy::move)
            .def_ro("state", &cirrt::Contact::preContact, "The primitive's state at t_c.")
            .def("__repr__", [](const cirrt::Contact &c)
                 { return "Contact(time=" + std::to_string(c.time) + ", obstacle=" + std::to_string(c.obstacle) + ")"; });

        nb::class_<cirrt::RapidCollisionDetector>(
            m, "RapidCollisionDetector",
            "First-contact detection of minimum-jerk primitives against convex obstacles (Bucki and Mueller, IROS "
            "2019; the seed paper's CollisionFree and CollisionTime, Sec. III-B).")
            .def(
                "__init__",
                [](cirrt::RapidCollisionDetector *d, std::shared_ptr<cirrt::World> world, double radius, double tolerance)
                {
                    new (d) cirrt::RapidCollisionDetector(world, radius, tolerance);
                    if (const nb::handle self = nb::find(world.get()); self.is_valid())
                        markInUse(self);  // first_contact() reads it without the GIL
                },
                "world"_a, "vehicle_radius"_a = 0.0, "time_tolerance"_a = 1e-3,
                "A detector for a vehicle of the given radius, contact times within time_tolerance seconds.")
            .def(
                "first_contact",
                [](const cirrt::RapidCollisionDetector &d, const cirrt::MinimumJerkPrimitive &p) -> nb::object
                {
                    cirrt::CollisionResult r;
                    {
                        nb::gil_scoped_release release;
                        r = d.firstContact(p);
                    }
                    if (r.status == cirrt::CollisionStatus::Free)
                        return nb::none();
                    if (r.status == cirrt::CollisionStatus::Indeterminate)
                        return nb::str("indeterminate");
                    return nb::cast(r.contact);
                },
                "primitive"_a,
                nb::sig("def first_contact(self, primitive: MinimumJerkPrimitive) -> Contact | str | None"),
                "The first contact of the primitive: a Contact, None when it is free (proven), or 'indeterminate' "
                "when it grazes an obstacle closer than the resolution can decide.")
            .def_prop_ro("vehicle_radius", &cirrt::RapidCollisionDetector::getVehicleRadius)
            .def_prop_ro("time_tolerance", &cirrt::RapidCollisionDetector::getTimeTolerance);

        nb::class_<cirrt::RestitutionCollisionModel>(
            m, "RestitutionCollisionModel",
            "The collision model of the seed paper's vehicle (Sec. V-A, Eq. 3-4): position unchanged, the normal "
            "velocity reversed and scaled by the restitution e, the tangential velocity reduced by "
            "kappa (1 + e) atan(|v_t| / |v_n|) |v_n| (never reversed), the acceleration zero; impacts with a normal "
            "speed above max_normal_speed are not survivable.")
            .def(nb::init<double, double, double>(), "restitution"_a = 0.43, "kappa"_a = 0.2,
                 "max_normal_speed"_a = 6.5)
            .def(
                "post_collision_state",
                [](const cirrt::RestitutionCollisionModel &model, const cirrt::KinematicState &pre,
                   const nb::handle &normal) { return model.postCollisionState(pre, toVector(normal, "normal")); },
                "pre"_a, "normal"_a,
                nb::sig("def post_collision_state(self, pre: State, normal: numpy.typing.ArrayLike) -> State | None"),
                "The state just after a contact with outward normal n, or None when the impact is not survivable.")
            .def_prop_ro("restitution", &cirrt::RestitutionCollisionModel::getRestitution)
            .def_prop_ro("kappa", &cirrt::RestitutionCollisionModel::getKappa)
            .def_prop_ro("max_normal_speed", &cirrt::RestitutionCollisionModel::getMaxImpactSpeed);
    }
}  // namespace cirrt_python
