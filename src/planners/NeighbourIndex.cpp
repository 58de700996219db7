// NeighbourIndex: its buckets and bounds, and the searches that skip what the bounds rule out.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/NeighbourIndex.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
    /** Entries of a kd-tree leaf before it is split. */
    constexpr std::size_t bucketSize = 32;

    /** Coordinates of an entry: time, position (3), departure velocity and acceleration (6), arrival velocity
        and acceleration (6), path cost (1: cells of similar costs prune better by their cost bounds). */
    constexpr int coordinateCount = 17;
    constexpr int costCoordinate = 16;

    /** The kd-tree coordinate range [low, high] of a cell along \e k (as coordinate()). */
    std::pair<double, double> extent(const cirrt::KinematicBox &departure, const cirrt::KinematicBox &arrival,
                                     double minCost, double maxCost, int k)
    {
        if (k == 0)
            return {arrival.timeLow, arrival.timeHigh};
        if (k == costCoordinate)
            return {minCost, maxCost};
        const int axis = (k - 1) % 3;
        switch ((k - 1) / 3)
        {
            case 0:
                return {arrival.low.position[axis], arrival.high.position[axis]};
            case 1:
                return {departure.low.velocity[axis], departure.high.velocity[axis]};
            case 2:
                return {departure.low.acceleration[axis], departure.high.acceleration[axis]};
            case 3:
                return {arrival.low.velocity[axis], arrival.high.velocity[axis]};
            default:
                return {arrival.low.acceleration[axis], arrival.high.acceleration[axis]};
        }
    }
}  // namespace

cirrt::NeighbourIndex::NeighbourIndex(unsigned int dimension, double minimumDuration,
                                      ReachabilityTest reachability)
  : dimension_(dimension), minimumDuration_(minimumDuration), reachability_(reachability)
{
    if (dimension < 1 || dimension > 3)
        throw ompl::Exception("NeighbourIndex: the dimension must be 1, 2 or 3, got " + std::to_string(dimension));
}

bool cirrt::NeighbourIndex::laterCell(const Search::Queued &a, const Search::Queued &b)
{
    return a.bound > b.bound;
}

void cirrt::NeighbourIndex::clear()
{
    cells_.clear();
    roots_.clear();
    locators_[0].clear();
    locators_[1].clear();
}

double cirrt::NeighbourIndex::coordinate(const Entry &entry, int k)
{
    if (k == 0)
        return entry.time;
    if (k == costCoordinate)
        return entry.cost;
    const int axis = (k - 1) % 3;
    switch ((k - 1) / 3)
    {
        case 0:
            return entry.arrival.position[axis];
        case 1:
            return entry.departure.velocity[axis];
        case 2:
            return entry.departure.acceleration[axis];
        case 3:
            return entry.arrival.velocity[axis];
        default:
            return entry.arrival.acceleration[axis];
    }
}

std::int32_t cirrt::NeighbourIndex::root(bool parents, EndStateConstraint constraint)
{
    for (const Root &r : roots_)
        if (r.parents == parents && r.constraint == constraint)
            return r.cell;
    const auto cell = static_cast<std::int32_t>(cells_.size());
    cells_.emplace_back();
    cells_.back().constraint = constraint;
    cells_.back().parents = parents;
    roots_.push_back({parents, constraint, cell});
    return cell;
}

void cirrt::NeighbourIndex::include(Cell &cell, const Entry &entry)
{
    cell.departure.extend(entry.departure, entry.time);
    cell.arrival.extend(entry.arrival, entry.time);
    cell.minCost = std::min(cell.minCost, entry.cost);
    cell.maxCost = std::max(cell.maxCost, entry.cost);
}

void cirrt::NeighbourIndex::add(std::uint32_t id, double time, const KinematicState &departure,
                                const KinematicState &arrival, double cost, EndStateConstraint arrivalConstraint)
{
    if (id != size())
        throw ompl::Exception("NeighbourIndex: node " + std::to_string(id) + " added where node " +
                              std::to_string(size()) + " was expected");
    const Entry entry{id, time, cost, departure, arrival};
    locators_[0].push_back({-1, 0});
    locators_[1].push_back({-1, 0});
    if (arrivalConstraint == EndStateConstraint::PositionVelocityAcceleration)
        insert(root(true, arrivalConstraint), entry);
    insert(root(false, arrivalConstraint), entry);
}

void cirrt::NeighbourIndex::insert(std::int32_t c, const Entry &entry)
{
    while (cells_[c].left >= 0)
    {
        include(cells_[c], entry);
        c = coordinate(entry, cells_[c].splitDimension) < cells_[c].splitValue ? cells_[c].left : cells_[c].right;
    }
    include(cells_[c], entry);
    cells_[c].entries.push_back(entry);
    locators_[cells_[c].parents ? 0 : 1][entry.id] = {c, static_cast<std::uint32_t>(cells_[c].entries.size() - 1)};
    if (cells_[c].entries.size() > bucketSize)
        split(c);
}

