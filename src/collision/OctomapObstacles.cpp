// mergeCells()'s greedy box growth over sorted cell keys, and readOctomap()'s checked reading of every occupancy
// tree OctoMap writes (OcTree, ColorOcTree, OcTreeStamped).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/OctomapObstacles.h"

#include "cirrt/primitive/Format.h"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>

namespace
{
    /** The sorted cells (by z, then y, then x: the order mergeCells() grows boxes in) as 64-bit keys, 21 bits an
        axis with x lowest, so that the cell after (x, y, z) along x has the next key; and which cells are covered
        by a box already. Lookups gallop forward from the cell being grown, whose neighbours all come after it. */
    class CellSet
    {
    public:
        static constexpr int bits = 21;
        static constexpr int offset = 1 << (bits - 1);

        explicit CellSet(const std::vector<Eigen::Vector3i> &cells)
        {
            keys_.reserve(cells.size());
            for (const Eigen::Vector3i &c : cells)
            {
                if ((c.array() < -offset).any() || (c.array() >= offset).any())
                    throw ompl::Exception("mergeCells: cell (" + std::to_string(c.x()) + ", " + std::to_string(c.y()) +
                                          ", " + std::to_string(c.z()) + ") is outside [-2^20, 2^20) on an axis");
                keys_.push_back(key(c));
            }
            std::sort(keys_.begin(), keys_.end());
            keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
            taken_.assign(keys_.size(), 0);
        }

        static std::uint64_t key(const Eigen::Vector3i &c)
        {
            return (static_cast<std::uint64_t>(c.z() + offset) << (2 * bits)) |
                   (static_cast<std::uint64_t>(c.y() + offset) << bits) | static_cast<std::uint64_t>(c.x() + offset);
        }

        static Eigen::Vector3i cell(std::uint64_t k)
        {
            const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
            return {static_cast<int>(k & mask) - offset, static_cast<int>((k >> bits) & mask) - offset,
                    static_cast<int>(k >> (2 * bits)) - offset};
        }

        std::size_t size() const
        {
            return keys_.size();
        }

        std::uint64_t at(std::size_t i) const
        {
            return keys_[i];
        }

        bool taken(std::size_t i) const
        {
            return taken_[i] != 0;
        }

        /** The position of the first key >= \e k at or after \e from (size() if none). */
        std::size_t find(std::uint64_t k, std::size_t from) const
        {
            std::size_t step = 1, lo = from, hi = from;
            while (hi < keys_.size() && keys_[hi] < k)
            {
                lo = hi + 1;
                hi = from + step;
                step *= 2;
            }
            hi = std::min(hi, keys_.size());
            return static_cast<std::size_t>(std::lower_bound(keys_.begin() + static_cast<std::ptrdiff_t>(lo),
                                                             keys_.begin() + static_cast<std::ptrdiff_t>(hi), k) -
                                            keys_.begin());
        }

        /** True when the \e length cells from key \e k along x are all in the set and free; \e from: a position
            at or before them, moved to the first of them. */
        bool freeRun(std::uint64_t k, int length, std::size_t &from) const
        {
            from = find(k, from);
            if (from + static_cast<std::size_t>(length) > keys_.size())
                return false;
            for (int x = 0; x < length; ++x)
                if (keys_[from + x] != k + static_cast<std::uint64_t>(x) || taken_[from + x] != 0)
                    return false;
            return true;
        }

        /** Mark \e length cells from position \e at as covered. */
        void take(std::size_t at, int length)
        {
            std::fill(taken_.begin() + static_cast<std::ptrdiff_t>(at),
                      taken_.begin() + static_cast<std::ptrdiff_t>(at) + length, 1);
        }

    private:
        std::vector<std::uint64_t> keys_;
        std::vector<char> taken_;
    };

    [[noreturn]] void fail(const std::string &path, const std::string &what)
    {
        throw ompl::Exception(path + ": " + what);
    }

    struct Header
    {
        bool binary{true};
        std::string id;
        double resolution{0.0};
        std::size_t size{0};
    };

