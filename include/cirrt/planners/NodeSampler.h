// NodeSampler: Sample() of the seed paper (Sec. III-C) and its extensions: the next (state, time) pair.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_NODE_SAMPLER_
#define CIRRT_PLANNERS_NODE_SAMPLER_

#include "cirrt/planners/GoalSpecification.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <ompl/util/RandomNumbers.h>

#include <cstddef>

namespace cirrt
{
    /** \brief Sample() of CIRRTstar (Zha and Mueller, ICRA 2021, Sec. III-C) and its extensions: a (state, time)
        pair for the next iteration.

        - With probability goalBias, the goal: its state, the position uniform in the tolerance ball (the free
          components follow the parent: the sample is a leaf).
        - Else, with probability propagationFraction under a finite jerk box, a node of the tree (of the best
          trajectory with probability propagationPathBias) propagated with a random constant jerk of the box for a
          time in (0, t*_end / 2]: reachable within the jerk limits by construction. Out of the bounds, a uniform
          sample instead.
        - Else uniform: the position in the sampling box and, unless it is a free-end sample (probability
          freeEndFraction: velocity and acceleration follow the parent), the velocity and acceleration in their
          bounds.
        Times are uniform in [0, t*_end] (relative to the start), as in the paper; with probability
        informedFraction they are drawn from the informed set [g(p), t*_end - h(p)) of TimeBounds instead (a
        position whose set is empty is drawn again, up to 8 times). Random draws happen in a fixed order, and none
        for an extension whose fraction is 0, so that the paper's samples are drawn exactly as the paper's planner
        drew them. A value type; sample() is const and draws only from the generator it is given. */
    class NodeSampler
    {
    public:
        /** \brief The fractions of the samples (see the class). */
        struct Settings
        {
            double goalBias{0.05};
            double freeEndFraction{0.0};
            double propagationFraction{0.0};
            double propagationPathBias{0.5};
            double informedFraction{0.0};
        };

        /** \brief A node a propagated sample may start from: its departure state and its time (the tree's clock). */
        struct Origin
        {
            const KinematicState *departure{nullptr};
            double time{0.0};
        };

        /** \brief The tree as the propagated samples see it. */
        class Tree
        {
        public:
            virtual ~Tree() = default;
            /** \brief Nodes of the best trajectory before its goal node (0 without a trajectory). */
            virtual std::size_t bestDepth() const = 0;
            /** \brief The \e k-th ancestor of the best goal node (0: its parent). */
            virtual Origin bestAncestor(std::size_t k) const = 0;
            virtual std::size_t size() const = 0;
            /** \brief The root's time. */
            virtual double startTime() const = 0;
            /** \brief Node \e i, unless it is a leaf (never a parent). */
            virtual bool origin(std::size_t i, Origin &origin) const = 0;
        };

        /** \brief A sample: its state, time from the start, the end constraint of connections into it, whether it is
            the goal, and whether it is a leaf. */
        struct Sample
        {
            KinematicState state;
            double time{0.0};
            EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
            bool goal{false};
            bool leaf{false};
        };

        NodeSampler() = default;

        /** \brief Samples in \e space (not owned: it must outlive the sampler) for \e goal, with \e bounds (no
            informed times unless \e boundsHold) and the jerk box [\e jerkLow, \e jerkHigh] (no propagated samples
            unless it is finite); a propagated arc must last longer than \e minimumDuration (the planner's shortest
            primitive). */
        NodeSampler(const MulticopterStateSpace *space, const GoalSpecification &goal, const TimeBounds &bounds,
                    bool boundsHold, const Eigen::Vector3d &jerkLow, const Eigen::Vector3d &jerkHigh,
                    double minimumDuration);

        /** \brief The next sample, times in [0, \e tEnd] from the start. */
        Sample sample(ompl::RNG &rng, const Settings &settings, double tEnd, const Tree &tree) const;

    private:
        /** \brief A propagated sample into \e out; false if it fell outside the bounds (its time may be changed then,
            as the paper-mode fingerprints record). */
        bool propagated(ompl::RNG &rng, const Settings &settings, double tEnd, const Tree &tree, Sample &out) const;

        /** \brief An informed time for \e out's position; false if its informed set is empty. */
        bool informedTime(ompl::RNG &rng, double tEnd, Sample &out) const;

        const MulticopterStateSpace *space_{nullptr};
        GoalSpecification goal_;
        TimeBounds bounds_;
        bool boundsHold_{false};
        Eigen::Vector3d jerkLow_{Eigen::Vector3d::Zero()}, jerkHigh_{Eigen::Vector3d::Zero()};
        bool haveJerkBox_{false};
        double minimumDuration_{1e-6};
    };
}  // namespace cirrt

#endif
