// Tests of CIRRTstarSettings and of CIRRTstar's parameters made from its table: the presets' resolved values as
// documented (written out here, not computed), one resolved value whatever the order in which parameters are set
// (seeded random orders, paper first and last), and declared ranges that are the ranges the setters enforce.
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/CIRRTstarSettings.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerSetup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

using cirrt::CIRRTstar;
using Settings = cirrt::CIRRTstarSettings;

namespace
{
    cirrt::PlannerSetup planner(const std::string &cfg)
    {
        const std::string path =
            (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / cfg).string();
        const cirrt::Problem problem = cirrt::loadProblem(path);
        return cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, "cirrtstar"));
    }

    CIRRTstar &ours(const cirrt::PlannerSetup &s)
    {
        return *dynamic_cast<CIRRTstar *>(s.planner.get());
    }

    /** Every declared parameter with a value away from its default (as text, the way problem files set them). */
    const std::vector<std::pair<std::string, std::string>> &values()
    {
        static const std::vector<std::pair<std::string, std::string>> v{
            {"goal_bias", "0.1"},          {"collision_inclusive", "0"},     {"time_horizon", "9"},
            {"prescreen", "0"},            {"contact_time_tolerance", "0.002"}, {"free_end_fraction", "0.4"},
            {"propagation_fraction", "0.6"}, {"propagation_path_bias", "0.3"}, {"informed_fraction", "0.7"},
            {"collision_node_fraction", "0.4"}, {"pruning", "0"},             {"arrival_search", "0"},
            {"refinement_share", "0.3"},   {"restart_after", "700"},        {"neighbour_index", "0"},
            {"neighbour_index_min_nodes", "3000"}, {"threads", "3"},         {"exchange_iterations", "40"},
            {"min_normal_speed", "0.7"},   {"goalward_collision_nodes", "0"}};
        return v;
    }
}  // namespace

TEST(CIRRTstarSettings, ThePresetsResolveToTheirDocumentedValues)
{
    struct Expected
    {
        bool paper, jerkBounded, jerkBox;
        double freeEnd, propagation, informed, collisionNodes, share;
        bool pruning, arrival;
        unsigned int restartAfter;
    };
    const std::vector<Expected> table = {
        {false, false, false, 0.5, 0.0, 0.8, 0.25, 0.5, true, true, 300},
        {false, true, false, 0.5, 0.8, 0.8, 0.25, 0.5, true, true, 300},
        {false, true, true, 0.5, 0.8, 0.8, 0.25, 0.8, true, true, 300},
        {true, false, false, 0.0, 0.0, 0.0, 1.0, 0.0, false, false, 0},
        {true, true, true, 0.0, 0.0, 0.0, 1.0, 0.0, false, false, 0},
    };
    for (const Expected &e : table)
    {
        Settings s;
        s.paper = e.paper;
        const Settings r = s.resolved({e.jerkBounded, e.jerkBox});
        const std::string what = std::string("paper ") + (e.paper ? "1" : "0") +
                                 (e.jerkBounded ? ", jerk bounds" : "") + (e.jerkBox ? ", jerk box" : "");
        EXPECT_EQ(*r.freeEndFraction, e.freeEnd) << what;
        EXPECT_EQ(*r.propagationFraction, e.propagation) << what;
        EXPECT_EQ(*r.informedFraction, e.informed) << what;
        EXPECT_EQ(*r.collisionNodeFraction, e.collisionNodes) << what;
        EXPECT_EQ(*r.goalwardCollisionNodes, !e.paper) << what;
        EXPECT_EQ(*r.refinementShare, e.share) << what;
        EXPECT_EQ(*r.pruning, e.pruning) << what;
        EXPECT_EQ(*r.arrivalSearch, e.arrival) << what;
        EXPECT_EQ(*r.restartAfter, e.restartAfter) << what;
        // the minimum normal speed of the problem's validator, the paper's 0
        Settings::Problem problem{e.jerkBounded, e.jerkBox, 0.5};
        EXPECT_EQ(*s.resolved(problem).minNormalSpeed, e.paper ? 0.0 : 0.5) << what;
        // what is set stays, whatever the preset
        Settings t = s;
        t.refinementShare = 0.3;
        t.pruning = e.paper;
        EXPECT_EQ(*t.resolved({e.jerkBounded, e.jerkBox}).refinementShare, 0.3) << what;
        EXPECT_EQ(*t.resolved({e.jerkBounded, e.jerkBox}).pruning, e.paper) << what;
    }
}

