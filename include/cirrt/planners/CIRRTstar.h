/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#ifndef CIRRT_PLANNERS_CIRRTSTAR_
#define CIRRT_PLANNERS_CIRRTSTAR_

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/planners/JerkProfileRefiner.h"
#include "cirrt/planners/LinearNeighbourScan.h"
#include "cirrt/planners/NeighbourSearch.h"
#include "cirrt/planners/NodeSampler.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/planners/TrajectoryRefiner.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace cirrt
{
    /** \brief Collision-inclusive RRT* (Zha and Mueller, "Exploiting collisions for sampling-based multicopter
        motion planning", ICRA 2021, Sec. III, Algorithms 1-4).

        Nodes are (state, time) pairs on a MulticopterStateSpace, connected by minimum-jerk primitives whose
        duration is the difference of the node times (Alg. 1); the tree minimises the accumulated jerk cost (seed
        Eq. 1) and the planner returns the earliest goal node, so the best cost is the trajectory duration.

        Each iteration samples a node (Sec. III-C: the goal state with probability goal_bias, else uniform in
        the state space; time uniform in [0, t*_end], t*_end the best trajectory time so far, first the
        time_horizon overestimate). A non-goal sample is steered from its closest earlier node (lowest
        primitive cost); if that primitive hits an obstacle, the sample becomes a collision node at the first
        contact, with a post-collision node from the collision model (Alg. 2); a contact the model finds not
        survivable discards the sample. The node is connected to its minimum-cost feasible earlier parent and the
        later nodes are rewired through it (Alg. 3), with the pre-screen of Sec. III-D. Connections leave a
        collision node from its post-collision state.
        That loop is Alg. 4.

        Additions of issue 21 (each not in the paper; paper = 1 switches all of them off and gives the paper's tree
        bit for bit): times drawn from the informed set of bounds that hold through contacts (TimeBounds), pruning of
        nodes that cannot lead to an earlier arrival, a direct search of the earliest feasible arrival from each new
        node, the refinement of the best trajectory with its contacts kept (TrajectoryRefiner), restarts from the
        best trajectory, colliding samples kept as samples half of the time, and free-end samples everywhere.
        Measured on the benchmark problems (1 s, one thread, 100 runs; benchmark_configs/README.md: Best known
        trajectory times), they lower the median best time by 2-24 %, most of it from the refinement: the paper's
        samples refine a trajectory only when a random sample happens to fall near it.

        With threads = n (setThreads(), issue 22), n trees grow in n threads and the earliest trajectory of any of
        them is the result; with a seed and an iteration budget it is the same on every run.

        With collision_inclusive = false, collision node generation is off and nothing else changes: the
        paper's collision-exclusive planner, also available under the name "cerrtstar" (CERRTstar).

        The space information's motion validator must be a MulticopterMotionValidator (it supplies the input
        limits, the world, the vehicle radius and the collision model); the goal must be an
        ompl::base::GoalState (an exact goal state; its time is ignored) or a MulticopterGoalRegion, which the
        planner reaches exactly whatever its threshold: goal samples take a position uniform in the region's
        tolerance ball and are connected with the minimum-jerk primitive that leaves the region's free end
        components free (such a goal node is a leaf: its free components follow its parent when it is rewired),
        and every node but the root that lands in the region is a goal node, collision nodes included (the
        trajectory then ends at the pre-contact state, in the region, just before the contact); the best is the
        earliest.

        Two sampling extensions help under tight input limits: setPropagationFraction() (samples from the reachable
        set; on by default only under explicit jerk bounds) and setFreeEndFraction() (samples of a position and a
        time only; on by default except in the paper's algorithm without jerk bounds).

        The searches of Alg. 2 and 3 (closest node, parents, rewiring) run on the exact NeighbourIndex once the tree
        is large (setNeighbourIndexMinNodes()), else as linear scans; both give the same tree. Every candidate first
        passes the ReachabilityTest (necessary conditions of the state and jerk bounds), which only drops
        connections the full check would reject.

        The best cost is the trajectory duration, the cost of TrajectoryDurationObjective, the only objective the
        planner optimises: setup() takes the problem definition's (one without gets a TrajectoryDurationObjective,
        as OMPL's RRTstar falls back to its default, path length) and refuses any other type. solve() stops as soon
        as the best trajectory time is at or below the objective's cost threshold (setCostThreshold(); OMPL's
        default 0 is never met, so by default the planner optimises until its termination condition), like RRTstar
        with OptimizationObjective::isSatisfied(). The problem definition holds one solution, the current best
        trajectory (reportBest()).

        Parameters: see the constructor's declareParam calls and the README; their setters throw
        std::invalid_argument on a value out of range, which params().setParam() turns into false and a warning
        naming the parameter and the range, as OMPL's own parameters do. Progress properties: "best cost"
        (best trajectory time), "iterations", "nodes", "collision nodes". */
    class CIRRTstar : public ompl::base::Planner
    {
    public:
        /** \brief Vertex tags in getPlannerData(). */
        enum VertexTag : int
        {
            REGULAR = 0,
            COLLISION = 1,
            POST_COLLISION = 2
        };

        /** \brief The planner; \e collisionInclusive false gives the collision-exclusive control (named
            "CERRTstar" unless \e name is given). */
        explicit CIRRTstar(const ompl::base::SpaceInformationPtr &si, bool collisionInclusive = true,
                           const std::string &name = "");

        ~CIRRTstar() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        void clear() override;

        void setup() override;

        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Probability eta_f of sampling the goal state (default 0.05, the paper's goal sampling rate).
            \throws std::invalid_argument naming the parameter unless \e goalBias is in [0, 1] (the exception OMPL's
            ParamSet::setParam() turns into false and a logged warning). */
        void setGoalBias(double goalBias);
        double getGoalBias() const
        {
            return goalBias_;
        }

        /** \brief Generate collision nodes (default true: CI-RRT*; false: the collision-exclusive planner). */
        void setCollisionInclusive(bool collisionInclusive);
        bool getCollisionInclusive() const
        {
            return collisionInclusive_;
        }

        /** \brief The overestimate of the trajectory time that bounds sampled times until a trajectory is found
            (s). 0 (default) uses the state space's time horizon. \throws std::invalid_argument unless it is in
            [0, 1e6]. */
        void setTimeHorizon(double timeHorizon);
        double getTimeHorizon() const
        {
            return timeHorizon_;
        }

        /** \brief The pre-screen of Sec. III-D (default true): candidates are taken in increasing primitive cost,
            those that cannot lower the cost are skipped without a check, and the search stops once k = 2 e log|T|
            of the checked ones were feasible (the k-th smallest feasible cost bounds the rest). False: every
            candidate that could lower the cost is checked (parents in increasing path cost, so the first
            feasible one is the minimum). */
        void setPrescreen(bool prescreen);
        bool getPrescreen() const
        {
            return prescreen_;
        }

        /** \brief The fraction of the non-goal samples that fix only a position and a time (default: derived from
            the problem by setup(): 0.5, except in the paper's algorithm (getPaper()) without explicit per-axis jerk
            bounds (InputFeasibilityChecker::hasJerkBounds()), which takes 0, the paper's full-state samples; a value
            set here is kept): they are connected with the primitive that leaves the end velocity and acceleration free
            (EndStateConstraint::Position), which gives them those of their parent's cheapest continuation. Under tight input limits (the jerk bounds of hysst_tunnel.cfg) most random
            full states are out of reach, and these samples keep the tree growing. The validity pre-check of such
            a sample sees it at rest (velocity and acceleration 0): a position where the vehicle cannot hover
            (thrust limits that exclude g) is not sampled this way; the connection itself is checked in full.
            \throws std::invalid_argument unless \e fraction is in [0, 1]. */
        void setFreeEndFraction(double fraction);
        double getFreeEndFraction() const
        {
            return freeEndFraction_;
        }

        /** \brief The fraction of the non-goal samples drawn from the reachable set (default: derived from the
            problem by setup(), 0.8 under explicit per-axis jerk bounds, else 0, the paper's uniform samples; a value
            set here is kept): a random tree node (earlier than t*_end) is propagated exactly with a random
            constant jerk from InputFeasibilityChecker::getJerkBox() (each component at a bound or uniform
            between them, even odds) for a time uniform in (0, t*_end / 2]; the end state is the sample (if it
            lies in the sampling box, the velocity and acceleration bounds and before t*_end). Once a trajectory
            exists, the node is one of the best trajectory's with probability setPropagationPathBias(). The minimum-jerk
           primitive between two states of a constant-jerk arc is that arc, so such a sample can be reached within the
           jerk limits by construction, where a uniform full state rarely is. Without a finite jerk box the samples are
            uniform. \throws std::invalid_argument unless \e fraction is in [0, 1]. */
        void setPropagationFraction(double fraction);
        double getPropagationFraction() const
        {
            return propagationFraction_;
        }

        /** \brief Of the samples of setPropagationFraction(), the fraction propagated from a node of the best
            trajectory so far (uniform over its nodes but the last) rather than from any node (default 0.5; no
            effect while there is no trajectory or without propagation): it refines the best trajectory, whose
            nodes are a vanishing fraction of a large tree. \throws std::invalid_argument unless \e bias is in
            [0, 1]. */
        void setPropagationPathBias(double bias);
        double getPropagationPathBias() const
        {
            return propagationPathBias_;
        }

        /** \brief Search the tree with the exact NeighbourIndex once it has setNeighbourIndexMinNodes() nodes
            (default true) or, false, always with linear scans over every node. Both build the same tree for the
            same seed: the index only skips nodes that a bound proves cannot be chosen, and both break ties by node
            order. The linear scans are the test oracle. */
        void setNeighbourIndex(bool neighbourIndex);
        bool getNeighbourIndex() const
        {
            return neighbourIndex_;
        }

        /** \brief The tree size from which the neighbour index is used (default 10000; 0: from the start). Below it
            linear scans are faster (their constant is smaller: on the tunnel the index overtakes them at about 10000
            nodes, on the HySST problem and the forest not within 30 s; README: Scaling); the index is built from
            every node when the tree reaches it. */
        void setNeighbourIndexMinNodes(unsigned int nodes);
        unsigned int getNeighbourIndexMinNodes() const
        {
            return neighbourIndexMinNodes_;
        }

        /** \brief Time tolerance of the first-contact search (s, default 1e-3, the detector's default; in
            [1e-6, 1]): the pre-collision state is at most this long before the true contact.
            \throws std::invalid_argument outside [1e-6, 1]. */
        void setContactTimeTolerance(double tolerance);
        double getContactTimeTolerance() const
        {
            return contactTimeTolerance_;
        }

        /** \brief The seed paper's algorithm exactly (true) or with the additions of issue 21 (false, the default):
            true switches off setInformedFraction(), setPruning(), setArrivalSearch(), setRefinementShare() and
            setRestartAfter(), sets setCollisionNodeFraction() to 1 and (through setup(), unless set) the free-end
            fraction to the paper's 0 without jerk bounds, which then build, for a seed and a number of iterations,
            the tree of the paper's Alg. 1-4 as the planner built it before them (tests/test_paper_mode.cpp keeps its
            fingerprint); false restores their defaults. */
        void setPaper(bool paper);
        /** \brief Whether every addition is off (setPaper()). */
        bool getPaper() const;

        /** \brief The fraction of the non-goal samples (uniform, free-end) whose time is drawn from the informed set
            of their position, t0 + g(p) <= t < t0 + t*_end - h(p) (TimeBounds; a position with no such time is drawn
            again, up to 8 times), rather than uniform in [t0, t0 + t*_end] (default 0.8: the rest, the paper's
            uniform times, keep every time reachable as the paper's samples do). Goal samples take their time in
            [g(goal), t*_end]. No effect without admissible bounds (a collision model that does not keep the
            position). \throws std::invalid_argument unless \e fraction is in [0, 1]. */
        void setInformedFraction(double fraction);
        double getInformedFraction() const
        {
            return informedFraction_;
        }

        /** \brief The probability that a sample whose closest primitive hits an obstacle becomes a collision node
            (Alg. 2; default 0.5, the paper's 1); otherwise the sample is kept as it is and connected to its cheapest
            feasible parent, as the collision-exclusive planner does. Collision nodes slow the tree's expansion behind
            obstacles (the seed paper's Fig. 6): on problems whose fastest trajectories do not touch a wall the
            collision-inclusive planner then lagged the collision-exclusive one. No effect with collision_inclusive
            false. \throws std::invalid_argument unless \e fraction is in [0, 1]. */
        void setCollisionNodeFraction(double fraction);
        double getCollisionNodeFraction() const
        {
            return collisionNodeFraction_;
        }

        /** \brief Restart after this many iterations without a better trajectory, twice as many after each restart
            (default 300; 0: never): a new tree
            with the root and the best trajectory only, so that the samples explore other sequences of contacts, now
            where an earlier arrival may be (the pruning bound is the best time); the iterations are counted on.
            Measured at 1 s (30 seeds): forest 5.15 -> 4.99 s, hysst_tunnel 4.77 -> 4.70 s, the gap and the pillars
            unchanged; 1000 iterations gained less. */
        void setRestartAfter(unsigned int iterations)
        {
            restartAfter_ = iterations;
        }
        unsigned int getRestartAfter() const
        {
            return restartAfter_;
        }

        /** \brief Prune (default true): once a trajectory of time T* exists, nodes with t + h(p) >= t0 + T*, which
            cannot lead to an earlier arrival (TimeBounds), leave every search (closest node, parents, rewiring), a
            sample that cannot improve is discarded before it is connected, and the pre-screen's k counts the live
            nodes. The nodes stay in the tree (and in getPlannerData()). */
        void setPruning(bool pruning);
        bool getPruning() const
        {
            return pruning_;
        }

        /** \brief Search the arrival time directly (default true): every new node that can still improve (t +
            h(p) < t0 + T*, or before a first trajectory) is connected to the goal at the earliest feasible duration
            that a scan from the lower bound h(p) to the best time finds (earliestFeasibleDuration(); the goal
            position the point of the goal region closest to the node, or its centre for a node inside it), which
            becomes a goal node. */
        void setArrivalSearch(bool arrivalSearch);
        bool getArrivalSearch() const
        {
            return arrivalSearch_;
        }

        /** \brief The share of the checked primitives spent on refining the best trajectory (default 0.5, 0: none):
            TrajectoryRefiner's retiming and shortcuts, then its perturbations with its contacts kept, or, under
            explicit jerk bounds (InputFeasibilityChecker::hasJerkBounds()), JerkProfileRefiner's moves of its input,
            a piecewise-constant jerk whose contacts come and go (default share 0.8 there: 1 s medians on hysst_tunnel
            of 4.49 / 4.38 / 4.23 / 4.36 / 4.20 s at 0.3 / 0.5 / 0.7 / 0.8 / 0.9, 30 seeds each, before its reflection
            moves, against 4.81 s with the perturbations of TrajectoryRefiner at 0.5; 4.157 s with them, 100 seeds).
            Counted in primitives, not time, so that a run with a seed and an iteration budget is reproducible; a
            refined trajectory that passes MulticopterTrajectory::check() goes into the tree as new nodes, its goal
            node the best. The share trades the tree's exploration for the refinement: at 1 s (24 seeds), 0.3 / 0.5
            / 0.7 gave medians of 2.876 / 2.876 / 2.858 s on the tunnel, 5.03 / 4.76 / 4.92 s on the forest and 6.36
            / 6.53 / 6.46 s on the pillars. \throws std::invalid_argument unless \e share is in [0, 0.9]. */
        void setRefinementShare(double share);
        double getRefinementShare() const
        {
            return refinementShare_;
        }

        /** \brief Seed this planner's random number generator (by default it is seeded from OMPL's global seed,
            ompl::RNG::setSeed, like every OMPL planner). */
        void setSeed(std::uint_fast32_t seed);

        /** \brief The threads solve() plans with (default 1, as OMPL's planners; 0: the hardware's cores,
            std::thread::hardware_concurrency()). With n > 1, n trees grow in n threads, this planner's and n - 1 of
            its own (same parameters, their random number generators seeded from this one's), in lockstep rounds
            (ThreadTeam); by default the trees stay independent until the end of solve(), and then the earliest
            trajectory of any of them is copied into this planner's tree (setExchangeIterations(): exchanges between
            rounds). The const parts are shared read-only (space information, world, collision model); each tree
            has its own detector, refiners and searches.

            The scheme was chosen by measurement (issue 22; README: Threads), on this 2-core machine, 100 seeds: 2
            threads for 0.5 s on the tunnel give a median best time of 2.865 s against 2.869 s for 1 thread for 1 s,
            and 2 threads for 1 s give 4.720 s on the forest against 4.858 s for 1 thread for 2 s, and 4.128 s on
            hysst_tunnel against 4.128 s (independent trees do 1.85-2.14 times the iterations of one in the same
            time: smaller trees search faster). Exchanging the best every 20-200 iterations did no better (the trees
            then refine one trajectory instead of each its own, and wait for each other); one tree with parallel checks could give at most 1.14-1.29 times
            the iterations (its checks are 25-45 % of the time), not built.

            With a seed, an iteration budget (setMaxIterations()) and a thread count (not 0) the result is the same on
            every run, whatever the scheduling (not when a cost threshold ends it: the first tree to meet it does): the
            budget is split in fixed shares and the exchanges are at fixed iteration counts. solve()'s termination
            condition is evaluated in the calling thread only, every millisecond, and stops every thread (within 5 ms,
            BM_StopLatency); an exception in a thread stops the others and is rethrown by solve(); no thread outlives
            solve(). Every tree's improvement that is earlier than the problem definition's solution replaces it at
            once, from the planning thread that found it (the intermediate solution callback too, one call at a time),
            so that exactSolnPlannerTerminationCondition and the objective's cost threshold stop every thread as with
            one. The counts (getIterationCount(), getNodeCount(), ...), the progress properties and getPlannerData()
            (one start vertex per tree) cover every tree. Changing the count between solve() calls drops the other
            threads' trees (this planner's holds the best trajectory). \throws std::invalid_argument above 1024. */
        void setThreads(unsigned int threads);
        unsigned int getThreads() const
        {
            return threads_;
        }

        /** \brief The threads getThreads() stands for (0: the hardware's cores, at least 1). */
        unsigned int getThreadCount() const;

        /** \brief The iterations of each thread between two exchanges of the best trajectory (setThreads(); default
            0: none until the end of solve(), independent trees): the earliest trajectory of any tree is copied into
            every tree whose best is later, as nodes below its root (its pruning bound and sampling horizon follow),
            and its refinement goes on there from the sender's state. Measured worse than independent trees at 1 s
            budgets (README: Threads). \throws std::invalid_argument above 10^7. */
        void setExchangeIterations(unsigned int iterations);
        unsigned int getExchangeIterations() const
        {
            return exchangeIterations_;
        }

        /** \brief Each solve() also returns after \e iterations iterations of its own, counted over every thread
            (default 0: no limit; it stays for later solve() calls until changed). Unlike a termination condition
            that counts iterations, it is known to every thread in advance, so that with threads the iterations are
            split among them in fixed shares (planningBudget() sets it). */
        void setMaxIterations(std::uint64_t iterations)
        {
            iterationLimit_ = iterations;
        }
        std::uint64_t getMaxIterations() const
        {
            return iterationLimit_;
        }

        /** \brief The best trajectory found (null before one is found). */
        MulticopterTrajectoryPtr getBestTrajectory() const;

        /** \brief Trajectory time of the best goal node (infinity before one is found). */
        double getBestTime() const;

        /** \brief Nodes of the trees (every thread's, setThreads()), collision nodes among them. */
        std::size_t getNodeCount() const;
        std::size_t getCollisionNodeCount() const;

        /** \brief Iterations of Alg. 4 so far (every thread's). */
        std::uint64_t getIterationCount() const;

        /** \brief Primitives generated (candidate connections and steering). */
        std::uint64_t getPrimitiveCount() const;

        /** \brief Refined trajectories taken into the trees (setRefinementShare()). */
        std::uint64_t getRefinementCount() const;

        /** \brief Restarts so far (setRestartAfter()). */
        std::uint64_t getRestartCount() const;

        /** \brief Motions checked for input feasibility and collisions. */
        std::uint64_t getCollisionCheckCount() const;

    protected:
        /** \brief A node n = (s, t) of the tree; a collision node also holds its post-collision state PC(n). */
        struct Node
        {
            std::uint32_t id{0};  // the order of the nodes (nodes_[id])
            KinematicState state;
            double time{0.0};
            bool collision{false};
            KinematicState post;  // departure state of a collision node
            bool goal{false};
            /** End-state constraint of the primitive from the parent: the components it leaves free were taken
                from that primitive when the node was connected. */
            EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
            /** A goal sample with free components: they follow its parent also when it is rewired, so it is
                never a parent itself. */
            bool leaf{false};
            Node *parent{nullptr};
            double reach{0.0};     // t + h(p) (TimeBounds; -infinity without bounds): pruned once not below t0 + T*
            double cost{0.0};      // Cost(n): accumulated jerk cost from the start
            double edgeCost{0.0};  // C of the primitive from the parent
            std::vector<Node *> children;
            // contact of a collision node
            std::size_t obstacle{0};
            Eigen::Vector3d point{Eigen::Vector3d::Zero()};
            Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
            // OMPL states for PlannerData
            ompl::base::State *omplState{nullptr};
            ompl::base::State *omplPost{nullptr};

            /** \brief The state a connection leaves from (Alg. 1). */
            const KinematicState &departure() const
            {
                return collision ? post : state;
            }
        };

        /** \brief The goal: its state, position tolerance and the end constraint of primitives into it. */
        struct GoalSpecification
        {
            KinematicState state;
            double tolerance{0.0};
            EndStateConstraint constraint{EndStateConstraint::PositionVelocityAcceleration};
            bool operator==(const GoalSpecification &other) const;
        };

        /** \brief The tree as NodeSampler's propagated samples see it. */
        class SampledTree : public NodeSampler::Tree
        {
        public:
            explicit SampledTree(const CIRRTstar &planner) : planner_(planner)
            {
            }
            std::size_t bestDepth() const override;
            NodeSampler::Origin bestAncestor(std::size_t k) const override;
            std::size_t size() const override;
            double startTime() const override;
            bool origin(std::size_t i, NodeSampler::Origin &origin) const override;

        private:
            const CIRRTstar &planner_;
        };

        /** \brief A candidate connection (its primitive is rebuilt when checked). */
        using Candidate = NeighbourSearch::Candidate;

        /** \brief Connect(n1, n2) of Alg. 1: the primitive from n1 (its post-collision state if a collision
            node) to n2 over their time difference, with the end components \e constraint leaves free. */
        static MinimumJerkPrimitive connect(
            const KinematicState &from, double t1, const KinematicState &to, double t2,
            EndStateConstraint constraint = EndStateConstraint::PositionVelocityAcceleration);

        /** \brief C(Connect(n1, n2)) (MinimumJerkPrimitive::cost()). */
        static double connectCost(const KinematicState &from, double t1, const KinematicState &to, double t2,
                                  EndStateConstraint constraint = EndStateConstraint::PositionVelocityAcceleration)
        {
            return MinimumJerkPrimitive::cost(from, to, t2 - t1, constraint);
        }

        /** \brief The goal of the problem definition into \e goal; false for a goal type the planner cannot reach. */
        bool readGoal(GoalSpecification &goal) const;

        /** \brief A new goal: the goal nodes and the best become those of its region. */
        void retarget();

        /** \brief The root, at the problem definition's start; false if it has none. */
        bool addRoot();

        /** \brief What solve() does before the iterations (the objective, the goal, the root); a status when it
            cannot plan. */
        std::optional<ompl::base::PlannerStatus> prepare(bool log);

        /** \brief Up to \e iterations iterations of Alg. 4, until \e ptc or a trajectory that meets the objective. */
        void runIterations(const ompl::base::PlannerTerminationCondition &ptc, std::uint64_t iterations);

        /** \brief The iterations in \e threads threads (setThreads()), the best in this planner's tree at the end. */
        void solveTeam(const ompl::base::PlannerTerminationCondition &ptc, unsigned int threads);

        /** \brief No other threads' planners (their trees dropped). */
        void dropTeam();

        /** \brief team_ as the other threads' planners: this one's parameters and problem, prepared. */
        void syncTeam(unsigned int threads);

        /** \brief This planner's parameters on \e worker (every declared parameter but threads). */
        void copySettingsTo(CIRRTstar &worker) const;

        /** \brief The earliest trajectory of \e planners into those whose best is later (ties: the first), or
            into the first only (\e firstOnly: the end of solve()). */
        static void shareBest(const std::vector<CIRRTstar *> &planners, bool firstOnly);

        /** \brief The iterations of each planner's next round into \e quotas (this solve()'s budget, from
            solveStart_); false when none are left. */
        bool nextQuotas(std::size_t planners, std::vector<std::uint64_t> &quotas) const;

        /** \brief \e source's best trajectory (from the same root) as new nodes below the root, the best, and its
            refinement continued where \e source is. */
        void adoptShared(const std::vector<Waypoint> &chain, const CIRRTstar &source);

        /** \brief This tree's vertices and edges into \e data. */
        void addTreeTo(ompl::base::PlannerData &data) const;

        /** \brief The counts that other threads read while solve() runs (the progress properties, OMPL's benchmark
            thread, a termination condition): relaxed atomics, published after every iteration (publishProgress()) and
            the best time at once (reportBest()). */
        struct Progress
        {
            std::atomic<std::uint64_t> iterations{0}, nodes{0}, collisionNodes{0}, primitives{0}, checks{0},
                refinements{0}, restarts{0};
            std::atomic<double> bestTime{std::numeric_limits<double>::infinity()};
        };

        /** \brief The counts into progress_. */
        void publishProgress();

        /** \brief The sum of \e count over this planner and the other threads'. */
        std::uint64_t overTeam(std::atomic<std::uint64_t> Progress::*count) const;

        /** \brief Trajectory time of this tree's best goal node (infinity before one is found). */
        double ownBestTime() const;

        /** \brief One iteration of Alg. 4 (with the additions of issue 21). */
        void iterate(const NodeSampler::Settings &settings, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Whether \e state is in the goal region (the goal state itself for an ompl::base::GoalState). */
        bool inGoal(const KinematicState &state) const;

        /** \brief Whether the node's state is valid (si's state validity checker); connections to an invalid
            one would all fail. */
        bool isValidNode(const Node &node);

        /** \brief The closest node of Alg. 2: the earlier node (not a leaf) with the lowest primitive cost to the
            sample, the first in node order among equal costs (pruned nodes excluded); null if there is none. */
        const Node *closestNode(const Node &sampled);

        /** \brief GetCollisionNode of Alg. 2; false when the sample is discarded. */
        bool collisionNode(Node &sampled);

        /** \brief ConnectMinCostPath of Alg. 3; false when no feasible parent exists. */
        bool connectMinCostPath(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Rewire of Alg. 3. */
        void rewire(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief \e value if it is in [0, 1]. \throws std::invalid_argument naming \e parameter otherwise (the
            setters are reached through declareParam: OMPL's SpecificParam::setValue() catches only that type). */
        double probability(const char *parameter, double value) const;

        /** \brief best_ is a new best goal node: lower t*_end to its time and report its trajectory to the
            problem definition, in place of our earlier one (withdrawSolution()), and to its intermediate solution
            callback. */
        void reportBest();

        /** \brief Remove our solution (published_) from the problem definition; another planner's sharing it
            stay. */
        void withdrawSolution();

        /** \brief opt_ becomes the problem definition's objective, a TrajectoryDurationObjective (set on the problem
            definition when it has none). \throws ompl::Exception for any other type of objective: the planner
            minimises the trajectory duration and nothing else (Sec. III-C: t*_end bounds the sampled times), so it
            would return trajectories that are not optimal for that objective, and their costs would be wrong. An
            exception, as setup() reports the other problems it cannot plan for (and OMPL's checkValidity() its own):
            OMPL_ERROR and a planner left not set up would not stop solve(), whose checkValidity() runs setup()
            again and plans on. */
        void useObjective();

        /** \brief Whether the best trajectory time meets the objective's cost threshold (at or below it). */
        bool objectiveSatisfied() const;
        /** \brief Whether a trajectory of duration \e time would. */
        bool satisfies(double time) const;

        /** \brief \e from's best trajectory into this planner's problem definition when it is earlier than the one
            there (in place of it; every improvement of a single thread is), and to its intermediate solution
            callback; from any thread (under publishMutex_). */
        void publish(const CIRRTstar &from);

        /** \brief The ReachabilityTest of a connection (the state space's velocity and acceleration bounds, the
            jerk bounds): candidates that fail it are dropped before they are ranked or checked. */
        bool reachable(const KinematicState &from, const KinematicState &to, double T,
                       EndStateConstraint constraint) const
        {
            return reachability_.reachable(from, to, T, constraint);
        }

        /** \brief The searches run on the index once it is on and the tree has neighbour_index_min_nodes nodes
            (built from every node when that happens). */
        void updateIndex();

        /** \brief The searches on linear scans, built from every node. */
        void useLinearScans();

        /** \brief What the searches hold of a node. */
        static NeighbourEntry entryOf(const Node &node);

        /** \brief k = 2 e log|T| of Sec. III-D (at least 1). */
        std::size_t prescreenCount() const;

        bool feasible(const MinimumJerkPrimitive &primitive);

        /** \brief Whether a node whose t + h(p) is \e reach can still lead to an earlier arrival (always without
            pruning or before a trajectory exists). */
        bool alive(double reach) const
        {
            return reach < pruneAt_;
        }

        /** \brief t + h(p) of a node at \e position and \e time, or -infinity when the bounds are off. */
        double reachOf(const Eigen::Vector3d &position, double time) const;

        /** \brief The arrival-time search from \e node (setArrivalSearch()): a goal node at the earliest feasible
            arrival found, added, rewired and made the best when it is earlier; false if none was found. */
        bool searchArrival(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Refinement of the best trajectory within the share of the checks (setRefinementShare()). */
        void refineBest();
        /** \brief The time horizon t*_end before a first trajectory: time_horizon within the state space's time
            bound. */
        double horizon() const;

        /** \brief The best trajectory's nodes as waypoints (intermediate ones with their full states fixed). */
        std::vector<Waypoint> bestChain() const;

        /** \brief A refined chain into the tree (the nodes it shares with the best trajectory's prefix kept), its
            last node the new best; false (nothing changed) if its trajectory fails MulticopterTrajectory::check(). */
        bool adoptChain(const std::vector<Waypoint> &chain);

        /** \brief The bounds on time (TimeBounds) from \e start to the goal, the refiner on them, every node's t +
            h(p), and the searches built anew with them. */
        void setBounds(const Eigen::Vector3d &start);

        /** \brief The pruning bound t0 + T* and the live count, for the best node and the bounds. */
        void updatePruning();

        /** \brief The waypoints \e chain[from...] as new nodes below \e parent; the last node. */
        Node *insertChain(const std::vector<Waypoint> &chain, std::size_t from, Node *parent);

        /** \brief A new tree of the root and the best trajectory (setRestartAfter()). */
        void restart();

        /** \brief After an iteration: the iteration of the last improvement, and a restart when it is due. */
        void noteProgress();

        /** \brief A node becomes the best goal node if it is earlier than the best. */
        void offerGoal(Node *node);

        /** \brief The live nodes (alive()): the count that the pre-screen's k uses; recounted when the best improves. */
        std::size_t liveCount() const
        {
            return pruneAt_ == std::numeric_limits<double>::infinity() ? nodes_.size() : liveNodes_;
        }

        Node *addNode(const Node &node);

        void freeMemory();

        GoalSpecification goal_;
        GoalSpecification previousGoal_;
        bool haveGoal_{false};
        ompl::RNG rng_;

        double goalBias_{0.05};
        bool collisionInclusive_{true};
        double timeHorizon_{0.0};
        bool prescreen_{true};
        double contactTimeTolerance_{1e-3};
        double freeEndFraction_{0.0};
        double propagationFraction_{0.0};
        bool shareSet_{false};  // refinement_share set by the user
        bool samplingSet_[2]{false, false};  // free_end_fraction, propagation_fraction set by the user
        double propagationPathBias_{0.5};
        double informedFraction_{0.8};
        bool pruning_{true};
        bool arrivalSearch_{true};
        double refinementShare_{0.5};
        double collisionNodeFraction_{0.5};
        /** Whether TimeBounds hold (set up with the collision model): informed sampling, pruning and the lower
            bounds of the duration scans use them only then. */
        bool boundsHold_{false};
        TimeBounds bounds_;
        TrajectoryRefiner refiner_;
        /** Under an explicit jerk box: the refinement of the inputs (JerkProfileRefiner), its profile and score. */
        bool profiling_{false};
        JerkProfileRefiner profileRefiner_;
        JerkProfile profile_;
        double profileScore_{std::numeric_limits<double>::infinity()};
        NodeSampler sampler_;  // Sample() of Sec. III-C (built by setBounds())
        const Node *shortcutDone_{nullptr};  // the best node whose trajectory refined_ started from (or adopted)
        const Node *refused_{nullptr};       // the best node whose refinement the trajectory check refused
        std::vector<Waypoint> refined_;      // the trajectory the refiner works on, kept from one iteration to the next
        double pruneAt_{std::numeric_limits<double>::infinity()};  // t0 + T* with pruning, else infinity
        std::size_t liveNodes_{0};
        std::uint64_t refinerChecks_{0}, refinements_{0};
        unsigned int restartAfter_{300};
        std::uint64_t restarts_{0}, lastRestart_{0}, lastImprovement_{0};
        double lastBestTime_{std::numeric_limits<double>::infinity()};
        Eigen::Vector3d jerkLow_{Eigen::Vector3d::Zero()}, jerkHigh_{Eigen::Vector3d::Zero()};

        std::shared_ptr<MulticopterMotionValidator> validator_;
        ReachabilityTest reachability_;
        const MulticopterStateSpace *space_{nullptr};

        std::deque<Node> nodes_;
        Node *best_{nullptr};
        double tEnd_{0.0};
        std::size_t collisionNodes_{0};
        std::uint64_t iterations_{0};
        std::uint64_t primitives_{0};
        std::uint64_t checks_{0};

        bool neighbourIndex_{true};
        unsigned int neighbourIndexMinNodes_{10000};
        /** The searches of Alg. 2 and 3: LinearNeighbourScan, then IndexedNeighbourSearch once the tree is large. */
        std::unique_ptr<NeighbourSearch> searches_;
        bool indexed_{false};
        std::vector<Node *> stack_;
        ompl::base::State *scratch_{nullptr};
        unsigned int threads_{1};
        unsigned int exchangeIterations_{0};
        std::uint64_t iterationLimit_{0};
        std::uint64_t solveStart_{0};  // getIterationCount() when the iterations of this solve() began
        /** The other threads' planners (setThreads()), with problem definitions of their own (their start this
            planner's root); they publish their improvements through this planner (parent_). */
        std::vector<std::unique_ptr<CIRRTstar>> team_;
        CIRRTstar *parent_{nullptr};
        std::mutex publishMutex_;  // published_ and the problem definition's solution, with threads
        double publishedTime_{std::numeric_limits<double>::infinity()};
        std::atomic<bool> teamSatisfied_{false};  // a published trajectory meets the objective (threads stop)
        mutable std::mutex teamMutex_;  // team_'s size changes under it (the progress is read from other threads)
        Progress progress_;
        std::uint64_t setups_{0};  // setup() calls (a worker is set up again after its planner's)
        MulticopterTrajectoryPtr published_;  // this planner's solution in the problem definition
        ompl::base::OptimizationObjectivePtr opt_;  // the problem definition's (a TrajectoryDurationObjective)
    };
}  // namespace cirrt

#endif
