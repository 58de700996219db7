// OctoMap worlds: greedy merging of grid cells (the union of the boxes is the set of cells, each covered once), a
// map written by the test read back as the same occupied space (sampled points against the boxes it was made
// from), unknown space and bounds, the YAML entry and the problem file, and bad files refused with a message.
#include "TestUtilities.h"

#include "cirrt/collision/OctomapObstacles.h"
#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/World.h"
#include "cirrt/io/ProblemFile.h"

#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

namespace
{
    using cirrt_test::errorOf;

    constexpr double kRes = 0.05;

    std::filesystem::path scratch()
    {
        const auto dir = std::filesystem::temp_directory_path() / ("cirrt_octomap_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir;
    }

    /** The known occupied space: boxes with corners on the 5 cm grid (octomap's cell boundaries are the
        multiples of the resolution). */
    const std::vector<Eigen::AlignedBox3d> &truthBoxes()
    {
        static const std::vector<Eigen::AlignedBox3d> boxes = {
            {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(2.0, 0.1, 1.0)},     // a wall
            {Eigen::Vector3d(0.5, 0.5, 0.0), Eigen::Vector3d(0.7, 0.7, 1.0)},     // a pillar
            {Eigen::Vector3d(-0.4, 0.3, 0.2), Eigen::Vector3d(-0.1, 0.9, 0.35)},  // a shelf
            {Eigen::Vector3d(1.0, 0.1, 0.0), Eigen::Vector3d(1.1, 1.2, 0.5)},     // an arm: an L with the wall
        };
        return boxes;
    }

    bool inTruth(const Eigen::Vector3d &p)
    {
        for (const auto &b : truthBoxes())
            if (b.contains(p))
                return true;
        return false;
    }

    /** An occupancy tree (OcTree, or another of octomap's) with every cell of the truth occupied and the cells around
        them observed free. */
    template <class Tree = octomap::OcTree>
    std::unique_ptr<Tree> truthTree()
    {
        auto tree = std::make_unique<Tree>(kRes);
        for (double x = -0.6 + kRes / 2; x < 2.2; x += kRes)
            for (double y = -0.2 + kRes / 2; y < 1.4; y += kRes)
                for (double z = 0.0 + kRes / 2; z < 1.2; z += kRes)
                    tree->updateNode(octomap::point3d(float(x), float(y), float(z)), inTruth({x, y, z}));
        return tree;
    }

    bool inWorld(const cirrt::World &w, const Eigen::Vector3d &p)
    {
        for (std::size_t i = 0; i < w.getObstacleCount(); ++i)
            if (w.getObstacle(i).getBoundingBox().contains(p))
                return true;
        return false;
    }

    std::string writeText(const std::string &name, const std::string &text)
    {
        const std::string path = (scratch() / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

}  // namespace

TEST(Octomap, MergedCellsCoverEachCellExactlyOnce)
{
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> coordinate(0, 11);
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<Eigen::Vector3i> cells;
        for (int i = 0; i < 800; ++i)
            cells.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
        // and a solid block, which must not stay 60 cells
        for (int z = 20; z < 23; ++z)
            for (int y = 0; y < 4; ++y)
                for (int x = 0; x < 5; ++x)
                    cells.push_back({x, y, z});
        const std::set<std::tuple<int, int, int>> truth = [&]
        {
            std::set<std::tuple<int, int, int>> s;
            for (const auto &c : cells)
                s.insert({c.x(), c.y(), c.z()});
            return s;
        }();
        std::map<std::tuple<int, int, int>, int> covered;
        const std::vector<cirrt::CellBox> boxes = cirrt::mergeCells(cells);
        for (const auto &b : boxes)
            for (int z = b.min.z(); z <= b.max.z(); ++z)
                for (int y = b.min.y(); y <= b.max.y(); ++y)
                    for (int x = b.min.x(); x <= b.max.x(); ++x)
                        ++covered[{x, y, z}];
        EXPECT_EQ(covered.size(), truth.size());
        for (const auto &[cell, count] : covered)
        {
            EXPECT_EQ(count, 1);
            EXPECT_TRUE(truth.count(cell));
        }
        EXPECT_LT(boxes.size(), truth.size());
    }
    // one solid block is one box; an L is two
    std::vector<Eigen::Vector3i> block, ell;
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 10; ++x)
            {
                block.push_back({x, y, z});
                if (x < 2 || y < 2)
                    ell.push_back({x, y, z});
            }
    EXPECT_EQ(cirrt::mergeCells(block).size(), 1u);
    EXPECT_EQ(cirrt::mergeCells(ell).size(), 2u);
}

TEST(Octomap, BinaryAndFullFilesReadBackAsTheOccupiedSpace)
{
    const auto tree = truthTree();
    const std::string bt = (scratch() / "truth.bt").string(), ot = (scratch() / "truth.ot").string();
    ASSERT_TRUE(tree->writeBinary(bt));
    ASSERT_TRUE(tree->write(ot));
    // the same cells in the other occupancy trees octomap has: a coloured one (RGB-D mapping) and a time-stamped
    // one, each written as .bt (occupancy only, header "id ColorOcTree") and as .ot (their own node payload)
    const auto color = truthTree<octomap::ColorOcTree>();
    const auto stamped = truthTree<octomap::OcTreeStamped>();
    for (auto it = color->begin_leafs(), end = color->end_leafs(); it != end; ++it)
        it->setColor(color->isNodeOccupied(*it) ? 200 : 0, 100, 50);
    std::vector<std::string> paths = {bt, ot};
    for (const auto &[name, written] :
         {std::pair{"color.ot", color->write((scratch() / "color.ot").string())},
          std::pair{"color.bt", color->writeBinary((scratch() / "color.bt").string())},
          std::pair{"stamped.ot", stamped->write((scratch() / "stamped.ot").string())},
          std::pair{"stamped.bt", stamped->writeBinary((scratch() / "stamped.bt").string())}})
    {
        ASSERT_TRUE(written) << name;
        paths.push_back((scratch() / name).string());
    }
    std::ifstream colorBt(paths[3]);
    std::string line;
    bool typed = false;
    while (std::getline(colorBt, line) && line != "data")
        typed = typed || line == "id ColorOcTree";
    EXPECT_TRUE(typed) << "a ColorOcTree's .bt says its type";
    for (const std::string &path : paths)
    {
        const cirrt::OctomapObstacles map = cirrt::readOctomap(path);
        EXPECT_DOUBLE_EQ(map.resolution, kRes);
        const std::shared_ptr<cirrt::World> world = cirrt::World::load(path);
        ASSERT_EQ(world->getObstacleCount(), map.boxes.size()) << path;
        // the cells of the truth: wall 40 x 2 x 20, pillar 4 x 4 x 20, shelf 6 x 12 x 3, the L's arm 2 x 22 x 10
        EXPECT_EQ(map.cells, 1600u + 320u + 216u + 440u) << path;
        EXPECT_LT(map.boxes.size(), 12u) << "greedy merging of " << map.cells << " cells";
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> x(-0.6, 2.2), y(-0.2, 1.4), z(0.0, 1.2);
        int inside = 0;
        for (int i = 0; i < 20000; ++i)
        {
            const Eigen::Vector3d p(x(rng), y(rng), z(rng));
            const bool truth = inTruth(p);
            inside += truth;
            ASSERT_EQ(inWorld(*world, p), truth) << path << ": " << p.transpose();
        }
        EXPECT_GT(inside, 1000);
    }
}

TEST(Octomap, UnknownSpaceAndBoundsAndTheYamlEntry)
{
    const auto tree = truthTree();
    const std::string bt = (scratch() / "entry.bt").string();
    ASSERT_TRUE(tree->writeBinary(bt));
    // bounds clip the wall at x = 1.5; unknown space (beyond x = 2.2, observed only up to there) is occupied
    const std::string yaml = "obstacles:\n"
                             "  - name: room\n"
                             "    octomap: {file: entry.bt, unknown: occupied, bounds: {min: [0, -0.2, 0], max: [2.5, 1.4, 1.2]}}\n"
                             "  - box: {center: [5, 5, 5], size: [1, 1, 1]}\n";
    const std::string path = writeText("entry.yaml", yaml);
    const std::shared_ptr<cirrt::World> world = cirrt::World::load(path);
    EXPECT_EQ(world->getObstacle(0).getName(), "room_0");
    // the map's boxes are compact and named room_<k>; the box after them keeps its name from the file
    const std::size_t last = world->getObstacleCount() - 1;
    EXPECT_TRUE(world->isAxisAlignedBox(0));
    EXPECT_EQ(world->getObstacleName(last - 1), "room_" + std::to_string(last - 1));
    EXPECT_EQ(world->getObstacleName(last), "obstacle_1");
    EXPECT_EQ(world->findObstacle("obstacle_1"), last);
    EXPECT_EQ(world->findObstacle("room_1"), 1u);
    EXPECT_TRUE(inWorld(*world, {5, 5, 5}));
    EXPECT_TRUE(inWorld(*world, {1.0, 0.05, 0.5}));   // the wall
    EXPECT_FALSE(inWorld(*world, {-0.2, 0.5, 0.3}));  // the shelf is outside the bounds
    EXPECT_FALSE(inWorld(*world, {1.5, 0.5, 0.5}));   // observed free
    EXPECT_TRUE(inWorld(*world, {2.35, 0.5, 0.5}));   // unknown, inside the bounds
    EXPECT_FALSE(inWorld(*world, {2.6, 0.5, 0.5}));   // outside the bounds
    // without unknown: occupied, unknown space is free
    const std::string free = writeText("free.yaml", "obstacles:\n  - octomap: {file: entry.bt}\n");
    EXPECT_FALSE(inWorld(*cirrt::World::load(free), {2.35, 0.5, 0.5}));
    EXPECT_TRUE(inWorld(*cirrt::World::load(free), {-0.2, 0.5, 0.3}));
}

TEST(Octomap, ProblemFileWorldMayBeAMap)
{
    const auto tree = truthTree();
    ASSERT_TRUE(tree->writeBinary((scratch() / "problem.bt").string()));
    const std::string cfg = "[problem]\nworld = problem.bt\nstart.x = 1.5\nstart.y = 0.5\nstart.z = 0.5\n"
                            "goal.x = 0.2\ngoal.y = 1.0\ngoal.z = 0.5\nvolume.min.x = -1\nvolume.min.y = -1\n"
                            "volume.min.z = -1\nvolume.max.x = 3\nvolume.max.y = 2\nvolume.max.z = 2\n";
    const cirrt::Problem p = cirrt::parseProblem(cfg, "map.cfg", scratch().string());
    EXPECT_GT(p.world->getObstacleCount(), 3u);
    EXPECT_TRUE(inWorld(*p.world, {1.0, 0.05, 0.5}));
}

TEST(Octomap, BadFilesAreRefusedWithTheReason)
{
    EXPECT_NE(errorOf([] { cirrt::readOctomap("/nonexistent.bt"); }).find("/nonexistent.bt: cannot open"),
              std::string::npos);
    const std::string text = writeText("text.bt", "obstacles: []\n");
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(text); }).find("text.bt: not an OctoMap file"), std::string::npos);
    // a good file cut in half
    const auto tree = truthTree();
    std::ostringstream whole;
    tree->writeBinary(whole);
    const std::string cut = writeText("cut.bt", whole.str().substr(0, whole.str().size() / 2));
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(cut); }).find("truncated or corrupt"), std::string::npos)
        << errorOf([&] { cirrt::readOctomap(cut); });
    const std::string header = "# Octomap OcTree binary file\nid OcTree\n";
    const std::string zero = writeText("zero.bt", header + "size 10\nres 0\ndata\n");
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(zero); }).find("header key 'res'"), std::string::npos);
    const std::string huge = writeText("huge.bt", header + "size 100000000\nres 0.05\ndata\n");
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(huge); }).find("100000000 nodes, more than the limit"),
              std::string::npos);
    // a map at the node limit is read; one node fewer allowed and it is refused before its data, with its size
    {
        const std::string exact = (scratch() / "limit.bt").string();
        ASSERT_TRUE(tree->writeBinary(exact));
        cirrt::OctomapSettings limit;
        limit.maxNodes = tree->size();
        EXPECT_EQ(cirrt::readOctomap(exact, limit).nodes, tree->size());
        limit.maxNodes = tree->size() - 1;
        EXPECT_NE(errorOf([&] { cirrt::readOctomap(exact, limit); })
                      .find(std::to_string(tree->size()) + " nodes, more than the limit of " +
                            std::to_string(tree->size() - 1)),
                  std::string::npos)
            << errorOf([&] { cirrt::readOctomap(exact, limit); });
    }
    // a .ot of a tree that is not an occupancy map (or not one octomap's full reader knows) names its type
    const std::string counting = writeText("counting.ot", "# Octomap OcTree file\nid CountingOcTree\nsize 1\nres 0.1\ndata\n");
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(counting); })
                  .find("header key 'id': .ot files of type 'CountingOcTree' are not read (OcTree, ColorOcTree"),
              std::string::npos);
    const std::string noType = writeText("untyped.bt", "# Octomap OcTree binary file\nsize 1\nres 0.1\ndata\n");
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(noType); }).find("no 'id' line"), std::string::npos);
    // corrupt data: octomap's readers would follow its child bits for ever (until memory is exhausted); the node
    // stream is walked first. Bytes 0xff: every child an inner node, deeper than octomap's 16 levels; a file cut
    // off: it ends before the header's node count.
    const std::string garbage(4000, '\xff');
    const std::string deepBt = writeText("deep.bt", header + "size 100000\nres 0.05\ndata\n" + garbage);
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(deepBt); }).find("deeper than octomap's 16 levels"), std::string::npos)
        << errorOf([&] { cirrt::readOctomap(deepBt); });
    const std::string deepOt =
        writeText("deep.ot", "# Octomap OcTree file\nid ColorOcTree\nsize 100000\nres 0.05\ndata\n" + garbage);
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(deepOt); }).find("deeper than octomap's 16 levels"), std::string::npos);
    {
        const std::string whole = (scratch() / "whole.ot").string();
        ASSERT_TRUE(tree->write(whole));
        std::ifstream in(whole, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string cutOt = writeText("cut.ot", bytes.substr(0, bytes.size() * 2 / 3));
        EXPECT_NE(errorOf([&] { cirrt::readOctomap(cutOt); }).find("truncated or corrupt data: the file ends before the header's"),
                  std::string::npos)
            << errorOf([&] { cirrt::readOctomap(cutOt); });
    }
    cirrt::OctomapSettings unknown;
    unknown.unknownOccupied = true;
    EXPECT_NE(errorOf([&] { cirrt::readOctomap(cut, unknown); }).find("give the bounds"), std::string::npos);
    // in a YAML world the message names the entry and the key
    const std::string yaml = writeText("bad.yaml", "obstacles:\n  - octomap: {file: huge.bt}\n");
    EXPECT_NE(errorOf([&] { cirrt::World::load(yaml); }).find("obstacle 0 (octomap_0): key 'octomap.file'"),
              std::string::npos);
}

