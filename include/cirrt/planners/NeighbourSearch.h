// NeighbourSearch: the interface of the closest-node, parent and rewiring searches of Alg. 2 and 3.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_NEIGHBOUR_SEARCH_
#define CIRRT_PLANNERS_NEIGHBOUR_SEARCH_

#include "cirrt/planners/NeighbourIndex.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <cstdint>
#include <limits>

namespace cirrt
{
    /** \brief A node of the tree as the neighbour searches see it. */
    struct NeighbourEntry
    {
        std::uint32_t id{0};  // 0, 1, 2, ... in the order the entries are added
        double time{0.0};
        KinematicState departure;  // the state connections leave from (a collision node's post-collision state)
        KinematicState arrival;    // the state connections into it reach
        double cost{0.0};          // path cost
        /** PositionVelocityAcceleration for a node that can be a parent; another: a leaf, never a parent, whose
            connections leave these components free. */
        EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
        /** t + h(p) (TimeBounds): the entry is pruned once this is not below the prune bound. */
        double reach{-std::numeric_limits<double>::infinity()};
    };

    /** \brief The three searches of the seed paper's Algorithms 2 and 3 (Zha and Mueller, ICRA 2021, Sec. III) over
        the nodes of a tree: the closest earlier node of a sample, the parents of a new node in increasing primitive
        or path cost (ConnectMinCostPath), and the later nodes in increasing cost of the primitive from it (Rewire).

        Two implementations give the same candidates in the same order, (key, id) increasing: LinearNeighbourScan
        computes the cost of every node (the smaller constant for small trees, and the oracle of the tests), and
        IndexedNeighbourSearch runs on the exact NeighbourIndex (sublinear where its bounds separate the nodes).
        Entries whose t + h(p) is not below the prune bound (setPruneBound()) are never returned: they cannot lead to
        an arrival earlier than the best (TimeBounds). A search is stateful: begin one, then take its candidates
        with next(); one object per thread (adding and updating are not thread-safe either). */
    class NeighbourSearch
    {
    public:
        using Candidate = NeighbourIndex::Candidate;

        virtual ~NeighbourSearch() = default;

        virtual std::size_t size() const = 0;

        /** \brief Add an entry (its id must be size()). */
        virtual void add(const NeighbourEntry &entry) = 0;

        /** \brief Lower the path cost of \e id. */
        virtual void setCost(std::uint32_t id, double cost) = 0;

        /** \brief The arrival state of a leaf whose free components changed. */
        virtual void setArrival(std::uint32_t id, const KinematicState &arrival) = 0;

        /** \brief Parents of (\e to, \e time) reached with \e constraint: the live entries that can be parents,
            earlier by more than the minimum duration and, when \e reachableOnly, whose connection passes the
            ReachabilityTest, in increasing key (C of the primitive, or the path cost plus C when \e pathCost). */
        virtual void beginParents(const KinematicState &to, double time, EndStateConstraint constraint, bool pathCost,
                                  bool reachableOnly) = 0;

        /** \brief Children of (\e from, \e time) with path cost \e cost: the live entries later by more than the
            minimum duration whose connection passes the ReachabilityTest and would lower their path cost, in
            increasing C. */
        virtual void beginChildren(const KinematicState &from, double time, double cost) = 0;

        /** \brief The next candidate; false when there is none. A parent search skips entries whose path cost plus
            C is not below \e threshold (which may only decrease from one call to the next). */
        virtual bool next(Candidate &candidate, double threshold = std::numeric_limits<double>::infinity()) = 0;

        /** \brief Primitive costs computed since the current search began. */
        virtual std::uint64_t getCostCount() const = 0;

        /** \brief Entries with t + h(p) at or above \e bound leave every search begun after this call. */
        void setPruneBound(double bound)
        {
            pruneBound_ = bound;
        }

        bool alive(double reach) const
        {
            return reach < pruneBound_;
        }

    protected:
        double pruneBound_{std::numeric_limits<double>::infinity()};
    };
}  // namespace cirrt

#endif
