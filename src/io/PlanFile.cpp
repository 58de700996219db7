// worldToJson(), plannerDataToJson(), planToJson(), writeJsonFile() and the world files plans name: the plan file's
// parts as JSON.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/PlanFile.h"

#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/Exception.h>

#include <zlib.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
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

    /** The world's workspace box as worldToJson() writes it, or null. */
    Json boundsToJson(const cirrt::World &world)
    {
        if (!world.getBounds())
            return nullptr;
        return {{"min", cirrt::vectorToJson(world.getBounds()->min())},
                {"max", cirrt::vectorToJson(world.getBounds()->max())}};
    }
}  // namespace

nlohmann::json cirrt::worldToJson(const World &world)
{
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
    return {{"bounds", boundsToJson(world)}, {"obstacles", obstacles}};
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

nlohmann::json cirrt::worldFileToJson(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw ompl::Exception("worldFileToJson: cannot read the world file '" + path + "'");
    uLong crc = crc32(0L, Z_NULL, 0);
    std::uint64_t bytes = 0;
    std::vector<char> buffer(1 << 16);
    while (in)
    {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        const auto n = static_cast<std::size_t>(in.gcount());
        crc = crc32(crc, reinterpret_cast<const Bytef *>(buffer.data()), static_cast<uInt>(n));
        bytes += n;
    }
    if (in.bad())
        throw ompl::Exception("worldFileToJson: cannot read the world file '" + path + "'");
    const std::filesystem::path p(path);
    return {{"name", p.filename().string()},
            {"path", std::filesystem::absolute(p).lexically_normal().string()},
            {"bytes", bytes},
            {"crc32", static_cast<std::uint64_t>(crc)}};
}

void cirrt::checkPlanWorldFile(const nlohmann::json &plan, const std::string &worldPath, const std::string &planPath)
{
    if (!plan.is_object() || !plan.contains("world") || !plan["world"].is_object() || !plan["world"].contains("file"))
        return;
    const Json &named = plan["world"]["file"];
    if (worldPath.empty())
        throw ompl::Exception(planPath + ": key 'world.file': the plan names the world file " +
                              (named.is_object() && named.contains("name") ? named["name"].dump() : "(no name)") +
                              ", but the problem's world is not read from a file");
    const Json actual = worldFileToJson(worldPath);
    for (const char *key : {"bytes", "crc32"})
    {
        if (!named.is_object() || !named.contains(key) || !named[key].is_number_unsigned())
            throw ompl::Exception(planPath + ": key 'world.file." + key + "': expected a non-negative integer, got " +
                                  (named.is_object() && named.contains(key) ? named[key].dump() : "none"));
        if (named[key] != actual[key])
            throw ompl::Exception(planPath + ": key 'world.file." + key + "': the plan was made in a world file of " +
                                  named[key].dump() + ", the problem's '" + worldPath + "' has " + actual[key].dump() +
                                  " (another or a changed map)");
    }
}

nlohmann::json cirrt::planToJson(const Problem &problem, const ompl::base::SpaceInformationPtr &si,
                                 const MulticopterTrajectory *trajectory, const std::string &planner, bool solved,
                                 const ompl::base::PlannerData &tree, std::size_t inlineObstacles)
{
    const MulticopterTrajectory empty(si);
    nlohmann::json plan = trajectoryToJson(trajectory != nullptr ? *trajectory : empty, planner, solved,
                                           Eigen::Vector3d(0, 0, -problem.gravity));
    const World &world = *problem.world;
    if (world.getObstacleCount() > inlineObstacles && !problem.worldPath.empty())
    {
        plan["world"] = {{"bounds", boundsToJson(world)},
                         {"obstacles", nullptr},
                         {"obstacle_count", world.getObstacleCount()},
                         {"file", worldFileToJson(problem.worldPath)}};
    }
    else
        plan["world"] = worldToJson(world);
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
