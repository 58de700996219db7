// IncumbentRefiner: the refinement of a planner's best trajectory within a share of its checks, and its state.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_INCUMBENT_REFINER_
#define CIRRT_PLANNERS_INCUMBENT_REFINER_

#include "cirrt/planners/JerkProfileRefiner.h"
#include "cirrt/planners/TrajectoryRefiner.h"
#include "cirrt/planners/Waypoint.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace cirrt
{
    /** \brief The refinement of CIRRTstar's incumbent, its best trajectory so far (not in the seed paper, whose
        samples refine a trajectory only when one happens to fall near it).

        The incumbent is known by a key (the planner's best goal node) and its chain of waypoints. refine() keeps the
        checks it spends to about \e share of all the checks made so far (the planner's and its own, counted in checks,
        not time, so that a run with a seed and an iteration budget is reproducible: the share is tested before each
        move, and the start on a new incumbent and a move once begun run to their end), on one of two refiners:
        - by default TrajectoryRefiner: a new incumbent's segments at their earliest feasible durations and its
          shortcuts, then perturbations of its waypoints with its contacts kept (split into more waypoints once they
          have converged);
        - under an explicit jerk box (configure()'s \e moveInputs), JerkProfileRefiner: the incumbent's input as a
          piecewise-constant jerk, moved so that contacts come and go.
        A refined chain that arrives earlier than the incumbent is returned only once its trajectory passes
        MulticopterTrajectory::check() (independently of the refiners' own tests); the planner adds it to its tree and
        tells adopted() the new incumbent's key, whose refinement then goes on from the same state. After the check
        refused a chain of the waypoint moves, the same incumbent is not refined again (until another one comes); after
        it refused a profile's chain, refinement starts again from the incumbent.
        Not thread-safe (one per planner and thread). */
    class IncumbentRefiner
    {
    public:
        /** \brief What identifies an incumbent (the planner's goal node). */
        using Key = const void *;

        /** \brief A refiner whose chains are checked in \e si (its motion validator; a MulticopterStateSpace). */
        explicit IncumbentRefiner(ompl::base::SpaceInformationPtr si);

        /** \brief The two refiners (for the problem's bounds and goal; their step sizes start again), the profile's
            moves used when \e moveInputs; the incumbent, its chain and profile, and the count of checks stay. */
        void configure(const TrajectoryRefiner &waypoints, const JerkProfileRefiner &inputs, bool moveInputs);

        /** \brief One step of refinement of the incumbent \e best (arriving at \e bestTime; \e chainOf gives its
            chain, called when refinement starts from it), within about \e share (in [0, 1)) of \e checks, the checks
            so far, to which those spent here are added. A chain that arrives earlier and passes the check, or
            nothing. */
        std::optional<std::vector<Waypoint>> refine(Key best, double bestTime,
                                                    const std::function<std::vector<Waypoint>()> &chainOf, double share,
                                                    std::uint64_t &checks, ompl::RNG &rng);

        /** \brief The chain refine() returned went into the tree, and \e best is the incumbent now. */
        void adopted(Key best)
        {
            done_ = best;
        }

        /** \brief Start again from the next incumbent (a new goal, a new tree). */
        void forget()
        {
            done_ = refused_ = nullptr;
        }

        /** \brief forget() and no checks spent. */
        void reset()
        {
            forget();
            checks_ = 0;
        }

        /** \brief Whether the incumbent \e best is being refined (refine() started on it). */
        bool refining(Key best) const
        {
            return best != nullptr && done_ == best;
        }

        /** \brief Go on with \e source's refinement of its incumbent \e sourceBest as the refinement of this
            refiner's incumbent \e best (the same trajectory: another thread's, copied into this tree): its chain,
            profile and step sizes. */
        void continueFrom(const IncumbentRefiner &source, Key sourceBest, Key best);

        /** \brief Checks spent refining. */
        std::uint64_t getCheckCount() const
        {
            return checks_;
        }

    private:
        /** \brief A new incumbent: its segments at their earliest and shortcuts, its input for the profile's moves. */
        void start(std::vector<Waypoint> chain);

        /** \brief Whether \e chain's trajectory passes MulticopterTrajectory::check(). */
        bool passes(const std::vector<Waypoint> &chain) const;

        /** \brief Checks made by the two refiners so far. */
        std::uint64_t spent() const
        {
            return waypoints_.getCheckCount() + inputs_.getCheckCount();
        }

        ompl::base::SpaceInformationPtr si_;
        TrajectoryRefiner waypoints_;
        JerkProfileRefiner inputs_;
        bool moveInputs_{false};
        JerkProfile profile_;
        double profileScore_{0.0};
        std::vector<Waypoint> refined_;  // the chain being refined, kept from one call to the next
        Key done_{nullptr};              // the incumbent refined_ belongs to
        Key refused_{nullptr};           // the incumbent whose refinement the check refused
        std::uint64_t checks_{0};
    };
}  // namespace cirrt

#endif
