// World::parse() and World::load(): the YAML world format checked into a World, and OctoMap files.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// World files: the YAML world format and OctoMap files (World::parse(), World::load()).

#include "cirrt/collision/World.h"

#include "cirrt/collision/OctomapObstacles.h"

#include "YamlTree.h"

#include <ompl/util/Exception.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

namespace
{
    /** Where a value sits in the file, for error messages: "tunnel.yaml: obstacle 2 (top_wall)"; the text is
        made only for a message (a world file may hold 10^6 obstacles). */
    struct Where
    {
        const std::string &source;
        /** The obstacle's index in the file, if the value is in one. */
        std::optional<std::size_t> obstacle;
        /** The obstacle's name, once known. */
        std::string name;

        [[noreturn]] void fail(std::string_view key, const std::string &what) const
        {
            std::string text = source;
            if (obstacle)
            {
                text += ": obstacle " + std::to_string(*obstacle);
                if (!name.empty())
                    text += " (" + name + ")";
            }
            throw ompl::Exception(text + ": key '" + std::string(key) + "': " + what);
        }
    };

    std::string join(std::string_view a, std::string_view b)
    {
        std::string s(a);
        s += b;
        return s;
    }

    std::string describe(const cirrt::yaml::Node &node)
    {
        if (!node.IsDefined() || node.IsNull())
            return "nothing";
        if (node.IsScalar())
            return "'" + node.Scalar() + "'";
        return node.IsSequence() ? "a list" : "a map";
    }

    /** A number as strtod() reads it (the slow path of number(): a leading '+', hexadecimal), or false. */
    bool strtodNumber(std::string_view view, double &value)
    {
        const std::string text(view);
        if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
            return false;
        char *end = nullptr;
        value = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0';
    }

    /** The finite number \e node holds; \e key (with [element] if element >= 0) names it in messages. */
    double number(const cirrt::yaml::Node &node, const Where &where, std::string_view key, int element = -1)
    {
        const auto fail = [&](const std::string &what)
        { where.fail(element < 0 ? std::string(key) : join(key, "[" + std::to_string(element) + "]"), what); };
        if (!node.IsDefined() || !node.IsScalar())
            fail("expected a number, got " + describe(node));
        const std::string_view text = node.ScalarView();
        double value = 0.0;
        if (text == ".inf" || text == "+.inf" || text == "-.inf" || text == ".nan" || text == ".Inf" ||
            text == "-.Inf" || text == ".NaN")
            value = std::numeric_limits<double>::infinity();  // YAML's infinities and NaN: not finite
        else
        {
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if ((error != std::errc() || end != text.data() + text.size()) && !strtodNumber(text, value))
                fail("expected a number, got " + describe(node));
        }
        if (!std::isfinite(value))
            fail("expected a finite number, got " + describe(node));
        return value;
    }

