// NeighbourIndex: an exact index of tree nodes by lower bounds of the primitive cost (Alg. 2 and 3 searches).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_NEIGHBOUR_INDEX_
#define CIRRT_PLANNERS_NEIGHBOUR_INDEX_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkCostBound.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/primitive/ReachabilityTest.h"

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace cirrt
{
    /** \brief The exact neighbour searches of CIRRTstar: the nodes of a tree in increasing minimum-jerk cost of
        the connection to (or from) a query state, without computing the cost of every node.

        The three searches of the seed paper's Algorithms 2 and 3 (Zha and Mueller, ICRA 2021, Sec. III) rank
        tree nodes by the cost of a primitive, which is no metric: the closest earlier node of a sample
        (steering), the parents of a new node in increasing primitive or path cost (ConnectMinCostPath), and the
        later nodes in increasing cost of the primitive from it (Rewire). OMPL's nearest-neighbour structures
        need a metric; radius heuristics (the back-propagated position kd-tree of the FAST Lab's kinodynamic
        RRT*, the reachable-set boxes for a fixed cost radius of Webb and van den Berg, "Kinodynamic RRT*",
        ICRA 2013) lose candidates. This index is exact instead: a branch and bound over a kd-tree.

        Approaches compared before choosing: reachable-set bounding boxes in a kd-tree (Webb and van den Berg) find
        the nodes within a fixed cost radius, which needs a radius and loses the rest; time buckets with per-bucket
        state boxes are exact with a bound but stay linear in the number of buckets; the FAST Lab's position
        kd-tree around a back-propagated query centre is a heuristic radius. Chosen: a kd-tree over time and state
        with best-first branch and bound on an admissible cost bound, exact for any tree and sublinear where the
        bound separates the nodes.

        Entries are kept in two kd-trees, one of the entries that can be parents over (time, position, the
        departure's velocity and acceleration), one over (time, position, the arrival's velocity and acceleration,
        path cost) for the searches of children, buckets of 32 split at the median of the widest coordinate
        relative to the whole tree's extent; each cell keeps the box of its entries' states and bounds of their
        path costs. A search is best first: cells come out of a priority queue in increasing
        MinimumJerkCostBound::lowerBound() (an admissible lower bound on the cost of every primitive between the
        query and the cell's box: the Cauchy-Schwarz bound in the metric of the controllability Gramian, exact for
        points), entries in increasing exact cost, ties by id; an entry is returned only once its key is below
        every cell's bound still queued, so the order is exactly that of sorting all entries by (key, id). Whole
        cells are skipped only when a bound proves that no entry in them can be returned: no duration longer than
        the minimum, the ReachabilityTest over the cell's box, a path cost that cannot beat the caller's threshold,
        or (children) a cost that cannot lower any entry's path cost. Parents must be earlier and children later
        than the query by more than the minimum duration, which the time coordinate bounds.

        Entries that cannot be parents (the leaves of CIRRTstar: goal samples whose free end components follow
        their parent) are kept in a tree of their own per end-state constraint, searched only for children with
        that constraint's cost. Path costs may only decrease (rewiring); setCost() keeps the cells' lower
        bounds exact, while their upper bounds may go stale, which keeps them admissible.

        The search methods are const and thread-safe given one Search per thread; adding and updating are not. */
    class NeighbourIndex
    {
    public:
        /** \brief A connection a search returns: the entry, C of the primitive, and the key it is ranked by. */
        struct Candidate
        {
            std::uint32_t id;
            double primitiveCost;
            double key;
        };

        /** \brief The state of one search (begin with beginParents() or beginChildren(), then next()). */
        class Search
        {
        public:
            Search() = default;

            /** \brief Cells whose bound was computed and entries whose cost was, since this search began. */
            std::uint64_t getBoundCount() const
            {
                return bounds_;
            }
            std::uint64_t getCostCount() const
            {
                return costs_;
            }

        private:
            friend class NeighbourIndex;
            struct Queued
            {
                double bound;      // the cell's place in the queue: a lower bound on its entries' keys
                double pathBound;  // a lower bound on their path costs plus C (parent searches)
                std::int32_t cell;
            };
            std::vector<Queued> cells_;
            std::vector<Candidate> found_;
            KinematicBox query_;
            KinematicState state_;
            double time_{0.0};
            double cost_{0.0};
            EndStateConstraint constraint_{EndStateConstraint::PositionVelocityAcceleration};
            bool children_{false};
            bool pathCost_{false};
            bool reachableOnly_{false};
            std::uint64_t bounds_{0}, costs_{0};
        };

        /** \brief An index of nodes with \e dimension axes (1 to 3), parents earlier than children by more than \e
            minimumDuration; candidates must pass \e reachability (for parents only when asked).
            \throws ompl::Exception for another dimension. */
        NeighbourIndex(unsigned int dimension, double minimumDuration, ReachabilityTest reachability = {});

        void clear();

        std::size_t size() const
        {
            return locators_[1].size();
        }

        /** \brief Add the node \e id (ids are 0, 1, 2, ... in the order they are added): its time, the state its
            connections leave from (a collision node's post-collision state), the state connections into it reach,
            its path cost, and the end-state constraint of connections into it (PositionVelocityAcceleration for a
            node that can be a parent; another: a leaf, never a parent). \throws ompl::Exception if \e id is not
            the next id. */
        void add(std::uint32_t id, double time, const KinematicState &departure, const KinematicState &arrival,
                 double cost, EndStateConstraint arrivalConstraint = EndStateConstraint::PositionVelocityAcceleration);

        /** \brief Lower the path cost of \e id (costs only decrease: a higher one is an error, not checked). */
        void setCost(std::uint32_t id, double cost);

        /** \brief The arrival state of a leaf whose free components changed (its fixed ones stay). */
        void setArrival(std::uint32_t id, const KinematicState &arrival);

        /** \brief Start a search for parents of (\e to, \e time) with end constraint \e constraint: the entries that
            can be parents, earlier than \e time by more than the minimum duration and, when \e reachableOnly, whose
            connection passes the ReachabilityTest, in increasing key: C of the primitive, or the path cost of the
            parent plus C when \e pathCost. */
        void beginParents(Search &search, const KinematicState &to, double time, EndStateConstraint constraint,
                          bool pathCost, bool reachableOnly) const;

        /** \brief Start a search for children of (\e from, \e time) whose path cost is \e cost: every entry later
            than \e time by more than the minimum duration whose connection (with the entry's constraint) passes the
            ReachabilityTest and whose path cost the connection would lower (\e cost + C below it, at the time
            next() returns it), in increasing C. */
        void beginChildren(Search &search, const KinematicState &from, double time, double cost) const;

        /** \brief The next candidate of the search; false when there is none. A parent search skips entries whose
            path cost plus C is not below \e threshold (which may only decrease from one call to the next). */
        bool next(Search &search, Candidate &candidate,
                  double threshold = std::numeric_limits<double>::infinity()) const;

    private:
        struct Entry
        {
            std::uint32_t id;
            double time;
            double cost;
            KinematicState departure;
            KinematicState arrival;
        };

        struct Cell
        {
            KinematicBox departure;  // of the entries below
            KinematicBox arrival;
            double minCost{std::numeric_limits<double>::infinity()};   // exact
            double maxCost{-std::numeric_limits<double>::infinity()};  // an upper bound
            std::int32_t parent{-1}, left{-1}, right{-1};
            int splitDimension{0};
            double splitValue{0.0};
            EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
            bool parents{false};         // a cell of the tree of parents (else of children with its constraint)
            std::vector<Entry> entries;  // a leaf's
        };

        struct Locator
        {
            std::int32_t cell;
            std::uint32_t slot;
        };

        static double coordinate(const Entry &entry, int dimension);
        static bool laterCell(const Search::Queued &a, const Search::Queued &b);
        void include(Cell &cell, const Entry &entry);
        void split(std::int32_t cell);
        std::int32_t root(bool parents, EndStateConstraint constraint);
        /** Add to the tree of \e root. */
        void insert(std::int32_t root, const Entry &entry);
        /** The part of beginParents() and beginChildren() they share: the query, the roots queued. */
        void begin(Search &search, const KinematicState &state, double time, bool children) const;
        /** Queue a cell unless a bound proves that none of its entries is a candidate. */
        void queue(Search &search, std::int32_t cell, double threshold) const;
        /** The candidate of an entry of a cell of \e constraint; false when it is none. */
        bool entryCandidate(Search &search, const Entry &entry, EndStateConstraint constraint, double threshold,
                            Candidate &out) const;

        unsigned int dimension_;
        double minimumDuration_;
        ReachabilityTest reachability_;
        std::vector<Cell> cells_;
        struct Root
        {
            bool parents;
            EndStateConstraint constraint;
            std::int32_t cell;
        };
        std::vector<Root> roots_;
        std::vector<Locator> locators_[2];  // of each entry in the tree of parents (cell -1: none), of children
    };
}  // namespace cirrt

#endif
