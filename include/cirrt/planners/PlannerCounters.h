// PlannerCounters: what CIRRTstar counts (iterations, nodes, checks, ...), and their copy other threads may read.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_PLANNER_COUNTERS_
#define CIRRT_PLANNERS_PLANNER_COUNTERS_

#include <array>
#include <atomic>
#include <cstdint>

namespace cirrt
{
    /** \brief The counts of one CIRRTstar tree: one value, reset, summed over the threads' trees and published
        together (Published). */
    struct PlannerCounters
    {
        std::uint64_t iterations{0};      // iterations of Alg. 4
        std::uint64_t nodes{0};           // nodes of the tree
        std::uint64_t collisionNodes{0};  // collision nodes among them (Alg. 2)
        std::uint64_t primitives{0};      // primitives generated (candidate connections and steering)
        std::uint64_t checks{0};          // motions checked for input feasibility and collisions
        std::uint64_t refinements{0};     // refined trajectories taken into the tree
        std::uint64_t restarts{0};        // new trees from the best trajectory

        /** \brief Every count, in the order of the fields (for sums and copies). */
        static constexpr std::array<std::uint64_t PlannerCounters::*, 7> fields{
            &PlannerCounters::iterations, &PlannerCounters::nodes,       &PlannerCounters::collisionNodes,
            &PlannerCounters::primitives, &PlannerCounters::checks,      &PlannerCounters::refinements,
            &PlannerCounters::restarts};

        PlannerCounters &operator+=(const PlannerCounters &other)
        {
            for (std::uint64_t PlannerCounters::*f : fields)
                this->*f += other.*f;
            return *this;
        }

        /** \brief The counts as other threads read them while the tree grows (OMPL's progress properties and
            benchmark thread, a termination condition): relaxed atomics, each count exact, the set of them not a
            snapshot of one instant. */
        class Published
        {
        public:
            void store(const PlannerCounters &counters)
            {
                for (std::size_t i = 0; i < fields.size(); ++i)
                    counts_[i].store(counters.*fields[i], std::memory_order_relaxed);
            }
            PlannerCounters load() const
            {
                PlannerCounters c;
                for (std::size_t i = 0; i < fields.size(); ++i)
                    c.*fields[i] = counts_[i].load(std::memory_order_relaxed);
                return c;
            }

        private:
            std::array<std::atomic<std::uint64_t>, fields.size()> counts_{};
        };
    };
}  // namespace cirrt

#endif
