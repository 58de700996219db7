// World: convex and compact box obstacles in one index space, the workspace box and the broad phase.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_WORLD_
#define CIRRT_COLLISION_WORLD_

#include "cirrt/collision/AxisAlignedBox.h"
#include "cirrt/collision/BoxTree.h"
#include "cirrt/collision/ConvexObstacle.h"
#include "cirrt/collision/ObstacleNames.h"

#include <Eigen/Geometry>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The obstacles a multicopter flies among, and an optional workspace box.

        Two kinds of obstacle, one index space (0 .. getObstacleCount() - 1, in the order they were added):
        - **axis-aligned boxes** (AxisAlignedBox, 48 bytes each, named on demand): the merged boxes of OctoMaps
          and the YAML boxes without a rotation, so that maps of 10^6 voxels fit in a few hundred MB;
        - **other convex shapes** (ConvexObstacle: rotated boxes, spheres, hulls, with FCL geometry for the hulls'
          distances).

        Every obstacle answers the rapid collision detector's questions (closestPoint(), support(), contains())
        through the world, whatever its kind. A BoxTree over all bounding boxes (built in bulk, once, after the
        last obstacle is added: load() and parse() build it before they return, a world built by hand on its
        first query) finds the obstacles whose boxes meet a query box, so that the collision detector checks only
        those (cost per query grows with the logarithm of the obstacle count, not linearly).

        Worlds are read from YAML:
        \code{.yaml}
        bounds: {min: [0, 0, -1], max: [6, 6, 1]}      # optional workspace box
        obstacles:
          - name: back_wall                            # optional; default obstacle_<index>
            box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0], rpy: [0, 0, 0]}
          - sphere: {center: [3, 4, 0], radius: 0.5}
          - convex: {vertices: [[0,0,0], [1,0,0], [0,1,0], [0,0,1]]}
          - name: room                                 # an OctoMap's occupied space, as merged boxes
            octomap: {file: room.bt, unknown: free, bounds: {min: [..], max: [..]}}
        \endcode
        An octomap entry's file is relative to the world file's folder; its occupied leaves become axis-aligned
        boxes merged greedily (readOctomap()), named <name>_<k>; unknown space is free unless
        <tt>unknown: occupied</tt> (which needs bounds); bounds clip the map. A world file may also be an
        OctoMap itself (load() of a .bt or .ot file: the map's boxes, unknown free, no workspace box).
        Bad files are rejected with an ompl::Exception naming the file, the obstacle index and the key.

        A world is built, then only queried: the queries are const and thread-safe (adding obstacles while
        another thread queries is not). Not copyable; share it with a WorldPtr. */
    class World
    {
    public:
        World();
        ~World();
        World(const World &) = delete;
        World &operator=(const World &) = delete;

        /** \brief Read a world file: YAML, or an OctoMap (.bt or .ot). \throws ompl::Exception naming the file,
            obstacle index and key. */
        static std::shared_ptr<World> load(const std::string &path);

        /** \brief Read a world from YAML text; \e source names it in error messages. */
        static std::shared_ptr<World> parse(const std::string &yaml, const std::string &source);

        /** \brief Add a convex obstacle, kept as it is (also a box: see addBox() for the compact kind); returns
            its index. */
        std::size_t addObstacle(ConvexObstacle obstacle);

        /** \brief Add many convex obstacles (indices in order from getObstacleCount()). */
        void addObstacles(std::vector<ConvexObstacle> obstacles);

        /** \brief Add an axis-aligned box, stored compactly; named \e name, or obstacle_<index> if empty.
            Returns its index. \throws ompl::Exception unless its centre is finite and its half extents positive
            and finite. */
        std::size_t addBox(const AxisAlignedBox &box, const std::string &name = "");

        /** \brief Add axis-aligned boxes named <prefix>_0, <prefix>_1, ... (obstacle_<index> with an empty
            prefix), stored compactly: AxisAlignedBox::fromBounds() of each. \throws ompl::Exception unless every
            box has finite corners with min < max on every axis, naming the box. */
        void addBoxes(const std::vector<Eigen::AlignedBox3d> &boxes, const std::string &prefix);

        /** \brief Set the workspace box. \throws ompl::Exception unless min < max on every axis. */
        void setBounds(const Eigen::AlignedBox3d &bounds);

        /** \brief The workspace box, if the world has one. */
        const std::optional<Eigen::AlignedBox3d> &getBounds() const
        {
            return bounds_;
        }

        std::size_t getObstacleCount() const
        {
            return slots_.size();
        }

        /** \brief True when obstacle \e index is a compact axis-aligned box (addBox()). */
        bool isAxisAlignedBox(std::size_t index) const
        {
            return (slots_[index] & shapeBit) == 0;
        }

        /** \brief The surface of obstacle \e index nearest to \e x. */
        Proximity closestPoint(std::size_t index, const Eigen::Vector3d &x) const
        {
            const std::uint32_t s = slots_[index];
            return (s & shapeBit) == 0 ? boxes_[s].closestPoint(x) : shapes_[s & ~shapeBit].closestPoint(x);
        }

        /** \brief The support function of obstacle \e index, \f$h(n) = \max_{x \in O} n \cdot x\f$. */
        double support(std::size_t index, const Eigen::Vector3d &n) const
        {
            const std::uint32_t s = slots_[index];
            return (s & shapeBit) == 0 ? boxes_[s].support(n) : shapes_[s & ~shapeBit].support(n);
        }

        /** \brief True when \e x is strictly inside obstacle \e index inflated by \e radius. */
        bool contains(std::size_t index, const Eigen::Vector3d &x, double radius) const
        {
            return closestPoint(index, x).distance < radius;
        }

        /** \brief The axis-aligned bounding box of obstacle \e index. */
        Eigen::AlignedBox3d getBoundingBox(std::size_t index) const
        {
            const std::uint32_t s = slots_[index];
            return (s & shapeBit) == 0 ? boxes_[s].getBoundingBox() : shapes_[s & ~shapeBit].getBoundingBox();
        }

        /** \brief The name of obstacle \e index (computed for compact boxes). */
        std::string getObstacleName(std::size_t index) const;

        /** \brief The lowest index of an obstacle called \e name, if there is one. */
        std::optional<std::size_t> findObstacle(const std::string &name) const;

        /** \brief Obstacle \e index as a ConvexObstacle, made for a compact box (a box with its name, no
            rotation): for drawing and export, not for the queries, which are much cheaper on the world. */
        ConvexObstacle getObstacle(std::size_t index) const;

        /** \brief Append to \e indices the obstacles whose bounding box meets \e box (closed boxes). Any
            container with push_back (std::vector, boost::container::small_vector, ...). */
        template <typename Container>
        void queryBox(const Eigen::AlignedBox3d &box, Container &indices) const
        {
            visitBox(box,
                     [&indices](std::size_t i)
                     {
                         indices.push_back(i);
                         return true;
                     });
        }

        /** \brief Call \e visit with the index of each obstacle whose bounding box meets \e box (and perhaps a
            few that miss it by single-precision rounding: see BoxTree), until it returns false; returns false if
            it was stopped. */
        template <typename Visit>
        bool visitBox(const Eigen::AlignedBox3d &box, Visit &&visit) const
        {
            return index().visit(box, visit);
        }

        /** \brief As visitBox(), but returns false as soon as it is certain that the bounding boxes of more than
            \e most obstacles meet \e box (BoxTree::collect(): without visiting them all). */
        template <typename Visit>
        bool visitBoxUpTo(const Eigen::AlignedBox3d &box, std::size_t most, Visit &&visit) const
        {
            return index().collect(box, most, visit);
        }

        /** \brief Bytes held by the obstacles (both kinds), their names and the broad phase, not counting the
            FCL geometry of hulls. */
        std::size_t memoryBytes() const;

    private:
        /** Set in a slot for a ConvexObstacle (the rest indexes shapes_); clear for a box of boxes_. */
        static constexpr std::uint32_t shapeBit = 0x80000000u;

        /** The broad phase, built on the first query after the last obstacle was added. */
        const BoxTree &index() const
        {
            if (!indexed_.load(std::memory_order_acquire))
                buildIndex();
            return tree_;
        }

        void buildIndex() const;
        void reserveSlot() const;

        std::vector<AxisAlignedBox> boxes_;
        std::vector<ConvexObstacle> shapes_;
        std::vector<std::uint32_t> slots_;
        ObstacleNames names_;
        std::optional<Eigen::AlignedBox3d> bounds_;
        mutable std::mutex indexMutex_;
        mutable std::atomic<bool> indexed_{true};
        mutable BoxTree tree_;
    };

    /** \brief Shared pointer to a constant world. */
    using WorldPtr = std::shared_ptr<const World>;
}  // namespace cirrt

#endif
