/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_COLLISION_WORLD_
#define CIRRT_COLLISION_WORLD_

#include "cirrt/collision/ConvexObstacle.h"

#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The obstacles a multicopter flies among, and an optional workspace box.

        Each obstacle is a ConvexObstacle with one FCL collision object; an FCL broad-phase manager (dynamic
        AABB tree) finds the obstacles whose bounding boxes meet a query box, so that the collision detector
        checks only those (cost per query grows with the logarithm of the obstacle count, not linearly).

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

        A world is built once and then only queried: the queries are const and thread-safe. It is not
        copyable (FCL's manager refers to the objects); share it with a WorldPtr. */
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

        /** \brief Add an obstacle; returns its index. */
        std::size_t addObstacle(ConvexObstacle obstacle);

        /** \brief Add many obstacles at once (indices in order from getObstacleCount()): into an empty world the
            broad phase is built in bulk, top-down, instead of by one insertion per obstacle. */
        void addObstacles(std::vector<ConvexObstacle> obstacles);

        /** \brief Set the workspace box. \throws ompl::Exception unless min < max on every axis. */
        void setBounds(const Eigen::AlignedBox3d &bounds);

        /** \brief The workspace box, if the world has one. */
        const std::optional<Eigen::AlignedBox3d> &getBounds() const
        {
            return bounds_;
        }

        std::size_t getObstacleCount() const
        {
            return obstacles_.size();
        }

        const ConvexObstacle &getObstacle(std::size_t index) const
        {
            return obstacles_[index];
        }

        /** \brief Append to \e indices the obstacles whose bounding box meets \e box (FCL's dynamic AABB tree).
            Any container with push_back (std::vector, boost::container::small_vector, ...). */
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

        /** \brief Call \e visit with the index of each obstacle whose bounding box meets \e box, until it
            returns false; returns false if it was stopped. */
        bool visitBox(const Eigen::AlignedBox3d &box, const std::function<bool(std::size_t)> &visit) const;

    private:
        struct Fcl;
        std::vector<ConvexObstacle> obstacles_;
        std::optional<Eigen::AlignedBox3d> bounds_;
        std::unique_ptr<Fcl> fcl_;
    };

    /** \brief Shared pointer to a constant world. */
    using WorldPtr = std::shared_ptr<const World>;
}  // namespace cirrt

#endif
