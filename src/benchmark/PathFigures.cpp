// pathFigures(): a path's figures from its MulticopterTrajectory, or its length when it is none.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/benchmark/PathFigures.h"

#include "cirrt/planners/MulticopterTrajectory.h"

cirrt::PathFigures cirrt::pathFigures(const ompl::base::PathPtr &path)
{
    PathFigures f;
    if (const auto trajectory = MulticopterTrajectory::fromPath(path))
    {
        f.duration = trajectory->getDuration();
        f.jerkCost = trajectory->getJerkCost();
        f.contacts = trajectory->getCollisions().size();
    }
    else if (path)
        f.duration = path->length();
    return f;
}
