/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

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

        Built once, top-down: each node splits its boxes at the median of their centres along the longest axis
        of those centres, down to leaves of at most four boxes. The nodes are stored in depth-first order (a
        node's first child follows it) with single-precision bounds rounded outwards, 32 bytes a node and
        28 bytes a box: for 10^6 boxes about 50 MB, against about 300 MB for FCL's dynamic AABB tree with its
        collision objects. A query never misses a box that meets it; it may report a box that misses it by the
        rounding of single precision (about 10^-7 of the coordinates), which callers test exactly anyway.
        Queries are const and allocate nothing: thread-safe. */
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
            if (nodes_.empty())
                return true;
            const double lo[3] = {box.min().x(), box.min().y(), box.min().z()};
            const double hi[3] = {box.max().x(), box.max().y(), box.max().z()};
            std::uint32_t stack[maxDepth];
            unsigned int top = 0;
            std::uint32_t n = 0;
            for (;;)
            {
                const Node &node = nodes_[n];
                if (overlaps(node.lo, node.hi, lo, hi))
                {
                    if (node.count == 0)
                    {
                        stack[top++] = node.next;  // the second child, after the first
                        ++n;
                        continue;
                    }
                    for (std::uint32_t k = node.next, end = node.next + node.count; k < end; ++k)
                        if (overlaps(items_[k].lo, items_[k].hi, lo, hi) && !visit(items_[k].index))
                            return false;
                }
                if (top == 0)
                    return true;
                n = stack[--top];
            }
        }

    private:
        /** A node: its bounds; an inner node has count 0 and its second child at next (its first child follows
            it); a leaf has its count boxes at items_[next, next + count). */
        struct Node
        {
            float lo[3], hi[3];
            std::uint32_t next, count;
        };

        /** Deeper than any tree of up to 2^32 boxes built by median splits (32 levels). */
        static constexpr unsigned int maxDepth = 64;

        static bool overlaps(const float *alo, const float *ahi, const double *lo, const double *hi)
        {
            return alo[0] <= hi[0] && alo[1] <= hi[1] && alo[2] <= hi[2] && ahi[0] >= lo[0] && ahi[1] >= lo[1] &&
                   ahi[2] >= lo[2];
        }

        std::uint32_t build(std::size_t begin, std::size_t end);

        std::vector<Item> items_;
        std::vector<Node> nodes_;
    };
}  // namespace cirrt

#endif
