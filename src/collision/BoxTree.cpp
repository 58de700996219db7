/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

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

    constexpr std::size_t leafSize = 4;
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
        throw ompl::Exception("BoxTree: more than 2^32 - 1 boxes");
    if (items_.empty())
        return;
    nodes_.reserve(items_.size() / 2 + 1);
    build(0, items_.size());
    nodes_.shrink_to_fit();
}

std::uint32_t cirrt::BoxTree::build(std::size_t begin, std::size_t end)
{
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    float lo[3], hi[3], clo[3], chi[3];  // bounds of the boxes and of their centres (doubled)
    for (int i = 0; i < 3; ++i)
    {
        lo[i] = clo[i] = std::numeric_limits<float>::infinity();
        hi[i] = chi[i] = -std::numeric_limits<float>::infinity();
    }
    for (std::size_t k = begin; k < end; ++k)
        for (int i = 0; i < 3; ++i)
        {
            const Item &item = items_[k];
            lo[i] = std::min(lo[i], item.lo[i]);
            hi[i] = std::max(hi[i], item.hi[i]);
            const float c = item.lo[i] + item.hi[i];
            clo[i] = std::min(clo[i], c);
            chi[i] = std::max(chi[i], c);
        }
    std::copy(lo, lo + 3, nodes_[index].lo);
    std::copy(hi, hi + 3, nodes_[index].hi);
    if (end - begin <= leafSize)
    {
        nodes_[index].next = static_cast<std::uint32_t>(begin);
        nodes_[index].count = static_cast<std::uint32_t>(end - begin);
        return index;
    }
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (chi[i] - clo[i] > chi[axis] - clo[axis])
            axis = i;
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(items_.begin() + static_cast<std::ptrdiff_t>(begin),
                     items_.begin() + static_cast<std::ptrdiff_t>(middle),
                     items_.begin() + static_cast<std::ptrdiff_t>(end), [axis](const Item &a, const Item &b)
                     { return a.lo[axis] + a.hi[axis] < b.lo[axis] + b.hi[axis]; });
    build(begin, middle);
    const std::uint32_t second = build(middle, end);
    nodes_[index].next = second;
    nodes_[index].count = 0;
    return index;
}