#ifdef CIRRT_MAKE_ROOM_MAP
TEST(Octomap, TheGeneratorsRoomIsTheSameOccupiedSpaceInEveryTreeTypeAndFile)
{
    // demos/make_room_map scans the room into an OcTree or a ColorOcTree and writes .bt (maximum likelihood,
    // pruned) or .ot (every node's log-odds, and colour): the same occupied cells and merged boxes from each
    const auto make = [](const std::string &name, const std::string &type)
    {
        const std::string path = (scratch() / name).string();
        const std::string command =
            std::string(CIRRT_MAKE_ROOM_MAP) + " '" + path + "' --tree " + type + " > '" + path + ".log'";
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        return path;
    };
    const cirrt::OctomapObstacles reference = cirrt::readOctomap(make("room.bt", "OcTree"));
    EXPECT_EQ(reference.occupiedLeaves, 36308u);  // the committed room.bt's (MakeRoomMap.RebuildsTheCommittedMap)
    for (const auto &[name, type] : {std::pair{"room.ot", "OcTree"}, std::pair{"room_color.bt", "ColorOcTree"},
                                     std::pair{"room_color.ot", "ColorOcTree"}})
    {
        const cirrt::OctomapObstacles map = cirrt::readOctomap(make(name, type));
        EXPECT_EQ(map.cells, reference.cells) << name;
        ASSERT_EQ(map.boxes.size(), reference.boxes.size()) << name;
        for (std::size_t i = 0; i < map.boxes.size(); ++i)
            ASSERT_TRUE(map.boxes[i].min() == reference.boxes[i].min() && map.boxes[i].max() == reference.boxes[i].max())
                << name << ": box " << i;
    }
    EXPECT_GT(cirrt::readOctomap((scratch() / "room.ot").string()).nodes, reference.nodes);  // unpruned
}
#endif

