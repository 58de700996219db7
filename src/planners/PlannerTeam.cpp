// PlannerTeam: the other threads' planners of a CIRRTstar, their rounds and exchanges, and the published solution.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/PlannerTeam.h"

#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/ThreadTeam.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>

#include <algorithm>

cirrt::PlannerTeam::PlannerTeam(CIRRTstar &lead) : lead_(lead)
{
}

cirrt::PlannerTeam::~PlannerTeam() = default;

void cirrt::PlannerTeam::solve(const ompl::base::PlannerTerminationCondition &ptc, unsigned int threads)
{
    sync(threads);
    solveStart_ = counters().iterations;
    std::vector<CIRRTstar *> planners{&lead_};
    for (const std::unique_ptr<CIRRTstar> &p : others_)
        planners.push_back(p.get());
    std::vector<std::uint64_t> quotas;
    satisfied_ = lead_.objectiveSatisfied();
    if (!satisfied_ && nextQuotas(planners.size(), quotas))
    {
        // the caller's condition, or a trajectory of any thread that meets the objective (publish())
        const ompl::base::PlannerTerminationCondition satisfied([this] { return satisfied_.load(); });
        ThreadTeam team(threads);
        team.run(
            ompl::base::plannerOrTerminationCondition(ptc, satisfied),
            [&](unsigned int i, const ompl::base::PlannerTerminationCondition &stop) {
                planners[i]->runIterations(
                    ompl::base::PlannerTerminationCondition([&] { return stop() || satisfied_.load(); }), quotas[i]);
            },
            [&] {
                shareBest(planners, false);
                return !satisfied_ && nextQuotas(planners.size(), quotas);
            });
        OMPL_DEBUG("%s: %u threads, %llu rounds, %.3g s waiting at their ends", lead_.getName().c_str(), threads,
                   static_cast<unsigned long long>(team.getRounds()), team.getWaitTime());
    }
    shareBest(planners, true);  // (the lead's tree holds the earliest trajectory)
}

bool cirrt::PlannerTeam::nextQuotas(std::size_t planners, std::vector<std::uint64_t> &quotas) const
{
    const std::uint64_t limit = lead_.resolved_.maxIterations, exchange = lead_.resolved_.exchangeIterations;
    const std::uint64_t done = counters().iterations - solveStart_;
    const std::uint64_t left = limit == 0 ? std::numeric_limits<std::uint64_t>::max() : limit > done ? limit - done : 0;
    if (left == 0)
        return false;
    const std::uint64_t round = exchange > 0 ? exchange : std::numeric_limits<std::uint64_t>::max() / planners;
    quotas.assign(planners, round);
    if (left / planners < round)
        for (std::size_t i = 0; i < planners; ++i)
            quotas[i] = left / planners + (i < left % planners ? 1 : 0);  // the last round: the rest, in fixed shares
    return true;
}

void cirrt::PlannerTeam::drop()
{
    const std::lock_guard<std::mutex> lock(othersMutex_);
    others_.clear();
}

void cirrt::PlannerTeam::seed(ompl::RNG &rng)
{
    for (const std::unique_ptr<CIRRTstar> &p : others_)
        p->setSeed(static_cast<std::uint_fast32_t>(rng.uniformInt(0, 0x7fffffff)));
}

void cirrt::PlannerTeam::sync(unsigned int threads)
{
    {
        const std::lock_guard<std::mutex> lock(othersMutex_);
        while (others_.size() + 1 > threads)
            others_.pop_back();
        while (others_.size() + 1 < threads)
        {
            auto p = std::make_unique<CIRRTstar>(lead_.si_, lead_.resolved_.collisionInclusive, lead_.getName());
            p->setSeed(static_cast<std::uint_fast32_t>(lead_.rng_.uniformInt(0, 0x7fffffff)));
            p->publisher_ = this;
            others_.push_back(std::move(p));
        }
    }
    const CIRRTstar::Node &root = lead_.nodes_.front();
    for (const std::unique_ptr<CIRRTstar> &p : others_)
    {
        // the lead's settings (each planner is one thread; the budget is the lead's, split in quotas)
        CIRRTstarSettings settings = lead_.settings_;
        settings.threads = 1;
        settings.maxIterations = 0;
        p->applySettings(settings);
        if (!p->pdef_ || (!p->nodes_.empty() && !(p->nodes_.front().time == root.time &&
                                                  sameState(p->nodes_.front().state, root.state))))
        {
            // a problem definition of its own, its start the lead's root (a tree from another start is dropped)
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(lead_.si_);
            pdef->addStartState(root.omplState);
            p->clear();
            p->setProblemDefinition(pdef);
        }
        p->pdef_->setGoal(lead_.pdef_->getGoal());
        p->pdef_->setOptimizationObjective(lead_.pdef_->getOptimizationObjective());
        if (p->setups_ < lead_.setups_ || !p->isSetup())
        {
            p->setup_ = false;
            p->setup();
            p->setups_ = lead_.setups_;
        }
        if (p->prepare(false))
            throw ompl::Exception(lead_.getName() + ": a planning thread could not start on the problem");
    }
}

