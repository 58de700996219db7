// worldToJson(), plannerDataToJson(), planToJson() and writeJsonFile(): the plan file and its parts.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_PLAN_FILE_
#define CIRRT_IO_PLAN_FILE_

#include "cirrt/collision/World.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

/** \file
    The plan file: a trajectory JSON (TrajectoryJson.h) with the world, the tree and the problem, what cirrt_plan
    --json writes and the plots and the viewer read. */

namespace cirrt
{
    /** \brief The world for plots:
        \code{.json}
        {"bounds": {"min": [x, y, z], "max": [x, y, z]},   (or null without a workspace box)
         "obstacles": [{"name": "wall", "type": "box", "center": [..], "size": [..],
                        "rotation": [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]},
                       {"name": "ball", "type": "sphere", "center": [..], "radius": r},
                       {"name": "rock", "type": "convex", "vertices": [[x, y, z], ..], "triangles": [[i, j, k], ..]}]}
        \endcode
        "size" holds the edge lengths; "rotation" (rows of the matrix) turns the box frame into the world frame;
        "triangles" index "vertices", counter-clockwise seen from outside. */
    nlohmann::json worldToJson(const World &world);

    /** \brief The planner's tree for plots:
        \code{.json}
        {"vertices": [{"position": [x, y, z], "time": t, "tag": T}, ..], "edges": [[from, to, cost], ..],
         "start": [indices], "goal": [indices]}
        \endcode
        T is the vertex tag as the planner set it (CIRRTstar: 0 regular, 1 collision (pre-collision) node, 2
        post-collision node). Positions (z = 0 in planar problems) and times come from the MulticopterStateSpace
        states; the cost of an edge is its weight (null if not finite).
        \throws ompl::Exception if the planner data is not on a MulticopterStateSpace. */
    nlohmann::json plannerDataToJson(const ompl::base::PlannerData &data);

    /** \brief Write \e json to the file \e path, pretty-printed with a 2-space indent and a final newline.
        \throws ompl::Exception naming the path if it cannot be written. */
    void writeJsonFile(const nlohmann::json &json, const std::string &path);

    /** \brief Worlds of more obstacles than this are named in a plan file, not written (planToJson()): a sensor
        map's 10^5-10^6 merged boxes would make it 40-200 MB. */
    constexpr std::size_t kPlanInlineObstacles = 10000;

    /** \brief The world file a plan names, what planToJson() writes as "world.file":
        \code{.json}
        {"name": "hall.bt", "path": "/abs/path/benchmark_configs/hall.bt", "bytes": 1048576, "crc32": 3735928559}
        \endcode
        "crc32" is the CRC-32 of the file's bytes (zlib's crc32(), as Python's zlib.crc32): it tells a changed or
        another map from the one planned in (not a security check). Of a YAML world it covers the YAML file, not
        the OctoMap files its entries name.
        \throws ompl::Exception naming \e path if it cannot be read. */
    nlohmann::json worldFileToJson(const std::string &path);

    /** \brief A plan file that names its world (planToJson() of a world of more than \e inlineObstacles
        obstacles) is for the world file \e worldPath: \throws ompl::Exception naming \e planPath and the key
        ("world.file.bytes", "world.file.crc32") when the file's size or CRC-32 differs, or the key is malformed.
        Plans that hold their obstacles pass. */
    void checkPlanWorldFile(const nlohmann::json &plan, const std::string &worldPath, const std::string &planPath);

    /** \brief A plan file, what demos/plot_plan.py draws: the trajectory JSON of \e trajectory (an empty one when
        null) with "world", "tree" (plannerDataToJson of \e tree) and "problem" (name, dimension, start and goal
        positions, goal tolerance, vehicle radius, clearance, minimum normal speed) of \e problem. "world" is
        worldToJson() of the problem's world, or, when it has more than \e inlineObstacles obstacles and was read
        from a file (Problem::worldPath), the file named instead: {"bounds": .., "obstacles": null,
        "obstacle_count": N, "file": worldFileToJson()} (readers load that file: the plot scripts, Python, and
        cirrt_simulate, which checks it against the problem's world with checkPlanWorldFile()). */
    nlohmann::json planToJson(const Problem &problem, const ompl::base::SpaceInformationPtr &si,
                              const MulticopterTrajectory *trajectory, const std::string &planner, bool solved,
                              const ompl::base::PlannerData &tree,
                              std::size_t inlineObstacles = kPlanInlineObstacles);
}  // namespace cirrt

#endif