    Eigen::Vector3d vector3(const cirrt::yaml::Node &node, const Where &where, std::string_view key)
    {
        if (!node.IsDefined() || !node.IsSequence() || node.size() != 3)
            where.fail(key, "expected a list of 3 numbers, got " +
                                (node.IsSequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
        return {number(node[0], where, key, 0), number(node[1], where, key, 1), number(node[2], where, key, 2)};
    }

    cirrt::yaml::Node requireMap(const cirrt::yaml::Node &node, const Where &where, std::string_view key)
    {
        if (!node.IsMap())
            where.fail(key, "expected a map, got " + describe(node));
        return node;
    }

    /** Every key of \e map is one of \e allowed (at most 16), and none is given twice. */
    void onlyKeys(const cirrt::yaml::Node &map, std::initializer_list<std::string_view> allowed, const Where &where,
                  std::string_view prefix)
    {
        unsigned int seen = 0;
        map.forEachEntry(
            [&](const cirrt::yaml::Node &key, const cirrt::yaml::Node &)
            {
                if (!key.IsScalar())
                    where.fail(join(prefix, "<key>"),
                               "keys must be plain names, got " + describe(key) + " as a key");
                const std::string_view name = key.ScalarView();
                unsigned int bit = 1;
                for (const std::string_view a : allowed)
                {
                    if (a == name)
                    {
                        if ((seen & bit) != 0)
                            where.fail(join(prefix, name), "given twice");
                        seen |= bit;
                        return;
                    }
                    bit <<= 1;
                }
                std::vector<std::string_view> sorted(allowed);
                std::sort(sorted.begin(), sorted.end());
                std::string list;
                for (const std::string_view a : sorted)
                    list += (list.empty() ? "" : ", ") + std::string(a);
                where.fail(join(prefix, name), "unknown key (expected one of: " + list + ")");
            });
    }

    cirrt::yaml::Node required(const cirrt::yaml::Node &map, std::string_view name, const Where &where,
                               std::string_view prefix)
    {
        const cirrt::yaml::Node node = map[name];
        if (!node.IsDefined())
            where.fail(join(prefix, name), "missing");
        return node;
    }

    /** The entry's "name" (or \e fallback), added to \e where for the messages that follow. */
    std::string entryName(const cirrt::yaml::Node &item, const std::string &fallback, Where &where)
    {
        std::string name = fallback;
        const cirrt::yaml::Node given = item["name"];
        if (given.IsDefined())
        {
            if (!given.IsScalar())
                where.fail("name", "expected a string, got " + describe(given));
            name = given.Scalar();
        }
        where.name = name;
        return name;
    }

    /** Obstacle \e index of the file into \e world: a box without a rotation as a compact AxisAlignedBox, the
        others as ConvexObstacle. */
    void addEntry(cirrt::World &world, const cirrt::yaml::Node &item, std::size_t index, const std::string &source)
    {
        Where where{source, index, ""};
        if (!item.IsMap())
            where.fail("obstacles[" + std::to_string(index) + "]", "expected a map, got " + describe(item));
        const std::string name = entryName(item, "obstacle_" + std::to_string(index), where);
        onlyKeys(item, {"name", "box", "sphere", "convex"}, where, "");
        const int kinds = item["box"].IsDefined() + item["sphere"].IsDefined() + item["convex"].IsDefined();
        if (kinds != 1)
            where.fail("box|sphere|convex",
                       kinds == 0 ? "missing: each obstacle needs one shape" : "more than one shape in one obstacle");
        if (item["box"].IsDefined())
        {
            const cirrt::yaml::Node box = requireMap(item["box"], where, "box");
            onlyKeys(box, {"center", "size", "rpy"}, where, "box.");
            const Eigen::Vector3d center = vector3(required(box, "center", where, "box."), where, "box.center");
            const Eigen::Vector3d size = vector3(required(box, "size", where, "box."), where, "box.size");
            for (int i = 0; i < 3; ++i)
                if (!(size[i] > 0.0))
                    where.fail("box.size[" + std::to_string(i) + "]",
                               "must be positive, got " + std::to_string(size[i]));
            const Eigen::Vector3d rpy =
                box["rpy"].IsDefined() ? vector3(box["rpy"], where, "box.rpy") : Eigen::Vector3d::Zero();
            if (rpy.isZero(0.0))
                // named as in the file: its own name, or obstacle_<its index in the file>
                world.addBox(cirrt::AxisAlignedBox(center, size / 2),
                             item["name"].IsDefined() || index != world.getObstacleCount() ? name : "");
            else
                world.addObstacle(cirrt::ConvexObstacle::box(name, center, size, rpy));
            return;
        }
        if (item["sphere"].IsDefined())
        {
            const cirrt::yaml::Node sphere = requireMap(item["sphere"], where, "sphere");
            onlyKeys(sphere, {"center", "radius"}, where, "sphere.");
            const Eigen::Vector3d center =
                vector3(required(sphere, "center", where, "sphere."), where, "sphere.center");
            const double radius = number(required(sphere, "radius", where, "sphere."), where, "sphere.radius");
            if (!(radius > 0.0))
                where.fail("sphere.radius", "must be positive, got " + std::to_string(radius));
            world.addObstacle(cirrt::ConvexObstacle::sphere(name, center, radius));
            return;
        }
        const cirrt::yaml::Node convex = requireMap(item["convex"], where, "convex");
        onlyKeys(convex, {"vertices"}, where, "convex.");
        const cirrt::yaml::Node list = required(convex, "vertices", where, "convex.");
        if (!list.IsSequence() || list.size() < 4)
            where.fail("convex.vertices",
                       "expected a list of at least 4 non-coplanar vertices, got " +
                           (list.IsSequence() ? "a list of " + std::to_string(list.size()) : describe(list)));
        std::vector<Eigen::Vector3d> vertices;
        const std::vector<cirrt::yaml::Node> points = list.children();
        for (std::size_t k = 0; k < points.size(); ++k)
            vertices.push_back(vector3(points[k], where, "convex.vertices[" + std::to_string(k) + "]"));
        try
        {
            world.addObstacle(cirrt::ConvexObstacle::hull(name, vertices));
        }
        catch (const ompl::Exception &e)
        {
            where.fail("convex.vertices", e.what());
        }
    }

    /** An obstacle entry {octomap: {file: map.bt, unknown: free|occupied, bounds: {min, max}}, name: ..}: the
        map's boxes, the file relative to the world file's folder. */
    void addOctomapEntry(cirrt::World &world, const cirrt::yaml::Node &item, std::size_t index,
                         const std::string &source)
    {
        Where where{source, index, ""};
        onlyKeys(item, {"name", "octomap"}, where, "");
        const std::string name = entryName(item, "octomap_" + std::to_string(index), where);
        const cirrt::yaml::Node map = requireMap(item["octomap"], where, "octomap");
        onlyKeys(map, {"file", "unknown", "bounds"}, where, "octomap.");
        const cirrt::yaml::Node file = required(map, "file", where, "octomap.");
        if (!file.IsScalar() || file.Scalar().empty())
            where.fail("octomap.file", "expected a file name, got " + describe(file));
        std::filesystem::path path(file.Scalar());
        if (path.is_relative())
            path = std::filesystem::path(source).parent_path() / path;
        cirrt::OctomapSettings settings;
        if (map["unknown"].IsDefined())
        {
            const std::string unknown = map["unknown"].IsScalar() ? map["unknown"].Scalar() : "";
            if (unknown != "free" && unknown != "occupied")
                where.fail("octomap.unknown", "expected free or occupied, got " + describe(map["unknown"]));
            settings.unknownOccupied = unknown == "occupied";
        }
        if (map["bounds"].IsDefined())
        {
            const cirrt::yaml::Node bounds = requireMap(map["bounds"], where, "octomap.bounds");
            onlyKeys(bounds, {"min", "max"}, where, "octomap.bounds.");
            const Eigen::Vector3d lo =
                vector3(required(bounds, "min", where, "octomap.bounds."), where, "octomap.bounds.min");
            const Eigen::Vector3d hi =
                vector3(required(bounds, "max", where, "octomap.bounds."), where, "octomap.bounds.max");
            if (!(lo.array() < hi.array()).all())
                where.fail("octomap.bounds", "min must be below max on every axis");
            settings.bounds = Eigen::AlignedBox3d(lo, hi);
        }
        else if (settings.unknownOccupied)
            where.fail("octomap.bounds", "missing: unknown: occupied needs the bounds to fill");
        try
        {
            world.addBoxes(cirrt::readOctomap(path.lexically_normal().string(), settings).boxes, name);
        }
        catch (const ompl::Exception &e)
        {
            where.fail("octomap.file", e.what());
        }
    }
}  // namespace

std::shared_ptr<cirrt::World> cirrt::World::parse(const std::string &yaml, const std::string &source)
{
    std::unique_ptr<cirrt::yaml::Document> document;
    try
    {
        document = std::make_unique<cirrt::yaml::Document>(yaml);
    }
    catch (const cirrt::yaml::SyntaxError &e)
    {
        throw ompl::Exception(source + ": line " + std::to_string(e.line) + ": not valid YAML: " + e.what());
    }
    const cirrt::yaml::Node root = document->root();
    const Where top{source, std::nullopt, ""};
    if (!root.IsMap())
        throw ompl::Exception(source + ": expected a map with the keys 'bounds' and 'obstacles', got " +
                              describe(root));
    onlyKeys(root, {"bounds", "obstacles"}, top, "");
    auto world = std::make_shared<World>();
    if (root["bounds"].IsDefined())
    {
        const cirrt::yaml::Node bounds = requireMap(root["bounds"], top, "bounds");
        onlyKeys(bounds, {"min", "max"}, top, "bounds.");
        const Eigen::Vector3d lo = vector3(required(bounds, "min", top, "bounds."), top, "bounds.min");
        const Eigen::Vector3d hi = vector3(required(bounds, "max", top, "bounds."), top, "bounds.max");
        for (int i = 0; i < 3; ++i)
            if (!(lo[i] < hi[i]))
                top.fail("bounds", "min must be below max on every axis, axis " + std::to_string(i) + " has " +
                                       std::to_string(lo[i]) + " >= " + std::to_string(hi[i]));
        world->setBounds(Eigen::AlignedBox3d(lo, hi));
    }
    const cirrt::yaml::Node obstacles = root["obstacles"];
    if (obstacles.IsDefined() && !obstacles.IsNull())
    {
        if (!obstacles.IsSequence())
            top.fail("obstacles", "expected a list, got " + describe(obstacles));
        const std::vector<cirrt::yaml::Node> items = obstacles.children();
        world->boxes_.reserve(items.size());
        world->slots_.reserve(items.size());
        for (std::size_t i = 0; i < items.size(); ++i)
            if (items[i].IsMap() && items[i]["octomap"].IsDefined())
                addOctomapEntry(*world, items[i], i, source);
            else
                addEntry(*world, items[i], i, source);
    }
    world->buildIndex();  // ready to plan
    return world;
}

std::shared_ptr<cirrt::World> cirrt::World::load(const std::string &path)
{
    const std::string extension = std::filesystem::path(path).extension().string();
    if (extension == ".bt" || extension == ".ot")
    {
        auto world = std::make_shared<World>();
        world->addBoxes(readOctomap(path).boxes, std::filesystem::path(path).stem().string());
        world->buildIndex();  // ready to plan
        return world;
    }
    std::ifstream in(path);
    if (!in)
        throw ompl::Exception(path + ": cannot open the world file");
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), path);
}
