// worldToJson(), plannerDataToJson(), planToJson() and writeJsonFile(): the plan file's parts as JSON.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/PlanFile.h"

#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/Exception.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace
{
    using Json = nlohmann::json;

    void requireMulticopterSpace(const ompl::base::SpaceInformationPtr &si)
    {
        if (!si || dynamic_cast<const cirrt::MulticopterStateSpace *>(si->getStateSpace().get()) == nullptr)
            throw ompl::Exception("plannerDataToJson: the state space must be a MulticopterStateSpace");
    }
}  // namespace

nlohmann::json cirrt::worldToJson(const World &world)
{
    Json bounds = nullptr;
    if (world.getBounds())
        bounds = {{"min", cirrt::vectorToJson(world.getBounds()->min())}, {"max", cirrt::vectorToJson(world.getBounds()->max())}};
    Json obstacles = Json::array();
    for (std::size_t k = 0; k < world.getObstacleCount(); ++k)
    {
        const ConvexObstacle &o = world.getObstacle(k);
        switch (o.getShape())
        {
            case ConvexObstacle::Shape::Box:
            {
                const Eigen::Matrix3d &R = o.getRotation();
                Json rotation = Json::array();
                for (int i = 0; i < 3; ++i)
                    rotation.push_back(Json::array({R(i, 0), R(i, 1), R(i, 2)}));
                obstacles.push_back({{"name", o.getName()},
                                     {"type", "box"},
                                     {"center", cirrt::vectorToJson(o.getCenter())},
                                     {"size", cirrt::vectorToJson(2.0 * o.getHalfExtents())},
                                     {"rotation", rotation}});
                break;
            }
            case ConvexObstacle::Shape::Sphere:
                obstacles.push_back({{"name", o.getName()},
                                     {"type", "sphere"},
                                     {"center", cirrt::vectorToJson(o.getCenter())},
                                     {"radius", o.getHalfExtents().x()}});
                break;
            case ConvexObstacle::Shape::Hull:
            {
                Json vertices = Json::array();
                for (const Eigen::Vector3d &v : o.getVertices())
                    vertices.push_back(cirrt::vectorToJson(v));
                Json triangles = Json::array();
                for (const Eigen::Vector3i &t : o.getTriangles())
                    triangles.push_back(Json::array({t.x(), t.y(), t.z()}));
                obstacles.push_back(
                    {{"name", o.getName()}, {"type", "convex"}, {"vertices", vertices}, {"triangles", triangles}});
                break;
            }
        }
    }
    return {{"bounds", bounds}, {"obstacles", obstacles}};
}

nlohmann::json cirrt::plannerDataToJson(const ompl::base::PlannerData &data)
{
    requireMulticopterSpace(data.getSpaceInformation());
    Json vertices = Json::array();
    Json edges = Json::array();
    std::vector<unsigned int> targets;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const ompl::base::PlannerDataVertex &v = data.getVertex(i);
        const auto *state = v.getState()->as<MulticopterStateSpace::StateType>();
        vertices.push_back({{"position", cirrt::vectorToJson(state->position3())}, {"time", state->getTime()}, {"tag", v.getTag()}});
        targets.clear();
        data.getEdges(i, targets);
        for (unsigned int j : targets)
        {
            ompl::base::Cost weight(std::numeric_limits<double>::quiet_NaN());
            data.getEdgeWeight(i, j, &weight);
            // nlohmann writes a non-finite double as null
            edges.push_back(Json::array({i, j, weight.value()}));
        }
    }
    Json start = Json::array(), goal = Json::array();
    for (unsigned int k = 0; k < data.numStartVertices(); ++k)
        start.push_back(data.getStartIndex(k));
    for (unsigned int k = 0; k < data.numGoalVertices(); ++k)
        goal.push_back(data.getGoalIndex(k));
    return {{"vertices", vertices}, {"edges", edges}, {"start", start}, {"goal", goal}};
}

void cirrt::writeJsonFile(const nlohmann::json &json, const std::string &path)
{
    std::ofstream file(path);
    if (!file)
        throw ompl::Exception("writeJsonFile: cannot open '" + path + "' for writing: " + std::strerror(errno));
    file << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    file.close();
    if (!file)
        throw ompl::Exception("writeJsonFile: cannot write '" + path + "'");
}

nlohmann::json cirrt::planToJson(const Problem &problem, const ompl::base::SpaceInformationPtr &si,
                                 const MulticopterTrajectory *trajectory, const std::string &planner, bool solved,
                                 const ompl::base::PlannerData &tree)
{
    const MulticopterTrajectory empty(si);
    nlohmann::json plan = trajectoryToJson(trajectory != nullptr ? *trajectory : empty, planner, solved,
                                           Eigen::Vector3d(0, 0, -problem.gravity));
    plan["world"] = worldToJson(*problem.world);
    plan["tree"] = plannerDataToJson(tree);
    plan["problem"] = {{"name", problem.name},
                       {"dimension", problem.dimension},
                       {"start", vectorToJson(problem.start.position)},
                       {"goal", vectorToJson(problem.goal.position)},
                       {"goal_tolerance", problem.goalTolerance},
                       {"vehicle_radius", problem.vehicleRadius},
                       {"clearance", problem.clearance},
                       {"min_normal_speed", problem.minNormalSpeed}};
    return plan;
}
