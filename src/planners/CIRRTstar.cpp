// CIRRTstar: the seed paper's Alg. 1-4 (Sec. III), with pruning, the arrival search and restarts, on one tree.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The seed paper's algorithms (Zha and Mueller, ICRA 2021, Sec. III) in this file:
//   Alg. 1  Connect(n1, n2)                      connect() (Waypoint.h for a pair of nodes)
//   Alg. 2  GetCollisionNode(n_s)                closestNode(), collisionNode()
//   Alg. 3  ConnectMinCostPath(n_n), Rewire(n_n) connectMinCostPath(), rewire() (pre-screen of Sec. III-D)
//   Alg. 4  Collision-inclusive RRT*             solve(), one iteration in iterate(): Sample() (Sec. III-C,
//                                                NodeSampler), Alg. 2, Alg. 3
// and the additions, each off with paper = 1 (CIRRTstarSettings):
//   informed times            NodeSampler, with TimeBounds (math-reference Sec. 8)
//   pruning                   alive(), reachOf(), updatePruning()
//   the arrival-time search   searchArrival()
//   refinement                refineBest(), adoptChain(), with IncumbentRefiner
//   restarts                  noteProgress(), restart()
// The threads are PlannerTeam's.
#include "cirrt/planners/CIRRTstar.h"

#include "cirrt/planners/DurationSearch.h"
#include "cirrt/planners/IndexedNeighbourSearch.h"
#include "cirrt/planners/LinearNeighbourScan.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"

#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>

namespace
{
    /** Connections shorter than this are not primitives (their cost grows as 1/T^5). */
    constexpr double minimumDuration = 1e-6;

    /** The scan of the arrival-time search (setArrivalSearch()): a grid of durations, then bisections. */
    constexpr cirrt::DurationSearchSettings arrivalScan{12, 5};

    /** How often the inner loops look at the termination condition (candidates). */
    constexpr std::size_t terminationStride = 64;

    /** The value of a setting (of an optional one, resolved: set). */
    template <typename T>
    T valueOf(const T &value)
    {
        return value;
    }
    template <typename T>
    T valueOf(const std::optional<T> &value)
    {
        return *value;
    }
}  // namespace

cirrt::CIRRTstar::CIRRTstar(const ompl::base::SpaceInformationPtr &si, bool collisionInclusive, const std::string &name)
  : ompl::base::Planner(si, name.empty() ? (collisionInclusive ? "CIRRTstar" : "CERRTstar") : name)
  , incumbent_(si)
  , team_(*this)
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.canReportIntermediateSolutions = true;

    settings_.collisionInclusive = collisionInclusive;
    resolved_ = settings_.resolved(problem_);
    for (const Settings::Parameter &p : Settings::parameters())
        std::visit([&](auto field) { declare(p, field); }, p.field);

    addPlannerProgressProperty("best cost REAL", [this] { return formatNumber(getBestTime(), 12); });
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(getIterationCount()); });
    addPlannerProgressProperty("nodes INTEGER", [this] { return std::to_string(getNodeCount()); });
    addPlannerProgressProperty("collision nodes INTEGER", [this] { return std::to_string(getCollisionNodeCount()); });
    addPlannerProgressProperty("refinements INTEGER", [this] { return std::to_string(getRefinementCount()); });
    addPlannerProgressProperty("restarts INTEGER", [this] { return std::to_string(getRestartCount()); });
}

cirrt::CIRRTstar::~CIRRTstar()
{
    freeMemory();
}

template <typename F>
void cirrt::CIRRTstar::declare(const Settings::Parameter &parameter, F Settings::*field)
{
    using Value = decltype(valueOf(std::declval<F>()));
    params().declareParam<Value>(
        parameter.name, [this, field](Value v) { set(field, v); },
        [this, field] { return valueOf(resolved_.*field); });
    params()[parameter.name].setRangeSuggestion(parameter.rangeSuggestion());
}

void cirrt::CIRRTstar::setSettings(const Settings &settings)
{
    settings.check(getName());
    applySettings(settings);
}

void cirrt::CIRRTstar::applySettings(const Settings &settings)
{
    const Settings before = settings_;
    settings_ = settings;
    resolved_ = settings.resolved(problem_);
    // what setup() builds from them: the validator (its detector's tolerance, its minimum normal speed), whether the bounds on time hold, the refiners and
    // searches (built anew after a setup(), as when the preset changes)
    if (validator_ && (settings.collisionInclusive != before.collisionInclusive ||
                       settings.contactTimeTolerance != before.contactTimeTolerance || settings.paper != before.paper ||
                       settings.minNormalSpeed != before.minNormalSpeed))
        setup_ = false;
    updatePruning();  // (the bound of the tree there is)
    if (indexed_ && (!resolved_.neighbourIndex || nodes_.size() < resolved_.neighbourIndexMinNodes))
        useLinearScans();
}

