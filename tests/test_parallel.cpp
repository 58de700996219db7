// Tests of CIRRTstar's threads (setThreads()) and of the schedule they run on (ThreadTeam): the same plan for a
// seed and an iteration budget whatever the scheduling, the budget split exactly, every tree in getPlannerData(),
// the best of every tree kept, the termination condition evaluated in the calling thread only and no thread left
// after solve(), a worker's exception rethrown, the parameters. Every planner run is bounded by iterations (or by
// a condition that counts its own evaluations), never by wall time. ThreadSanitizer runs these tests (the tsan
// preset, label "parallel").
#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/planners/ThreadTeam.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Exception.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

using cirrt::CIRRTstar;

namespace
{
    /** The threads of this process (/proc/self/status), to see that none outlives solve(). (A thread started and
        joined first: ThreadSanitizer's runtime starts a thread of its own with the first one.) */
    int processThreads()
    {
        static const bool settled = [] {
            std::thread([] {}).join();
            return true;
        }();
        (void)settled;
        std::ifstream status("/proc/self/status");
        std::string key;
        while (status >> key)
        {
            if (key == "Threads:")
            {
                int n = 0;
                status >> n;
                return n;
            }
            status.ignore(1 << 20, '\n');
        }
        return -1;
    }

    /** Whether the process is back to \e threads threads (a joined thread may leave the count a moment later). */
    bool backTo(int threads)
    {
        for (int k = 0; k < 2000 && processThreads() != threads; ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return processThreads() == threads;
    }

    /** A benchmark problem with its cirrtstar entry and \e parameters set. */
    cirrt::PlannerSetup setupFor(const std::string &config,
                                 const std::vector<std::pair<std::string, std::string>> &parameters)
    {
        const cirrt::Problem problem = cirrt::loadProblem(
            (std::filesystem::path(__FILE__).parent_path() / ".." / "benchmark_configs" / (config + ".cfg")).string());
        cirrt::PlannerEntry entry = cirrt::findPlannerEntry(problem, "cirrtstar");
        for (const auto &[name, value] : parameters)
            cirrt::setPlannerParameter(entry, name, value);
        return cirrt::makePlannerSetup(problem, entry);
    }

    CIRRTstar &ours(const cirrt::PlannerSetup &s)
    {
        return *dynamic_cast<CIRRTstar *>(s.planner.get());
    }

    /** What a run leaves: the best time, the counts, the trajectory's waypoints and the tree's vertex times. */
    struct Outcome
    {
        double best{0.0};
        std::uint64_t iterations{0}, checks{0};
        std::size_t nodes{0}, collisionNodes{0};
        std::vector<double> waypoints;
        std::multiset<double> vertexTimes;
        unsigned int startVertices{0}, vertices{0};

        bool operator==(const Outcome &o) const
        {
            return best == o.best && iterations == o.iterations && checks == o.checks && nodes == o.nodes &&
                   collisionNodes == o.collisionNodes && waypoints == o.waypoints && vertexTimes == o.vertexTimes;
        }
    };

    Outcome run(const std::string &config, unsigned int threads, unsigned int exchange, std::uint64_t iterations,
                std::uint_fast32_t seed)
    {
        const cirrt::PlannerSetup s =
            setupFor(config, {{"threads", std::to_string(threads)}, {"exchange_iterations", std::to_string(exchange)}});
        CIRRTstar &p = ours(s);
        p.setSeed(seed);
        p.setMaxIterations(iterations);
        p.solve(ompl::base::plannerNonTerminatingCondition());
        Outcome o;
        o.best = p.getBestTime();
        o.iterations = p.getIterationCount();
        o.checks = p.getCollisionCheckCount();
        o.nodes = p.getNodeCount();
        o.collisionNodes = p.getCollisionNodeCount();
        if (const auto t = p.getBestTrajectory())
            for (const auto &segment : t->getSegments())
            {
                o.waypoints.push_back(segment.t0);
                for (int i = 0; i < 3; ++i)
                    o.waypoints.push_back(segment.primitive.position(segment.primitive.getDuration())[i]);
            }
        ompl::base::PlannerData data(s.si);
        p.getPlannerData(data);
        o.startVertices = data.numStartVertices();
        o.vertices = data.numVertices();
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            o.vertexTimes.insert(
                data.getVertex(i).getState()->as<cirrt::MulticopterStateSpace::StateType>()->getTime());
        return o;
    }
}  // namespace

TEST(ThreadTeam, RoundsInLockstepWithTheExchangeBetween)
{
    // every worker counts its rounds; each exchange must see every worker at the same round, then the run ends
    // after the tenth
    constexpr unsigned int workers = 3;
    std::vector<int> rounds(workers, 0);
    std::vector<std::thread::id> ids(workers);
    int exchanges = 0;
    bool lockstep = true;
    cirrt::ThreadTeam team(workers);
    const bool stopped = team.run(
        ompl::base::plannerNonTerminatingCondition(),
        [&](unsigned int i, const ompl::base::PlannerTerminationCondition &) {
            ++rounds[i];
            ids[i] = std::this_thread::get_id();
        },
        [&] {
            ++exchanges;
            for (unsigned int i = 0; i < workers; ++i)
                lockstep = lockstep && rounds[i] == exchanges;
            return exchanges < 10;
        });
    EXPECT_FALSE(stopped);
    EXPECT_TRUE(lockstep);
    EXPECT_EQ(exchanges, 10);
    EXPECT_EQ(team.getRounds(), 10u);
    for (unsigned int i = 0; i < workers; ++i)
    {
        EXPECT_EQ(rounds[i], 10);
        EXPECT_NE(ids[i], std::this_thread::get_id());  // (the caller only watches the condition)
        for (unsigned int j = 0; j < i; ++j)
            EXPECT_NE(ids[i], ids[j]);
    }
    EXPECT_THROW(cirrt::ThreadTeam(0), ompl::Exception);
}

TEST(ThreadTeam, TheCallersConditionStopsTheWorkersFromTheCallersThread)
{
    // the condition turns true at its 5th evaluation; it must only be evaluated in this thread, and the workers
    // (which would run forever) must see their own condition turn true and return
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> evaluations{0};
    std::atomic<bool> elsewhere{false};
    const int before = processThreads();
    cirrt::ThreadTeam team(2);
    const bool stopped = team.run(
        ompl::base::PlannerTerminationCondition([&] {
            elsewhere = elsewhere || std::this_thread::get_id() != caller;
            return ++evaluations >= 5;
        }),
        [&](unsigned int, const ompl::base::PlannerTerminationCondition &stop) {
            while (!stop())
                std::this_thread::yield();
        },
        [] { return true; });
    EXPECT_TRUE(stopped);
    EXPECT_EQ(evaluations.load(), 5);
    EXPECT_FALSE(elsewhere.load());
    EXPECT_TRUE(backTo(before));
}

TEST(ThreadTeam, AWorkersExceptionStopsTheOthersAndReachesTheCaller)
{
    const int before = processThreads();
    cirrt::ThreadTeam team(3);
    std::atomic<bool> othersStopped{true};
    try
    {
        team.run(
            ompl::base::plannerNonTerminatingCondition(),
            [&](unsigned int i, const ompl::base::PlannerTerminationCondition &stop) {
                if (i == 1)
                    throw std::runtime_error("worker 1 failed");
                while (!stop())  // (only the exception can end these rounds)
                    std::this_thread::yield();
            },
            [] { return true; });
        ADD_FAILURE() << "no exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_STREQ(e.what(), "worker 1 failed");
    }
    EXPECT_TRUE(backTo(before));
}

TEST(Parallel, SeedAndIterationsGiveTheSamePlanOnEveryRun)
{
    // independent trees (the default) and trees that exchange their best every 50 iterations: two runs each, the
    // same to the last bit, the budget exactly spent (counted over the threads), and the other scheme another plan
    for (const unsigned int exchange : {0u, 50u})
    {
        SCOPED_TRACE("exchange_iterations " + std::to_string(exchange));
        const Outcome a = run("tunnel", 2, exchange, 900, 11);
        const Outcome b = run("tunnel", 2, exchange, 900, 11);
        EXPECT_TRUE(a == b);
        EXPECT_EQ(a.iterations, 900u);
        EXPECT_TRUE(std::isfinite(a.best));
        EXPECT_EQ(a.startVertices, 2u);  // (one tree per thread)
        EXPECT_FALSE(a == run("tunnel", 2, exchange, 900, 12));
    }
    EXPECT_FALSE(run("tunnel", 2, 0, 900, 11) == run("tunnel", 2, 50, 900, 11));
}

TEST(Parallel, TheTreesOfEveryThreadAndTheBestOfThem)
{
    // 3 threads (more than this machine's cores): getPlannerData() holds three trees (their nodes, a post-collision
    // vertex per collision node), the counts are the sums, and the best trajectory is the earliest goal vertex of
    // any tree, checked as a trajectory
    const cirrt::PlannerSetup s = setupFor("gap", {{"threads", "3"}});
    CIRRTstar &p = ours(s);
    p.setSeed(5);
    p.setMaxIterations(1200);
    ASSERT_EQ(p.solve(ompl::base::plannerNonTerminatingCondition()), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(s.si);
    p.getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 3u);
    EXPECT_EQ(data.numVertices(), p.getNodeCount() + p.getCollisionNodeCount());
    EXPECT_EQ(data.properties["threads INTEGER"], "3");
    EXPECT_EQ(data.properties["iterations INTEGER"], "1200");
    EXPECT_EQ(p.getIterationCount(), 1200u);
    const double start = data.getStartVertex(0).getState()->as<cirrt::MulticopterStateSpace::StateType>()->getTime();
    double earliest = std::numeric_limits<double>::infinity();
    for (unsigned int i = 0; i < data.numGoalVertices(); ++i)
        earliest = std::min(earliest,
                            data.getGoalVertex(i).getState()->as<cirrt::MulticopterStateSpace::StateType>()->getTime() -
                                start);
    EXPECT_EQ(p.getBestTime(), earliest);
    const auto best = p.getBestTrajectory();
    ASSERT_TRUE(best);
    EXPECT_NEAR(best->getDuration(), earliest, 1e-9);
    EXPECT_TRUE(best->check());
    // the problem definition holds it (the only solution)
    ASSERT_EQ(s.pdef->getSolutions().size(), 1u);
    EXPECT_NEAR(s.pdef->getSolutions()[0].cost_.value(), earliest, 1e-12);
    // a second solve() goes on with the same trees (the budget is per solve())
    p.setMaxIterations(300);
    p.solve(ompl::base::plannerNonTerminatingCondition());
    EXPECT_EQ(p.getIterationCount(), 1500u);
    EXPECT_LE(p.getBestTime(), earliest);
    // clear() drops every tree
    p.clear();
    EXPECT_EQ(p.getNodeCount(), 0u);
    EXPECT_EQ(p.getIterationCount(), 0u);
}

TEST(Parallel, TheConditionStopsEveryThreadAndIsEvaluatedInTheCallersThreadOnly)
{
    const cirrt::PlannerSetup s = setupFor("tunnel", {{"threads", "2"}});
    CIRRTstar &p = ours(s);
    p.setSeed(3);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> evaluations{0};
    std::atomic<bool> elsewhere{false};
    const int before = processThreads();
    // true from the 50th evaluation (each a millisecond apart or more) once the threads have done 20 iterations
    // (the counts are readable from this thread while they plan): no iteration limit otherwise; it must not be
    // evaluated again once true
    std::atomic<int> afterTrue{0};
    p.solve(ompl::base::PlannerTerminationCondition([&] {
        elsewhere = elsewhere || std::this_thread::get_id() != caller;
        const bool done = ++evaluations >= 50 && p.getIterationCount() >= 20;
        afterTrue += done ? 1 : 0;
        return done;
    }));
    EXPECT_GE(evaluations.load(), 50);
    EXPECT_EQ(afterTrue.load(), 1);
    EXPECT_FALSE(elsewhere.load());
    EXPECT_TRUE(backTo(before));
    EXPECT_GE(p.getIterationCount(), 20u);
}

namespace
{
    /** The space's own validity checker, but the n-th call (from any thread) throws. */
    class FailingChecker : public ompl::base::StateValidityChecker
    {
    public:
        FailingChecker(const ompl::base::SpaceInformationPtr &si, ompl::base::StateValidityCheckerPtr inner, int n)
          : ompl::base::StateValidityChecker(si), inner_(std::move(inner)), left_(n)
        {
        }
        bool isValid(const ompl::base::State *state) const override
        {
            if (--left_ == 0)
                throw std::runtime_error("the validity checker failed");
            return inner_->isValid(state);
        }

