// IndexedNeighbourSearch: the searches of Alg. 2 and 3 on the exact NeighbourIndex, for large trees.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_INDEXED_NEIGHBOUR_SEARCH_
#define CIRRT_PLANNERS_INDEXED_NEIGHBOUR_SEARCH_

#include "cirrt/planners/NeighbourIndex.h"
#include "cirrt/planners/NeighbourSearch.h"

#include <vector>

namespace cirrt
{
    /** \brief The searches of NeighbourSearch on the exact NeighbourIndex (a branch and bound over kd-trees, the
        faster one for large trees: README, Scaling). Pruned entries stay in the index and are skipped as they come
        out, which keeps the order of the others. */
    class IndexedNeighbourSearch : public NeighbourSearch
    {
    public:
        /** \brief An index of \e dimension axes holding \e entries (ids 0, 1, 2, ...). */
        IndexedNeighbourSearch(unsigned int dimension, double minimumDuration, const ReachabilityTest &reachability,
                               const std::vector<NeighbourEntry> &entries = {});

        std::size_t size() const override
        {
            return index_.size();
        }

        void add(const NeighbourEntry &entry) override;

        void setCost(std::uint32_t id, double cost) override
        {
            index_.setCost(id, cost);
        }

        void setArrival(std::uint32_t id, const KinematicState &arrival) override
        {
            index_.setArrival(id, arrival);
        }

        void beginParents(const KinematicState &to, double time, EndStateConstraint constraint, bool pathCost,
                          bool reachableOnly) override
        {
            index_.beginParents(search_, to, time, constraint, pathCost, reachableOnly);
        }

        void beginChildren(const KinematicState &from, double time, double cost) override
        {
            index_.beginChildren(search_, from, time, cost);
        }

        bool next(Candidate &candidate, double threshold = std::numeric_limits<double>::infinity()) override;

        std::uint64_t getCostCount() const override
        {
            return search_.getCostCount();
        }

    private:
        NeighbourIndex index_;
        NeighbourIndex::Search search_;
        std::vector<double> reach_;  // t + h(p) of every entry
    };
}  // namespace cirrt

#endif