TEST(Octomap, NodeStreamsAreReadToOctomapsDepthAndNoDeeper)
{
    // a chain of inner nodes down to one occupied cell: at the deepest level octomap has (16) it is read, one level
    // deeper it is refused before octomap reads it (its readers would follow the chain)
    const auto chain = [](bool binary, int depth, const std::string &id)
    {
        // binary: a record of 2 bytes per inner node, child 0's code 11 (inner) or, in the last, 10 (occupied leaf);
        // full: per node its log-odds (1.0f, little endian), a ColorOcTree's 3 colour bytes, and its child bits
        const std::string payload = std::string("\x00\x00\x80\x3f", 4) + (id == "ColorOcTree" ? "abc" : "");
        std::string data;
        for (int d = 0; d < depth; ++d)
            data += binary ? std::string("\x03\x00", 2) : payload + std::string("\x01", 1);
        data += binary ? std::string("\x02\x00", 2) : payload + std::string("\x00", 1);
        // the nodes: binary, the root, the inner ones and the leaf (the leaf has no record); full, one a record
        const std::size_t nodes = static_cast<std::size_t>(depth) + (binary ? 2 : 1);
        return (binary ? "# Octomap OcTree binary file\nid " : "# Octomap OcTree file\nid ") + id + "\nsize " +
               std::to_string(nodes) + "\nres 0.1\ndata\n" + data;
    };
    for (const std::string id : {"OcTree", "ColorOcTree"})
    {
        // the leaf at depth 16: .bt, 15 records of inner nodes and the record that holds the leaf; .ot, 16 records
        // of inner nodes and the leaf's
        const std::string okBt = writeText("ok.bt", chain(true, 15, id));
        const std::string okOt = writeText("ok.ot", chain(false, 16, id));
        for (const std::string &path : {okBt, okOt})
        {
            const cirrt::OctomapObstacles map = cirrt::readOctomap(path);
            EXPECT_EQ(map.cells, 1u) << path << " " << id;
            EXPECT_EQ(map.occupiedLeaves, 1u) << path << " " << id;
        }
        const std::string deepBt = writeText("deeper.bt", chain(true, 16, id));
        const std::string deepOt = writeText("deeper.ot", chain(false, 17, id));
        for (const std::string &path : {deepBt, deepOt})
            EXPECT_NE(errorOf([&] { cirrt::readOctomap(path); }).find("deeper than octomap's 16 levels"),
                      std::string::npos)
                << path << " " << id << ": " << errorOf([&] { cirrt::readOctomap(path); });
    }
    // a header of no nodes: an empty map, whatever follows (octomap's own reader would read a root from it)
    const std::string empty =
        writeText("empty.ot", "# Octomap OcTree file\nid OcTree\nsize 0\nres 0.1\ndata\n" + std::string(100, '\xff'));
    EXPECT_EQ(cirrt::readOctomap(empty).cells, 0u);
}

