// writeTrajectoryCsv(): the rows of TrajectorySampleGrid, with 17 significant digits.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/TrajectoryCsv.h"

#include "cirrt/planners/TrajectorySampleGrid.h"

#include <iomanip>

void cirrt::writeTrajectoryCsv(const MulticopterTrajectory &trajectory, std::ostream &out, double step,
                               const Eigen::Vector3d &gravity)
{
    const TrajectorySampleGrid grid(trajectory, step, gravity);  // checks the step before anything is written
    out << "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision\n";
    const std::ios_base::fmtflags flags = out.flags();
    const std::streamsize precision = out.precision();
    out << std::setprecision(17);
    for (const TrajectorySample &s : grid)
    {
        out << s.t;
        for (const Eigen::Vector3d *x : {&s.state.position, &s.state.velocity, &s.state.acceleration, &s.jerk})
            out << ',' << x->x() << ',' << x->y() << ',' << x->z();
        out << ',' << s.thrust << ',' << s.bodyRateBound << ',' << s.segment << ',' << s.contacts << '\n';
    }
    out.flags(flags);
    out.precision(precision);
}
