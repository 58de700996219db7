// CIRRTstarSettings: the resolution of the paper preset and the problem's defaults, and the table of parameters.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/CIRRTstarSettings.h"

#include "cirrt/primitive/Format.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace
{
    using S = cirrt::CIRRTstarSettings;

    /** \e field if set, else \e preset. */
    template <typename T>
    std::optional<T> orPreset(const std::optional<T> &field, T preset)
    {
        return field ? field : std::optional<T>(preset);
    }

    /** \e x with the fewest significant digits that read back as \e x ("1e-06", "0.9", "1000000"). */
    std::string shortest(double x)
    {
        if (std::abs(x) < 1e15 && x == std::floor(x))
            return std::to_string(static_cast<long long>(x));  // (integers whole: "10000000", not "1e+07")
        for (int digits = 6;; ++digits)
        {
            const std::string text = cirrt::formatNumber(x, digits);
            if (digits >= 17 || std::strtod(text.c_str(), nullptr) == x)
                return text;
        }
    }

    /** The fields as one tuple, for the comparison. */
    auto fieldsOf(const S &s)
    {
        return std::tie(s.goalBias, s.collisionInclusive, s.timeHorizon, s.prescreen, s.contactTimeTolerance, s.paper,
                        s.freeEndFraction, s.propagationFraction, s.informedFraction, s.collisionNodeFraction,
                        s.goalwardCollisionNodes,
                        s.pruning, s.arrivalSearch, s.refinementShare, s.restartAfter, s.minNormalSpeed, s.propagationPathBias,
                        s.neighbourIndex, s.neighbourIndexMinNodes, s.threads, s.exchangeIterations, s.maxIterations);
    }
}  // namespace

cirrt::CIRRTstarSettings cirrt::CIRRTstarSettings::resolved(const Problem &problem) const
{
    CIRRTstarSettings r = *this;
    // (the paper's samples are full states drawn uniformly; the default under jerk bounds propagates most of them,
    // since almost no uniform full state is reachable there, and half the rest fix only a position and a time)
    r.freeEndFraction = orPreset(freeEndFraction, paper ? 0.0 : 0.5);
    r.propagationFraction = orPreset(propagationFraction, !paper && problem.jerkBounded ? 0.8 : 0.0);
    r.informedFraction = orPreset(informedFraction, paper ? 0.0 : 0.8);
    r.collisionNodeFraction = orPreset(collisionNodeFraction, paper ? 1.0 : 0.25);
    r.goalwardCollisionNodes = orPreset(goalwardCollisionNodes, !paper);
    r.pruning = orPreset(pruning, !paper);
    r.arrivalSearch = orPreset(arrivalSearch, !paper);
    r.refinementShare = orPreset(refinementShare, paper ? 0.0 : problem.jerkBox ? 0.8 : 0.5);
    r.restartAfter = orPreset(restartAfter, paper ? 0U : 300U);
    r.minNormalSpeed = orPreset(minNormalSpeed, paper ? 0.0 : problem.minNormalSpeed);
    return r;
}

void cirrt::CIRRTstarSettings::check(const std::string &planner) const
{
    for (const Parameter &p : parameters())
        std::visit(
            [&](auto field) {
                const auto &value = this->*field;
                using V = std::decay_t<decltype(value)>;
                if constexpr (std::is_same_v<V, std::optional<double>> ||
                              std::is_same_v<V, std::optional<unsigned int>>)
                {
                    if (value)
                        p.check(planner, static_cast<double>(*value));
                }
                else if constexpr (std::is_same_v<V, double> || std::is_same_v<V, unsigned int>)
                    p.check(planner, static_cast<double>(value));
            },
            p.field);
}

cirrt::NodeSampler::Settings cirrt::CIRRTstarSettings::sampling() const
{
    return {goalBias, freeEndFraction.value_or(0.0), propagationFraction.value_or(0.0), propagationPathBias,
            informedFraction.value_or(0.0)};
}

bool cirrt::CIRRTstarSettings::operator==(const CIRRTstarSettings &other) const
{
    return fieldsOf(*this) == fieldsOf(other);
}

const std::vector<cirrt::CIRRTstarSettings::Parameter> &cirrt::CIRRTstarSettings::parameters()
{
    static const std::vector<Parameter> table = {
        {"goal_bias", &S::goalBias, 0.0, 1.0, "0.01"},
        {"collision_inclusive", &S::collisionInclusive},
        {"time_horizon", &S::timeHorizon, 0.0, 1e6, "1", " s (0: the state space's)"},
        {"prescreen", &S::prescreen},
        {"contact_time_tolerance", &S::contactTimeTolerance, 1e-6, 1.0, "0.0001", " s"},
        {"paper", &S::paper},
        {"free_end_fraction", &S::freeEndFraction, 0.0, 1.0, "0.05"},
        {"propagation_fraction", &S::propagationFraction, 0.0, 1.0, "0.05"},
        {"propagation_path_bias", &S::propagationPathBias, 0.0, 1.0, "0.05"},
        {"informed_fraction", &S::informedFraction, 0.0, 1.0, "0.05"},
        {"collision_node_fraction", &S::collisionNodeFraction, 0.0, 1.0, "0.05"},
        {"goalward_collision_nodes", &S::goalwardCollisionNodes},
        {"pruning", &S::pruning},
        {"arrival_search", &S::arrivalSearch},
        {"refinement_share", &S::refinementShare, 0.0, 0.9, "0.05"},
        {"restart_after", &S::restartAfter, 0.0, 1e7, "100", " (0: never)"},
        {"min_normal_speed", &S::minNormalSpeed, 0.0, 100.0, "0.1", " m/s"},
        {"neighbour_index", &S::neighbourIndex},
        {"neighbour_index_min_nodes", &S::neighbourIndexMinNodes, 0.0, 1e9, "1000"},
        {"threads", &S::threads, 0.0, 1024.0, "1", " (0: the hardware's cores)"},
        {"exchange_iterations", &S::exchangeIterations, 0.0, 1e7, "100", " (0: no exchanges)"},
    };
    return table;
}

std::string cirrt::CIRRTstarSettings::Parameter::rangeSuggestion() const
{
    if (std::holds_alternative<bool S::*>(field) || std::holds_alternative<std::optional<bool> S::*>(field))
        return "0,1";
    if (std::holds_alternative<unsigned int S::*>(field) ||
        std::holds_alternative<std::optional<unsigned int> S::*>(field))
        return shortest(low) + ":" + step + ":" + shortest(high);
    // reals with a decimal point ("1." rather than "1"), as OMPL asks, so that their type is read from the range
    const auto real = [](std::string text) {
        return text.find_first_of(".en") == std::string::npos ? text + "." : text;
    };
    return real(shortest(low)) + ":" + real(step) + ":" + real(shortest(high));
}

double cirrt::CIRRTstarSettings::Parameter::check(const std::string &planner, double value) const
{
    if (!(value >= low && value <= high))
        throw std::invalid_argument(planner + ": " + name + " must be in [" + shortest(low) + ", " +
                                    shortest(high) + "]" + note + ", got " + shortest(value));
    return value;
}
