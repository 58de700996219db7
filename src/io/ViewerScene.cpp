// viewerScene(): the world packed in float32 arrays by kind, the plan's segments and contacts, tree, runs.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/ViewerScene.h"

#include "Base64.h"
#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/Exception.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace
{
    using Json = nlohmann::json;

    static_assert(std::numeric_limits<float>::is_iec559, "the viewer reads IEEE float32");

    /** A packed array of float32, as the viewer reads it (x86 and ARM are little-endian). */
    class Floats
    {
    public:
        void add(const Eigen::Vector3d &v)
        {
            for (int i = 0; i < 3; ++i)
                values_.push_back(static_cast<float>(v[i]));
        }
        void add(double x)
        {
            values_.push_back(static_cast<float>(x));
        }
        std::string base64() const
        {
            return cirrt::detail::base64(values_.data(), values_.size() * sizeof(float));
        }

    private:
        std::vector<float> values_;
    };

    Json packed(std::size_t count, const Floats &data)
    {
        return {{"count", count}, {"data", data.base64()}};
    }

    Json worldScene(const cirrt::World &world)
    {
        Floats boxes, rotated, spheres, hullVertices;
        std::vector<std::uint32_t> hullTriangles;
        std::size_t boxCount = 0, rotatedCount = 0, sphereCount = 0, hullCount = 0, hullVertexCount = 0;
        for (std::size_t k = 0; k < world.getObstacleCount(); ++k)
        {
            if (world.isAxisAlignedBox(k))
            {
                const Eigen::AlignedBox3d box = world.getBoundingBox(k);
                boxes.add(box.center());
                boxes.add(Eigen::Vector3d(box.sizes() / 2));
                ++boxCount;
                continue;
            }
            const cirrt::ConvexObstacle o = world.getObstacle(k);
            switch (o.getShape())
            {
                case cirrt::ConvexObstacle::Shape::Box:
                    if (o.getRotation() == Eigen::Matrix3d::Identity())
                    {
                        boxes.add(o.getCenter());
                        boxes.add(o.getHalfExtents());
                        ++boxCount;
                    }
                    else
                    {
                        const Eigen::Quaterniond q(o.getRotation());
                        rotated.add(o.getCenter());
                        rotated.add(o.getHalfExtents());
                        for (double x : {q.x(), q.y(), q.z(), q.w()})
                            rotated.add(x);
                        ++rotatedCount;
                    }
                    break;
                case cirrt::ConvexObstacle::Shape::Sphere:
                    spheres.add(o.getCenter());
                    spheres.add(o.getHalfExtents().x());
                    ++sphereCount;
                    break;
                case cirrt::ConvexObstacle::Shape::Hull:  // one mesh of all hulls: vertices numbered on from 0
                {
                    const auto base = static_cast<std::uint32_t>(hullVertexCount);
                    for (const Eigen::Vector3d &v : o.getVertices())
                        hullVertices.add(v);
                    for (const Eigen::Vector3i &t : o.getTriangles())
                        for (int i = 0; i < 3; ++i)
                            hullTriangles.push_back(base + static_cast<std::uint32_t>(t[i]));
                    hullVertexCount += o.getVertices().size();
                    ++hullCount;
                    break;
                }
            }
        }
        return {{"boxes", packed(boxCount, boxes)},
                {"rotated_boxes", packed(rotatedCount, rotated)},
                {"spheres", packed(sphereCount, spheres)},
                {"hulls",
                 {{"count", hullCount},
                  {"vertices", hullVertices.base64()},
                  {"triangles",
                   cirrt::detail::base64(hullTriangles.data(), hullTriangles.size() * sizeof(std::uint32_t))}}}};
    }

    Json trajectoryScene(const cirrt::ViewerContent &content)
    {
        Json segments = Json::array(), contacts = Json::array();
        double duration = 0.0;
        if (content.trajectory != nullptr)
        {
            for (const cirrt::TrajectorySegment &s : content.trajectory->getSegments())
            {
                const cirrt::MinimumJerkPrimitive::Coefficients c = s.primitive.getPositionCoefficients();
                Json rows = Json::array();
                for (int i = 0; i < 3; ++i)
                    rows.push_back(Json::array({c(i, 0), c(i, 1), c(i, 2), c(i, 3), c(i, 4), c(i, 5)}));
                segments.push_back({{"t0", s.t0}, {"t1", s.t1()}, {"c", rows}});
            }
            for (const cirrt::TrajectoryCollision &c : content.trajectory->getCollisions())
                contacts.push_back({{"t", c.time},
                                    {"position", cirrt::vectorToJson(c.before.position)},
                                    {"point", cirrt::vectorToJson(c.point)},
                                    {"normal", cirrt::vectorToJson(c.normal)},
                                    {"speed_before", c.before.velocity.norm()},
                                    {"speed_after", c.after.velocity.norm()},
                                    {"obstacle", c.obstacle}});
            duration = content.trajectory->getDuration();
        }
        return {{"planner", content.planner},
                {"solved", content.solved},
                {"duration", duration},
                {"segments", segments},
                {"contacts", contacts}};
    }

    Json treeScene(const ompl::base::PlannerData &data, std::size_t maxEdges)
    {
        Floats positions;
        std::vector<std::uint8_t> tags;
        std::vector<std::uint32_t> edges;
        std::vector<unsigned int> targets;
        std::size_t total = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            total += data.getEdges(i, targets);
        const std::size_t limit = maxEdges == 0 ? total : maxEdges;  // 0: every edge
        const std::size_t stride = std::max<std::size_t>(1, (total + limit - 1) / std::max<std::size_t>(limit, 1));
        std::size_t seen = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const auto *state = data.getVertex(i).getState()->as<cirrt::MulticopterStateSpace::StateType>();
            positions.add(state->position3());
            tags.push_back(static_cast<std::uint8_t>(std::clamp(data.getVertex(i).getTag(), 0, 255)));
            targets.clear();
            data.getEdges(i, targets);
            for (unsigned int j : targets)
                if (seen++ % stride == 0 && edges.size() / 2 < limit)
                {
                    edges.push_back(i);
                    edges.push_back(j);
                }
        }
        return {{"vertex_count", data.numVertices()},
                {"positions", positions.base64()},
                {"tags", cirrt::detail::base64(tags.data(), tags.size())},
                {"total_edges", total},
                {"shown_edges", edges.size() / 2},
                {"edges", cirrt::detail::base64(edges.data(), edges.size() * sizeof(std::uint32_t))}};
    }

    Json runsScene(const std::vector<cirrt::ViewerRun> &runs)
    {
        constexpr std::size_t maxPoints = 2000;
        Json out = Json::array();
        for (const cirrt::ViewerRun &run : runs)
        {
            Floats positions;
            const std::size_t n = run.positions.size();
            // every stride-th position and the last: at most maxPoints
            const std::size_t stride = std::max<std::size_t>(1, (n + maxPoints - 2) / (maxPoints - 1));
            for (std::size_t i = 0; i < n; i += stride)
                positions.add(run.positions[i]);
            if (n > 0 && (n - 1) % stride != 0)  // always the last point
                positions.add(run.positions[n - 1]);
            out.push_back({{"label", run.label}, {"success", run.success}, {"positions", positions.base64()}});
        }
        return out;
    }
}  // namespace