void cirrt::CIRRTstar::setSeed(std::uint_fast32_t seed)
{
    rng_.setLocalSeed(seed);
    team_.seed(rng_);  // (the other threads' from this one's)
}

unsigned int cirrt::CIRRTstar::getThreadCount() const
{
    return resolved_.threads > 0 ? resolved_.threads : std::max(1U, std::thread::hardware_concurrency());
}

void cirrt::CIRRTstar::setup()
{
    ompl::base::Planner::setup();
    ++setups_;
    space_ = dynamic_cast<const MulticopterStateSpace *>(si_->getStateSpace().get());
    if (space_ == nullptr)
        throw ompl::Exception(getName() + ": the state space must be a cirrt::MulticopterStateSpace");
    const auto validator = std::dynamic_pointer_cast<MulticopterMotionValidator>(si_->getMotionValidator());
    if (!validator)
        throw ompl::Exception(getName() + ": the motion validator must be a cirrt::MulticopterMotionValidator");
    const InputFeasibilityChecker &inputs = validator->getInputFeasibilityChecker();
    const unsigned int n = space_->getSpatialDimension();
    jerkBox_ = inputs.getJerkBox(n);
    // the defaults that follow the problem: under jerk bounds most samples are propagated ones, under a finite jerk
    // box the refinement moves the input (the box that thrust and body rates imply is too loose for bang-bang
    // profiles to be near the fastest), and contacts strike at least as fast as the motion validator's rules say
    problem_.jerkBounded = inputs.hasJerkBounds();
    problem_.jerkBox =
        problem_.jerkBounded && jerkBox_.first.head(n).allFinite() && jerkBox_.second.head(n).allFinite();
    problem_.minNormalSpeed = validator->getContactRules().minNormalSpeed;
    resolved_ = settings_.resolved(problem_);
    // The planner's own validator: its detector with its contact time tolerance, on the same world, vehicle and
    // model, with its minimum normal speed and the validator's clearance (the problem's, in paper mode too).
    const RapidCollisionDetector &d = validator->getDetector();
    validator_ = std::make_shared<MulticopterMotionValidator>(
        si_,
        std::make_shared<RapidCollisionDetector>(d.getWorld(), d.getVehicleRadius(), resolved_.contactTimeTolerance),
        inputs, validator->getCollisionModel(),
        ContactRules{*resolved_.minNormalSpeed, validator->getContactRules().clearance});
    const auto bounds = [&](bool high) {
        const ompl::base::RealVectorBounds *b[3] = {&space_->getPositionBounds(), &space_->getVelocityBounds(),
                                                    &space_->getAccelerationBounds()};
        KinematicState s;
        Eigen::Vector3d *out[3] = {&s.position, &s.velocity, &s.acceleration};
        for (int k = 0; k < 3; ++k)
            for (unsigned int i = 0; i < n; ++i)
                (*out[k])[i] = high ? b[k]->high[i] : b[k]->low[i];
        return s;
    };
    reachability_ = ReachabilityTest(n, bounds(false), bounds(true), inputs.getMinJerk(), inputs.getMaxJerk());
    searches_.reset();  // (built by solve() on these bounds)
    indexed_ = false;
    if (resolved_.collisionInclusive && !validator_->getCollisionModel())
        throw ompl::Exception(getName() + ": collision_inclusive needs a collision model in the motion validator");
    // The bounds on time hold through contacts only when the collision model keeps the position
    boundsHold_ = !resolved_.collisionInclusive || validator_->getCollisionModel()->keepsPosition();
    if (pdef_)
        useObjective();  // (else at solve())
}

void cirrt::CIRRTstar::useObjective()
{
    if (!pdef_->hasOptimizationObjective())
    {
        OMPL_INFORM("%s: no optimization objective specified: minimising the trajectory duration", getName().c_str());
        pdef_->setOptimizationObjective(std::make_shared<TrajectoryDurationObjective>(si_));
    }
    const ompl::base::OptimizationObjectivePtr &opt = pdef_->getOptimizationObjective();
    if (dynamic_cast<const TrajectoryDurationObjective *>(opt.get()) == nullptr)
        throw ompl::Exception(getName() + ": the optimization objective must be a cirrt::TrajectoryDurationObjective " +
                              "(the planner minimises the trajectory duration), not '" + opt->getDescription() + "'");
    opt_ = opt;
}

bool cirrt::CIRRTstar::objectiveSatisfied() const
{
    return best_ != nullptr && satisfies(ownBestTime());
}

bool cirrt::CIRRTstar::satisfies(double time) const
{
    if (!opt_)
        return false;
    const ompl::base::Cost cost(time);
    return opt_->isSatisfied(cost) || opt_->isCostEquivalentTo(cost, opt_->getCostThreshold());
}

