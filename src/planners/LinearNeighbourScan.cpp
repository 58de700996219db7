// LinearNeighbourScan: the candidates of each search, ranked by a scan over every entry.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/LinearNeighbourScan.h"

#include <algorithm>

namespace
{

    /** The first chunk of candidates sorted; each next one twice as large. */
    constexpr std::size_t firstChunk = 64;
}  // namespace

cirrt::LinearNeighbourScan::LinearNeighbourScan(double minimumDuration, ReachabilityTest reachability)
  : minimumDuration_(minimumDuration), reachability_(std::move(reachability))
{
}

void cirrt::LinearNeighbourScan::add(const NeighbourEntry &entry)
{
    entries_.push_back(entry);
    entries_.back().id = static_cast<std::uint32_t>(entries_.size() - 1);
}

void cirrt::LinearNeighbourScan::setCost(std::uint32_t id, double cost)
{
    entries_[id].cost = cost;
}

void cirrt::LinearNeighbourScan::setArrival(std::uint32_t id, const KinematicState &arrival)
{
    entries_[id].arrival = entries_[id].departure = arrival;  // (a leaf: never departed from)
}

void cirrt::LinearNeighbourScan::beginParents(const KinematicState &to, double time, EndStateConstraint constraint,
                                              bool pathCost, bool reachableOnly)
{
    const bool cached = costs_.size() == entries_.size() && costsTime_ == time && costsConstraint_ == constraint &&
                        sameState(costsQuery_, to);
    if (!reachableOnly && !cached)
    {
        costs_.clear();
        costsQuery_ = to;
        costsTime_ = time;
        costsConstraint_ = constraint;
    }
    costCount_ = 0;
    children_ = false;
    candidates_.clear();
    for (const NeighbourEntry &e : entries_)
    {
        const bool eligible = time - e.time > minimumDuration_ &&
                              e.constraint == EndStateConstraint::PositionVelocityAcceleration && alive(e.reach);
        double c = std::numeric_limits<double>::infinity();
        if (eligible && (!reachableOnly || reachability_.reachable(e.departure, to, time - e.time, constraint)))
        {
            if (cached)
                c = costs_[e.id];
            else
            {
                ++costCount_;
                c = MinimumJerkPrimitive::cost(e.departure, to, time - e.time, constraint);
            }
            candidates_.push_back({e.id, c, pathCost ? e.cost + c : c});
        }
        if (!reachableOnly && !cached)
            costs_.push_back(c);
    }
    taken_ = selected_ = 0;
}

void cirrt::LinearNeighbourScan::beginChildren(const KinematicState &from, double time, double cost)
{
    costCount_ = 0;
    children_ = true;
    queryCost_ = cost;
    candidates_.clear();
    for (const NeighbourEntry &e : entries_)
    {
        if (!(e.time - time > minimumDuration_) || !alive(e.reach))
            continue;
        // to a leaf with its free components free; to any other node's full state
        ++costCount_;
        const double c = MinimumJerkPrimitive::cost(from, e.arrival, e.time - time, e.constraint);
        // only those that would lower the entry's cost are candidates
        if (cost + c < e.cost && reachability_.reachable(from, e.arrival, e.time - time, e.constraint))
            candidates_.push_back({e.id, c, c});
    }
    taken_ = selected_ = 0;
}

bool cirrt::LinearNeighbourScan::next(Candidate &candidate, double threshold)
{
    for (;;)
    {
        if (taken_ == selected_)
        {
            // the next chunk in order
            if (selected_ == candidates_.size())
                return false;
            const auto before = [](const Candidate &a, const Candidate &b) {
                return a.key < b.key || (a.key == b.key && a.id < b.id);
            };
            const std::size_t end = std::min(candidates_.size(), selected_ + std::max(firstChunk, selected_));
            const auto first = candidates_.begin() + static_cast<std::ptrdiff_t>(selected_);
            const auto last = candidates_.begin() + static_cast<std::ptrdiff_t>(end);
            std::nth_element(first, last - 1, candidates_.end(), before);
            std::sort(first, last, before);
            selected_ = end;
        }
        const Candidate &c = candidates_[taken_++];
        // (path costs fall while a search runs: rewiring)
        const double cost = entries_[c.id].cost;
        if (children_ ? !(queryCost_ + c.primitiveCost < cost) : !(cost + c.primitiveCost < threshold))
            continue;
        candidate = c;
        return true;
    }
}
