// ViewerContent and viewerScene(): the viewer's scene format "cirrt.viewer.v1" (packed world, plan, tree, runs).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_VIEWER_SCENE_
#define CIRRT_IO_VIEWER_SCENE_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"

#include <ompl/base/PlannerData.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The name of the viewer's scene format, the value of its key "format". */
    constexpr const char *VIEWER_SCENE_FORMAT = "cirrt.viewer.v1";

    /** \brief A flight to draw beside the plan: an executed path (a simulation run). */
    struct ViewerRun
    {
        std::string label;
        bool success{false};
        /** \brief Positions in time order. */
        std::vector<Eigen::Vector3d> positions;
    };

    /** \brief What the interactive viewer draws (writeViewerPage()), besides the problem: the plan and its tree
        (either may be absent) and simulated runs. */
    struct ViewerContent
    {
        const MulticopterTrajectory *trajectory{nullptr};
        std::string planner;
        bool solved{false};
        const ompl::base::PlannerData *tree{nullptr};
        std::vector<ViewerRun> runs;
        /** \brief Page title; empty: the problem's name. */
        std::string title;
        /** \brief At most this many tree edges are kept (every k-th in the tree's vertex order); 0 keeps all. */
        std::size_t maxTreeEdges{20000};
    };

    /** \brief The viewer's scene (format "cirrt.viewer.v1"): plain values in the order the viewer draws them.

        The world goes in packed arrays, so that a map of 10^6 boxes is 24 MB of floats and the page draws each
        kind in one instanced mesh: "world": {"boxes": {"count", "data"}, "rotated_boxes": {..}, "spheres": {..},
        "hulls": {"count", "vertices", "triangles"}}. "data" is base64 of little-endian float32: per axis-aligned
        box its centre and half extents (6 floats; compact boxes and boxes without rotation), per rotated box the
        centre, half extents and rotation quaternion x, y, z, w (10), per sphere its centre and radius (4); the
        hulls are one triangle mesh (float32 vertices, uint32 triangle indices). "bounds" is the workspace box or
        null. "trajectory" holds the segments as their position polynomials ({"t0", "t1", "c": 3 rows of 6}, as in
        the trajectory JSON) and the contacts with the speeds before and after them; "tree" the vertex positions
        (float32), tags (uint8) and edges (uint32 pairs, thinned to maxTreeEdges); "runs" the executed paths
        (float32 positions, thinned to at most 2000 points a run). Values in float32 are for drawing, not for
        computing: the plan file (planToJson()) is the exact record. */
    nlohmann::json viewerScene(const Problem &problem, const ViewerContent &content);
}  // namespace cirrt

#endif
