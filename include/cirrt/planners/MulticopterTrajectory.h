// MulticopterTrajectory: the piecewise minimum-jerk trajectory with its contacts, as an OMPL path.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_MULTICOPTER_TRAJECTORY_
#define CIRRT_PLANNERS_MULTICOPTER_TRAJECTORY_

#include "cirrt/collision/World.h"
#include "cirrt/planners/Waypoint.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/base/Path.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief A contact on a trajectory: where a segment ends in collision and the collision model's
        post-collision state starts the next one (seed paper, Sec. III-A and III-C). */
    struct TrajectoryCollision
    {
        /** \brief Trajectory time of the contact (the end of the segment that ends in it). */
        double time{0.0};
        /** \brief The closest point of the obstacle surface at the contact. */
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        /** \brief Outward unit surface normal at the contact. */
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        /** \brief The pre-collision state (the end state of the segment). */
        KinematicState before;
        /** \brief The post-collision state of the collision model (the start state of the next segment). */
        KinematicState after;
        /** \brief Name of the obstacle hit. */
        std::string obstacle;
    };

    /** \brief One piece of a trajectory: a minimum-jerk primitive starting at trajectory time t0. */
    struct TrajectorySegment
    {
        double t0{0.0};
        MinimumJerkPrimitive primitive;
        /** \brief True when the segment ends in the contact getCollisions()[collision]. */
        bool endsInCollision{false};
        std::size_t collision{0};

        double t1() const
        {
            return t0 + primitive.getDuration();
        }
    };

    /** \brief The piecewise minimum-jerk trajectory that CIRRTstar returns, with its collision events: an
        ompl::base::Path whose length is its duration.

        Segments follow each other in time; a segment that ends in collision is followed by one that starts
        from the collision model's post-collision state, every other one by a segment that starts from its end
        state. check() validates every piece with the space information's motion validator (inputs, bounds,
        collisions) and that continuity; toPathGeometric() samples it for OMPL's geometric tools. */
    class MulticopterTrajectory : public ompl::base::Path
    {
    public:
        /** \brief An empty trajectory on a MulticopterStateSpace. \throws ompl::Exception for another space. */
        explicit MulticopterTrajectory(const ompl::base::SpaceInformationPtr &si);

        /** \brief Append a segment starting at trajectory time \e t0, optionally ending in \e collision.
            \throws ompl::Exception when \e t0 is not the end of the last segment. */
        void append(double t0, const MinimumJerkPrimitive &primitive,
                    const std::optional<TrajectoryCollision> &collision = std::nullopt);

        /** \brief Make this trajectory a copy of \e other (ompl::base::Path cannot be copied; the space
            information stays). */
        void assign(const MulticopterTrajectory &other)
        {
            segments_ = other.segments_;
            collisions_ = other.collisions_;
        }

        const std::vector<TrajectorySegment> &getSegments() const
        {
            return segments_;
        }

        const std::vector<TrajectoryCollision> &getCollisions() const
        {
            return collisions_;
        }

        /** \brief Trajectory time of the start (0 for a planner's result). */
        double getStartTime() const;

        /** \brief Trajectory time of the end. */
        double getEndTime() const;

        /** \brief Duration (end time minus start time). */
        double getDuration() const;

        /** \brief Sum of the segments' jerk costs (seed paper Eq. 1). */
        double getJerkCost() const;

        /** \brief Index of the segment that holds trajectory time \e t (the later one at a joint; clamped). */
        std::size_t segmentAt(double t) const;

        /** \brief The state at trajectory time \e t (clamped to the trajectory). */
        KinematicState stateAt(double t) const;

        /** \brief Jerk at trajectory time \e t. */
        Eigen::Vector3d jerkAt(double t) const;

        /** \brief Duration: the planners' objective is minimum time. */
        double length() const override;

        /** \brief The objective's cost: its motion costs between consecutive segment end states combined. */
        ompl::base::Cost cost(const ompl::base::OptimizationObjectivePtr &obj) const override;

        /** \brief Every segment valid under the space information's motion validator (ending in its contact
            when it ends in collision), consecutive segments joined, times increasing. */
        bool check() const override;

        void print(std::ostream &out) const override;

        /** \brief The trajectory of a geometric planner's path on a MulticopterStateSpace: consecutive states
            joined by the minimum-jerk primitive (the motion MulticopterMotionValidator checks); pairs that do not
            advance in time are skipped. */
        static std::shared_ptr<MulticopterTrajectory> fromPathGeometric(const ompl::geometric::PathGeometric &path);

        /** \brief The trajectory of any planner's solution path on a MulticopterStateSpace: \e path itself when
            it is a MulticopterTrajectory (CIRRTstar's), fromPathGeometric() of a geometric planner's path, and
            fromPathGeometric() of the states of a control planner's path (piecewise-constant jerk: the minimum-jerk
            primitive between the two ends of a constant-jerk arc is that arc). Null for any other path. */
        static std::shared_ptr<const MulticopterTrajectory> fromPath(const ompl::base::PathPtr &path);

        /** \brief The trajectory of a chain of waypoints (a planner's nodes from the start): each waypoint joined to
            the next by Connect() of Alg. 1, a collision waypoint's contact (its obstacle named by \e world) ending
            the segment into it. */
        static std::shared_ptr<MulticopterTrajectory> fromChain(const ompl::base::SpaceInformationPtr &si,
                                                                const std::vector<Waypoint> &chain, const World &world);

        /** \brief States sampled every \e step seconds (and at every segment end and start). */
        ompl::geometric::PathGeometric toPathGeometric(double step) const;

    private:
        std::vector<TrajectorySegment> segments_;
        std::vector<TrajectoryCollision> collisions_;
    };

    using MulticopterTrajectoryPtr = std::shared_ptr<MulticopterTrajectory>;
}  // namespace cirrt

#endif