void cirrt::CIRRTstar::dropNodes()
{
    for (Node &n : nodes_)
    {
        if (n.omplState != nullptr)
            si_->freeState(n.omplState);
        if (n.omplPost != nullptr)
            si_->freeState(n.omplPost);
    }
    nodes_.clear();
    counters_.collisionNodes = 0;
    liveNodes_ = 0;
    best_ = nullptr;
}

void cirrt::CIRRTstar::freeMemory()
{
    dropNodes();
    searches_.reset();
    indexed_ = false;
    if (scratch_ != nullptr)
    {
        si_->freeState(scratch_);
        scratch_ = nullptr;
    }
}

void cirrt::CIRRTstar::clear()
{
    ompl::base::Planner::clear();
    freeMemory();
    team_.drop();
    team_.forget();
    counters_ = PlannerCounters{};
    haveGoal_ = false;
    incumbent_.reset();
    pruneAt_ = std::numeric_limits<double>::infinity();
    schedule_ = RestartSchedule{};
    publishProgress();
}

std::size_t cirrt::CIRRTstar::SampledTree::bestDepth() const
{
    std::size_t depth = 0;  // nodes before the goal node (at least the root)
    if (planner_.best_ != nullptr)
        for (const Node *k = planner_.best_->parent; k != nullptr; k = k->parent)
            ++depth;
    return depth;
}

cirrt::NodeSampler::Origin cirrt::CIRRTstar::SampledTree::bestAncestor(std::size_t k) const
{
    const Node *n = planner_.best_->parent;
    while (k-- > 0)
        n = n->parent;
    return {&n->departure(), n->time};
}

std::size_t cirrt::CIRRTstar::SampledTree::size() const
{
    return planner_.nodes_.size();
}

double cirrt::CIRRTstar::SampledTree::startTime() const
{
    return planner_.nodes_.front().time;
}

bool cirrt::CIRRTstar::SampledTree::origin(std::size_t i, NodeSampler::Origin &origin) const
{
    const Node &n = planner_.nodes_[i];
    if (n.leaf)
        return false;
    origin = {&n.departure(), n.time};
    return true;
}

cirrt::MinimumJerkPrimitive cirrt::CIRRTstar::connect(const KinematicState &from, double t1, const KinematicState &to,
                                                      double t2, EndStateConstraint constraint)
{
    return MinimumJerkPrimitive(from.position, from.velocity, from.acceleration, to.position, to.velocity,
                                to.acceleration, t2 - t1, constraint);
}

std::size_t cirrt::CIRRTstar::prescreenCount() const
{
    const double k = 2.0 * std::exp(1.0) * std::log(static_cast<double>(std::max<std::size_t>(liveCount(), 1)));
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(k)));
}

bool cirrt::CIRRTstar::feasible(const MinimumJerkPrimitive &primitive, const ContactEnds &ends)
{
    ++counters_.checks;
    return validator_->isValid(primitive, ends);
}

cirrt::CIRRTstar::Node *cirrt::CIRRTstar::addNode(const Node &node)
{
    nodes_.push_back(node);
    Node *n = &nodes_.back();
    n->id = static_cast<std::uint32_t>(nodes_.size() - 1);
    n->reach = reachOf(n->state.position, n->time);
    if (alive(n->reach))
        ++liveNodes_;
    n->omplState = si_->allocState();
    auto *s = n->omplState->as<MulticopterStateSpace::StateType>();
    s->setFromVectors(n->state.position, n->state.velocity, n->state.acceleration);
    s->setTime(n->time);
    if (n->collision)
    {
        n->omplPost = si_->allocState();
        auto *p = n->omplPost->as<MulticopterStateSpace::StateType>();
        p->setFromVectors(n->post.position, n->post.velocity, n->post.acceleration);
        p->setTime(n->time);
        ++counters_.collisionNodes;
    }
    if (n->parent != nullptr)
        n->parent->children.push_back(n);
    searches_->add(entryOf(*n));
    return n;
}

cirrt::NeighbourEntry cirrt::CIRRTstar::entryOf(const Node &n)
{
    // a leaf is never a parent: connections into it leave its free components free
    return {n.id,   n.time, n.departure(), n.state, n.cost,
            n.leaf ? n.constraint : EndStateConstraint::PositionVelocityAcceleration, n.reach};
}

void cirrt::CIRRTstar::useLinearScans()
{
    auto scans = std::make_unique<LinearNeighbourScan>(minimumDuration, reachability_);
    for (const Node &n : nodes_)
        scans->add(entryOf(n));
    scans->setPruneBound(pruneAt_);
    searches_ = std::move(scans);
    indexed_ = false;
}