nlohmann::json cirrt::viewerScene(const Problem &problem, const ViewerContent &content)
{
    if (!problem.world)
        throw ompl::Exception("viewerScene: the problem '" + problem.name + "' has no world");
    if (content.tree != nullptr &&
        dynamic_cast<const MulticopterStateSpace *>(content.tree->getSpaceInformation()->getStateSpace().get()) ==
            nullptr)
        throw ompl::Exception("viewerScene: the tree must be on a MulticopterStateSpace");
    const World &world = *problem.world;
    Json bounds = nullptr;
    if (world.getBounds())
        bounds = {{"min", vectorToJson(world.getBounds()->min())}, {"max", vectorToJson(world.getBounds()->max())}};
    return {{"format", VIEWER_SCENE_FORMAT},
            {"title", content.title.empty() ? problem.name : content.title},
            {"problem",
             {{"name", problem.name},
              {"dimension", problem.dimension},
              {"start", vectorToJson(problem.start.position)},
              {"goal", vectorToJson(problem.goal.position)},
              {"goal_tolerance", problem.goalTolerance},
              {"vehicle_radius", problem.vehicleRadius}}},
            {"bounds", bounds},
            {"world", worldScene(world)},
            {"trajectory", trajectoryScene(content)},
            {"tree", content.tree != nullptr ? treeScene(*content.tree, content.maxTreeEdges) : Json(nullptr)},
            {"runs", runsScene(content.runs)}};
}
