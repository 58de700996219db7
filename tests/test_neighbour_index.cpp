// The exact neighbour searches of CIRRTstar: the lower bound of MinimumJerkCostBound against the cost itself
// (random pairs of points and of boxes, sampled densely), the box jerk-reachability test against the per-pair one,
// NeighbourIndex against sorting every entry, and CIRRTstar with the index against CIRRTstar with linear scans
// (identical trees for a fixed iteration count on every benchmark problem).
#include "TestUtilities.h"

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/NeighbourIndex.h"
#include "cirrt/primitive/MinimumJerkCostBound.h"
#include "cirrt/setup/PlannerSetup.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using cirrt::EndStateConstraint;
using cirrt::KinematicBox;
using cirrt::KinematicState;
using cirrt::MinimumJerkCostBound;
using cirrt::MinimumJerkPrimitive;
using cirrt_test::Vector3;

namespace
{
    constexpr EndStateConstraint allConstraints[] = {
        EndStateConstraint::PositionVelocityAcceleration, EndStateConstraint::PositionVelocity,
        EndStateConstraint::PositionAcceleration,         EndStateConstraint::Position,
        EndStateConstraint::VelocityAcceleration,         EndStateConstraint::Velocity,
        EndStateConstraint::Acceleration};

    KinematicState randomState(std::mt19937_64 &rng, double r = 4)
    {
        return {cirrt_test::uniformVector(rng, r), cirrt_test::uniformVector(rng, r),
                cirrt_test::uniformVector(rng, r)};
    }

    /** The cost by quadrature of the primitive's squared jerk (independent of the closed forms). */
    double quadratureCost(const KinematicState &a, const KinematicState &b, double T, EndStateConstraint c)
    {
        const MinimumJerkPrimitive p(a.position, a.velocity, a.acceleration, b.position, b.velocity,
                                     b.acceleration, T, c);
        return cirrt_test::integrate([&](double t) { return p.jerk(t).squaredNorm(); }, 0.0, T, 4);
    }

    /** A random box around a random state: each interval of half-width up to \e size (some of width 0). */
    KinematicBox randomBox(std::mt19937_64 &rng, double size, double time, double duration)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const KinematicState centre = randomState(rng);
        KinematicBox box;
        const auto widths = [&] {
            Vector3 w;
            for (int i = 0; i < 3; ++i)
                w[i] = u(rng) < 0.2 ? 0.0 : size * u(rng);
            return w;
        };
        const Vector3 wp = widths(), wv = widths(), wa = widths();
        box.extend({centre.position - wp, centre.velocity - wv, centre.acceleration - wa}, time);
        box.extend({centre.position + wp, centre.velocity + wv, centre.acceleration + wa}, time + duration);
        return box;
    }

    KinematicState pointIn(std::mt19937_64 &rng, const KinematicBox &b, double &time)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const auto pick = [&](const Vector3 &lo, const Vector3 &hi) {
            Vector3 v;
            for (int i = 0; i < 3; ++i)
            {
                // the corners as often as inside: the bound is tightest there
                const double s = u(rng) < 0.3 ? (u(rng) < 0.5 ? 0.0 : 1.0) : u(rng);
                v[i] = lo[i] + s * (hi[i] - lo[i]);
            }
            return v;
        };
        time = b.timeLow + u(rng) * (b.timeHigh - b.timeLow);
        return {pick(b.low.position, b.high.position), pick(b.low.velocity, b.high.velocity),
                pick(b.low.acceleration, b.high.acceleration)};
    }
}  // namespace