void cirrt::CIRRTstar::updateIndex()
{
    if (indexed_ || !resolved_.neighbourIndex || nodes_.size() < resolved_.neighbourIndexMinNodes)
        return;
    // built from every node
    const auto *scans = dynamic_cast<const LinearNeighbourScan *>(searches_.get());
    searches_ = std::make_unique<IndexedNeighbourSearch>(space_->getSpatialDimension(), minimumDuration,
                                                         reachability_, scans->getEntries());
    searches_->setPruneBound(pruneAt_);
    indexed_ = true;
}

double cirrt::CIRRTstar::reachOf(const Eigen::Vector3d &position, double time) const
{
    return boundsHold_ ? time + bounds_.toGoal(position) : -std::numeric_limits<double>::infinity();
}

const cirrt::CIRRTstar::Node *cirrt::CIRRTstar::closestNode(const Node &sampled)
{
    // least primitive cost: of every node (Alg. 2), else of those the reachability test allows (from the others
    // the primitive breaks the limits: no flight makes its contact; and the test is far cheaper than a cost)
    Candidate c;
    searches_->beginParents(sampled.state, sampled.time, sampled.constraint, false, !resolved_.paper);
    const bool found = searches_->next(c);
    counters_.primitives += searches_->getCostCount();
    return found ? &nodes_[c.id] : nullptr;
}

bool cirrt::CIRRTstar::collisionNode(Node &sampled)
{
    // drawn first: the other samples are connected as the collision-exclusive planner would, with no closest node
    const double fraction = *resolved_.collisionNodeFraction;
    if (fraction < 1.0 && !(rng_.uniform01() < fraction))
        return true;
    const Node *closest = closestNode(sampled);
    if (closest == nullptr)
        return false;
    ++counters_.checks;
    const CollisionResult hit = validator_->getDetector().firstContact(cirrt::connect(*closest, sampled));
    if (hit.status != CollisionStatus::Contact)
        return true;  // the sample itself
    // Alg. 2: a collision node at the first contact (whatever else the primitive does: connections to the node
    // are checked in full), with the post-collision node of the collision model
    const Contact &contact = hit.contact;
    if (!(contact.time > minimumDuration))
        return false;  // in contact at once
    const std::optional<KinematicState> post = validator_->postCollisionState(contact.preContact, contact.normal);
    if (!post || (*resolved_.goalwardCollisionNodes && !goal_.isApproachedBy(*post)))
        return false;  // not survivable, not a real impact, or a bounce away from the goal: the sample is discarded
    sampled.state = contact.preContact;
    sampled.time = closest->time + contact.time;
    sampled.constraint = EndStateConstraint::PositionVelocityAcceleration;  // the state is the contact's
    sampled.collision = true;
    sampled.post = *post;
    sampled.obstacle = contact.obstacle;
    sampled.point = contact.point;
    sampled.normal = contact.normal;
    return true;
}

bool cirrt::CIRRTstar::isValidNode(const Node &node)
{
    // a state no connection can reach (outside the bounds, in an obstacle, thrust out of range) is not worth
    // checking candidates for: every one of them would fail
    auto *s = scratch_->as<MulticopterStateSpace::StateType>();
    s->setFromVectors(node.state.position, node.state.velocity, node.state.acceleration);
    s->setTime(node.time);
    return si_->isValid(scratch_);
}

bool cirrt::CIRRTstar::connectMinCostPath(Node &node, const ompl::base::PlannerTerminationCondition &ptc)
{
    // Candidates in increasing key: without the pre-screen the key is the path cost, so the first feasible one is
    // the minimum-cost parent of Alg. 3; with it, they come in increasing primitive cost and the search stops
    // after k feasible ones (Sec. III-D). (Those that cannot lower the cost are skipped by the search.)
    const bool prescreen = resolved_.prescreen;
    searches_->beginParents(node.state, node.time, node.constraint, !prescreen, true);
    const std::size_t k = prescreenCount();
    std::size_t feasibleCount = 0, checked = 0;
    node.parent = nullptr;
    node.cost = std::numeric_limits<double>::infinity();
    KinematicState arrival = node.state;  // the end state of the chosen primitive (for the free components)
    Candidate c;
    while (searches_->next(c, node.cost))
    {
        Node &parent = nodes_[c.id];
        if (++checked % terminationStride == 0 && ptc())
            break;
        const MinimumJerkPrimitive p = cirrt::connect(parent, node);
        if (!feasible(p, endsOf(parent, node)))
            continue;
        if (node.constraint != EndStateConstraint::PositionVelocityAcceleration)
            arrival = p.endState();
        node.parent = &parent;
        node.cost = parent.cost + c.primitiveCost;
        node.edgeCost = c.primitiveCost;
        if (!prescreen || ++feasibleCount >= k)
            break;
    }
    counters_.primitives += searches_->getCostCount();
    if (node.constraint != EndStateConstraint::PositionVelocityAcceleration)
    {
        node.state.velocity = arrival.velocity;
        node.state.acceleration = arrival.acceleration;
    }
    return node.parent != nullptr;
}