namespace
{
    /** A map of the cells whose centres satisfy \e occupied in the box [lo, hi], written and read back. */
    std::shared_ptr<cirrt::World> voxelWorld(const std::string &name, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                                             const std::function<bool(const Eigen::Vector3d &)> &occupied)
    {
        octomap::OcTree tree(kRes);
        for (double x = lo.x() + kRes / 2; x < hi.x(); x += kRes)
            for (double y = lo.y() + kRes / 2; y < hi.y(); y += kRes)
                for (double z = lo.z() + kRes / 2; z < hi.z(); z += kRes)
                    if (occupied({x, y, z}))
                        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), true);
        const std::string path = (scratch() / name).string();
        EXPECT_TRUE(tree.writeBinary(path));
        return cirrt::World::load(path);
    }

    /** Angles (deg) between the reported and the true normal of the first contacts of \e n random primitives
        flown from x in [0, 0.5] towards +x into the wall. */
    std::vector<double> wallNormalErrors(const std::shared_ptr<cirrt::World> &world, const Eigen::Vector3d &normal,
                                         int n, std::size_t &boxes)
    {
        boxes = world->getObstacleCount();
        const cirrt::RapidCollisionDetector detector(world, 0.1, 1e-4);
        std::mt19937_64 rng(17);
        std::uniform_real_distribution<double> u(-1, 1), x0(0.0, 0.5), duration(0.6, 2.0);
        std::vector<double> angles;
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d p0(x0(rng), 0.6 * u(rng), 0.6 * u(rng));
            const Eigen::Vector3d pf(2.0, 0.6 * u(rng), 0.6 * u(rng));
            const Eigen::Vector3d v0(1.0 + u(rng), 0.5 * u(rng), 0.5 * u(rng));
            const cirrt::MinimumJerkPrimitive primitive(p0, v0, zero, pf, v0, zero, duration(rng));
            const cirrt::CollisionResult r = detector.firstContact(primitive);
            if (r.status != cirrt::CollisionStatus::Contact || r.contact.time <= 0.0)
                continue;
            const double c = std::clamp(r.contact.normal.dot(normal), -1.0, 1.0);
            angles.push_back(std::acos(c) * 180.0 / M_PI);
        }
        return angles;
    }

    double quantile(std::vector<double> v, double q)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * (v.size() - 1))];
    }
}  // namespace

