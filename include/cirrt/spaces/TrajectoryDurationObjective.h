// TrajectoryDurationObjective: the minimum-time objective, each motion costing its duration t2 - t1.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SPACES_TRAJECTORY_DURATION_OBJECTIVE_
#define CIRRT_SPACES_TRAJECTORY_DURATION_OBJECTIVE_

#include <ompl/base/OptimizationObjective.h>

namespace cirrt
{
    /** \brief The minimum-time objective on the MulticopterStateSpace: the cost of a path is the duration of the
        trajectory it describes, so OMPL's stock optimizing planners (RRT*, SST, ...) minimise the same quantity as
        CIRRTstar's best cost (the arrival time at the goal, for a start at time 0).

        States carry their time, so the cost of a motion is its duration \f$t_2 - t_1\f$; the state cost is the
        identity (0). A motion that does not go forward in time (\f$t_2 \le t_1\f$) does not exist and costs
        infinity: time never runs back. Costs add along a path (OMPL's default combineCosts()), and the path cost is
        \f$t_{end} - t_{start}\f$.

        The objective is not symmetric (isSymmetric() is false), as the state space's distance is not. The cost-to-go
        and motion cost heuristics are OMPL's defaults (the identity cost, 0), which are admissible. The cost
        threshold is OMPL's default (0): optimizing planners keep improving until their time runs out; set it with
        setCostThreshold() to stop at the first solution that is good enough. */
    class TrajectoryDurationObjective : public ompl::base::OptimizationObjective
    {
    public:
        /** \brief The objective on \e si. \throws ompl::Exception unless the space is a MulticopterStateSpace. */
        explicit TrajectoryDurationObjective(const ompl::base::SpaceInformationPtr &si);

        ~TrajectoryDurationObjective() override = default;

        /** \brief The identity cost (0): time is only spent along motions. */
        ompl::base::Cost stateCost(const ompl::base::State *s) const override;

        /** \brief \f$t_2 - t_1\f$ when positive, else the infinite cost. */
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief False: a motion backwards in time costs infinity, the reverse motion its duration. */
        bool isSymmetric() const override
        {
            return false;
        }
    };
}  // namespace cirrt

#endif