void cirrt::CIRRTstar::rewire(Node &node, const ompl::base::PlannerTerminationCondition &ptc)
{
    if (node.leaf)
        return;  // never a parent
    // (the search skips those whose cost an earlier rewiring lowered below what this one would give)
    searches_->beginChildren(node.departure(), node.time, node.cost);
    const std::size_t k = resolved_.prescreen ? prescreenCount() : std::numeric_limits<std::size_t>::max();
    std::size_t feasibleCount = 0, checked = 0;
    Candidate c;
    while (feasibleCount < k && searches_->next(c))
    {
        Node *n = &nodes_[c.id];
        if (++checked % terminationStride == 0 && ptc())
            break;
        const EndStateConstraint constraint =
            n->leaf ? n->constraint : EndStateConstraint::PositionVelocityAcceleration;
        const MinimumJerkPrimitive p = connect(node.departure(), node.time, n->state, n->time, constraint);
        if (!feasible(p, endsOf(node, *n)))
            continue;
        ++feasibleCount;
        n->constraint = constraint;
        if (n->leaf)
        {
            // a leaf's free components follow its new parent (it has no children to keep consistent)
            n->state.velocity = p.velocity(p.getDuration());
            n->state.acceleration = p.acceleration(p.getDuration());
            n->omplState->as<MulticopterStateSpace::StateType>()->setFromVectors(n->state.position, n->state.velocity,
                                                                                 n->state.acceleration);
            searches_->setArrival(n->id, n->state);
        }
        // re-parent n under node and update the costs of its descendants
        auto &siblings = n->parent->children;
        siblings.erase(std::find(siblings.begin(), siblings.end(), n));
        n->parent = &node;
        node.children.push_back(n);
        n->edgeCost = c.primitiveCost;
        const double delta = node.cost + c.primitiveCost - n->cost;
        stack_.assign(1, n);
        while (!stack_.empty())
        {
            Node *d = stack_.back();
            stack_.pop_back();
            d->cost += delta;
            searches_->setCost(d->id, d->cost);
            stack_.insert(stack_.end(), d->children.begin(), d->children.end());
        }
    }
    counters_.primitives += searches_->getCostCount();
}

void cirrt::CIRRTstar::retarget()
{
    // the goal nodes are those in the new region
    best_ = nullptr;
    progress_.bestTime.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
    incumbent_.forget();
    pruneAt_ = std::numeric_limits<double>::infinity();
    team_.withdraw();  // our trajectory to the old goal solves nothing now
    for (Node &n : nodes_)
    {
        // (never the root: a trajectory has a positive duration, as in the first solve())
        n.goal = n.parent != nullptr && inGoal(n.state);
        if (n.goal && (best_ == nullptr || n.time < best_->time))
            best_ = &n;
    }
    if (best_ != nullptr)
        reportBest();
}

bool cirrt::CIRRTstar::addRoot()
{
    const ompl::base::State *start = pis_.nextStart();
    if (start == nullptr)
        return false;
    Node root;
    root.state = start->as<MulticopterStateSpace::StateType>()->kinematicState();
    root.time = start->as<MulticopterStateSpace::StateType>()->getTime();
    setBounds(root.state.position);
    addNode(root);
    return true;
}

void cirrt::CIRRTstar::iterate(const NodeSampler::Settings &sampling,
                               const ompl::base::PlannerTerminationCondition &ptc)
{
    // Sample() (Sec. III-C)
    const NodeSampler::Sample sampled = sampler_.sample(rng_, sampling, tEnd_, SampledTree(*this));
    const bool goalSample = sampled.goal;
    Node n;
    n.state = sampled.state;
    n.time = sampled.time + nodes_.front().time;
    n.constraint = sampled.constraint;
    n.leaf = sampled.leaf;
    // GetCollisionNode (Alg. 2), for samples that are not the goal
    if (!goalSample && resolved_.collisionInclusive && !collisionNode(n))
        return;
    if (!goalSample && !isValidNode(n))
        return;
    if (!alive(reachOf(n.state.position, n.time)))
        return;  // (pruning: it cannot lead to an earlier arrival)
    // ConnectMinCostPath and Rewire (Alg. 3)
    if (!connectMinCostPath(n, ptc))
        return;
    // the best end node is the earliest node in the goal region, goal sample or not
    n.goal = goalSample || inGoal(n.state);
    Node *added = addNode(n);
    updateIndex();  // (once the tree is large enough for it)
    rewire(*added, ptc);
    offerGoal(added);
    // the additions: the earliest arrival from the new node, and the refinement of the best trajectory
    if (*resolved_.arrivalSearch && !added->goal && !added->leaf)
        searchArrival(*added, ptc);
    if (*resolved_.refinementShare > 0.0 && best_ != nullptr)
        refineBest();
}