TEST(Octomap, AFlatVoxelWallGivesItsNormalEverywhereIncludingSeams)
{
    // the face at x = 1 is flat; bumps on the back split the wall into many merged boxes with coplanar faces
    std::mt19937_64 rng(3);
    std::set<std::pair<int, int>> bumps;
    for (int i = 0; i < 120; ++i)
        bumps.insert({std::uniform_int_distribution<int>(-20, 19)(rng), std::uniform_int_distribution<int>(-20, 19)(rng)});
    const auto world = voxelWorld("flat_wall.bt", {0.9, -1.0, -1.0}, {1.3, 1.0, 1.0},
                                  [&](const Eigen::Vector3d &c)
                                  {
                                      const std::pair<int, int> cell{int(std::floor(c.y() / kRes)),
                                                                     int(std::floor(c.z() / kRes))};
                                      return c.x() > 1.0 && (c.x() < 1.1 || (c.x() < 1.2 && bumps.count(cell)));
                                  });
    std::size_t boxes = 0;
    const std::vector<double> angles = wallNormalErrors(world, -Eigen::Vector3d::UnitX(), 10000, boxes);
    std::cout << "[ stats    ] flat voxel wall: " << boxes << " merged boxes, " << angles.size()
              << " contacts, worst normal error " << quantile(angles, 1.0) << " deg" << std::endl;
    EXPECT_GT(boxes, 50u);
    EXPECT_GT(angles.size(), 8000u);
    EXPECT_LT(quantile(angles, 1.0), 1.0);
}

