// writeTrajectoryCsv(): a trajectory's samples (state, jerk, thrust, body-rate bound, contacts) as CSV.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_TRAJECTORY_CSV_
#define CIRRT_IO_TRAJECTORY_CSV_

#include "cirrt/planners/MulticopterTrajectory.h"

#include <Eigen/Core>

#include <ostream>

namespace cirrt
{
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
        The rows are those of TrajectorySampleGrid.
        \throws ompl::Exception when \e step is not positive and finite. */
    void writeTrajectoryCsv(const MulticopterTrajectory &trajectory, std::ostream &out, double step,
                            const Eigen::Vector3d &gravity);
}  // namespace cirrt

#endif
