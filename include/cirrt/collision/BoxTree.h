// BoxTree: the flat SAH bounding-volume hierarchy over a World's obstacle boxes (its broad phase).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_BOX_TREE_
#define CIRRT_COLLISION_BOX_TREE_

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cirrt
{
    /** \brief A static bounding-volume hierarchy of axis-aligned boxes in two flat arrays: the broad phase of a
        World, which finds the obstacles whose bounding boxes meet a query box (the sections of a primitive in
        the rapid collision detector, seed paper Sec. II-B; the ball of a state in the validity checker).

        Built once, top-down, by the binned surface-area heuristic (Wald, "On fast construction of SAH-based
        bounding volume hierarchies", 2007) down to leaves of at most eight boxes. A node holds the bounds of its
        two children (single precision, rounded outwards) and the number of boxes under each: one 64-byte cache
        line per node visited, and a query that only asks whether more than k boxes meet it (collect()) stops
        at the first child that lies inside the query with more than k boxes under it. About 40 bytes a box
        (28 for the box, about 12 for its share of the nodes): for 10^6 boxes 40 MB, against about 300 MB for
        FCL's dynamic AABB tree with its collision objects. The binning samples about 1024 boxes of a node with
        more, and uses the longest axis of the centres only. A query never misses a box that meets it; it may
        report a box that misses it by the rounding of single precision (about 10^-7 of the coordinates), which
        callers test exactly anyway. Queries are const and allocate nothing: thread-safe. */
    class BoxTree
    {
    public:
        /** \brief One box: its bounds (rounded outwards to single precision) and the index it is reported by. */
        struct Item
        {
            float lo[3], hi[3];
            std::uint32_t index;
        };

        BoxTree() = default;

        /** \brief The tree of these boxes; \e items[k].index is what a query reports for box k. */
        explicit BoxTree(std::vector<Item> items);

        /** \brief The item of \e box, reported as \e index. */
        static Item makeItem(const Eigen::AlignedBox3d &box, std::uint32_t index);

        std::size_t size() const
        {
            return items_.size();
        }

        /** \brief Bytes the tree holds (its two arrays). */
        std::size_t memoryBytes() const
        {
            return items_.capacity() * sizeof(Item) + nodes_.capacity() * sizeof(Node);
        }

        /** \brief Call \e visit(index) for each box that meets \e box (closed boxes: touching counts), in the
            tree's order, until it returns false; returns false if it was stopped. */
        template <typename Visit>
        bool visit(const Eigen::AlignedBox3d &box, Visit &&visit) const
        {
            return walk(box, std::size_t(-1), visit);
        }

        /** \brief Call \e visit(index) for each box that meets \e box, or return false (perhaps after some calls)
            as soon as it is certain that more than \e most boxes meet it. */
        template <typename Visit>
        bool collect(const Eigen::AlignedBox3d &box, std::size_t most, Visit &&visit) const
        {
            return walk(box, most, visit);
        }

    private:
        static constexpr std::uint32_t leafSize = 8;

        /** A child of a node: its bounds, the number of boxes under it, and a node index (more than leafSize
            boxes) or its first box in items_ (a leaf). */
        struct Child
        {
            float lo[3], hi[3];
            std::uint32_t ref, count;
        };

        /** An inner node: its two children. */
        struct alignas(64) Node
        {
            Child child[2];
        };

        /** More than the pending children of any walk: the build splits at the median below depth 64, so no tree
            of up to 2^32 boxes is deeper than 96. */
        static constexpr unsigned int maxDepth = 128;

        static bool overlaps(const Child &c, const double *lo, const double *hi)
        {
            return c.lo[0] <= hi[0] && c.lo[1] <= hi[1] && c.lo[2] <= hi[2] && c.hi[0] >= lo[0] && c.hi[1] >= lo[1] &&
                   c.hi[2] >= lo[2];
        }

        static bool inside(const Child &c, const double *lo, const double *hi)
        {
            return c.lo[0] >= lo[0] && c.lo[1] >= lo[1] && c.lo[2] >= lo[2] && c.hi[0] <= hi[0] && c.hi[1] <= hi[1] &&
                   c.hi[2] <= hi[2];
        }

        template <typename Visit>
        bool walk(const Eigen::AlignedBox3d &box, std::size_t most, Visit &visit) const
        {
            if (root_.count == 0)
                return true;
            const double lo[3] = {box.min().x(), box.min().y(), box.min().z()};
            const double hi[3] = {box.max().x(), box.max().y(), box.max().z()};
            if (!overlaps(root_, lo, hi))
                return true;
            if (root_.count > most && inside(root_, lo, hi))
                return false;  // every box meets the query
            const Child *stack[maxDepth];
            unsigned int top = 0;
            std::size_t found = 0;
            stack[top++] = &root_;
            while (top > 0)
            {
                const Child &c = *stack[--top];
                if (c.count <= leafSize)
                {
                    for (std::uint32_t k = c.ref, end = c.ref + c.count; k < end; ++k)
                    {
                        const Item &item = items_[k];
                        if (item.lo[0] <= hi[0] && item.lo[1] <= hi[1] && item.lo[2] <= hi[2] && item.hi[0] >= lo[0] &&
                            item.hi[1] >= lo[1] && item.hi[2] >= lo[2])
                        {
                            if (++found > most || !visit(static_cast<std::size_t>(item.index)))
                                return false;
                        }
                    }
                    continue;
                }
                const Node &node = nodes_[c.ref];
                // the second child below the first: the first is walked first
                for (int k = 1; k >= 0; --k)
                {
                    const Child &child = node.child[k];
                    if (!overlaps(child, lo, hi))
                        continue;
                    if (found + child.count > most && inside(child, lo, hi))
                        return false;  // every box under it meets the query
                    stack[top++] = &child;
                }
            }
            return true;
        }

        Child build(std::size_t begin, std::size_t end, unsigned int depth);

        std::vector<Item> items_;
        std::vector<Node> nodes_;
        Child root_{{0, 0, 0}, {0, 0, 0}, 0, 0};
    };
}  // namespace cirrt

#endif
