// LinearNeighbourScan: the searches of Alg. 2 and 3 as scans over every node (small trees, the test oracle).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_LINEAR_NEIGHBOUR_SCAN_
#define CIRRT_PLANNERS_LINEAR_NEIGHBOUR_SCAN_

#include "cirrt/planners/NeighbourSearch.h"
#include "cirrt/primitive/ReachabilityTest.h"

#include <vector>

namespace cirrt
{
    /** \brief The searches of NeighbourSearch as the seed paper writes them (Alg. 2 and 3: "for n in T"): the cost
        of the primitive to (or from) every node, then the candidates in increasing (key, id), taken in sorted chunks
        (a partial selection, no heap over every node). The entries are kept contiguous (what a scan reads of a node),
        and the costs of a search for the closest node (all eligible entries) are kept for a parent search of the
        same query on the same tree, which then computes none (Alg. 2 then Alg. 3 on an unchanged sample). */
    class LinearNeighbourScan : public NeighbourSearch
    {
    public:
        /** \brief Parents earlier than children by more than \e minimumDuration; candidates pass \e reachability (for
            parents only when asked). */
        LinearNeighbourScan(double minimumDuration, ReachabilityTest reachability);

        std::size_t size() const override
        {
            return entries_.size();
        }

        /** \brief Every entry, in id order. */
        const std::vector<NeighbourEntry> &getEntries() const
        {
            return entries_;
        }

        void add(const NeighbourEntry &entry) override;
        void setCost(std::uint32_t id, double cost) override;
        void setArrival(std::uint32_t id, const KinematicState &arrival) override;
        void beginParents(const KinematicState &to, double time, EndStateConstraint constraint, bool pathCost,
                          bool reachableOnly) override;
        void beginChildren(const KinematicState &from, double time, double cost) override;
        bool next(Candidate &candidate, double threshold = std::numeric_limits<double>::infinity()) override;

        std::uint64_t getCostCount() const override
        {
            return costCount_;
        }

    private:
        double minimumDuration_;
        ReachabilityTest reachability_;
        std::vector<NeighbourEntry> entries_;
        // the current search
        std::vector<Candidate> candidates_;  // those before selected_ in order
        std::size_t taken_{0}, selected_{0};
        bool children_{false};
        double queryCost_{0.0};
        std::uint64_t costCount_{0};
        // the costs of the last closest-node search (infinity: not eligible), for its query on a tree of that size
        std::vector<double> costs_;
        KinematicState costsQuery_;
        double costsTime_{std::numeric_limits<double>::quiet_NaN()};
        EndStateConstraint costsConstraint_{EndStateConstraint::PositionVelocityAcceleration};
    };
}  // namespace cirrt

#endif
