/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_IO_TRAJECTORY_IO_
#define CIRRT_IO_TRAJECTORY_IO_

#include "cirrt/collision/World.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The name of the trajectory JSON format, the value of its key "format". */
    constexpr const char *TRAJECTORY_JSON_FORMAT = "cirrt.trajectory.v1";

    /** \brief The trajectory as JSON of the format "cirrt.trajectory.v1".

        Vectors always have three components (z = 0 in planar problems); doubles keep full precision.
        \code{.json}
        {"format": "cirrt.trajectory.v1", "planner": "CIRRTstar", "solved": true,
         "duration": 3.2, "jerk_cost": 412.0, "gravity": [0, 0, -9.81],
         "segments": [{"t0": 0.0, "t1": 0.8,
                       "p0": [1, 2, 0], "v0": [0, 0, 0], "a0": [0, 0, 0],
                       "p1": [..], "v1": [..], "a1": [..],
                       "coefficients": [[c0, c1, c2, c3, c4, c5], [..], [..]],
                       "ends_in_collision": true}],
         "collisions": [{"t": 0.8, "position": [..], "point": [..], "normal": [..],
                         "velocity_before": [..], "velocity_after": [..], "acceleration_after": [..],
                         "obstacle": "top_wall"}]}
        \endcode
        Times are trajectory times. "coefficients" holds per axis the position polynomial
        \f$p_i(\tau) = \sum_k c_{ik} \tau^k\f$ with \f$\tau = t - t_0\f$
        (MinimumJerkPrimitive::getPositionCoefficients()); (p1, v1, a1) is the segment's end state. The k-th
        collision belongs to the k-th segment with "ends_in_collision"; its "position" is the pre-collision
        position, "point" the obstacle surface point, "normal" the outward surface normal, and the obstacle name
        is the collision's. An empty (unsolved) trajectory has no segments and no collisions and duration 0. */
    nlohmann::json trajectoryToJson(const MulticopterTrajectory &trajectory, const std::string &planner, bool solved,
                                    const Eigen::Vector3d &gravity);

    /** \brief The trajectory back from JSON written by trajectoryToJson(), as a shared pointer (an
        ompl::base::Path cannot be copied or moved).

        Each segment is rebuilt as the minimum-jerk primitive from (p0, v0, a0) to (p1, v1, a1) in t1 - t0. Its
        position polynomial must agree with "coefficients" to 1e-6 relative (each term \f$c_{ik} T^k\f$, relative
        to the largest term of the segment or 1 m), "duration" and "jerk_cost" with the segments to 1e-6
        relative, and each t0 with the previous t1. A collision's pre-collision state is (position,
        velocity_before, the segment's a1), its post-collision state (position, velocity_after,
        acceleration_after). In a planar space the segments' z components must be 0. The keys "planner",
        "solved" and "gravity" are checked for their types only.
        \throws ompl::Exception naming the key for a missing key, a wrong type, a non-finite number, t0 >= t1,
        or a disagreement, e.g. "trajectoryFromJson: segments[2].t1: must be greater than t0 (1.5), got 1.2". */
    MulticopterTrajectoryPtr trajectoryFromJson(const nlohmann::json &json, const ompl::base::SpaceInformationPtr &si);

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

    /** \brief One sample of a trajectory (a row of writeTrajectoryCsv()). */
    struct TrajectorySample
    {
        /** \brief Trajectory time. */
        double t{0.0};
        /** \brief Position, velocity and acceleration (after a contact at t: the post-collision state). */
        KinematicState state;
        Eigen::Vector3d jerk{Eigen::Vector3d::Zero()};
        /** \brief Mass-normalised thrust \f$\|a - g\|\f$ (m/s^2). */
        double thrust{0.0};
        /** \brief MinimumJerkPrimitive::bodyRateBound() (rad/s, inf without thrust). */
        double bodyRateBound{0.0};
        /** \brief Index of the segment sampled. */
        std::size_t segment{0};
        /** \brief Contacts at or since the previous sample. */
        int contacts{0};
    };

    /** \brief Call \e visit with each sample of writeTrajectoryCsv() in time order: every \e step seconds from the
        start time and at the end (see there), one at a time (no sample is stored). An empty trajectory gives none.
        \throws ompl::Exception when \e step is not positive and finite. */
    void visitTrajectorySamples(const MulticopterTrajectory &trajectory, double step, const Eigen::Vector3d &gravity,
                                const std::function<void(const TrajectorySample &)> &visit);

    /** \brief The number of samples visitTrajectorySamples() gives, without computing them.
        \throws ompl::Exception when \e step is not positive and finite or gives more than 10^15 samples. */
    std::size_t countTrajectorySamples(const MulticopterTrajectory &trajectory, double step);

    /** \brief Samples of the trajectory as CSV, with the header
        \code
        t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision
        \endcode
        one row every \e step seconds from the start time, and one at the end unless a grid time lies within
        1e-9 s of it. A sample within 1e-9 s of a segment boundary is taken exactly at the boundary; at a joint
        the state is the later segment's (after a contact, the post-collision state). thrust is
        \f$\|a - g\|\f$ (m/s^2), body_rate_bound is MinimumJerkPrimitive::bodyRateBound() (rad/s, inf without
        thrust), segment the index of the segment, and collision the number of contacts at or since the
        previous sample (1 on the sample at, or the first after, each contact time; 0 elsewhere). Numbers are
        written with 17 significant digits. An empty trajectory gives the header alone.
        \throws ompl::Exception when \e step is not positive and finite. */
    void writeTrajectoryCsv(const MulticopterTrajectory &trajectory, std::ostream &out, double step,
                            const Eigen::Vector3d &gravity);

    /** \brief Write \e json to the file \e path, pretty-printed with a 2-space indent and a final newline.
        \throws ompl::Exception naming the path if it cannot be written. */
    void writeJsonFile(const nlohmann::json &json, const std::string &path);

    /** \brief A plan file, what demos/plot_plan.py draws: the trajectory JSON of \e trajectory (an empty one when
        null) with "world" (worldToJson), "tree" (plannerDataToJson of \e tree) and "problem" (name, dimension, start
        and goal positions, goal tolerance, vehicle radius) of \e problem. */
    nlohmann::json planToJson(const Problem &problem, const ompl::base::SpaceInformationPtr &si,
                              const MulticopterTrajectory *trajectory, const std::string &planner, bool solved,
                              const ompl::base::PlannerData &tree);
}  // namespace cirrt

#endif
