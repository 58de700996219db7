// CIRRTstar: the collision-inclusive RRT* of Zha and Mueller (ICRA 2021, Sec. III, Alg. 1-4) as an OMPL planner.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_CIRRTSTAR_
#define CIRRT_PLANNERS_CIRRTSTAR_

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/planners/CIRRTstarSettings.h"
#include "cirrt/planners/GoalSpecification.h"
#include "cirrt/planners/IncumbentRefiner.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/planners/NeighbourSearch.h"
#include "cirrt/planners/NodeSampler.h"
#include "cirrt/planners/PlannerCounters.h"
#include "cirrt/planners/PlannerTeam.h"
#include "cirrt/planners/TimeBounds.h"
#include "cirrt/planners/Waypoint.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"
#include "cirrt/primitive/ReachabilityTest.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace cirrt
{
    /** \brief Collision-inclusive RRT* (Zha and Mueller, "Exploiting collisions for sampling-based multicopter
        motion planning", ICRA 2021, Sec. III, Algorithms 1-4).

        Nodes are (state, time) pairs on a MulticopterStateSpace, connected by minimum-jerk primitives whose
        duration is the difference of the node times (Alg. 1); the tree minimises the accumulated jerk cost (seed
        Eq. 1) and the planner returns the earliest goal node, so the best cost is the trajectory duration.

        Each iteration (Alg. 4) samples a node (Sec. III-C: the goal state with probability goal_bias, else uniform in
        the state space; time uniform in [0, t*_end], t*_end the best trajectory time so far, first the time_horizon
        overestimate). A non-goal sample is steered from its closest earlier node (lowest primitive cost); if that
        primitive hits an obstacle, the sample becomes a collision node at the first contact, with a post-collision
        node from the collision model (Alg. 2); a contact the model finds not survivable discards the sample. The
        node is connected to its minimum-cost feasible earlier parent and the later nodes are rewired through it
        (Alg. 3), with the pre-screen of Sec. III-D. Connections leave a collision node from its post-collision state.

        Additions to the paper, each a parameter, all off with paper = 1 (which then builds, for a seed and an
        iteration budget, the tree of the paper's Alg. 1-4; tests/test_paper_mode.cpp keeps its fingerprint): times
        from the informed set of bounds that hold through contacts (TimeBounds), pruning of nodes that cannot lead to
        an earlier arrival, a direct search of the earliest feasible arrival from each new node, the refinement of
        the best trajectory (IncumbentRefiner), restarts from the best trajectory, colliding samples kept as samples
        part of the time, free-end samples, and under explicit jerk bounds samples propagated within the jerk box.
        Every setting is one CIRRTstarSettings value; the additions' defaults follow the paper preset and the
        problem (CIRRTstarSettings::resolved()), whatever the order in which parameters were set.

        With threads = n, n trees grow in n threads (PlannerTeam) and the earliest trajectory of any of them is the
        result; with a seed, an iteration budget and a thread count (not 0) it is the same on every run.

        With collision_inclusive = false, collision node generation is off and nothing else changes: the paper's
        collision-exclusive planner, also available under the name "cerrtstar" (CERRTstar).

        The space information's motion validator must be a MulticopterMotionValidator (it supplies the input
        limits, the world, the vehicle radius and the collision model); the goal must be an ompl::base::GoalState (an
        exact goal state; its time is ignored) or a MulticopterGoalRegion, which the planner reaches exactly whatever
        its threshold: goal samples take a position uniform in the region's tolerance ball and are connected with the
        minimum-jerk primitive that leaves the region's free end components free (such a goal node is a leaf: its
        free components follow its parent when it is rewired), and every node but the root that lands in the region
        is a goal node, collision nodes included (the trajectory then ends at the pre-contact state, in the region,
        just before the contact); the best is the earliest.

        The searches of Alg. 2 and 3 (closest node, parents, rewiring) run on the exact NeighbourIndex once the tree
        is large, else as linear scans; both give the same tree. Every candidate first passes the ReachabilityTest
        (necessary conditions of the state and jerk bounds), which only drops connections the full check would
        reject.

        The best cost is the trajectory duration, the cost of TrajectoryDurationObjective, the only objective the
        planner optimises: setup() takes the problem definition's (one without gets a TrajectoryDurationObjective,
        as OMPL's RRTstar falls back to its default, path length) and refuses any other type. solve() stops as soon
        as the best trajectory time is at or below the objective's cost threshold (OMPL's default 0 is never met),
        like RRTstar with OptimizationObjective::isSatisfied(). The problem definition holds one solution, the current
        best trajectory.

        Parameters: CIRRTstarSettings::parameters() (declared with OMPL's declareParam; the README's table); their
        setters throw std::invalid_argument on a value out of range, which params().setParam() turns into false and a
        warning naming the parameter and the range. Progress properties: "best cost" (best trajectory time),
        "iterations", "nodes", "collision nodes", "refinements", "restarts". */
    class CIRRTstar : public ompl::base::Planner
    {
    public:
        using Settings = CIRRTstarSettings;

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

        /** \brief Every setting at once. \throws std::invalid_argument naming the first value out of its range. */
        void setSettings(const Settings &settings);
        /** \brief The settings as given (the additions unset unless set). */
        const Settings &getSettings() const
        {
            return settings_;
        }
        /** \brief The settings in use: every addition resolved from the preset and the problem (as of setup()). */
        const Settings &getResolvedSettings() const
        {
            return resolved_;
        }

        /** \brief Probability eta_f of sampling the goal state (default 0.05, the paper's goal sampling rate), in
            [0, 1]. */
        void setGoalBias(double goalBias)
        {
            set(&Settings::goalBias, goalBias);
        }
        double getGoalBias() const
        {
            return resolved_.goalBias;
        }

        /** \brief Generate collision nodes (default true: CI-RRT*; false: the collision-exclusive planner). */
        void setCollisionInclusive(bool collisionInclusive)
        {
            set(&Settings::collisionInclusive, collisionInclusive);
        }
        bool getCollisionInclusive() const
        {
            return resolved_.collisionInclusive;
        }

        /** \brief The overestimate of the trajectory time that bounds sampled times until a trajectory is found
            (s, in [0, 1e6]); 0 (default) uses the state space's time horizon, which also caps it. */
        void setTimeHorizon(double timeHorizon)
        {
            set(&Settings::timeHorizon, timeHorizon);
        }
        double getTimeHorizon() const
        {
            return resolved_.timeHorizon;
        }

        /** \brief The pre-screen of Sec. III-D (default true): candidates are taken in increasing primitive cost,
            those that cannot lower the cost are skipped without a check, and the search stops once k = 2 e log|T|
            of the checked ones were feasible (the k-th smallest feasible cost bounds the rest). False: every
            candidate that could lower the cost is checked (parents in increasing path cost, so the first feasible
            one is the minimum). */
        void setPrescreen(bool prescreen)
        {
            set(&Settings::prescreen, prescreen);
        }
        bool getPrescreen() const
        {
            return resolved_.prescreen;
        }

        /** \brief Time tolerance of the first-contact search (s, default 1e-3, in [1e-6, 1]): the pre-collision
            state is at most this long before the true contact. */
        void setContactTimeTolerance(double tolerance)
        {
            set(&Settings::contactTimeTolerance, tolerance);
        }
        double getContactTimeTolerance() const
        {
            return resolved_.contactTimeTolerance;
        }

        /** \brief The preset of the additions' defaults: true, the seed paper's algorithm (every addition off,
            samples uniform full states, every colliding sample a collision node); false (default), the additions
            on. An addition set explicitly keeps its value whatever the preset. */
        void setPaper(bool paper)
        {
            set(&Settings::paper, paper);
        }
        bool getPaper() const
        {
            return resolved_.paper;
        }

        /** \brief The fraction of the non-goal samples that fix only a position and a time (in [0, 1]; preset: 0.5,
            the paper 0): connected with the primitive that leaves the end velocity and acceleration free
            (EndStateConstraint::Position), they take those of their parent's cheapest continuation, and keep the
            tree growing under tight input limits, where most random full states are out of reach. The validity
            pre-check of such a sample sees it at rest: a position where the vehicle cannot hover (thrust limits that
            exclude g) is not sampled this way; the connection itself is checked in full. */
        void setFreeEndFraction(double fraction)
        {
            set(&Settings::freeEndFraction, fraction);
        }
        double getFreeEndFraction() const
        {
            return *resolved_.freeEndFraction;
        }

        /** \brief The fraction of the non-goal samples drawn from the reachable set (in [0, 1]; preset: 0.8 under
            explicit per-axis jerk bounds, else 0; the paper 0): a random tree node (earlier than t*_end) propagated
            exactly with a random constant jerk of the jerk box (each component at a bound or uniform between them)
            for a time uniform in (0, t*_end / 2]; the end state is the sample if it lies in the bounds. The
            minimum-jerk primitive between two states of a constant-jerk arc is that arc, so such a sample is
            reachable within the jerk limits by construction. Without a finite jerk box the samples are uniform. */
        void setPropagationFraction(double fraction)
        {
            set(&Settings::propagationFraction, fraction);
        }
        double getPropagationFraction() const
        {
            return *resolved_.propagationFraction;
        }

        /** \brief Of the propagated samples, the fraction propagated from a node of the best trajectory (uniform
            over its nodes but the last) rather than from any node (default 0.5, in [0, 1]; no effect without a
            trajectory or without propagation). */
        void setPropagationPathBias(double bias)
        {
            set(&Settings::propagationPathBias, bias);
        }
        double getPropagationPathBias() const
        {
            return resolved_.propagationPathBias;
        }

        /** \brief The fraction of the non-goal samples whose time is drawn from the informed set of their position,
            t0 + g(p) <= t < t0 + t*_end - h(p) (TimeBounds; a position with no such time is drawn again, up to 8
            times), rather than uniform in [t0, t0 + t*_end] (in [0, 1]; preset 0.8, the paper 0: the rest keep every
            time reachable). Goal samples take their time in [g(goal), t*_end]. No effect without admissible bounds
            (a collision model that does not keep the position). */
        void setInformedFraction(double fraction)
        {
            set(&Settings::informedFraction, fraction);
        }
        double getInformedFraction() const
        {
            return *resolved_.informedFraction;
        }

        /** \brief The probability that a sample whose closest primitive hits an obstacle becomes a collision node
            (Alg. 2; in [0, 1]; preset 0.25, the paper 1); otherwise the sample is kept as it is and connected to its
            cheapest feasible parent, as the collision-exclusive planner does, without the search for its closest
            node. No effect with collision_inclusive false. */
        void setCollisionNodeFraction(double fraction)
        {
            set(&Settings::collisionNodeFraction, fraction);
        }
        double getCollisionNodeFraction() const
        {
            return *resolved_.collisionNodeFraction;
        }

        /** \brief Keep only the collision nodes whose post-collision velocity points toward the goal: its component
            along the direction from the contact to the goal position must be positive (preset true, the paper
            false: every survivable contact is a node). A heuristic of where bounces pay: an impact is worth its
            reset where it turns the vehicle round toward the goal faster than braking would (docs/contact_value.png);
            the bounces that send it away fill the tree with parents that cost a check in most later searches and
            rarely lead anywhere (issue 33: on the pillars 40-65 % of the connection checks were from collision
            nodes, and CIRRTstar ran 2.4 times fewer iterations a second than CERRTstar). A sample whose contact is
            refused is discarded, as the paper discards an unsurvivable one. No effect with collision_inclusive
            false. */
        void setGoalwardCollisionNodes(bool goalward)
        {
            set(&Settings::goalwardCollisionNodes, goalward);
        }
        bool getGoalwardCollisionNodes() const
        {
            return *resolved_.goalwardCollisionNodes;
        }

        /** \brief Restart after this many iterations without a better trajectory, twice as many after each restart
            (in [0, 10^7]; preset 300, the paper 0: never): a new tree with the root and the best trajectory only, so
            that the samples explore other sequences of contacts where an earlier arrival may be (the pruning bound
            is the best time); the iterations are counted on. */
        void setRestartAfter(unsigned int iterations)
        {
            set(&Settings::restartAfter, iterations);
        }
        unsigned int getRestartAfter() const
        {
            return *resolved_.restartAfter;
        }

        /** \brief The slowest normal speed \f$-v \cdot n\f$ a collision node may strike its obstacle with (in
            [0, 100] m/s; default the motion validator's ContactRules, which problem files set from
            collision.min_normal_speed, default 1 m/s; the paper 0): a slower touch is no impact, and the model's
            reset of the acceleration would be a free change of attitude (ContactRules). Below the problem's minimum, the
            trajectory check (MulticopterTrajectory::check(), with the problem's rules), and so the refinement that
            keeps only checked trajectories, refuses the slower contacts. */
        void setMinNormalSpeed(double speed)
        {
            set(&Settings::minNormalSpeed, speed);
        }
        double getMinNormalSpeed() const
        {
            return *resolved_.minNormalSpeed;
        }

        /** \brief Prune (preset true, the paper false): once a trajectory of time T* exists, nodes with t + h(p) >=
            t0 + T*, which cannot lead to an earlier arrival (TimeBounds), leave every search (closest node, parents,
            rewiring), a sample that cannot improve is discarded before it is connected, and the pre-screen's k
            counts the live nodes. The nodes stay in the tree (and in getPlannerData()). */
        void setPruning(bool pruning)
        {
            set(&Settings::pruning, pruning);
        }
        bool getPruning() const
        {
            return *resolved_.pruning;
        }

        /** \brief Search the arrival time directly (preset true, the paper false): every new node that can still
            improve is connected to the goal at the earliest feasible duration that a scan from the lower bound h(p)
            to the best time finds (earliestFeasibleDuration(); the goal position the point of the goal region
            closest to the node), which becomes a goal node. */
        void setArrivalSearch(bool arrivalSearch)
        {
            set(&Settings::arrivalSearch, arrivalSearch);
        }
        bool getArrivalSearch() const
        {
            return *resolved_.arrivalSearch;
        }

        /** \brief The share of the checked primitives spent on refining the best trajectory (IncumbentRefiner; in
            [0, 0.9]; preset 0.5, 0.8 under an explicit jerk box, where the input is refined; the paper 0: none).
            Counted in checks, not time, so that a run with a seed and an iteration budget is reproducible; a refined
            trajectory that passes MulticopterTrajectory::check() goes into the tree as new nodes, its goal node the
            best. */
        void setRefinementShare(double share)
        {
            set(&Settings::refinementShare, share);
        }
        double getRefinementShare() const
        {
            return *resolved_.refinementShare;
        }

        /** \brief Search the tree with the exact NeighbourIndex once it has setNeighbourIndexMinNodes() nodes
            (default true) or, false, always with linear scans over every node. Both build the same tree for the
            same seed: the index only skips nodes that a bound proves cannot be chosen, and both break ties by node
            order. The linear scans are the test oracle. */
        void setNeighbourIndex(bool neighbourIndex)
        {
            set(&Settings::neighbourIndex, neighbourIndex);
        }
        bool getNeighbourIndex() const
        {
            return resolved_.neighbourIndex;
        }

        /** \brief The tree size from which the neighbour index is used (default 10000, in [0, 10^9]; 0: from the
            start); the index is built from every node when the tree reaches it. */
        void setNeighbourIndexMinNodes(unsigned int nodes)
        {
            set(&Settings::neighbourIndexMinNodes, nodes);
        }
        unsigned int getNeighbourIndexMinNodes() const
        {
            return resolved_.neighbourIndexMinNodes;
        }

        /** \brief The threads solve() plans with (default 1, as OMPL's planners; 0: the hardware's cores; at most
            1024): n trees grow in n threads, this planner's and n - 1 of its own (PlannerTeam: the same settings,
            their random number generators seeded from this one's), and the earliest trajectory of any of them is
            copied into this planner's tree at the end. The const parts are shared read-only (space information,
            world, collision model); each tree has its own detector, refiners and searches.

            With a seed, an iteration budget (setMaxIterations()) and a thread count (not 0) the result is the same
            on every run, whatever the scheduling (not when a cost threshold ends it: the first tree to meet it
            does). solve()'s termination condition is evaluated in the calling thread only, every millisecond, and
            stops every thread; an exception in a thread stops the others and is rethrown by solve(); no thread
            outlives solve(). The counts (getIterationCount(), getNodeCount(), ...), the progress properties and
            getPlannerData() (one start vertex per tree) cover every tree. Changing the count between solve() calls
            drops the other threads' trees (this planner's holds the best trajectory). */
        void setThreads(unsigned int threads)
        {
            set(&Settings::threads, threads);
        }
        unsigned int getThreads() const
        {
            return resolved_.threads;
        }

        /** \brief The threads getThreads() stands for (0: the hardware's cores, at least 1). */
        unsigned int getThreadCount() const;

        /** \brief The iterations of each thread between two exchanges of the best trajectory (default 0: none until
            the end of solve(), independent trees; at most 10^7): the earliest trajectory of any tree is copied into
            every tree whose best is later, as nodes below its root (its pruning bound and sampling horizon follow),
            and its refinement goes on there from the sender's state. */
        void setExchangeIterations(unsigned int iterations)
        {
            set(&Settings::exchangeIterations, iterations);
        }
        unsigned int getExchangeIterations() const
        {
            return resolved_.exchangeIterations;
        }

        /** \brief Each solve() also returns after \e iterations iterations of its own, counted over every thread
            (default 0: no limit; it stays for later solve() calls until changed). Unlike a termination condition
            that counts iterations, it is known to every thread in advance, so that with threads the iterations are
            split among them in fixed shares (planningBudget() sets it). Not a declared parameter. */
        void setMaxIterations(std::uint64_t iterations)
        {
            Settings s = settings_;
            s.maxIterations = iterations;
            applySettings(s);
        }
        std::uint64_t getMaxIterations() const
        {
            return resolved_.maxIterations;
        }

        /** \brief Seed this planner's random number generator (by default it is seeded from OMPL's global seed,
            ompl::RNG::setSeed, like every OMPL planner), and the other threads' from it. */
        void setSeed(std::uint_fast32_t seed);

        /** \brief The best trajectory found (null before one is found). */
        MulticopterTrajectoryPtr getBestTrajectory() const;

        /** \brief Trajectory time of the best goal node of every thread's tree (infinity before one is found). */
        double getBestTime() const;

        /** \brief Nodes of the trees (every thread's), collision nodes among them. */
        std::size_t getNodeCount() const
        {
            return static_cast<std::size_t>(team_.counters().nodes);
        }
        std::size_t getCollisionNodeCount() const
        {
            return static_cast<std::size_t>(team_.counters().collisionNodes);
        }

        /** \brief Iterations of Alg. 4 so far (every thread's). */
        std::uint64_t getIterationCount() const
        {
            return team_.counters().iterations;
        }

        /** \brief Primitives generated (candidate connections and steering). */
        std::uint64_t getPrimitiveCount() const
        {
            return team_.counters().primitives;
        }

        /** \brief Refined trajectories taken into the trees (setRefinementShare()). */
        std::uint64_t getRefinementCount() const
        {
            return team_.counters().refinements;
        }

        /** \brief Restarts so far (setRestartAfter()). */
        std::uint64_t getRestartCount() const
        {
            return team_.counters().restarts;
        }

        /** \brief Motions checked for input feasibility and collisions. */
        std::uint64_t getCollisionCheckCount() const
        {
            return team_.counters().checks;
        }

    protected:
        friend class PlannerTeam;

        /** \brief A node n = (s, t) of the tree: a Waypoint (a collision node's contact and post-collision state
            PC(n) included) and its place in the tree. */
        struct Node : Waypoint
        {
            std::uint32_t id{0};  // the order of the nodes (nodes_[id])
            bool goal{false};
            /** A goal sample with free components: they follow its parent also when it is rewired, so it is never a
                parent itself. */
            bool leaf{false};
            Node *parent{nullptr};
            double reach{0.0};     // t + h(p) (TimeBounds; -infinity without bounds): pruned once not below t0 + T*
            double cost{0.0};      // Cost(n): accumulated jerk cost from the start
            double edgeCost{0.0};  // C of the primitive from the parent
            std::vector<Node *> children;
            // OMPL states for PlannerData
            ompl::base::State *omplState{nullptr};
            ompl::base::State *omplPost{nullptr};
        };

        /** \brief When the next restart is due (setRestartAfter()). */
        struct RestartSchedule
        {
            std::uint64_t lastRestart{0}, lastImprovement{0};
            double lastBestTime{std::numeric_limits<double>::infinity()};
        };

        /** \brief What other threads read while solve() runs (the progress properties, OMPL's benchmark thread, a
            termination condition): the counts, published after every iteration, and the best time, at once. */
        struct Progress
        {
            PlannerCounters::Published counts;
            std::atomic<double> bestTime{std::numeric_limits<double>::infinity()};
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

        // ---- settings ----

        /** \brief \e value into \e field of the settings. \throws std::invalid_argument out of its range. */
        template <typename F, typename V>
        void set(F Settings::*field, V value)
        {
            Settings s = settings_;
            s.*field = value;
            setSettings(s);  // (the check of every field: only this one can be out of range)
        }

        /** \brief \e settings (valid) become this planner's, resolved for the problem, with what depends on them. */
        void applySettings(const Settings &settings);

        /** \brief Declare \e parameter of \e field with OMPL (declareParam), its setter and getter through the
            settings. */
        template <typename F>
        void declare(const Settings::Parameter &parameter, F Settings::*field);

        // ---- Alg. 4 ----

        /** \brief What solve() does before the iterations (the objective, the goal, the root); a status when it
            cannot plan. */
        std::optional<ompl::base::PlannerStatus> prepare(bool log);

        /** \brief Up to \e iterations iterations of Alg. 4, until \e ptc or a trajectory that meets the objective. */
        void runIterations(const ompl::base::PlannerTerminationCondition &ptc, std::uint64_t iterations);

        /** \brief One iteration of Alg. 4 (with the additions). */
        void iterate(const NodeSampler::Settings &sampling, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Connect(n1, n2) of Alg. 1 from a departure state at \e t1 to \e to at \e t2, with the end
            components \e constraint leaves free. */
        static MinimumJerkPrimitive connect(const KinematicState &from, double t1, const KinematicState &to, double t2,
                                            EndStateConstraint constraint);

        /** \brief The closest node of Alg. 2: the earlier node (not a leaf) with the lowest primitive cost to the
            sample, the first in node order among equal costs (pruned nodes excluded); null if there is none. */
        const Node *closestNode(const Node &sampled);

        /** \brief GetCollisionNode of Alg. 2; false when the sample is discarded. */
        bool collisionNode(Node &sampled);

        /** \brief ConnectMinCostPath of Alg. 3; false when no feasible parent exists. */
        bool connectMinCostPath(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Rewire of Alg. 3. */
        void rewire(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The checked motion \e primitive (counted) is valid for the motion validator, with the contacts
            \e ends at its ends. */
        bool feasible(const MinimumJerkPrimitive &primitive, const ContactEnds &ends);

        /** \brief Whether the node's state is valid (si's state validity checker); connections to an invalid one
            would all fail. */
        bool isValidNode(const Node &node);

        /** \brief k = 2 e log|T| of Sec. III-D (at least 1), |T| the live nodes. */
        std::size_t prescreenCount() const;

        // ---- the goal and the problem ----

        /** \brief Whether \e state is in the goal region (the goal state itself for an ompl::base::GoalState). */
        bool inGoal(const KinematicState &state) const
        {
            return goal_.contains(state, space_->getSpatialDimension());
        }

        /** \brief A new goal: the goal nodes and the best become those of its region. */
        void retarget();

        /** \brief The root, at the problem definition's start; false if it has none. */
        bool addRoot();

        /** \brief The time horizon t*_end before a first trajectory: time_horizon within the state space's bound. */
        double horizon() const;

        /** \brief The bounds on time (TimeBounds) from \e start to the goal, the refiners and the sampler on them,
            every node's t + h(p), and the searches built anew with them. */
        void setBounds(const Eigen::Vector3d &start);

        /** \brief opt_ becomes the problem definition's objective, a TrajectoryDurationObjective (set on the problem
            definition when it has none). \throws ompl::Exception for any other type of objective: the planner
            minimises the trajectory duration and nothing else (Sec. III-C: t*_end bounds the sampled times). */
        void useObjective();

        /** \brief Whether the best trajectory time meets the objective's cost threshold (at or below it). */
        bool objectiveSatisfied() const;
        /** \brief Whether a trajectory of duration \e time would. */
        bool satisfies(double time) const;

        // ---- the additions: pruning, the arrival search, refinement, restarts ----

        /** \brief Whether a node whose t + h(p) is \e reach can still lead to an earlier arrival (always without
            pruning or before a trajectory exists). */
        bool alive(double reach) const
        {
            return reach < pruneAt_;
        }

        /** \brief t + h(p) of a node at \e position and \e time, or -infinity when the bounds are off. */
        double reachOf(const Eigen::Vector3d &position, double time) const;

        /** \brief The pruning bound t0 + T* and the live count, for the best node and the bounds. */
        void updatePruning();

        /** \brief The live nodes (alive()): the count that the pre-screen's k uses. */
        std::size_t liveCount() const
        {
            return pruneAt_ == std::numeric_limits<double>::infinity() ? nodes_.size() : liveNodes_;
        }

        /** \brief The arrival-time search from \e node: a goal node at the earliest feasible arrival found, added,
            rewired and made the best when it is earlier; false if none was found. */
        bool searchArrival(Node &node, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief A step of the refinement of the best trajectory (IncumbentRefiner), its result into the tree. */
        void refineBest();

        /** \brief A refined chain into the tree (the nodes it shares with the best trajectory's prefix kept); the
            earliest of its new nodes in the goal region becomes the best. */
        void adoptChain(const std::vector<Waypoint> &chain);

        /** \brief After an iteration: the iteration of the last improvement, and a restart when it is due. */
        void noteProgress();

        /** \brief A new tree of the root and the best trajectory (setRestartAfter()). */
        void restart();

        // ---- the tree ----

        Node *addNode(const Node &node);

        /** \brief The waypoints \e chain[from...] as new nodes below \e parent; the last node. */
        Node *insertChain(const std::vector<Waypoint> &chain, std::size_t from, Node *parent);

        /** \brief A node becomes the best goal node if it is earlier than the best. */
        void offerGoal(Node *node);

        /** \brief best_ is a new best goal node: lower t*_end to its time and publish its trajectory. */
        void reportBest();

        /** \brief The best trajectory's nodes as waypoints, as they are in the tree. */
        std::vector<Waypoint> bestPath() const;

        /** \brief bestPath() with the intermediate waypoints' full states fixed (for the refiners and the other
            threads). */
        std::vector<Waypoint> bestChain() const;

        /** \brief The OMPL states of the best trajectory's nodes (for the intermediate solution callback). */
        std::vector<const ompl::base::State *> bestStates() const;

        /** \brief Trajectory time of this tree's best goal node (infinity before one is found). */
        double ownBestTime() const;

        /** \brief \e source's best trajectory (from the same root) as new nodes below the root, the best, and its
            refinement continued where \e source is (PlannerTeam's exchanges). */
        void adoptShared(const std::vector<Waypoint> &chain, const CIRRTstar &source);

        /** \brief The searches run on the index once it is on and the tree has neighbour_index_min_nodes nodes
            (built from every node when that happens). */
        void updateIndex();

        /** \brief The searches on linear scans, built from every node. */
        void useLinearScans();

        /** \brief What the searches hold of a node. */
        static NeighbourEntry entryOf(const Node &node);

        /** \brief The counts and the best time into progress_. */
        void publishProgress();

        /** \brief This tree's vertices and edges into \e data. */
        void addTreeTo(ompl::base::PlannerData &data) const;

        /** \brief Every node dropped (their OMPL states freed). */
        void dropNodes();

        void freeMemory();

        GoalSpecification goal_;
        GoalSpecification previousGoal_;
        bool haveGoal_{false};
        ompl::RNG rng_;

        Settings settings_;         // as given
        Settings resolved_;         // in use (settings_.resolved(problem_))
        Settings::Problem problem_;  // what the resolution depends on (setup())

        /** Whether TimeBounds hold (set up with the collision model): informed sampling, pruning and the lower
            bounds of the duration scans use them only then. */
        bool boundsHold_{false};
        TimeBounds bounds_;
        NodeSampler sampler_;  // Sample() of Sec. III-C (built by setBounds())
        IncumbentRefiner incumbent_;
        double pruneAt_{std::numeric_limits<double>::infinity()};  // t0 + T* with pruning, else infinity
        std::size_t liveNodes_{0};
        RestartSchedule schedule_;
        std::pair<Eigen::Vector3d, Eigen::Vector3d> jerkBox_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

        std::shared_ptr<MulticopterMotionValidator> validator_;
        ReachabilityTest reachability_;
        const MulticopterStateSpace *space_{nullptr};

        std::deque<Node> nodes_;
        Node *best_{nullptr};
        double tEnd_{0.0};
        PlannerCounters counters_;

        /** The searches of Alg. 2 and 3: LinearNeighbourScan, then IndexedNeighbourSearch once the tree is large. */
        std::unique_ptr<NeighbourSearch> searches_;
        bool indexed_{false};
        std::vector<Node *> stack_;
        ompl::base::State *scratch_{nullptr};

        PlannerTeam team_;                    // the other threads' planners and the published solution
        PlannerTeam *publisher_{&team_};      // where this planner's improvements go (another thread's: the lead's)
        Progress progress_;
        std::uint64_t setups_{0};             // setup() calls (another thread's planner follows its lead's)
        ompl::base::OptimizationObjectivePtr opt_;  // the problem definition's (a TrajectoryDurationObjective)
    };
}  // namespace cirrt

#endif
