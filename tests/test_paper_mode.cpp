// The paper's algorithm stays exact: with `paper = 1` CIRRTstar and CERRTstar build, for a seed and a fixed number
// of iterations, the tree that the planner built before the additions of issue 21 (informed sampling, pruning, the
// arrival-time search, refinement, restarts). The oracle is a fingerprint of that tree recorded from the code of
// commit 64bed04 (before any of them existed): FNV-1a over every vertex of getPlannerData() (its state as reals, its
// tag), every edge (ends and cost) and the best trajectory time, for three problems x three seeds.
//
// Under jerk bounds (hysst_tunnel.cfg) that commit's paper mode still drew half its samples free-end and 80 % of them
// propagated within the jerk box; paper = 1 now means the paper's uniform full-state samples there too, and the
// fingerprints of that tree are kept as "paper with the jerk-box samplers": paper = 1 with free_end_fraction = 0.5
// and propagation_fraction = 0.8 set explicitly (which the preset never overrides).
//
// The contact rules of issue 33 are the problem's: the fingerprints are of the paper's problem, vehicle.clearance = 0
// (paper = 1 itself sets the minimum normal speed to 0).
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/PlannerSetup.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
    std::string config(const std::string &name)
    {
        return (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / name).string();
    }

    /** FNV-1a, 64 bits, over raw bytes. */
    struct Fnv
    {
        std::uint64_t h{1469598103934665603ull};
        void bytes(const void *data, std::size_t n)
        {
            const auto *p = static_cast<const unsigned char *>(data);
            for (std::size_t i = 0; i < n; ++i)
            {
                h ^= p[i];
                h *= 1099511628211ull;
            }
        }
        void real(double x)
        {
            bytes(&x, sizeof x);
        }
        void integer(std::uint64_t x)
        {
            bytes(&x, sizeof x);
        }
    };

    /** The fingerprint of the tree \e planner of \e cfg builds in \e iterations iterations from \e seed. */
    using Parameters = std::vector<std::pair<std::string, std::string>>;

    /** The parameters of commit 64bed04's paper mode under jerk bounds beside paper = 1. */
    const Parameters jerkBoxSamplers{{"free_end_fraction", "0.5"}, {"propagation_fraction", "0.8"}};

    std::string fingerprint(const std::string &cfg, const std::string &planner, std::uint_fast32_t seed,
                            std::uint64_t iterations, std::size_t &nodes, double &best,
                            const Parameters &extra = {})
    {
        cirrt::Problem problem = cirrt::loadProblem(config(cfg));
        problem.clearance = 0.0;  // the paper's problem: no clearance (paper = 1 sets no minimum normal speed)
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, planner));
        auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
        EXPECT_NE(p, nullptr);
        EXPECT_TRUE(p->params().setParam("paper", "1")) << "the planner has no 'paper' switch";
        for (const auto &[name, value] : extra)
            EXPECT_TRUE(p->params().setParam(name, value)) << name;
        p->setSeed(seed);
        p->solve(ompl::base::PlannerTerminationCondition([&] { return p->getIterationCount() >= iterations; }));
        ompl::base::PlannerData data(setup.si);
        p->getPlannerData(data);
        Fnv f;
        std::vector<double> reals;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const ompl::base::PlannerDataVertex &v = data.getVertex(i);
            setup.si->getStateSpace()->copyToReals(reals, v.getState());
            for (double x : reals)
                f.real(x);
            f.integer(static_cast<std::uint64_t>(v.getTag()));
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
            {
                ompl::base::Cost c;
                data.getEdgeWeight(i, j, &c);
                f.integer(i);
                f.integer(j);
                f.real(c.value());
            }
        }
        best = p->getBestTime();
        f.real(best);
        nodes = p->getNodeCount();
        std::ostringstream s;
        s << std::hex << std::setw(16) << std::setfill('0') << f.h;
        return s.str();
    }
}  // namespace

TEST(PaperMode, BuildsTheTreeOfThePapersAlgorithmBitForBit)
{
    struct Case
    {
        const char *cfg;
        const char *planner;
        std::uint_fast32_t seed;
        std::uint64_t iterations;
        const char *expected;
    };
    const std::vector<Case> cases = {
        {"tunnel.cfg", "cirrtstar", 1, 1500, "9498fe661bce5287"},       {"tunnel.cfg", "cirrtstar", 2, 1500, "71c40c8a4df97ff0"},
        {"tunnel.cfg", "cirrtstar", 3, 1500, "4fb76adf592995d2"},       {"gap.cfg", "cirrtstar", 1, 1500, "e90eaa18a5c84c80"},
        {"gap.cfg", "cirrtstar", 2, 1500, "a29372cf472b4973"},          {"gap.cfg", "cirrtstar", 3, 1500, "32480371f4cdb7de"},
        {"hysst_tunnel.cfg", "cirrtstar", 1, 1500, "b06db6a51a7fcd96"}, {"hysst_tunnel.cfg", "cirrtstar", 2, 1500, "be54f0be9cc9eb8b"},
        {"hysst_tunnel.cfg", "cirrtstar", 3, 1500, "48fe2db2bb6d716a"}, {"tunnel.cfg", "cerrtstar", 1, 1500, "703f1039f262c484"},
        {"corridor3d.cfg", "cirrtstar", 2, 1000, "da5025d551f6a7cb"},
    };
    for (const Case &c : cases)
    {
        std::size_t nodes = 0;
        double best = 0.0;
        const bool jerkBounded = std::strcmp(c.cfg, "hysst_tunnel.cfg") == 0;
        const std::string f = fingerprint(c.cfg, c.planner, c.seed, c.iterations, nodes, best,
                                          jerkBounded ? jerkBoxSamplers : Parameters{});
        std::cout << "[ paper    ] {\"" << c.cfg << "\", \"" << c.planner << "\", " << c.seed << ", " << c.iterations
                  << ", \"" << f << "\"},  // " << nodes << " nodes, best " << best << std::endl;
        EXPECT_GT(nodes, 50u) << c.cfg;
        EXPECT_EQ(f, c.expected) << c.cfg << " " << c.planner << " seed " << c.seed;
    }
}

TEST(PaperMode, MeansThePapersSamplesUnderJerkBoundsToo)
{
    // paper = 1 on the jerk-bounded problem: uniform full-state samples (no free-end, no propagated ones), whatever
    // the problem, and a tree other than the one with the jerk-box samplers
    const cirrt::Problem problem = cirrt::loadProblem(config("hysst_tunnel.cfg"));
    cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, cirrt::findPlannerEntry(problem, "cirrtstar"));
    auto *p = dynamic_cast<cirrt::CIRRTstar *>(setup.planner.get());
    ASSERT_NE(p, nullptr);
    p->setup();
    EXPECT_EQ(p->getPropagationFraction(), 0.8);  // (the default preset under jerk bounds)
    ASSERT_TRUE(p->params().setParam("paper", "1"));
    p->setup();
    EXPECT_EQ(p->getFreeEndFraction(), 0.0);
    EXPECT_EQ(p->getPropagationFraction(), 0.0);
    EXPECT_EQ(p->getRefinementShare(), 0.0);
    std::size_t nodes = 0, nodesWithSamplers = 0;
    double best = 0.0;
    const std::string paper = fingerprint("hysst_tunnel.cfg", "cirrtstar", 1, 300, nodes, best);
    const std::string samplers =
        fingerprint("hysst_tunnel.cfg", "cirrtstar", 1, 300, nodesWithSamplers, best, jerkBoxSamplers);
    EXPECT_NE(paper, samplers);
}