TEST(MinimumJerkCostBound, NeverAboveTheCostOfTwoPointsAndExactForThem)
{
    // 10^5 random pairs (start and end state uniform in [-4, 4], T in [0.2, 4] s), every constraint in turn: the
    // bound of the two points never exceeds the closed-form cost, and is that cost to 1e-6 (the bound is exact for
    // points: w is the optimal direction). Also against quadrature for a tenth of them.
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> duration(0.2, 4.0);
    double worstRatio = 0.0, loosest = 1.0;
    for (int i = 0; i < 100000; ++i)
    {
        const EndStateConstraint c = allConstraints[i % 7];
        const KinematicState a = randomState(rng), b = randomState(rng);
        const double t0 = 10 * duration(rng), T = duration(rng);
        const double cost = MinimumJerkPrimitive::cost(a, b, T, c);
        const double bound = MinimumJerkCostBound::lowerBound(KinematicBox::point(a, t0), KinematicBox::point(b, t0 + T),
                                                              c, 3, 1e-6);
        ASSERT_LE(bound, cost) << "case " << i;
        worstRatio = std::max(worstRatio, bound / cost);
        loosest = std::min(loosest, bound / cost);
        if (i % 10 == 0)
        {
            ASSERT_LE(bound, quadratureCost(a, b, T, c) * (1 + 1e-9)) << "case " << i;
        }
    }
    EXPECT_GT(loosest, 1 - 1e-6);
    std::cout << "[ stats    ] bound / cost of point pairs in [" << loosest << ", " << worstRatio << "]" << std::endl;
}

TEST(MinimumJerkCostBound, NeverAboveTheCostOfAnyPairOfStatesInTheBoxes)
{
    // 2000 random box pairs of sizes from 0.01 to 3, 50 pairs of points in each (corners included): the bound of
    // the boxes is below every pair's cost; and it is positive for most small boxes (it says something).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int positive = 0, small = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const EndStateConstraint c = allConstraints[i % 7];
        const double size = std::pow(10.0, -2 + 2.5 * u(rng));
        const KinematicBox from = randomBox(rng, size, 0.0, size * u(rng));
        const KinematicBox to = randomBox(rng, size, 0.1 + 3 * u(rng), size * u(rng));
        const unsigned int dimension = 1 + i % 3;
        const double bound = MinimumJerkCostBound::lowerBound(from, to, c, dimension, 1e-6);
        Eigen::Vector3d mask = Eigen::Vector3d::Zero();
        mask.head(dimension).setOnes();
        for (int k = 0; k < 50; ++k)
        {
            double ta, tb;
            KinematicState a = pointIn(rng, from, ta), b = pointIn(rng, to, tb);
            for (Vector3 *v : {&a.position, &a.velocity, &a.acceleration, &b.position, &b.velocity, &b.acceleration})
                *v = v->cwiseProduct(mask);
            if (!(tb - ta > 1e-6))
                continue;
            const double cost = MinimumJerkPrimitive::cost(a, b, tb - ta, c);
            ASSERT_LE(bound, cost) << "box pair " << i << ", pair " << k;
        }
        if (size < 0.1)
        {
            ++small;
            positive += bound > 0.0;
        }
    }
    EXPECT_GT(positive, small * 9 / 10);
}

TEST(MinimumJerkCostBound, DegenerateAndEdgeCases)
{
    // free flight (cost 0 up to rounding): the bound stays at or below the computed cost; no duration above the
    // minimum: infinity; an empty box: infinity
    std::mt19937_64 rng(3);
    for (int i = 0; i < 10000; ++i)
    {
        const KinematicState a = randomState(rng, 100);
        const double T = std::pow(10.0, -5 + 7 * std::uniform_real_distribution<double>(0, 1)(rng));
        KinematicState b{a.position + T * (a.velocity + T * a.acceleration / 2), a.velocity + T * a.acceleration,
                         a.acceleration};
        for (const EndStateConstraint c : allConstraints)
            ASSERT_LE(MinimumJerkCostBound::lowerBound(KinematicBox::point(a, 1.0), KinematicBox::point(b, 1.0 + T),
                                                       c, 3, 1e-6),
                      MinimumJerkPrimitive::cost(a, b, T, c))
                << "case " << i;
    }
    const KinematicState s;
    EXPECT_EQ(MinimumJerkCostBound::lowerBound(KinematicBox::point(s, 1.0), KinematicBox::point(s, 1.0), 
                                               EndStateConstraint::Position, 3, 1e-6),
              std::numeric_limits<double>::infinity());
    EXPECT_EQ(MinimumJerkCostBound::lowerBound(KinematicBox{}, KinematicBox::point(s, 1.0),
                                               EndStateConstraint::Position, 3, 1e-6),
              std::numeric_limits<double>::infinity());
}

