// CIRRTstarSettings: every parameter of CIRRTstar as one value, the paper preset's resolution, the parameter table.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_CIRRTSTAR_SETTINGS_
#define CIRRT_PLANNERS_CIRRTSTAR_SETTINGS_

#include "cirrt/planners/NodeSampler.h"

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cirrt
{
    /** \brief The settings of a CIRRTstar planner: one value, copied to every thread's planner as a whole.

        The fields of the seed paper's algorithm (Sec. III) have plain defaults. Those of the additions to it
        (informed times, pruning, the arrival-time search, refinement, restarts, the sampling extensions) are
        std::optional: unset, they take the default of the \e paper preset and of the problem (resolved()), so the
        order in which parameters are set never matters: paper = 1 gives the seed paper's algorithm (each addition
        off, its samples uniform full states), and an addition set explicitly keeps its value whatever \e paper says
        before or after it.

        The table parameters() names every field that OMPL's declareParam exposes, with its range: CIRRTstar declares
        its parameters from it, and its setters check values against it (std::invalid_argument naming the parameter
        and its range). */
    struct CIRRTstarSettings
    {
        // The seed paper's algorithm
        double goalBias{0.05};           ///< eta_f, the probability of sampling the goal (Sec. III-C)
        bool collisionInclusive{true};   ///< collision nodes (Alg. 2); false: the collision-exclusive planner
        double timeHorizon{0.0};         ///< t*_end before a first trajectory (s; 0: the state space's time bound)
        bool prescreen{true};            ///< the pre-screen of Sec. III-D
        double contactTimeTolerance{1e-3};  ///< time tolerance of the first-contact search (s)
        bool paper{false};               ///< the preset: the seed paper's algorithm (resolved())

        // The additions (unset: from the preset and the problem, resolved())
        std::optional<double> freeEndFraction;        ///< samples of a position and a time only
        std::optional<double> propagationFraction;    ///< samples propagated from the tree within the jerk box
        std::optional<double> informedFraction;       ///< sample times from the informed set (TimeBounds)
        std::optional<double> collisionNodeFraction;  ///< colliding samples that become collision nodes
        std::optional<bool> goalwardCollisionNodes;   ///< only bounces that head for the goal
        std::optional<bool> pruning;                  ///< nodes that cannot lead to an earlier arrival are cut
        std::optional<bool> arrivalSearch;            ///< the earliest feasible arrival from each new node
        std::optional<double> refinementShare;        ///< share of the checks spent refining the best trajectory
        std::optional<unsigned int> restartAfter;     ///< iterations without improvement before a new tree
        std::optional<double> minNormalSpeed;         ///< slowest contact a collision node may be (m/s)
        double propagationPathBias{0.5};              ///< propagated samples from the best trajectory's nodes

        // The searches (the same tree either way)
        bool neighbourIndex{true};                 ///< the exact NeighbourIndex for large trees
        unsigned int neighbourIndexMinNodes{10000};  ///< the tree size from which it is used

        // Threads and budgets (PlannerTeam)
        unsigned int threads{1};             ///< trees grown in as many threads (0: the hardware's cores)
        unsigned int exchangeIterations{0};  ///< iterations between exchanges of the best trajectory (0: none)
        std::uint64_t maxIterations{0};      ///< each solve()'s iteration budget over every thread (0: none)

        /** \brief What the derived defaults depend on in the problem. */
        struct Problem
        {
            /** Explicit per-axis jerk bounds (InputFeasibilityChecker::hasJerkBounds()): uniform full states are
                rarely reachable, so most samples are propagated ones. */
            bool jerkBounded{false};
            /** And a finite jerk box: the refinement moves the input (JerkProfileRefiner). */
            bool jerkBox{false};
            /** The motion validator's minimum normal speed of a contact (ContactRules, m/s). */
            double minNormalSpeed{0.0};
        };

        /** \brief These settings with every optional field set: the value given, else the preset's for \e problem.
            The paper preset: every addition off, samples as the paper's (no free-end or propagated samples, every
            colliding sample a collision node). The default preset: informed fraction 0.8, pruning, the arrival
            search, refinement share 0.5 (0.8 under a jerk box), collision node fraction 0.25, goalward collision
            nodes, restarts after 300 iterations, free-end fraction 0.5, propagation fraction 0.8 under jerk bounds
            (else 0), the minimum normal speed of the problem's motion validator (the paper's: 0, any touch is a
            contact). */
        CIRRTstarSettings resolved(const Problem &problem) const;

        /** \brief Every value set within its parameter's range. \throws std::invalid_argument naming \e planner and the
            first parameter out of its range. */
        void check(const std::string &planner) const;

        /** \brief The fractions of Sample() (Sec. III-C) of resolved settings. */
        NodeSampler::Settings sampling() const;

        bool operator==(const CIRRTstarSettings &other) const;
        bool operator!=(const CIRRTstarSettings &other) const
        {
            return !(*this == other);
        }

        /** \brief One declared parameter: its name, its field, its range [low, high] and OMPL's step suggestion. */
        struct Parameter
        {
            using Field = std::variant<bool CIRRTstarSettings::*, double CIRRTstarSettings::*,
                                       unsigned int CIRRTstarSettings::*, std::optional<bool> CIRRTstarSettings::*,
                                       std::optional<double> CIRRTstarSettings::*,
                                       std::optional<unsigned int> CIRRTstarSettings::*>;
            const char *name;
            Field field;
            double low{0.0}, high{1.0};
            const char *step{""};  ///< OMPL's range suggestion is low:step:high ("0,1" for a flag)
            const char *note{""};  ///< said after the range in a refusal, e.g. "(0: the state space's)"

            /** \brief The range suggestion OMPL shows (ompl::base::GenericParam::setRangeSuggestion()). */
            std::string rangeSuggestion() const;
            /** \brief \e value if it is in the range. \throws std::invalid_argument naming \e planner, the parameter
                and its range otherwise (the type OMPL's SpecificParam::setValue() turns into false). */
            double check(const std::string &planner, double value) const;
        };

        /** \brief Every declared parameter (maxIterations is not one: setMaxIterations()). */
        static const std::vector<Parameter> &parameters();
    };
}  // namespace cirrt

#endif
