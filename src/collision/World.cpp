// World's obstacle storage (shapes and compact boxes), names, lookup and broad-phase build.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/World.h"

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <sstream>

cirrt::World::World() = default;

cirrt::World::~World() = default;

void cirrt::World::reserveSlot() const
{
    if (slots_.size() >= shapeBit - 1)
        throw ompl::Exception("World: more than " + std::to_string(shapeBit - 1) + " obstacles");
}

std::size_t cirrt::World::addObstacle(ConvexObstacle obstacle)
{
    reserveSlot();
    const std::size_t index = slots_.size();
    slots_.push_back(shapeBit | static_cast<std::uint32_t>(shapes_.size()));
    shapes_.push_back(std::move(obstacle));
    indexed_.store(false, std::memory_order_relaxed);
    return index;
}

void cirrt::World::addObstacles(std::vector<ConvexObstacle> obstacles)
{
    shapes_.reserve(shapes_.size() + obstacles.size());
    slots_.reserve(slots_.size() + obstacles.size());
    for (ConvexObstacle &o : obstacles)
        addObstacle(std::move(o));
}

namespace
{
    /** Finite corners, min < max on every axis. */
    bool validBox(const Eigen::AlignedBox3d &box)
    {
        return box.min().allFinite() && box.max().allFinite() && (box.min().array() < box.max().array()).all();
    }

    [[noreturn]] void refuseBox(const Eigen::AlignedBox3d &box, const std::string &name)
    {
        throw ompl::Exception("obstacle '" + name + "': a box needs finite corners with min < max on every " +
                              "axis, got min " + cirrt::formatVector(box.min(), 3) + " max " +
                              cirrt::formatVector(box.max(), 3));
    }
}  // namespace

std::size_t cirrt::World::addBox(const AxisAlignedBox &box, const std::string &name)
{
    reserveSlot();
    const std::size_t index = slots_.size();
    if (!box.getCenter().allFinite() || !box.getHalfExtents().allFinite() || !(box.getHalfExtents().minCoeff() > 0.0))
        throw ompl::Exception("obstacle '" + (name.empty() ? "obstacle_" + std::to_string(index) : name) +
                              "': a box needs a finite centre and positive, finite half extents, got centre " +
                              formatVector(box.getCenter(), 3) + " half extents " +
                              formatVector(box.getHalfExtents(), 3));
    if (!name.empty())
        names_.addName(index, name);
    slots_.push_back(static_cast<std::uint32_t>(boxes_.size()));
    boxes_.push_back(box);
    indexed_.store(false, std::memory_order_relaxed);
    return index;
}

void cirrt::World::addBoxes(const std::vector<Eigen::AlignedBox3d> &boxes, const std::string &prefix)
{
    const std::size_t first = slots_.size();
    if (boxes.size() >= shapeBit - 1 - first)
        throw ompl::Exception("World: more than " + std::to_string(shapeBit - 1) + " obstacles");
    for (std::size_t k = 0; k < boxes.size(); ++k)
        if (!validBox(boxes[k]))
            refuseBox(boxes[k], prefix.empty() ? "obstacle_" + std::to_string(first + k)
                                              : prefix + "_" + std::to_string(k));
    boxes_.reserve(boxes_.size() + boxes.size());
    slots_.reserve(slots_.size() + boxes.size());
    for (const Eigen::AlignedBox3d &b : boxes)
    {
        slots_.push_back(static_cast<std::uint32_t>(boxes_.size()));
        boxes_.push_back(AxisAlignedBox::fromBounds(b));
    }
    if (!prefix.empty())
        names_.addRange(first, boxes.size(), prefix);
    indexed_.store(false, std::memory_order_relaxed);
}

void cirrt::World::setBounds(const Eigen::AlignedBox3d &bounds)
{
    if (!bounds.min().allFinite() || !bounds.max().allFinite() || !(bounds.min().array() < bounds.max().array()).all())
    {
        std::ostringstream s;
        s << "World: bounds must be finite with min < max on every axis, got min (" << bounds.min().transpose()
          << ") max (" << bounds.max().transpose() << ")";
        throw ompl::Exception(s.str());
    }
    bounds_ = bounds;
}

std::string cirrt::World::getObstacleName(std::size_t index) const
{
    const std::uint32_t s = slots_[index];
    return (s & shapeBit) != 0 ? shapes_[s & ~shapeBit].getName() : names_.name(index);
}

std::optional<std::size_t> cirrt::World::findObstacle(const std::string &name) const
{
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < slots_.size() && !best; ++i)  // the shapes' own names
        if ((slots_[i] & shapeBit) != 0 && shapes_[slots_[i] & ~shapeBit].getName() == name)
            best = i;
    std::vector<std::size_t> candidates;
    names_.candidates(name, candidates);
    for (const std::size_t i : candidates)
        if (i < slots_.size() && (!best || i < *best) && (slots_[i] & shapeBit) == 0 && names_.name(i) == name)
            best = i;
    return best;
}

cirrt::ConvexObstacle cirrt::World::getObstacle(std::size_t index) const
{
    const std::uint32_t s = slots_[index];
    if ((s & shapeBit) != 0)
        return shapes_[s & ~shapeBit];
    const AxisAlignedBox &b = boxes_[s];
    return ConvexObstacle::box(names_.name(index), b.getCenter(), 2.0 * b.getHalfExtents());
}

void cirrt::World::buildIndex() const
{
    const std::lock_guard<std::mutex> lock(indexMutex_);
    if (indexed_.load(std::memory_order_relaxed))
        return;
    std::vector<BoxTree::Item> items;
    items.reserve(slots_.size());
    for (std::size_t i = 0; i < slots_.size(); ++i)
        items.push_back(BoxTree::makeItem(getBoundingBox(i), static_cast<std::uint32_t>(i)));
    tree_ = BoxTree(std::move(items));
    indexed_.store(true, std::memory_order_release);
}

std::size_t cirrt::World::memoryBytes() const
{
    std::size_t bytes = boxes_.capacity() * sizeof(AxisAlignedBox) + slots_.capacity() * sizeof(std::uint32_t) +
                        shapes_.capacity() * sizeof(ConvexObstacle) + tree_.memoryBytes();
    for (const ConvexObstacle &o : shapes_)
        bytes += o.getName().capacity() + o.getVertices().capacity() * sizeof(Eigen::Vector3d) +
                 o.getPlanes().capacity() * sizeof(Eigen::Vector4d) +
                 o.getTriangles().capacity() * sizeof(Eigen::Vector3i);
    return bytes;
}