void cirrt::NeighbourIndex::split(std::int32_t c)
{
    // the widest coordinate relative to the whole tree's extent: the departure's velocity and acceleration in the
    // tree of parents, the arrival's in those of children
    std::int32_t top = c;
    while (cells_[top].parent >= 0)
        top = cells_[top].parent;
    const bool parents = cells_[c].parents;
    int best = -1;
    double widest = 0.0;
    for (int k = 0; k < coordinateCount; ++k)
    {
        const int kind = k == 0 || k == costCoordinate ? -1 : (k - 1) / 3;
        if (kind >= 0 && (k - 1) % 3 >= static_cast<int>(dimension_))
            continue;
        if ((!parents && (kind == 1 || kind == 2)) || (parents && (kind == 3 || kind == 4 || k == costCoordinate)))
            continue;
        // (the bucket's own values: its box and cost bounds may be wider than its entries are now)
        const Cell &all = cells_[top];
        const auto b = extent(all.departure, all.arrival, all.minCost, all.maxCost, k);
        const double range = b.second - b.first;
        if (!(range > 0.0))
            continue;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Entry &e : cells_[c].entries)
        {
            lo = std::min(lo, coordinate(e, k));
            hi = std::max(hi, coordinate(e, k));
        }
        const double relative = (hi - lo) / range;
        if (relative > widest)
        {
            widest = relative;
            best = k;
        }
    }
    if (best < 0)
        return;  // identical entries: the bucket grows
    std::vector<double> values;
    values.reserve(cells_[c].entries.size());
    for (const Entry &e : cells_[c].entries)
        values.push_back(coordinate(e, best));
    std::sort(values.begin(), values.end());
    double splitValue = values[values.size() / 2];
    if (!(splitValue > values.front()))
        splitValue = *std::upper_bound(values.begin(), values.end(), values.front());
    const auto left = static_cast<std::int32_t>(cells_.size());
    cells_.resize(cells_.size() + 2);
    std::vector<Entry> entries = std::move(cells_[c].entries);
    cells_[c].entries = {};
    cells_[c].splitDimension = best;
    cells_[c].splitValue = splitValue;
    cells_[c].left = left;
    cells_[c].right = left + 1;
    for (const std::int32_t child : {left, left + 1})
    {
        cells_[child].parent = c;
        cells_[child].constraint = cells_[c].constraint;
        cells_[child].parents = cells_[c].parents;
    }
    for (const Entry &e : entries)
    {
        const std::int32_t child = coordinate(e, best) < splitValue ? left : left + 1;
        include(cells_[child], e);
        cells_[child].entries.push_back(e);
        locators_[parents ? 0 : 1][e.id] = {child, static_cast<std::uint32_t>(cells_[child].entries.size() - 1)};
    }
}

void cirrt::NeighbourIndex::setCost(std::uint32_t id, double cost)
{
    for (const auto &locators : locators_)
    {
        const Locator l = locators[id];
        if (l.cell < 0)
            continue;
        cells_[l.cell].entries[l.slot].cost = cost;
        for (std::int32_t c = l.cell; c >= 0 && cells_[c].minCost > cost; c = cells_[c].parent)
            cells_[c].minCost = cost;
    }
}

void cirrt::NeighbourIndex::setArrival(std::uint32_t id, const KinematicState &arrival)
{
    const Locator l = locators_[1][id];
    Entry &entry = cells_[l.cell].entries[l.slot];
    entry.arrival = arrival;
    for (std::int32_t c = l.cell; c >= 0; c = cells_[c].parent)
        cells_[c].arrival.extend(arrival, entry.time);
}

void cirrt::NeighbourIndex::queue(Search &s, std::int32_t index, double threshold) const
{
    const Cell &cell = cells_[index];
    ++s.bounds_;
    if (!s.children_)
    {
        if (cell.departure.empty() ||
            (s.reachableOnly_ && !reachability_.reachable(cell.departure, s.query_, s.constraint_, minimumDuration_)))
            return;
        double bound = MinimumJerkCostBound::lowerBound(cell.departure, s.query_, s.constraint_, dimension_,
                                                        minimumDuration_);
        if (std::isnan(bound))
            bound = 0.0;
        // every entry's path cost plus C is at least this: none is below the threshold otherwise
        const double pathBound = cell.minCost + bound;
        if (!(pathBound < threshold))
            return;
        s.cells_.push_back({s.pathCost_ ? pathBound : bound, pathBound, index});
    }
    else
    {
        if (cell.arrival.empty() || !reachability_.reachable(s.query_, cell.arrival, cell.constraint, minimumDuration_))
            return;
        double bound =
            MinimumJerkCostBound::lowerBound(s.query_, cell.arrival, cell.constraint, dimension_, minimumDuration_);
        if (std::isnan(bound))
            bound = 0.0;
        // a connection from the query lowers no entry's path cost (the upper bound may be stale, never too low)
        if (!(s.cost_ + bound < cell.maxCost))
            return;
        s.cells_.push_back({bound, bound, index});
    }
    std::push_heap(s.cells_.begin(), s.cells_.end(), &NeighbourIndex::laterCell);
}