TEST(ReachabilityTest, NeverRejectsAPrimitiveThatKeepsTheBounds)
{
    // 2 x 10^4 random primitives (every constraint with a fixed position, 3D), their velocity, acceleration and jerk
    // sampled at 2001 times: when every sample keeps the bounds with a margin of 1e-6, the test passes the end
    // states; and it rejects a good share of the others (it is worth running)
    std::mt19937_64 rng(5);
    const Eigen::Vector3d plo(-3, -4, -5), phi(5, 4, 3), vlo(-3, -2, -4), vhi(3, 4, 2), alo(-5, -6, -4),
        ahi(5, 4, 7), jlo(-30, -20, -50), jhi(40, 20, 10);
    const cirrt::ReachabilityTest test(3, {plo, vlo, alo}, {phi, vhi, ahi}, jlo, jhi);
    int keeping = 0, rejected = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const EndStateConstraint c = allConstraints[i % 4];
        std::uniform_real_distribution<double> u(0.0, 1.0);
        KinematicState a, b;
        for (int k = 0; k < 3; ++k)
        {
            a.velocity[k] = vlo[k] + u(rng) * (vhi[k] - vlo[k]);
            a.acceleration[k] = alo[k] + u(rng) * (ahi[k] - alo[k]);
            b.velocity[k] = vlo[k] + u(rng) * (vhi[k] - vlo[k]);
            b.acceleration[k] = alo[k] + u(rng) * (ahi[k] - alo[k]);
        }
        a.position = cirrt_test::uniformVector(rng, 1);
        const double T = 0.05 + 3 * u(rng);
        b.position = a.position + T * (a.velocity + b.velocity) / 2 + cirrt_test::uniformVector(rng, 0.5 * T);
        const MinimumJerkPrimitive p(a.position, a.velocity, a.acceleration, b.position, b.velocity, b.acceleration,
                                     T, c);
        bool keeps = true;
        for (int k = 0; k <= 2000 && keeps; ++k)
        {
            const double t = T * k / 2000;
            const Vector3 x = p.position(t), v = p.velocity(t), acc = p.acceleration(t), j = p.jerk(t);
            for (int d = 0; d < 3; ++d)
                keeps = keeps && x[d] >= plo[d] + 1e-6 && x[d] <= phi[d] - 1e-6 && v[d] >= vlo[d] + 1e-6 &&
                        v[d] <= vhi[d] - 1e-6 && acc[d] >= alo[d] + 1e-6 && acc[d] <= ahi[d] - 1e-6 &&
                        j[d] >= jlo[d] + 1e-6 && j[d] <= jhi[d] - 1e-6;
        }
        const bool passes = test.reachable(a, b, T, c);
        if (keeps)
        {
            ++keeping;
            ASSERT_TRUE(passes) << "case " << i;
        }
        else
            rejected += !passes;
    }
    EXPECT_GT(keeping, 100);
    EXPECT_GT(rejected, 2000);
    std::cout << "[ stats    ] " << keeping << " primitives keep the bounds; the test rejects " << rejected
              << " of the " << 20000 - keeping << " others" << std::endl;
}

TEST(ReachabilityTest, BoxVersionHoldsForEveryReachablePair)
{
    // whenever one pair of states in the boxes passes the test, the box test is true; and it is false for some box
    // pairs (it prunes)
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const cirrt::ReachabilityTest test(3, {{-5, -5, -5}, {-3, -2, -4}, {-5, -6, -4}}, {{5, 5, 5}, {3, 4, 2}, {5, 4, 7}},
                                       {-3, -2, -5}, {4, 2, 1});
    int rejected = 0, reachablePairs = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const EndStateConstraint c = allConstraints[i % 7];
        const double size = std::pow(10.0, -2 + 2 * u(rng));
        const KinematicBox from = randomBox(rng, size, 0.0, size * u(rng));
        const KinematicBox to = randomBox(rng, size, 0.1 + 3 * u(rng), size * u(rng));
        const bool box = test.reachable(from, to, c, 1e-6);
        rejected += !box;
        for (int k = 0; k < 50; ++k)
        {
            double ta, tb;
            const KinematicState a = pointIn(rng, from, ta), b = pointIn(rng, to, tb);
            if (tb - ta > 1e-6 && test.reachable(a, b, tb - ta, c))
            {
                ++reachablePairs;
                ASSERT_TRUE(box) << "box pair " << i;
            }
        }
    }
    EXPECT_GT(rejected, 300);
    EXPECT_GT(reachablePairs, 1000);
}

