// The trajectory JSON "cirrt.trajectory.v1": trajectoryToJson() and its checked inverse trajectoryFromJson().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_TRAJECTORY_JSON_
#define CIRRT_IO_TRAJECTORY_JSON_

#include "cirrt/planners/MulticopterTrajectory.h"

#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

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

    /** \brief What a trajectory JSON holds: the trajectory (a shared pointer: an ompl::base::Path cannot be copied
        or moved) and the keys "planner", "solved" and "gravity". */
    struct TrajectoryFile
    {
        MulticopterTrajectoryPtr trajectory;
        std::string planner;
        bool solved{false};
        Eigen::Vector3d gravity{Eigen::Vector3d::Zero()};
    };

    /** \brief The trajectory back from JSON written by trajectoryToJson(), with its planner, solved flag and
        gravity.

        Each segment is rebuilt as the minimum-jerk primitive from (p0, v0, a0) to (p1, v1, a1) in t1 - t0. Its
        position polynomial must agree with "coefficients" to 1e-6 relative (each term \f$c_{ik} T^k\f$, relative
        to the largest term of the segment or 1 m), "duration" and "jerk_cost" with the segments to 1e-6
        relative, and each t0 with the previous t1. A collision's pre-collision state is (position,
        velocity_before, the segment's a1), its post-collision state (position, velocity_after,
        acceleration_after). In a planar space the segments' z components must be 0. "planner",
        "solved" and "gravity" are checked for their types and returned as they are.
        \throws ompl::Exception naming the key for a missing key, a wrong type, a non-finite number, t0 >= t1,
        or a disagreement, e.g. "trajectoryFromJson: segments[2].t1: must be greater than t0 (1.5), got 1.2". */
    TrajectoryFile trajectoryFromJson(const nlohmann::json &json, const ompl::base::SpaceInformationPtr &si);

    /** \brief A vector as the JSON array [x, y, z] (full precision). */
    nlohmann::json vectorToJson(const Eigen::Vector3d &v);
}  // namespace cirrt

#endif