bool cirrt::NeighbourIndex::entryCandidate(Search &s, const Entry &e, EndStateConstraint cellConstraint,
                                           double threshold, Candidate &out) const
{
    if (!s.children_)
    {
        const double T = s.time_ - e.time;
        if (!(T > minimumDuration_))
            return false;
        ++s.costs_;
        const double c = MinimumJerkPrimitive::cost(e.departure, s.state_, T, s.constraint_);
        if (!(e.cost + c < threshold) ||
            (s.reachableOnly_ && !reachability_.reachable(e.departure, s.state_, T, s.constraint_)))
            return false;
        out = {e.id, c, s.pathCost_ ? e.cost + c : c};
        return true;
    }
    const double T = e.time - s.time_;
    if (!(T > minimumDuration_))
        return false;
    ++s.costs_;
    const double c = MinimumJerkPrimitive::cost(s.state_, e.arrival, T, cellConstraint);
    if (!(s.cost_ + c < e.cost) || !reachability_.reachable(s.state_, e.arrival, T, cellConstraint))
        return false;
    out = {e.id, c, c};
    return true;
}

void cirrt::NeighbourIndex::beginParents(Search &s, const KinematicState &to, double time,
                                         EndStateConstraint constraint, bool pathCost, bool reachableOnly) const
{
    s.constraint_ = constraint;
    s.pathCost_ = pathCost;
    s.reachableOnly_ = reachableOnly;
    begin(s, to, time, false);
}

void cirrt::NeighbourIndex::beginChildren(Search &s, const KinematicState &from, double time, double cost) const
{
    s.cost_ = cost;
    s.pathCost_ = false;
    s.reachableOnly_ = true;
    begin(s, from, time, true);
}

void cirrt::NeighbourIndex::begin(Search &s, const KinematicState &state, double time, bool children) const
{
    s.cells_.clear();
    s.found_.clear();
    s.query_ = KinematicBox::point(state, time);
    s.state_ = state;
    s.time_ = time;
    s.children_ = children;
    s.bounds_ = s.costs_ = 0;
    for (const Root &r : roots_)
        if (r.parents != children)
            queue(s, r.cell, std::numeric_limits<double>::infinity());
}

bool cirrt::NeighbourIndex::next(Search &s, Candidate &candidate, double threshold) const
{
    const auto laterCandidate = [](const Candidate &a, const Candidate &b) {
        return a.key > b.key || (a.key == b.key && a.id > b.id);
    };
    for (;;)
    {
        if (!s.found_.empty() && (s.cells_.empty() || s.found_.front().key < s.cells_.front().bound))
        {
            std::pop_heap(s.found_.begin(), s.found_.end(), laterCandidate);
            const Candidate c = s.found_.back();
            s.found_.pop_back();
            // the entry's path cost now (rewiring lowers path costs while a search for children runs)
            const Locator l = locators_[s.children_ ? 1 : 0][c.id];
            const double cost = cells_[l.cell].entries[l.slot].cost;
            if (s.children_ ? !(s.cost_ + c.primitiveCost < cost) : !(cost + c.primitiveCost < threshold))
                continue;
            candidate = c;
            return true;
        }
        if (s.cells_.empty())
            return false;
        std::pop_heap(s.cells_.begin(), s.cells_.end(), &NeighbourIndex::laterCell);
        const Search::Queued q = s.cells_.back();
        s.cells_.pop_back();
        const Cell &cell = cells_[q.cell];
        if (!s.children_ && !(q.pathBound < threshold))
            continue;  // the threshold fell since the cell was queued
        if (cell.left >= 0)
        {
            queue(s, cell.left, threshold);
            queue(s, cell.right, threshold);
            continue;
        }
        for (const Entry &e : cell.entries)
        {
            Candidate c;
            if (entryCandidate(s, e, cell.constraint, threshold, c))
            {
                s.found_.push_back(c);
                std::push_heap(s.found_.begin(), s.found_.end(), laterCandidate);
            }
        }
    }
}