namespace
{
    /** Every entry's candidate by brute force, in the order NeighbourIndex must return them. */
    struct Brute
    {
        std::uint32_t id;
        double time, cost;
        KinematicState departure, arrival;
        EndStateConstraint constraint;
    };

    std::vector<std::pair<std::uint32_t, double>> sortedParents(const std::vector<Brute> &entries,
                                                                const KinematicState &to, double time,
                                                                EndStateConstraint c, bool pathCost, double threshold)
    {
        std::vector<std::tuple<double, std::uint32_t, double>> all;
        for (const Brute &e : entries)
        {
            const double T = time - e.time;
            if (e.constraint != EndStateConstraint::PositionVelocityAcceleration || !(T > 1e-6))
                continue;
            const double cost = MinimumJerkPrimitive::cost(e.departure, to, T, c);
            if (e.cost + cost < threshold)
                all.emplace_back(pathCost ? e.cost + cost : cost, e.id, cost);
        }
        std::sort(all.begin(), all.end());
        std::vector<std::pair<std::uint32_t, double>> out;
        for (const auto &a : all)
            out.emplace_back(std::get<1>(a), std::get<2>(a));
        return out;
    }
}  // namespace

TEST(NeighbourIndex, ReturnsEveryCandidateInTheOrderOfSortingThemAll)
{
    // 3000 random entries (a tenth of them leaves with a free end) in 2D and 3D, 200 queries each: the parents in
    // increasing primitive and path cost, and under a threshold, and the children, are exactly those of sorting the
    // filtered entries by (key, id); after lowering random costs too. Ties (entries that are copies) by id.
    for (const unsigned int dimension : {2u, 3u})
    {
        std::mt19937_64 rng(dimension);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        cirrt::NeighbourIndex index(dimension, 1e-6);
        std::vector<Brute> entries;
        Eigen::Vector3d mask = Eigen::Vector3d::Zero();
        mask.head(dimension).setOnes();
        for (std::uint32_t id = 0; id < 3000; ++id)
        {
            Brute e;
            e.id = id;
            if (id > 0 && u(rng) < 0.05)
            {
                e = entries[static_cast<std::size_t>(u(rng) * id)];  // a copy: ties
                e.id = id;
            }
            else
            {
                e.time = 5 * u(rng);
                e.cost = 100 * u(rng);
                e.arrival = randomState(rng, 3);
                e.departure = u(rng) < 0.5 ? e.arrival : randomState(rng, 3);
                e.departure.position = e.arrival.position;
                for (KinematicState *s : {&e.arrival, &e.departure})
                    for (Vector3 *v : {&s->position, &s->velocity, &s->acceleration})
                        *v = v->cwiseProduct(mask);
                e.constraint = u(rng) < 0.1 ? EndStateConstraint::Position
                                            : EndStateConstraint::PositionVelocityAcceleration;
            }
            entries.push_back(e);
            index.add(id, e.time, e.departure, e.arrival, e.cost, e.constraint);
        }
        cirrt::NeighbourIndex::Search search;
        std::uint64_t costs = 0, brute = 0;
        for (int q = 0; q < 200; ++q)
        {
            if (q == 100)
                for (int k = 0; k < 500; ++k)
                {
                    Brute &e = entries[static_cast<std::size_t>(u(rng) * entries.size())];
                    e.cost *= u(rng);
                    index.setCost(e.id, e.cost);
                }
            KinematicState x = randomState(rng, 3);
            for (Vector3 *v : {&x.position, &x.velocity, &x.acceleration})
                *v = v->cwiseProduct(mask);
            const double time = 5 * u(rng);
            const EndStateConstraint c = q % 3 == 0 ? EndStateConstraint::Position
                                                    : EndStateConstraint::PositionVelocityAcceleration;
            for (const bool pathCost : {false, true})
                for (const double threshold : {std::numeric_limits<double>::infinity(), 60.0})
                {
                    const auto expected = sortedParents(entries, x, time, c, pathCost, threshold);
                    index.beginParents(search, x, time, c, pathCost, false);
                    std::vector<std::pair<std::uint32_t, double>> got;
                    cirrt::NeighbourIndex::Candidate cand;
                    // the first 40 (what a planner takes): the whole order is checked for some queries
                    const std::size_t want = q % 20 == 0 ? expected.size() : std::min<std::size_t>(40, expected.size());
                    while (got.size() < want && index.next(search, cand, threshold))
                        got.emplace_back(cand.id, cand.primitiveCost);
                    ASSERT_EQ(got.size(), want) << "query " << q;
                    for (std::size_t k = 0; k < want; ++k)
                    {
                        ASSERT_EQ(got[k].first, expected[k].first) << "query " << q << ", candidate " << k;
                        ASSERT_EQ(got[k].second, expected[k].second);
                    }
                    if (want < expected.size())
                    {
                        costs += search.getCostCount();
                        brute += entries.size();
                    }
                    if (q % 20 == 0)
                    {
                        EXPECT_FALSE(index.next(search, cand, threshold));
                    }
                }
            // children: all later entries whose path cost the connection lowers, in increasing cost
            const double cost = 30 * u(rng);
            std::vector<std::tuple<double, std::uint32_t>> expected;
            for (const Brute &e : entries)
            {
                const double T = e.time - time;
                if (!(T > 1e-6))
                    continue;
                const double c2 = MinimumJerkPrimitive::cost(x, e.arrival, T, e.constraint);
                if (cost + c2 < e.cost)
                    expected.emplace_back(c2, e.id);
            }
            std::sort(expected.begin(), expected.end());
            index.beginChildren(search, x, time, cost);
            cirrt::NeighbourIndex::Candidate cand;
            std::size_t k = 0;
            while (index.next(search, cand))
            {
                ASSERT_LT(k, expected.size());
                ASSERT_EQ(cand.id, std::get<1>(expected[k])) << "query " << q << ", child " << k;
                ASSERT_EQ(cand.primitiveCost, std::get<0>(expected[k]));
                ++k;
            }
            ASSERT_EQ(k, expected.size());
        }
        std::cout << "[ stats    ] " << dimension << "D, 3000 entries: a search for the first 40 parents costs "
                  << static_cast<double>(costs) / static_cast<double>(brute) << " of the entries" << std::endl;
    }
}

