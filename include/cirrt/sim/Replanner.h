// ReplanResult and Replanner: CIRRTstar or CERRTstar run again from a measured state on a short budget.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_REPLANNER_
#define CIRRT_SIM_REPLANNER_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace cirrt
{
    /** \brief What one replanning attempt gave. */
    struct ReplanResult
    {
        /** \brief The new plan from the given start (plan time 0 there), or null. */
        std::shared_ptr<const MulticopterTrajectory> trajectory;
        /** \brief Why there is none: the start the problem setup refused, or "no solution within the budget". */
        std::string reason;
        /** \brief Iterations the planner ran. */
        std::uint64_t iterations{0};
    };

    /** \brief Plans again from a measured state, for a short budget: CIRRTstar (or its collision-exclusive
        counterpart) on the problem with its start replaced, with the problem file's parameters of that planner.
        The start's acceleration is taken as given (the simulator passes 0: the seed paper's post-collision
        assumption, Sec. V-A). Each call builds its own planner: plan() is const and thread-safe. */
    class Replanner
    {
    public:
        /** \brief Replan \e problem with \e planner (findPlannerEntry(): "cirrtstar", "cerrtstar", or a name of its
            [planner] section that is one of them) for \e budget seconds of planner time, or for \e iterations
            iterations when given (then only: the replans are the same on any machine).
            \throws ompl::Exception for another planner, a bad parameter of its entry, or a non-positive budget. */
        Replanner(const Problem &problem, const std::string &planner, double budget,
                  std::optional<std::uint64_t> iterations = std::nullopt);

        /** \brief Plan from \e start (z components set to 0 in a planar problem) with the planner's random seed
            \e seed. */
        ReplanResult plan(const KinematicState &start, std::uint_fast32_t seed) const;

        double getBudget() const
        {
            return budget_;
        }

    private:
        Problem problem_;
        PlannerEntry entry_;
        double budget_;
        std::optional<std::uint64_t> iterations_;
    };
}  // namespace cirrt

#endif