void cirrt::PlannerTeam::shareBest(const std::vector<CIRRTstar *> &planners, bool firstOnly)
{
    const CIRRTstar *best = nullptr;
    for (const CIRRTstar *p : planners)
        if (p->best_ != nullptr && (best == nullptr || p->best_->time < best->best_->time))
            best = p;
    if (best == nullptr)
        return;
    const std::vector<Waypoint> chain = best->bestChain();
    for (std::size_t i = 0; i < (firstOnly ? 1 : planners.size()); ++i)
    {
        CIRRTstar *p = planners[i];
        if (p != best && (p->best_ == nullptr || p->best_->time > best->best_->time))
            p->adoptShared(chain, *best);
    }
}

void cirrt::PlannerTeam::publish(const CIRRTstar &from)
{
    const std::lock_guard<std::mutex> lock(publishMutex_);
    const double time = from.ownBestTime();
    if (!(time < publishedTime_))
        return;  // (another thread's is earlier)
    // in place of the earlier one (addSolutionPath() appends: the problem definition would otherwise hold every
    // improvement)
    withdraw();
    published_ = from.getBestTrajectory();
    publishedTime_ = time;
    const bool satisfied = lead_.satisfies(time);
    ompl::base::PlannerSolution solution(published_);
    solution.setPlannerName(lead_.getName());
    solution.setOptimized(lead_.opt_, ompl::base::Cost(time), satisfied);
    lead_.pdef_->addSolutionPath(solution);
    if (const auto &callback = lead_.pdef_->getIntermediateSolutionCallback())
        callback(&lead_, from.bestStates(), ompl::base::Cost(time));
    if (satisfied)
        satisfied_ = true;
}

void cirrt::PlannerTeam::withdraw()
{
    if (published_ == nullptr)
        return;
    // the problem definition can only clear all its solutions: the others (another planner's) go back
    const ompl::base::ProblemDefinitionPtr &pdef = lead_.pdef_;
    std::vector<ompl::base::PlannerSolution> others;
    for (const ompl::base::PlannerSolution &s : pdef->getSolutions())
        if (s.path_ != published_)
            others.push_back(s);
    pdef->clearSolutionPaths();
    for (const ompl::base::PlannerSolution &s : others)
        pdef->addSolutionPath(s);
    forget();
}

void cirrt::PlannerTeam::refreshPublished(const MulticopterTrajectory &trajectory)
{
    if (published_ != nullptr)
        published_->assign(trajectory);
}

cirrt::PlannerCounters cirrt::PlannerTeam::counters() const
{
    PlannerCounters sum = lead_.progress_.counts.load();
    const std::lock_guard<std::mutex> lock(othersMutex_);
    for (const std::unique_ptr<CIRRTstar> &p : others_)
        sum += p->progress_.counts.load();
    return sum;
}

double cirrt::PlannerTeam::bestTime() const
{
    double best = lead_.progress_.bestTime.load(std::memory_order_relaxed);
    const std::lock_guard<std::mutex> lock(othersMutex_);
    for (const std::unique_ptr<CIRRTstar> &p : others_)
        best = std::min(best, p->progress_.bestTime.load(std::memory_order_relaxed));
    return best;
}

std::size_t cirrt::PlannerTeam::size() const
{
    const std::lock_guard<std::mutex> lock(othersMutex_);
    return others_.size() + 1;
}

void cirrt::PlannerTeam::addOtherTreesTo(ompl::base::PlannerData &data) const
{
    for (const std::unique_ptr<CIRRTstar> &p : others_)
        p->addTreeTo(data);  // (every thread's tree: a forest of as many start vertices)
}