namespace
{
    /** CIRRTstar with its tree readable, for comparing two runs node by node. */
    class InspectedPlanner : public cirrt::CIRRTstar
    {
    public:
        using cirrt::CIRRTstar::CIRRTstar;

        struct NodeRecord
        {
            double time, cost, edgeCost;
            KinematicState state;
            long parent;
            bool collision, goal;
        };

        /** Whether the searches run on the index, holding every node (else on linear scans). */
        bool indexed() const
        {
            return indexed_ && searches_->size() == nodes_.size();
        }

        std::vector<NodeRecord> tree() const
        {
            std::vector<NodeRecord> out;
            for (const Node &n : nodes_)
                out.push_back({n.time, n.cost, n.edgeCost, n.state,
                               n.parent == nullptr ? -1L : static_cast<long>(n.parent->id), n.collision, n.goal});
            return out;
        }
    };

    std::string config(const std::string &name)
    {
        return (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / name).string();
    }

    std::vector<InspectedPlanner::NodeRecord> plan(const cirrt::Problem &problem, bool index, bool prescreen,
                                                   std::uint_fast32_t seed, std::uint64_t iterations,
                                                   double &bestTime, unsigned int indexFrom = 0,
                                                   bool *indexed = nullptr)
    {
        cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, problem.planners.front());
        auto planner = std::make_shared<InspectedPlanner>(setup.si);
        std::map<std::string, std::string> params;
        setup.planner->params().getParams(params);
        planner->params().setParams(params);
        planner->setProblemDefinition(setup.pdef);
        planner->setNeighbourIndex(index);
        planner->setNeighbourIndexMinNodes(indexFrom);
        planner->setPrescreen(prescreen);
        planner->setRestartAfter(0);  // (a restart leaves a tree of the best trajectory only: less to compare)
        planner->setSeed(seed);
        planner->setup();
        planner->solve(ompl::base::PlannerTerminationCondition(
            [&] { return planner->getIterationCount() >= iterations; }));
        bestTime = planner->getBestTime();
        if (indexed != nullptr)
            *indexed = planner->indexed();
        return planner->tree();
    }
}  // namespace