void cirrt::CIRRTstar::noteProgress()
{
    if (best_ != nullptr && best_->time != schedule_.lastBestTime)
    {
        schedule_.lastBestTime = best_->time;
        schedule_.lastImprovement = counters_.iterations;
    }
    // the k-th restart after restart_after x 2^k iterations without improvement: runs of any length restart a few
    // times, and a tree that the pruning bound keeps small (every sample cut) is not restarted again and again
    const std::uint64_t after = *resolved_.restartAfter;
    const std::uint64_t patience = after << std::min<std::uint64_t>(counters_.restarts, 20);
    if (after > 0 && best_ != nullptr &&
        counters_.iterations - std::max(schedule_.lastImprovement, schedule_.lastRestart) >= patience)
        restart();
}

std::optional<ompl::base::PlannerStatus> cirrt::CIRRTstar::prepare(bool log)
{
    checkValidity();
    if (!opt_ || pdef_->getOptimizationObjective() != opt_)
        useObjective();  // (a problem definition or objective set after setup())
    const std::optional<GoalSpecification> goal = GoalSpecification::of(*pdef_->getGoal());
    if (!goal)
    {
        OMPL_ERROR("%s: the goal must be an ompl::base::GoalState or a cirrt::MulticopterGoalRegion",
                   getName().c_str());
        return ompl::base::PlannerStatus(ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    goal_ = *goal;
    const bool newGoal = haveGoal_ && goal_ != previousGoal_;
    if (newGoal)
        retarget();
    previousGoal_ = goal_;
    haveGoal_ = true;
    if (scratch_ == nullptr)
        scratch_ = si_->allocState();
    if (nodes_.empty())
    {
        if (!addRoot())
        {
            OMPL_ERROR("%s: there is no valid start state", getName().c_str());
            return ompl::base::PlannerStatus(ompl::base::PlannerStatus::INVALID_START);
        }
    }
    else if (newGoal || !searches_)
        setBounds(nodes_.front().state.position);  // (for this goal; setup() drops the searches with the validator)
    if (best_ == nullptr)
        tEnd_ = horizon();
    publishProgress();
    if (log)
        OMPL_INFORM("%s: starting with %zu nodes", getName().c_str(), getNodeCount());
    return std::nullopt;
}

void cirrt::CIRRTstar::runIterations(const ompl::base::PlannerTerminationCondition &ptc, std::uint64_t iterations)
{
    // Alg. 4: until the termination condition, or a trajectory good enough for the objective (as RRTstar's
    // isSatisfied())
    const NodeSampler::Settings sampling = resolved_.sampling();
    for (std::uint64_t k = 0; k < iterations && !ptc() && !objectiveSatisfied(); ++k)
    {
        ++counters_.iterations;
        publishProgress();  // (the iteration under way counts)
        iterate(sampling, ptc);
        noteProgress();
        publishProgress();
    }
}

ompl::base::PlannerStatus cirrt::CIRRTstar::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ompl::base::PlannerStatus> problem = prepare(true))
        return *problem;
    const unsigned int threads = getThreadCount();
    if (threads > 1)
        team_.solve(ptc, threads);
    else
    {
        team_.drop();
        const std::uint64_t limit = resolved_.maxIterations;
        runIterations(ptc, limit > 0 ? limit : std::numeric_limits<std::uint64_t>::max());
    }
    // Rewiring may since have lowered the jerk cost of the path to the best goal node (its time, the cost, stays):
    // the trajectory in the problem definition, its only solution (reportBest()), becomes the current one (updated
    // in place: solve() is over)
    if (best_ != nullptr)
        team_.refreshPublished(*getBestTrajectory());
    OMPL_DEBUG("%s: %llu refined trajectories taken (%llu of %llu checks), %llu restarts, %zu live nodes",
               getName().c_str(), static_cast<unsigned long long>(counters_.refinements),
               static_cast<unsigned long long>(incumbent_.getCheckCount()),
               static_cast<unsigned long long>(counters_.checks), static_cast<unsigned long long>(counters_.restarts),
               liveCount());
    OMPL_INFORM("%s: %zu nodes (%zu collision nodes) after %llu iterations; best trajectory time %g s",
                getName().c_str(), getNodeCount(), getCollisionNodeCount(),
                static_cast<unsigned long long>(getIterationCount()), getBestTime());
    return best_ == nullptr ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void cirrt::CIRRTstar::adoptShared(const std::vector<Waypoint> &chain, const CIRRTstar &source)
{
    if (!(chain.front().time == nodes_.front().time && sameState(chain.front().state, nodes_.front().state)))
        throw ompl::Exception(getName() + ": a shared trajectory from another start");  // (PlannerTeam prevents it)
    Node *last = insertChain(chain, 1, &nodes_.front());
    updateIndex();
    offerGoal(last);
    publishProgress();
    // (not an improvement of this tree: its restarts stay on their own schedule, as without the exchange)
    if (best_ != nullptr)
        schedule_.lastBestTime = best_->time;
    if (best_ != last || !source.incumbent_.refining(source.best_))
        return;  // (the source has not begun refining it: this planner starts on its own)
    // the source's refinement of it goes on here too, from the same state, with this planner's own moves: started
    // again from the chain, the refinements of the threads would restart at every exchange
    incumbent_.continueFrom(source.incumbent_, source.best_, best_);
}

void cirrt::CIRRTstar::publishProgress()
{
    counters_.nodes = nodes_.size();
    progress_.counts.store(counters_);
    progress_.bestTime.store(ownBestTime(), std::memory_order_relaxed);
}

void cirrt::CIRRTstar::offerGoal(Node *node)
{
    if (node->goal && (best_ == nullptr || node->time < best_->time))
    {
        best_ = node;
        reportBest();
    }
}

void cirrt::CIRRTstar::setBounds(const Eigen::Vector3d &start)
{
    const unsigned int d = space_->getSpatialDimension();
    Eigen::Vector3d low = Eigen::Vector3d::Zero(), high = Eigen::Vector3d::Zero();
    for (unsigned int i = 0; i < d; ++i)
    {
        low[i] = space_->getVelocityBounds().low[i];
        high[i] = space_->getVelocityBounds().high[i];
    }
    bounds_ = boundsHold_ ? TimeBounds(d, start, goal_.state.position, goal_.tolerance, low, high) : TimeBounds();
    const auto &[jerkLow, jerkHigh] = jerkBox_;
    incumbent_.configure(TrajectoryRefiner(validator_.get(), reachability_, bounds_, d, minimumDuration),
                         JerkProfileRefiner(validator_.get(), reachability_, bounds_, jerkLow, jerkHigh, d, goal_,
                                            resolved_.collisionInclusive, horizon(), minimumDuration),
                         problem_.jerkBox);
    sampler_ = NodeSampler(space_, goal_, bounds_, boundsHold_, jerkLow, jerkHigh, minimumDuration);
    for (Node &n : nodes_)
        n.reach = reachOf(n.state.position, n.time);
    updatePruning();
    useLinearScans();
    updateIndex();
}

double cirrt::CIRRTstar::horizon() const
{
    // the time_horizon overestimate, within the state space's time bound
    const double bound = space_->getSubspace(3)->as<ompl::base::TimeStateSpace>()->getMaxTimeBound();
    return resolved_.timeHorizon > 0.0 ? std::min(resolved_.timeHorizon, bound) : bound;
}

void cirrt::CIRRTstar::updatePruning()
{
    pruneAt_ = *resolved_.pruning && boundsHold_ && best_ != nullptr ? best_->time
                                                                     : std::numeric_limits<double>::infinity();
    liveNodes_ = static_cast<std::size_t>(
        std::count_if(nodes_.begin(), nodes_.end(), [this](const Node &n) { return alive(n.reach); }));
    if (searches_)
        searches_->setPruneBound(pruneAt_);
}

bool cirrt::CIRRTstar::searchArrival(Node &node, const ompl::base::PlannerTerminationCondition &ptc)
{
    if (!alive(node.reach))
        return false;
    const KinematicState &from = node.departure();
    // the goal state, at the point of the goal region closest to the node
    KinematicState to = goal_.state;
    to.position = closestGoalPosition(goal_.state.position, goal_.tolerance, from.position);
    const double latest = (best_ != nullptr ? best_->time : nodes_.front().time + tEnd_) - node.time;
    const double earliest = std::max(minimumDuration, bounds_.between(from.position, to.position));
    const ContactEnds ends{departureOf(node), std::nullopt};
    const std::optional<double> T =
        earliestFeasibleDuration(earliest, latest * (1 - 1e-9), arrivalScan, [&](double duration) {
            if (!reachability_.reachable(from, to, duration, goal_.constraint))
                return false;
            ++counters_.primitives;
            return feasible(connect(from, node.time, to, node.time + duration, goal_.constraint), ends);
        });
    if (!T)
        return false;
    Node g;
    g.time = node.time + *T;
    const MinimumJerkPrimitive p = connect(from, node.time, to, g.time, goal_.constraint);
    g.state = p.stateAt(*T);
    g.state.position = to.position;  // (exactly the region's point)
    g.constraint = goal_.constraint;
    g.leaf = goal_.constraint != EndStateConstraint::PositionVelocityAcceleration;
    g.goal = true;
    g.parent = &node;
    g.edgeCost = p.getCost();
    g.cost = node.cost + g.edgeCost;
    Node *added = addNode(g);
    rewire(*added, ptc);
    offerGoal(added);
    return true;
}

std::vector<cirrt::Waypoint> cirrt::CIRRTstar::bestChain() const
{
    std::vector<Waypoint> chain = bestPath();
    // the intermediate states are fixed whole (their free components were taken from their primitives)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
        chain[k].constraint = EndStateConstraint::PositionVelocityAcceleration;
    return chain;
}

std::vector<cirrt::Waypoint> cirrt::CIRRTstar::bestPath() const
{
    std::vector<Waypoint> path;
    for (const Node *n = best_; n != nullptr; n = n->parent)
        path.push_back(*n);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<const ompl::base::State *> cirrt::CIRRTstar::bestStates() const
{
    std::vector<const ompl::base::State *> states;
    for (const Node *k = best_; k != nullptr; k = k->parent)
        states.push_back(k->omplState);
    std::reverse(states.begin(), states.end());
    return states;
}

void cirrt::CIRRTstar::refineBest()
{
    const std::optional<std::vector<Waypoint>> chain = incumbent_.refine(
        best_, best_->time, [this] { return bestChain(); }, *resolved_.refinementShare, counters_.checks, rng_);
    if (!chain)
        return;
    adoptChain(*chain);
    incumbent_.adopted(best_);
}

void cirrt::CIRRTstar::adoptChain(const std::vector<Waypoint> &chain)
{
    // the nodes it shares with the best trajectory stay; the rest are new nodes, the last the new best
    std::vector<Node *> old;
    for (Node *n = best_; n != nullptr; n = n->parent)
        old.push_back(n);
    std::reverse(old.begin(), old.end());
    std::size_t k = 1;
    while (k + 1 < chain.size() && k + 1 < old.size() && old[k]->time == chain[k].time &&
           sameState(old[k]->state, chain[k].state))
        ++k;
    Node *last = insertChain(chain, k, old[k - 1]);
    ++counters_.refinements;
    // the earliest of the new nodes in the goal region becomes the best (a moved waypoint may have entered it)
    for (Node *n = last; n != old[k - 1]; n = n->parent)
        offerGoal(n);
}

cirrt::CIRRTstar::Node *cirrt::CIRRTstar::insertChain(const std::vector<Waypoint> &chain, std::size_t from,
                                                      Node *parent)
{
    for (std::size_t k = from; k < chain.size(); ++k)
    {
        Node n;
        static_cast<Waypoint &>(n) = chain[k];
        n.leaf = k + 1 == chain.size() && n.constraint != EndStateConstraint::PositionVelocityAcceleration;
        n.parent = parent;
        n.edgeCost = segmentOf(chain, k).getCost();
        n.cost = parent->cost + n.edgeCost;
        n.goal = k + 1 == chain.size() || inGoal(n.state);
        parent = addNode(n);
    }
    return parent;
}

void cirrt::CIRRTstar::restart()
{
    // a new tree that holds the root and the best trajectory (already refined), the pruning bound its time: the
    // samples explore again, now only where an earlier arrival may be
    const std::vector<Waypoint> chain = bestChain();
    const bool refining = incumbent_.refining(best_);  // (asked while its node lives)
    dropNodes();
    useLinearScans();
    Node root;
    static_cast<Waypoint &>(root) = chain.front();
    best_ = insertChain(chain, 1, addNode(root));
    incumbent_.forget();
    if (refining)
        incumbent_.adopted(best_);  // (the same trajectory: its refinement goes on)
    updatePruning();
    ++counters_.restarts;
    schedule_.lastRestart = counters_.iterations;
}

void cirrt::CIRRTstar::reportBest()
{
    tEnd_ = best_->time - nodes_.front().time;
    progress_.bestTime.store(ownBestTime(), std::memory_order_relaxed);
    updatePruning();
    // published at once, so that a termination condition on the solution (or a user watching the problem
    // definition) sees it
    publisher_->publish(*this);
}

double cirrt::CIRRTstar::ownBestTime() const
{
    return best_ == nullptr ? std::numeric_limits<double>::infinity() : best_->time - nodes_.front().time;
}

double cirrt::CIRRTstar::getBestTime() const
{
    return team_.bestTime();
}

cirrt::MulticopterTrajectoryPtr cirrt::CIRRTstar::getBestTrajectory() const
{
    if (best_ == nullptr)
        return nullptr;
    return MulticopterTrajectory::fromChain(si_, bestPath(), *validator_->getDetector().getWorld());
}
