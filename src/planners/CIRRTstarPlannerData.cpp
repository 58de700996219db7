// CIRRTstar's trees as OMPL's PlannerData: tagged vertices (collision and post-collision nodes), edges, the counts.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/CIRRTstar.h"

#include <ompl/base/PlannerData.h>

#include <string>

void cirrt::CIRRTstar::getPlannerData(ompl::base::PlannerData &data) const
{
    ompl::base::Planner::getPlannerData(data);
    addTreeTo(data);
    team_.addOtherTreesTo(data);
    const PlannerCounters c = team_.counters();
    data.properties["iterations INTEGER"] = std::to_string(c.iterations);
    data.properties["nodes INTEGER"] = std::to_string(c.nodes);
    data.properties["collision nodes INTEGER"] = std::to_string(c.collisionNodes);
    data.properties["primitives INTEGER"] = std::to_string(c.primitives);
    data.properties["collision checks INTEGER"] = std::to_string(c.checks);
    data.properties["refinements INTEGER"] = std::to_string(c.refinements);
    data.properties["restarts INTEGER"] = std::to_string(c.restarts);
    data.properties["threads INTEGER"] = std::to_string(team_.size());
}

void cirrt::CIRRTstar::addTreeTo(ompl::base::PlannerData &data) const
{
    // every node's vertex: collision nodes have a post-collision vertex joined by a zero-cost edge, and their
    // children leave from it
    const auto vertexOf = [](const Node &n) { return n.collision ? n.omplPost : n.omplState; };
    for (const Node &n : nodes_)
    {
        const ompl::base::PlannerDataVertex v(n.omplState, n.collision ? COLLISION : REGULAR);
        if (n.parent == nullptr)
            data.addStartVertex(v);
        else if (n.goal)
            data.addGoalVertex(v);
        else
            data.addVertex(v);
        if (n.collision)
            data.addEdge(v, ompl::base::PlannerDataVertex(n.omplPost, POST_COLLISION), ompl::base::PlannerDataEdge(),
                         ompl::base::Cost(0.0));
    }
    for (const Node &n : nodes_)
        if (n.parent != nullptr)
            data.addEdge(
                ompl::base::PlannerDataVertex(vertexOf(*n.parent), n.parent->collision ? POST_COLLISION : REGULAR),
                ompl::base::PlannerDataVertex(n.omplState, n.collision ? COLLISION : REGULAR),
                ompl::base::PlannerDataEdge(), ompl::base::Cost(n.edgeCost));
}
