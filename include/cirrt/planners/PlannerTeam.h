// PlannerTeam: the trees of a CIRRTstar grown in several threads, and the one solution they publish.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_PLANNER_TEAM_
#define CIRRT_PLANNERS_PLANNER_TEAM_

#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/planners/PlannerCounters.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

namespace cirrt
{
    class CIRRTstar;

    /** \brief The planners of one CIRRTstar's threads (its parameter threads), and the publication of their earliest
        trajectory into its problem definition.

        Each CIRRTstar is one tree. Its team holds the other threads' planners, one tree each (the same settings,
        their random number generators seeded from the lead's, problem definitions of their own whose start is the
        lead's root), and runs all of them in lockstep rounds of ThreadTeam: by default one round, the iterations
        split in fixed shares, so that with a seed and an iteration budget the result does not depend on the
        scheduling; with exchange_iterations, rounds of that many iterations with the earliest trajectory of any
        tree copied into every tree whose best is later between them. At the end the lead's tree holds the earliest
        trajectory.

        Every planner of the team, the lead included, reports its improvements here (publish()): the earliest so far
        replaces the lead's solution in the lead's problem definition at once, from the thread that found it, and
        goes to the intermediate solution callback (one call at a time), so that a termination condition on the
        solution or the objective's cost threshold stops every thread. The counts and the best time cover every
        tree. */
    class PlannerTeam
    {
    public:
        /** \brief The team of \e lead (which owns it), with no other planners yet. */
        explicit PlannerTeam(CIRRTstar &lead);
        ~PlannerTeam();
        PlannerTeam(const PlannerTeam &) = delete;
        PlannerTeam &operator=(const PlannerTeam &) = delete;

        /** \brief The iterations of \e threads trees (the lead's and threads - 1 others), until \e ptc, the lead's
            iteration budget or a published trajectory that meets the objective; the earliest trajectory in the
            lead's tree at the end. \throws what a thread threw (the others stopped). */
        void solve(const ompl::base::PlannerTerminationCondition &ptc, unsigned int threads);

        /** \brief No other planners (their trees dropped). */
        void drop();

        /** \brief The other planners' generators seeded anew from \e rng. */
        void seed(ompl::RNG &rng);

        /** \brief From any thread of the team: \e from's best trajectory into the lead's problem definition if it is
            earlier than the one published (in place of it), and to its intermediate solution callback. */
        void publish(const CIRRTstar &from);

        /** \brief The published solution out of the lead's problem definition (another planner's stay). Only while
            no thread of the team runs. */
        void withdraw();

        /** \brief Nothing published (the problem definition's solutions left as they are: a new run). */
        void forget()
        {
            published_ = nullptr;
            publishedTime_ = std::numeric_limits<double>::infinity();
        }

        /** \brief The published trajectory becomes \e trajectory (the same arrival; its jerk cost may have been
            lowered by rewiring). */
        void refreshPublished(const MulticopterTrajectory &trajectory);

        /** \brief The counts of every tree, summed; from any thread. */
        PlannerCounters counters() const;

        /** \brief The earliest trajectory time of any tree (infinity before one is found); from any thread. */
        double bestTime() const;

        /** \brief The trees (the lead's, then the others'). */
        std::size_t size() const;

        /** \brief The other planners' trees into \e data (the lead adds its own). */
        void addOtherTreesTo(ompl::base::PlannerData &data) const;

        /** \brief The other threads' planners. */
        const std::vector<std::unique_ptr<CIRRTstar>> &others() const
        {
            return others_;
        }

    private:
        /** \brief others_ as threads - 1 planners with the lead's settings and problem, prepared. */
        void sync(unsigned int threads);

        /** \brief The iterations of each planner's next round into \e quotas (this solve()'s budget); false when none
            are left. */
        bool nextQuotas(std::size_t planners, std::vector<std::uint64_t> &quotas) const;

        /** \brief The earliest trajectory of \e planners into those whose best is later (ties: the first), or into the
            first only (\e firstOnly: the end of solve()). */
        static void shareBest(const std::vector<CIRRTstar *> &planners, bool firstOnly);

        CIRRTstar &lead_;
        std::vector<std::unique_ptr<CIRRTstar>> others_;
        mutable std::mutex othersMutex_;  // others_'s size changes under it (counts are read from other threads)
        std::mutex publishMutex_;         // published_ and the lead's problem definition's solution
        MulticopterTrajectoryPtr published_;
        double publishedTime_{std::numeric_limits<double>::infinity()};
        std::atomic<bool> satisfied_{false};  // a published trajectory meets the objective (the threads stop)
        std::uint64_t solveStart_{0};         // the iteration count when this solve()'s iterations began
    };
}  // namespace cirrt

#endif