    /** The header of a .bt or .ot file, checked before octomap reads a byte of the data. */
    Header readHeader(std::istream &in, const std::string &path, const cirrt::OctomapSettings &settings)
    {
        Header h;
        std::string line;
        if (!std::getline(in, line))
            fail(path, "empty file: not an OctoMap file");
        if (line.rfind("# Octomap OcTree binary file", 0) == 0)
            h.binary = true;
        else if (line.rfind("# Octomap OcTree file", 0) == 0)
            h.binary = false;
        else
            fail(path, "not an OctoMap file (its first line is not '# Octomap OcTree binary file' or "
                       "'# Octomap OcTree file')");
        bool haveSize = false, haveRes = false, data = false;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#')
                continue;
            std::istringstream words(line);
            std::string key, value;
            words >> key >> value;
            if (key == "data")
            {
                data = true;
                break;
            }
            if (key == "id")
                h.id = value;
            else if (key == "size")
            {
                char *end = nullptr;
                const double n = std::strtod(value.c_str(), &end);
                if (value.empty() || *end != '\0' || !(n >= 0.0) || n != std::floor(n))
                    fail(path, "header key 'size': expected a node count, got '" + value + "'");
                if (n > static_cast<double>(settings.maxNodes))
                    fail(path, "header key 'size': " + value + " nodes, more than the limit of " +
                                   std::to_string(settings.maxNodes) + " (OctomapSettings::maxNodes)");
                h.size = static_cast<std::size_t>(n);
                haveSize = true;
            }
            else if (key == "res")
            {
                char *end = nullptr;
                h.resolution = std::strtod(value.c_str(), &end);
                if (value.empty() || *end != '\0' || !std::isfinite(h.resolution) || h.resolution <= 0.0)
                    fail(path, "header key 'res': the resolution must be a positive number, got '" + value + "'");
                haveRes = true;
            }
        }
        if (!data || !haveSize || !haveRes)
            fail(path, std::string("truncated header: no '") + (!haveRes ? "res" : !haveSize ? "size" : "data") +
                           "' line");
        if (h.id.empty())
            fail(path, "truncated header: no 'id' line");
        // a .bt file holds occupancy only, whatever tree wrote it (OccupancyOcTreeBase::writeBinary): it is read as
        // an OcTree; a .ot file holds each node's data, which only a tree of its own type reads
        if (!h.binary && h.id != "OcTree" && h.id != "ColorOcTree" && h.id != "OcTreeStamped")
            fail(path, "header key 'id': .ot files of type '" + h.id +
                           "' are not read (OcTree, ColorOcTree and OcTreeStamped are; a .bt file of any occupancy "
                           "tree is)");
        return h;
    }

    /** Walks the node stream of a tree's data (after the header's "data" line) as octomap will read it, without
        building the tree, and fails unless it is whole: no more nodes than the header's size, no deeper than the
        16 levels of octomap's keys, not past the end of the file. octomap's own readers trust the stream: a corrupt
        one reads children forever, until memory is exhausted. A .bt node is two bytes of child codes (2 bits a
        child: 01 free leaf, 10 occupied leaf, 11 inner node, read next; OccupancyOcTreeBase::readBinaryNode()), a
        .ot node its payload (the log-odds, a float, and a ColorOcTree's 3 colour bytes) and a byte of which
        children follow (OcTreeBaseImpl::readNodesRecurs()). The stream is left where it was. */
    void checkNodeStream(std::istream &in, const Header &h, const std::string &path)
    {
        if (h.size == 0)
            return;
        const std::istream::pos_type start = in.tellg();
        const std::size_t payload = h.binary ? 0 : h.id == "ColorOcTree" ? 4 + 3 : 4;
        std::size_t nodes = 1;  // the root
        char bytes[9];
        // the children still to read at each level: a node's child codes, kept until its children are walked
        struct Level
        {
            unsigned codes;
            int next;
        };
        std::vector<Level> stack;
        const auto readNode = [&]() -> unsigned
        {
            const std::size_t n = payload + (h.binary ? 2 : 1);
            if (!in.read(bytes, static_cast<std::streamsize>(n)))
                fail(path, "truncated or corrupt data: the file ends before the header's " + std::to_string(h.size) +
                               " nodes");
            if (h.binary)
                return static_cast<unsigned char>(bytes[0]) | static_cast<unsigned>(static_cast<unsigned char>(bytes[1])) << 8;
            return static_cast<unsigned char>(bytes[payload]);
        };
        const auto push = [&](unsigned codes)
        {
            if (h.binary)  // every child that exists is a node; the inner ones (code 11) are read next
                for (int i = 0; i < 8; ++i)
                    nodes += ((codes >> (2 * i)) & 3u) != 0 ? 1 : 0;
            if (nodes > h.size)
                fail(path, "truncated or corrupt data: more nodes than the header's " + std::to_string(h.size));
            stack.push_back({codes, 0});
        };
        push(readNode());
        while (!stack.empty())
        {
            Level &level = stack.back();
            int i = level.next;
            const auto follows = [&](int k)
            { return h.binary ? ((level.codes >> (2 * k)) & 3u) == 3u : ((level.codes >> k) & 1u) != 0; };
            while (i < 8 && !follows(i))
                ++i;
            if (i == 8)
            {
                stack.pop_back();
                continue;
            }
            level.next = i + 1;
            // the child's depth is stack.size(): leaves go down to depth 16, inner nodes (the binary format reads
            // only those) to 15
            if (stack.size() > (h.binary ? 15u : 16u))
                fail(path, "corrupt data: the tree is deeper than octomap's 16 levels");
            if (!h.binary)
                ++nodes;
            push(readNode());
        }
        in.clear();
        in.seekg(start);
    }

    /** The occupancy tree of a .bt or .ot file: an OcTree for any .bt, the file's own type for a .ot. */
    std::unique_ptr<octomap::AbstractOccupancyOcTree> readTree(const std::string &path,
                                                               const cirrt::OctomapSettings &settings,
                                                               std::size_t &nodes)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            fail(path, "cannot open the OctoMap file");
        const Header h = readHeader(in, path, settings);
        checkNodeStream(in, h, path);
        std::unique_ptr<octomap::AbstractOccupancyOcTree> tree;
        if (h.binary)
        {
            auto ocTree = std::make_unique<octomap::OcTree>(h.resolution);
            if (h.size > 0)
                ocTree->readBinaryData(in);
            tree = std::move(ocTree);
        }
        else
        {
            // the tree of the header's type, reading the data just walked (octomap's AbstractOcTree::read() would
            // parse the header again its own way, and read a root node even at size 0)
            std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::createTree(h.id, h.resolution));
            auto *occupancy = dynamic_cast<octomap::AbstractOccupancyOcTree *>(any.get());
            if (occupancy == nullptr)
                fail(path, "octomap could not make a tree of type '" + h.id + "'");
            any.release();
            tree.reset(occupancy);
            if (h.size > 0)
                tree->readData(in);
        }
        nodes = tree->size();
        if (nodes != h.size)
            fail(path, "truncated or corrupt data: " + std::to_string(nodes) + " nodes read, the header says " +
                           std::to_string(h.size));
        return tree;
    }

    /** The occupied space of \e tree as merged boxes into \e out (with its leaf and cell counts): every
        finest-resolution cell of an occupied leaf inside the bounds, and the unknown cells inside the bounds when
        settings.unknownOccupied. The same for every occupancy tree type (their nodes differ in payload only). */
    template <class Tree>
    void addObstacles(const Tree &tree, const std::string &path, const cirrt::OctomapSettings &settings,
                      cirrt::OctomapObstacles &out)
    {
        using cirrt::formatNumber;
        using cirrt::formatVector;
        const double res = out.resolution;

        // the cells of the grid at the finest resolution, by octomap's keys (the key of a point is its cell)
        std::optional<Eigen::AlignedBox3i> keyBounds;
        if (settings.bounds)
        {
            octomap::OcTreeKey lo, hi;
            const Eigen::Vector3d &a = settings.bounds->min(), &b = settings.bounds->max();
            if (!tree.coordToKeyChecked(a.x(), a.y(), a.z(), lo) || !tree.coordToKeyChecked(b.x(), b.y(), b.z(), hi))
                fail(path, "the bounds " + formatVector(a, 3) + " to " + formatVector(b, 3) +
                               " reach beyond the map's key range (" + formatNumber(res * 32768) + " m from the origin)");
            keyBounds = Eigen::AlignedBox3i(Eigen::Vector3i(lo[0], lo[1], lo[2]), Eigen::Vector3i(hi[0], hi[1], hi[2]));
        }
        const auto inside = [&](const Eigen::Vector3i &k) { return !keyBounds || keyBounds->contains(k); };

        std::vector<Eigen::Vector3i> cells;
        std::size_t total = 0;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            if (!tree.isNodeOccupied(*it))
                continue;
            ++out.occupiedLeaves;
            const double size = it.getSize();
            const auto n = static_cast<int>(std::lround(size / res));
            total += static_cast<std::size_t>(n) * n * n;
            if (total > settings.maxCells)
                fail(path, "the occupied space is more than " + std::to_string(settings.maxCells) +
                               " cells at the resolution " + formatNumber(res) + " m (OctomapSettings::maxCells)");
            if (n == 1)  // a leaf at the finest resolution: its key is its cell
            {
                const octomap::OcTreeKey &k = it.getKey();
                const Eigen::Vector3i cell(k[0], k[1], k[2]);
                if (inside(cell))
                    cells.push_back(cell);
                continue;
            }
            const octomap::point3d c = it.getCoordinate();
            const octomap::OcTreeKey k0 = tree.coordToKey(c.x() - size / 2 + res / 2, c.y() - size / 2 + res / 2,
                                                           c.z() - size / 2 + res / 2);
            for (int z = 0; z < n; ++z)
                for (int y = 0; y < n; ++y)
                    for (int x = 0; x < n; ++x)
                    {
                        const Eigen::Vector3i k(k0[0] + x, k0[1] + y, k0[2] + z);
                        if (inside(k))
                            cells.push_back(k);
                    }
        }
        if (settings.unknownOccupied)
        {
            const Eigen::Vector3i span = keyBounds->max() - keyBounds->min() + Eigen::Vector3i::Ones();
            if (static_cast<double>(span.x()) * span.y() * span.z() > static_cast<double>(settings.maxCells))
                fail(path, "the bounds hold more than " + std::to_string(settings.maxCells) +
                               " cells to look for unknown space in (OctomapSettings::maxCells)");
            for (int z = keyBounds->min().z(); z <= keyBounds->max().z(); ++z)
                for (int y = keyBounds->min().y(); y <= keyBounds->max().y(); ++y)
                    for (int x = keyBounds->min().x(); x <= keyBounds->max().x(); ++x)
                    {
                        const octomap::OcTreeKey key(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                                                     static_cast<octomap::key_type>(z));
                        if (tree.search(key) == nullptr)
                            cells.push_back({x, y, z});
                    }
        }
        out.cells = cells.size();

        for (const cirrt::CellBox &b : cirrt::mergeCells(std::move(cells)))
        {
            const octomap::point3d lo = tree.keyToCoord(octomap::OcTreeKey(
                static_cast<octomap::key_type>(b.min.x()), static_cast<octomap::key_type>(b.min.y()),
                static_cast<octomap::key_type>(b.min.z())));
            const octomap::point3d hi = tree.keyToCoord(octomap::OcTreeKey(
                static_cast<octomap::key_type>(b.max.x()), static_cast<octomap::key_type>(b.max.y()),
                static_cast<octomap::key_type>(b.max.z())));
            Eigen::AlignedBox3d box(Eigen::Vector3d(lo.x(), lo.y(), lo.z()) - Eigen::Vector3d::Constant(res / 2),
                                    Eigen::Vector3d(hi.x(), hi.y(), hi.z()) + Eigen::Vector3d::Constant(res / 2));
            if (settings.bounds)
                box = box.intersection(*settings.bounds);
            if (!box.isEmpty() && (box.sizes().array() > 0.0).all())
                out.boxes.push_back(box);
        }
    }
}  // namespace