TEST(NeighbourIndex, CIRRTstarBuildsTheSameTreeAsWithLinearScans)
{
    // five seeds of each benchmark problem (2D tunnel, forest, 3D corridor, the HySST problem with its goal region
    // and jerk box), pre-screen on and off, a fixed number of iterations: every node's state, time, parent and
    // cost, and the best trajectory time, are the same to the last bit
    const std::vector<std::pair<std::string, std::uint64_t>> problems = {
        {"tunnel.cfg", 1500}, {"forest.cfg", 1000}, {"corridor3d.cfg", 1000}, {"hysst_tunnel.cfg", 1500}};
    for (const auto &[name, iterations] : problems)
    {
        const cirrt::Problem problem = cirrt::loadProblem(config(name));
        for (const bool prescreen : {true, false})
            for (std::uint_fast32_t seed = 1; seed <= 5; ++seed)
            {
                if (!prescreen && seed > 2)
                    continue;  // (without the pre-screen every candidate is checked: slow)
                double linearBest, indexBest;
                const auto linear = plan(problem, false, prescreen, seed, iterations, linearBest);
                const auto indexed = plan(problem, true, prescreen, seed, iterations, indexBest);
                const std::string where = name + " prescreen " + std::to_string(prescreen) + " seed " +
                                          std::to_string(seed);
                ASSERT_EQ(linear.size(), indexed.size()) << where;
                ASSERT_GT(linear.size(), 20u) << where;
                for (std::size_t i = 0; i < linear.size(); ++i)
                {
                    const auto &a = linear[i], &b = indexed[i];
                    ASSERT_EQ(a.parent, b.parent) << where << ", node " << i;
                    ASSERT_EQ(a.time, b.time) << where << ", node " << i;
                    ASSERT_EQ(a.cost, b.cost) << where << ", node " << i;
                    ASSERT_EQ(a.edgeCost, b.edgeCost) << where << ", node " << i;
                    ASSERT_EQ(a.state.position, b.state.position) << where << ", node " << i;
                    ASSERT_EQ(a.state.velocity, b.state.velocity) << where << ", node " << i;
                    ASSERT_EQ(a.state.acceleration, b.state.acceleration) << where << ", node " << i;
                    ASSERT_EQ(a.collision, b.collision) << where << ", node " << i;
                    ASSERT_EQ(a.goal, b.goal) << where << ", node " << i;
                }
                EXPECT_EQ(linearBest, indexBest) << where;
                if (seed == 1 && prescreen)
                {
                    // the default: linear scans first, the index (built from every node) once the tree is large
                    double switchedBest;
                    bool indexed = false;
                    // from half the tree's final size on
                    const auto from = static_cast<unsigned int>(linear.size() / 2);
                    const auto switched =
                        plan(problem, true, prescreen, seed, iterations, switchedBest, from, &indexed);
                    // (the index served the searches from then on: the tree grew past it, and the index holds every
                    // node at the end; the run with neighbour_index off never builds one)
                    ASSERT_GT(switched.size(), from) << where;
                    EXPECT_TRUE(indexed) << where;
                    bool linearIndexed = true;
                    plan(problem, false, prescreen, seed, 50, switchedBest, 0, &linearIndexed);
                    EXPECT_FALSE(linearIndexed) << where;
                    ASSERT_EQ(switched.size(), linear.size()) << where;
                    for (std::size_t i = 0; i < linear.size(); ++i)
                    {
                        ASSERT_EQ(switched[i].parent, linear[i].parent) << where << ", node " << i;
                        ASSERT_EQ(switched[i].cost, linear[i].cost) << where << ", node " << i;
                        ASSERT_EQ(switched[i].state.position, linear[i].state.position) << where << ", node " << i;
                    }
                }
                std::cout << "[ stats    ] " << where << ": " << linear.size() << " nodes, best " << linearBest
                          << std::endl;
            }
    }
}