TEST(CIRRTstarSettings, EveryOrderOfTheParametersGivesOneResolvedSettings)
{
    // every parameter away from its default, in 60 seeded random orders, with paper = 1 first and last (and paper = 0
    // first and last): one resolved value for each preset, whose fields are the values set
    for (const std::string cfg : {"tunnel.cfg", "hysst_tunnel.cfg"})
        for (const char *paper : {"0", "1"})
        {
            std::mt19937 generator(17);
            std::vector<std::pair<std::string, std::string>> order = values();
            std::optional<Settings> first;
            for (int k = 0; k < 60; ++k)
            {
                std::shuffle(order.begin(), order.end(), generator);
                std::vector<std::pair<std::string, std::string>> sequence = order;
                if (k % 2 == 0)
                    sequence.insert(sequence.begin(), {"paper", paper});
                else
                    sequence.emplace_back("paper", paper);
                const cirrt::PlannerSetup s = planner(cfg);
                CIRRTstar &p = ours(s);
                for (const auto &[name, value] : sequence)
                    ASSERT_TRUE(p.params().setParam(name, value)) << name << " = " << value;
                p.setup();
                if (!first)
                    first = p.getResolvedSettings();
                EXPECT_EQ(p.getResolvedSettings(), *first) << cfg << ", order " << k;
            }
            // the values set, field by field (every addition was set, so the preset changes none of them)
            const Settings &r = *first;
            EXPECT_EQ(r.paper, paper[0] == '1');
            EXPECT_EQ(r.goalBias, 0.1);
            EXPECT_FALSE(r.collisionInclusive);
            EXPECT_EQ(r.timeHorizon, 9.0);
            EXPECT_FALSE(r.prescreen);
            EXPECT_EQ(r.contactTimeTolerance, 0.002);
            EXPECT_EQ(r.freeEndFraction.value(), 0.4);
            EXPECT_EQ(r.propagationFraction.value(), 0.6);
            EXPECT_EQ(r.propagationPathBias, 0.3);
            EXPECT_EQ(r.informedFraction.value(), 0.7);
            EXPECT_EQ(r.collisionNodeFraction.value(), 0.4);
            EXPECT_EQ(r.pruning.value(), false);
            EXPECT_EQ(r.arrivalSearch.value(), false);
            EXPECT_EQ(r.refinementShare.value(), 0.3);
            EXPECT_EQ(r.restartAfter.value(), 700u);
            EXPECT_FALSE(r.neighbourIndex);
            EXPECT_EQ(r.neighbourIndexMinNodes, 3000u);
            EXPECT_EQ(r.threads, 3u);
            EXPECT_EQ(r.exchangeIterations, 40u);
            EXPECT_EQ(r.minNormalSpeed.value(), 0.7);
        }
    // the table's parameters are exactly those of this test (a new one must be given a value above)
    EXPECT_EQ(Settings::parameters().size(), values().size() + 1);  // (and paper)
}

TEST(CIRRTstarSettings, APresetSetAfterAnAdditionKeepsTheAddition)
{
    // the order of a problem file's lines: refinement_share before paper = 1 is kept, as after it
    for (const bool shareFirst : {true, false})
    {
        const cirrt::PlannerSetup s = planner("tunnel.cfg");
        CIRRTstar &p = ours(s);
        if (shareFirst)
        {
            ASSERT_TRUE(p.params().setParam("refinement_share", "0.3"));
        }
        ASSERT_TRUE(p.params().setParam("paper", "1"));
        if (!shareFirst)
        {
            ASSERT_TRUE(p.params().setParam("refinement_share", "0.3"));
        }
        p.setup();
        EXPECT_EQ(p.getRefinementShare(), 0.3);
        EXPECT_TRUE(p.getPaper());
        EXPECT_FALSE(p.getPruning());  // (the preset's for the others)
        EXPECT_EQ(p.getInformedFraction(), 0.0);
    }
}

TEST(CIRRTstarSettings, DeclaredRangesAreTheRangesTheSettersEnforce)
{
    const cirrt::PlannerSetup s = planner("tunnel.cfg");
    CIRRTstar &p = ours(s);
    for (const Settings::Parameter &parameter : Settings::parameters())
    {
        ASSERT_TRUE(p.params().hasParam(parameter.name)) << parameter.name;
        const std::string range = p.params()[parameter.name].getRangeSuggestion();
        const bool flag = range == "0,1";
        if (flag)
        {
            EXPECT_TRUE(p.params().setParam(parameter.name, "1")) << parameter.name;
            EXPECT_TRUE(p.params().setParam(parameter.name, "0")) << parameter.name;
            continue;
        }
        // low:step:high, the bounds those of the check
        const std::size_t a = range.find(':'), b = range.rfind(':');
        ASSERT_TRUE(a != std::string::npos && b != a) << parameter.name << ": " << range;
        const double low = std::stod(range.substr(0, a)), high = std::stod(range.substr(b + 1));
        EXPECT_EQ(low, parameter.low) << parameter.name;
        EXPECT_EQ(high, parameter.high) << parameter.name;
        const bool integer = std::string(parameter.name) == "restart_after" ||
                             std::string(parameter.name) == "neighbour_index_min_nodes" ||
                             std::string(parameter.name) == "threads" ||
                             std::string(parameter.name) == "exchange_iterations";
        const auto text = [&](double x) {
            return integer ? std::to_string(static_cast<long long>(x)) : cirrt::formatNumber(x, 17);
        };
        EXPECT_TRUE(p.params().setParam(parameter.name, text(low))) << parameter.name;
        EXPECT_TRUE(p.params().setParam(parameter.name, text(high))) << parameter.name;
        const double below = integer ? low - 1 : std::nextafter(low, -1e300);
        const double above = integer ? high + 1 : std::nextafter(high, 1e300);
        if (!(integer && low == 0.0))  // (an unsigned parameter has nothing below 0)
        {
            EXPECT_FALSE(p.params().setParam(parameter.name, text(below))) << parameter.name << " = " << text(below);
        }
        EXPECT_FALSE(p.params().setParam(parameter.name, text(above))) << parameter.name << " = " << text(above);
        // the refusal of a setter names the parameter and its range
        try
        {
            p.setSettings([&] {
                Settings t = p.getSettings();
                std::visit(
                    [&](auto field) {
                        using F = std::decay_t<decltype(t.*field)>;
                        if constexpr (std::is_same_v<F, double> || std::is_same_v<F, std::optional<double>>)
                            t.*field = above;
                        else if constexpr (std::is_same_v<F, unsigned int> ||
                                           std::is_same_v<F, std::optional<unsigned int>>)
                            t.*field = static_cast<unsigned int>(above);
                    },
                    parameter.field);
                return t;
            }());
            ADD_FAILURE() << parameter.name << ": setSettings() took a value above the range";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(parameter.name), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("must be in ["), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(p.setGoalBias(std::nan("")), std::invalid_argument);
    EXPECT_THROW(p.setRestartAfter(20000000), std::invalid_argument);
}