std::vector<cirrt::CellBox> cirrt::mergeCells(std::vector<Eigen::Vector3i> cells)
{
    CellSet set(cells);
    cells = {};
    std::vector<CellBox> boxes;
    std::vector<std::size_t> rows, layer;  // the position of each row of the box grown, of the next layer
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        if (set.taken(i))
            continue;
        const std::uint64_t k0 = set.at(i);
        const Eigen::Vector3i lo = CellSet::cell(k0);
        Eigen::Vector3i hi = lo;
        // along x: the cells that follow in the set
        int length = 1;
        while (i + static_cast<std::size_t>(length) < set.size() && set.at(i + length) == k0 + length &&
               !set.taken(i + length))
            ++length;
        hi.x() = lo.x() + length - 1;
        // along y: while the whole next row is free
        rows.assign(1, i);
        for (std::size_t at = i; set.freeRun(CellSet::key({lo.x(), hi.y() + 1, lo.z()}), length, at);)
        {
            ++hi.y();
            rows.push_back(at);
        }
        // along z: while the whole next layer is free
        for (std::size_t at = i;;)
        {
            layer.clear();
            bool free = true;
            for (int y = lo.y(); y <= hi.y() && free; ++y)
            {
                free = set.freeRun(CellSet::key({lo.x(), y, hi.z() + 1}), length, at);
                layer.push_back(at);
            }
            if (!free)
                break;
            ++hi.z();
            rows.insert(rows.end(), layer.begin(), layer.end());
        }
        for (const std::size_t row : rows)
            set.take(row, length);
        boxes.push_back({lo, hi});
    }
    return boxes;
}

cirrt::OctomapObstacles cirrt::readOctomap(const std::string &path, const OctomapSettings &settings)
{
    if (settings.unknownOccupied && !settings.bounds)
        fail(path, "unknown space can be taken as occupied only inside bounds: give the bounds");
    OctomapObstacles out;
    const std::unique_ptr<octomap::AbstractOccupancyOcTree> tree = readTree(path, settings, out.nodes);
    out.resolution = tree->getResolution();
    if (const auto *ocTree = dynamic_cast<const octomap::OcTree *>(tree.get()))
        addObstacles(*ocTree, path, settings, out);
    else if (const auto *color = dynamic_cast<const octomap::ColorOcTree *>(tree.get()))
        addObstacles(*color, path, settings, out);
    else if (const auto *stamped = dynamic_cast<const octomap::OcTreeStamped *>(tree.get()))
        addObstacles(*stamped, path, settings, out);
    else
        fail(path, "octomap read a tree of type '" + tree->getTreeType() + "', which is not read");
    return out;
}
