// IndexedNeighbourSearch: the searches on NeighbourIndex, built from every entry.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/IndexedNeighbourSearch.h"

cirrt::IndexedNeighbourSearch::IndexedNeighbourSearch(unsigned int dimension, double minimumDuration,
                                                      const ReachabilityTest &reachability,
                                                      const std::vector<NeighbourEntry> &entries)
  : index_(dimension, minimumDuration, reachability)
{
    for (const NeighbourEntry &e : entries)
        add(e);
}

void cirrt::IndexedNeighbourSearch::add(const NeighbourEntry &entry)
{
    index_.add(entry.id, entry.time, entry.departure, entry.arrival, entry.cost, entry.constraint);
    reach_.push_back(entry.reach);
}

bool cirrt::IndexedNeighbourSearch::next(Candidate &candidate, double threshold)
{
    while (index_.next(search_, candidate, threshold))
        if (alive(reach_[candidate.id]))
            return true;
    return false;
}
