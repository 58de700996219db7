// BoxTree's top-down build by the binned surface-area heuristic, bounds rounded outwards to floats.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/BoxTree.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** The largest float not above \e x (the nearest float rounded towards minus infinity). */
    float floatBelow(double x)
    {
        const float f = static_cast<float>(x);
        return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
    }

    /** The smallest float not below \e x. */
    float floatAbove(double x)
    {
        const float f = static_cast<float>(x);
        return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
    }

    /** Bounds being grown. */
    struct Bounds
    {
        float lo[3]{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                    std::numeric_limits<float>::infinity()};
        float hi[3]{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()};

        void grow(const float *a, const float *b)
        {
            for (int i = 0; i < 3; ++i)
            {
                lo[i] = std::min(lo[i], a[i]);
                hi[i] = std::max(hi[i], b[i]);
            }
        }

        /** Half the surface area. */
        float area() const
        {
            const float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
            return dx * dy + dy * dz + dz * dx;
        }
    };

    /** The centre of an item along an axis, doubled. */
    float centre(const cirrt::BoxTree::Item &item, int axis)
    {
        return item.lo[axis] + item.hi[axis];
    }

    constexpr int bins = 16;
    constexpr unsigned int heuristicDepth = 64;
}  // namespace

cirrt::BoxTree::Item cirrt::BoxTree::makeItem(const Eigen::AlignedBox3d &box, std::uint32_t index)
{
    Item item{};
    for (int i = 0; i < 3; ++i)
    {
        item.lo[i] = floatBelow(box.min()[i]);
        item.hi[i] = floatAbove(box.max()[i]);
    }
    item.index = index;
    return item;
}

cirrt::BoxTree::BoxTree(std::vector<Item> items) : items_(std::move(items))
{
    if (items_.size() >= std::numeric_limits<std::uint32_t>::max())
        throw ompl::Exception("BoxTree: more than 2^32 - 2 boxes");
    if (items_.empty())
        return;
    nodes_.reserve(items_.size() / 2 + 1);
    root_ = build(0, items_.size(), 0);
    nodes_.shrink_to_fit();
}

cirrt::BoxTree::Child cirrt::BoxTree::build(std::size_t begin, std::size_t end, unsigned int depth)
{
    const auto count = static_cast<std::uint32_t>(end - begin);
    Bounds box, centres;
    for (std::size_t k = begin; k < end; ++k)
    {
        const Item &item = items_[k];
        box.grow(item.lo, item.hi);
        const float c[3] = {centre(item, 0), centre(item, 1), centre(item, 2)};
        centres.grow(c, c);
    }
    const auto child = [&](std::uint32_t ref)
    {
        Child c{};
        std::copy(box.lo, box.lo + 3, c.lo);
        std::copy(box.hi, box.hi + 3, c.hi);
        c.ref = ref;
        c.count = count;
        return c;
    };
    if (count <= leafSize)
        return child(static_cast<std::uint32_t>(begin));

    // Binned surface-area heuristic: of the splits between 16 bins of the centres along each axis, the one that
    // minimises the two halves' areas weighted by their box counts.
    int bestAxis = -1, bestBin = 0;
    float bestCost = std::numeric_limits<float>::infinity();
    if (depth < heuristicDepth)
    {
        Bounds bound[3][bins];
        std::size_t n[3][bins] = {};
        // along the longest axis of the centres only (three axes cost three times as much to build, for trees
        // that answer the detector's queries no faster)
        int longest = 0;
        for (int i = 1; i < 3; ++i)
            if (centres.hi[i] - centres.lo[i] > centres.hi[longest] - centres.lo[longest])
                longest = i;
        float scale[3] = {0.0f, 0.0f, 0.0f};
        for (int axis = 0; axis < 3; ++axis)
        {
            const float extent = centres.hi[axis] - centres.lo[axis];
            scale[axis] = axis == longest && extent > 0.0f ? bins / extent : 0.0f;
        }
        // over many boxes, a sample of about 1024 of them (the bins only estimate the costs)
        const std::size_t stride = std::max<std::size_t>(1, count / 1024);
        for (std::size_t k = begin; k < end; k += stride)
        {
            const Item &item = items_[k];
            const int axis = longest;
            const int b = std::min(bins - 1, static_cast<int>((centre(item, axis) - centres.lo[axis]) * scale[axis]));
            ++n[axis][b];
            bound[axis][b].grow(item.lo, item.hi);
        }
        for (int axis = 0; axis < 3; ++axis)
        {
            if (!(scale[axis] > 0.0f))
                continue;
            std::size_t sampled = 0;
            for (int b = 0; b < bins; ++b)
                sampled += n[axis][b];
            float leftCost[bins - 1];
            Bounds left;
            std::size_t leftCount = 0;
            for (int b = 0; b < bins - 1; ++b)
            {
                left.grow(bound[axis][b].lo, bound[axis][b].hi);
                leftCount += n[axis][b];
                leftCost[b] = leftCount == 0 ? 0.0f : left.area() * static_cast<float>(leftCount);
            }
            Bounds right;
            std::size_t rightCount = 0;
            for (int b = bins - 2; b >= 0; --b)
            {
                right.grow(bound[axis][b + 1].lo, bound[axis][b + 1].hi);
                rightCount += n[axis][b + 1];
                if (rightCount == 0 || rightCount == sampled)
                    continue;
                const float cost = leftCost[b] + right.area() * static_cast<float>(rightCount);
                if (cost < bestCost)
                {
                    bestCost = cost;
                    bestAxis = axis;
                    bestBin = b;
                }
            }
        }
    }
    std::size_t middle = begin;
    if (bestAxis >= 0)
    {
        const int axis = bestAxis;
        const float scale = bins / (centres.hi[axis] - centres.lo[axis]), c0 = centres.lo[axis];
        middle = static_cast<std::size_t>(
            std::partition(items_.begin() + static_cast<std::ptrdiff_t>(begin),
                           items_.begin() + static_cast<std::ptrdiff_t>(end), [&](const Item &item)
                           { return std::min(bins - 1, static_cast<int>((centre(item, axis) - c0) * scale)) <= bestBin; }) -
            items_.begin());
    }
    if (middle == begin || middle == end)
    {
        // every centre in one bin (equal centres), or too deep: the median along the longest axis
        int axis = 0;
        for (int i = 1; i < 3; ++i)
            if (centres.hi[i] - centres.lo[i] > centres.hi[axis] - centres.lo[axis])
                axis = i;
        middle = begin + (end - begin) / 2;
        std::nth_element(items_.begin() + static_cast<std::ptrdiff_t>(begin),
                         items_.begin() + static_cast<std::ptrdiff_t>(middle),
                         items_.begin() + static_cast<std::ptrdiff_t>(end),
                         [axis](const Item &a, const Item &b) { return centre(a, axis) < centre(b, axis); });
    }
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    const Child first = build(begin, middle, depth + 1);
    const Child second = build(middle, end, depth + 1);
    nodes_[index].child[0] = first;
    nodes_[index].child[1] = second;
    return child(index);
}