    private:
        ompl::base::StateValidityCheckerPtr inner_;
        mutable std::atomic<int> left_;
    };
}  // namespace

TEST(Parallel, AnExceptionInAThreadReachesTheCaller)
{
    const cirrt::PlannerSetup s = setupFor("tunnel", {{"threads", "2"}});
    CIRRTstar &p = ours(s);
    p.setSeed(3);
    p.setMaxIterations(100000);
    const int before = processThreads();
    s.si->setStateValidityChecker(std::make_shared<FailingChecker>(s.si, s.si->getStateValidityChecker(), 300));
    EXPECT_THROW(
        {
            try
            {
                p.solve(ompl::base::plannerNonTerminatingCondition());
            }
            catch (const std::runtime_error &e)
            {
                EXPECT_STREQ(e.what(), "the validity checker failed");
                throw;
            }
        },
        std::runtime_error);
    EXPECT_TRUE(backTo(before));
}

TEST(Parallel, ParametersAndTheThreadsOfTheOthers)
{
    const cirrt::PlannerSetup s = setupFor("tunnel", {});
    CIRRTstar &p = ours(s);
    EXPECT_EQ(p.getThreads(), 1u);  // OMPL's default: one thread
    EXPECT_EQ(p.getExchangeIterations(), 0u);
    EXPECT_TRUE(p.params().setParam("threads", "0"));
    EXPECT_EQ(p.getThreadCount(), std::max(1u, std::thread::hardware_concurrency()));
    EXPECT_TRUE(p.params().setParam("threads", "4"));
    EXPECT_EQ(p.getThreadCount(), 4u);
    EXPECT_FALSE(p.params().setParam("threads", "2000"));
    EXPECT_EQ(p.getThreads(), 4u);
    EXPECT_TRUE(p.params().setParam("exchange_iterations", "100"));
    EXPECT_FALSE(p.params().setParam("exchange_iterations", "20000000"));
    EXPECT_EQ(p.getExchangeIterations(), 100u);
}

namespace
{
    /** The planner with its other threads' planners in view. */
    class Exposed : public CIRRTstar
    {
    public:
        using CIRRTstar::CIRRTstar;
        using CIRRTstar::team_;
    };
}  // namespace

TEST(Parallel, EveryThreadPlansWithThisPlannersParameters)
{
    const cirrt::PlannerSetup s = setupFor("hysst_tunnel", {});
    Exposed p(s.si);
    p.setProblemDefinition(s.pdef);
    // every parameter away from its default (and the derived defaults set), then 3 threads
    const std::map<std::string, std::string> values{
        {"goal_bias", "0.1"},          {"time_horizon", "9"},          {"propagation_path_bias", "0.3"},
        {"prescreen", "0"},            {"free_end_fraction", "0.4"},   {"propagation_fraction", "0.6"},
        {"neighbour_index", "0"},      {"neighbour_index_min_nodes", "3000"}, {"contact_time_tolerance", "0.002"},
        {"informed_fraction", "0.7"},  {"collision_node_fraction", "0.4"}, {"restart_after", "0"},
        {"pruning", "0"},              {"arrival_search", "0"},        {"refinement_share", "0"},
        {"exchange_iterations", "40"}, {"collision_inclusive", "0"},   {"threads", "3"},
        {"min_normal_speed", "0.7"},   {"goalward_collision_nodes", "0"}};
    for (const auto &[name, value] : values)
        ASSERT_TRUE(p.params().setParam(name, value)) << name;
    p.setSeed(2);
    const auto compare = [&p] {
        std::map<std::string, std::string> mine;
        p.params().getParams(mine);
        for (const auto &w : p.team_.others())
        {
            std::map<std::string, std::string> theirs;
            w->params().getParams(theirs);
            EXPECT_EQ(theirs.size(), mine.size());
            for (const auto &[name, value] : mine)
            {
                if (name == "threads")
                    continue;
                EXPECT_EQ(theirs[name], value) << name;
            }
            EXPECT_EQ(theirs["threads"], "1");  // (each is one thread)
        }
        return mine.size();
    };
    p.setMaxIterations(150);
    p.solve(ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(p.team_.others().size(), 2u);
    EXPECT_EQ(compare(), values.size() + 1);  // (and "paper", which follows from the others)
    for (const auto &w : p.team_.others())
        EXPECT_EQ(w->getCollisionNodeCount(), 0u);  // (collision-exclusive trees; restarts and refinement off)
    // changed between two solve() calls, they reach the others too: collision-inclusive trees then make collision
    // nodes (collision_inclusive through setup(), which builds the bounds on time for it)
    ASSERT_TRUE(p.params().setParam("collision_inclusive", "1"));
    ASSERT_TRUE(p.params().setParam("goal_bias", "0.2"));
    ASSERT_TRUE(p.params().setParam("threads", "2"));
    p.setMaxIterations(1000);
    p.solve(ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(p.team_.others().size(), 1u);
    compare();
    EXPECT_GT(p.team_.others()[0]->getCollisionNodeCount(), 0u);
    EXPECT_EQ(p.getIterationCount(), 150u - 50u + 1000u);  // (the third thread's 50 went with its tree)
}

TEST(Parallel, EveryParameterOfTheTableReachesEveryThread)
{
    // every parameter of CIRRTstarSettings' table (a new one included) set away from its value, generically: a flag
    // flipped, a number to the middle of its range; the other threads' planners then have this planner's settings,
    // as one value (each planner one thread, the budget split by the lead)
    const cirrt::PlannerSetup s = setupFor("tunnel", {});
    Exposed p(s.si);
    p.setProblemDefinition(s.pdef);
    std::size_t changed = 0;
    for (const cirrt::CIRRTstarSettings::Parameter &parameter : cirrt::CIRRTstarSettings::parameters())
    {
        if (std::string(parameter.name) == "threads")
            continue;
        const std::string range = p.params()[parameter.name].getRangeSuggestion();
        const std::string before = p.params()[parameter.name].getValue();
        const double middle = parameter.low + 0.3 * (parameter.high - parameter.low);  // (no default is there)
        using Settings = cirrt::CIRRTstarSettings;
        const bool integer = std::holds_alternative<unsigned int Settings::*>(parameter.field) ||
                             std::holds_alternative<std::optional<unsigned int> Settings::*>(parameter.field);
        const std::string value = range == "0,1" ? (before == "1" ? "0" : "1")
                                  : integer      ? std::to_string(static_cast<unsigned long long>(middle))
                                                 : cirrt::formatNumber(middle);
        ASSERT_TRUE(p.params().setParam(parameter.name, value)) << parameter.name << " = " << value;
        EXPECT_NE(p.params()[parameter.name].getValue(), before) << parameter.name;
        ++changed;
    }
    ASSERT_TRUE(p.params().setParam("threads", "3"));
    p.setSeed(4);
    p.setMaxIterations(60);
    p.solve(ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(p.team_.others().size(), 2u);
    cirrt::CIRRTstarSettings expected = p.getSettings();
    expected.threads = 1;
    expected.maxIterations = 0;
    for (const auto &w : p.team_.others())
    {
        EXPECT_EQ(w->getSettings(), expected);
        EXPECT_EQ(w->getResolvedSettings(), expected.resolved({false, false}));
        for (const cirrt::CIRRTstarSettings::Parameter &parameter : cirrt::CIRRTstarSettings::parameters())
            if (std::string(parameter.name) != "threads")
            {
                EXPECT_EQ(w->params()[parameter.name].getValue(), p.params()[parameter.name].getValue())
                    << parameter.name;
            }
    }
    EXPECT_EQ(changed + 1, cirrt::CIRRTstarSettings::parameters().size());
}

TEST(PlannerTeam, CountsEveryTreeAndPublishesOneSolutionTheEarliest)
{
    // the team's counts against the trees themselves (PlannerData: a vertex per node and one more per collision node,
    // a start vertex per tree), its best time against each tree's, and the one solution it publishes
    const cirrt::PlannerSetup s = setupFor("tunnel", {});
    Exposed p(s.si);
    p.setProblemDefinition(s.pdef);
    p.setThreads(3);
    p.setSeed(6);
    p.setMaxIterations(900);
    p.solve(ompl::base::plannerNonTerminatingCondition());
    const cirrt::PlannerTeam &team = p.team_;
    ASSERT_EQ(team.size(), 3u);
    const cirrt::PlannerCounters c = team.counters();
    EXPECT_EQ(c.iterations, 900u);
    ompl::base::PlannerData data(s.si);
    p.getPlannerData(data);
    EXPECT_EQ(data.numVertices(), c.nodes + c.collisionNodes);
    EXPECT_EQ(data.numStartVertices(), 3u);
    double earliest = std::numeric_limits<double>::infinity();
    std::size_t nodes = 0;
    for (const auto &w : team.others())
    {
        earliest = std::min(earliest, w->getBestTime());
        nodes += w->getNodeCount();
    }
    // (the lead's tree holds the earliest trajectory at the end: copied into it if another tree found it)
    ASSERT_TRUE(std::isfinite(team.bestTime()));
    EXPECT_LE(team.bestTime(), earliest);
    EXPECT_NEAR(team.bestTime(), p.getBestTrajectory()->getDuration(), 1e-9);
    EXPECT_LT(nodes, c.nodes);  // (the lead's tree counts too)
    ASSERT_EQ(s.pdef->getSolutionCount(), 1u);
    EXPECT_NEAR(s.pdef->getSolutions().front().cost_.value(), team.bestTime(), 1e-12);
    // withdrawn, the problem definition holds no solution of this planner
    p.team_.withdraw();
    EXPECT_EQ(s.pdef->getSolutionCount(), 0u);
}

TEST(Parallel, AnyThreadsTrajectoryReachesTheProblemDefinitionAndTheThreshold)
{
    // exactSolnPlannerTerminationCondition (evaluated in this thread) sees the first trajectory of either tree at
    // once, and a cost threshold met by either tree stops both: each well before the budget
    {
        const cirrt::PlannerSetup s = setupFor("tunnel", {{"threads", "2"}});
        CIRRTstar &p = ours(s);
        p.setSeed(8);
        p.setMaxIterations(200000);
        EXPECT_EQ(p.solve(ompl::base::exactSolnPlannerTerminationCondition(s.pdef)),
                  ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_LT(p.getIterationCount(), 20000u);
        ASSERT_EQ(s.pdef->getSolutions().size(), 1u);
    }
    {
        const cirrt::PlannerSetup s = setupFor("tunnel", {{"threads", "2"}});
        auto opt = std::make_shared<cirrt::TrajectoryDurationObjective>(s.si);
        opt->setCostThreshold(ompl::base::Cost(3.6));
        s.pdef->setOptimizationObjective(opt);
        CIRRTstar &p = ours(s);
        p.setSeed(9);
        p.setMaxIterations(200000);
        EXPECT_EQ(p.solve(ompl::base::plannerNonTerminatingCondition()), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_LT(p.getIterationCount(), 20000u);
        EXPECT_LE(p.getBestTime(), 3.6);
        ASSERT_EQ(s.pdef->getSolutions().size(), 1u);
        EXPECT_TRUE(s.pdef->getSolutions()[0].optimized_);
        EXPECT_LE(s.pdef->getSolutions()[0].cost_.value(), 3.6);
    }
}

TEST(Parallel, RunsAfterClearAreNewRunsAndTheSeedRepeatsThem)
{
    // as OMPL's benchmark runs a planner: clear() between runs; each run is another sample (the other threads'
    // generators are drawn from this planner's, which goes on), and the same seed repeats the sequence
    const auto twoRuns = [] {
        const cirrt::PlannerSetup s = setupFor("tunnel", {{"threads", "2"}});
        CIRRTstar &p = ours(s);
        p.setSeed(21);
        p.setMaxIterations(700);
        std::vector<double> bests;
        for (int k = 0; k < 2; ++k)
        {
            p.clear();
            s.pdef->clearSolutionPaths();
            p.solve(ompl::base::plannerNonTerminatingCondition());
            EXPECT_EQ(p.getIterationCount(), 700u);
            bests.push_back(p.getBestTime() + 1e-3 * static_cast<double>(p.getNodeCount()));
        }
        return bests;
    };
    const std::vector<double> a = twoRuns();
    EXPECT_NE(a[0], a[1]);
    EXPECT_EQ(twoRuns(), a);
}