TEST(Octomap, ASlantedVoxelWallGivesStaircaseNormals)
{
    // a wall at 30 degrees to the grid: the voxels make a staircase, whose faces and edges the vehicle really
    // touches; reported, not bounded (what the planner does with it: README, OctoMap worlds)
    const double a = 30.0 * M_PI / 180.0;
    const Eigen::Vector3d n(-std::cos(a), -std::sin(a), 0.0);  // towards the vehicle
    const Eigen::Vector3d q(1.0, 0.0, 0.0);
    const auto world = voxelWorld("slanted_wall.bt", {0.4, -1.2, -1.0}, {1.8, 1.2, 1.0},
                                  [&](const Eigen::Vector3d &c)
                                  {
                                      const double behind = -n.dot(c - q);
                                      return behind >= 0.0 && behind <= 0.15;
                                  });
    std::size_t boxes = 0;
    const std::vector<double> angles = wallNormalErrors(world, n, 10000, boxes);
    std::cout << "[ stats    ] slanted voxel wall (30 deg): " << boxes << " merged boxes, " << angles.size()
              << " contacts; normal error median " << quantile(angles, 0.5) << " deg, 90th percentile "
              << quantile(angles, 0.9) << ", worst " << quantile(angles, 1.0) << std::endl;
    EXPECT_GT(angles.size(), 5000u);
    // a staircase of 5 cm steps under a 0.1 m vehicle: the normal lies between the two faces' (30 and 60 deg off)
    EXPECT_LE(quantile(angles, 1.0), 60.0 + 1e-6);
}
