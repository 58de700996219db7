/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// The seed paper's algorithms (Zha and Mueller, ICRA 2021, Sec. III) in this file:
//   Alg. 1  Connect(n1, n2)                      connect(), connectCost()
//   Alg. 2  GetCollisionNode(n_s)                closestNode(), collisionNode()
//   Alg. 3  ConnectMinCostPath(n_n), Rewire(n_n) connectMinCostPath(), rewire() (pre-screen of Sec. III-D)
//   Alg. 4  Collision-inclusive RRT*             solve(), one iteration in iterate(): Sample() (Sec. III-C,
//                                                NodeSampler), Alg. 2, Alg. 3
// and what issue 21 added, each off with paper = 1 (setPaper()):
//   informed times            NodeSampler, with TimeBounds (math-reference Sec. 8)
//   pruning                   alive(), reachOf(), updatePruning()
//   the arrival-time search   searchArrival()
//   refinement                refineBest(), bestChain(), adoptChain(), with TrajectoryRefiner (JerkProfileRefiner
//                             under explicit jerk bounds)
#include "cirrt/planners/CIRRTstar.h"

#include "cirrt/planners/DurationSearch.h"
#include "cirrt/planners/IndexedNeighbourSearch.h"
#include "cirrt/planners/ThreadTeam.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/spaces/MulticopterGoalRegion.h"
#include "cirrt/spaces/MulticopterStateSpace.h"
#include "cirrt/spaces/TrajectoryDurationObjective.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace
{
    /** Connections shorter than this are not primitives (their cost grows as 1/T^5). */
    constexpr double minimumDuration = 1e-6;

    /** The scan of the arrival-time search (setArrivalSearch()): a grid of durations, then bisections. */
    constexpr cirrt::DurationSearchSettings arrivalScan{12, 5};

    /** The defaults of the additions to the paper's algorithm (setPaper(false)). */
    constexpr double defaultInformedFraction = 0.8, defaultRefinementShare = 0.5, defaultCollisionNodeFraction = 0.5;
    constexpr double jerkBoxRefinementShare = 0.8;
    constexpr unsigned int defaultRestartAfter = 300;

    /** The profile of a new best trajectory for JerkProfileRefiner: about this many pieces (of constant jerk). 4-8
        pieces gave 1 s medians of 4.38-4.44 s on hysst_tunnel (30 seeds), 16 gave 4.56 and 32 4.66. */
    constexpr std::size_t profilePieces = 6;

    /** The refiner splits segments (TrajectoryRefiner::subdivide()) up to this many waypoints. */
    constexpr std::size_t mostWaypoints = 32;

    /** How often the inner loops look at the termination condition (candidates). */
    constexpr std::size_t terminationStride = 64;


}  // namespace

cirrt::CIRRTstar::CIRRTstar(const ompl::base::SpaceInformationPtr &si, bool collisionInclusive, const std::string &name)
    : ompl::base::Planner(si, name.empty() ? (collisionInclusive ? "CIRRTstar" : "CERRTstar") : name),
      collisionInclusive_(collisionInclusive)
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.canReportIntermediateSolutions = true;

    declareParam<double>("goal_bias", this, &CIRRTstar::setGoalBias, &CIRRTstar::getGoalBias, "0.:.01:1.");
    declareParam<bool>("collision_inclusive", this, &CIRRTstar::setCollisionInclusive,
                       &CIRRTstar::getCollisionInclusive, "0,1");
    declareParam<double>("time_horizon", this, &CIRRTstar::setTimeHorizon, &CIRRTstar::getTimeHorizon,
                         "0.:1.:1000000.");
    declareParam<double>("propagation_path_bias", this, &CIRRTstar::setPropagationPathBias,
                         &CIRRTstar::getPropagationPathBias, "0.:.05:1.");
    declareParam<bool>("prescreen", this, &CIRRTstar::setPrescreen, &CIRRTstar::getPrescreen, "0,1");
    declareParam<double>("free_end_fraction", this, &CIRRTstar::setFreeEndFraction, &CIRRTstar::getFreeEndFraction,
                         "0.:.05:1.");
    declareParam<double>("propagation_fraction", this, &CIRRTstar::setPropagationFraction,
                         &CIRRTstar::getPropagationFraction, "0.:.05:1.");
    declareParam<bool>("neighbour_index", this, &CIRRTstar::setNeighbourIndex, &CIRRTstar::getNeighbourIndex, "0,1");
    declareParam<unsigned int>("neighbour_index_min_nodes", this, &CIRRTstar::setNeighbourIndexMinNodes,
                               &CIRRTstar::getNeighbourIndexMinNodes, "0:1000:1000000");
    declareParam<double>("contact_time_tolerance", this, &CIRRTstar::setContactTimeTolerance,
                         &CIRRTstar::getContactTimeTolerance, "0.0001:0.0001:1.");
    declareParam<bool>("paper", this, &CIRRTstar::setPaper, &CIRRTstar::getPaper, "0,1");
    declareParam<double>("informed_fraction", this, &CIRRTstar::setInformedFraction, &CIRRTstar::getInformedFraction,
                         "0.:.05:1.");
    declareParam<double>("collision_node_fraction", this, &CIRRTstar::setCollisionNodeFraction,
                         &CIRRTstar::getCollisionNodeFraction, "0.:.05:1.");
    declareParam<unsigned int>("restart_after", this, &CIRRTstar::setRestartAfter, &CIRRTstar::getRestartAfter,
                               "0:100:100000");
    declareParam<bool>("pruning", this, &CIRRTstar::setPruning, &CIRRTstar::getPruning, "0,1");
    declareParam<bool>("arrival_search", this, &CIRRTstar::setArrivalSearch, &CIRRTstar::getArrivalSearch, "0,1");
    declareParam<double>("refinement_share", this, &CIRRTstar::setRefinementShare, &CIRRTstar::getRefinementShare,
                         "0.:.05:.9");
    declareParam<unsigned int>("threads", this, &CIRRTstar::setThreads, &CIRRTstar::getThreads, "0:1:64");
    declareParam<unsigned int>("exchange_iterations", this, &CIRRTstar::setExchangeIterations,
                               &CIRRTstar::getExchangeIterations, "0:100:10000");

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

void cirrt::CIRRTstar::setGoalBias(double goalBias)
{
    goalBias_ = probability("goal_bias", goalBias);
}

void cirrt::CIRRTstar::setFreeEndFraction(double fraction)
{
    freeEndFraction_ = probability("free_end_fraction", fraction);
    samplingSet_[0] = true;
}

void cirrt::CIRRTstar::setPropagationFraction(double fraction)
{
    propagationFraction_ = probability("propagation_fraction", fraction);
    samplingSet_[1] = true;
}

void cirrt::CIRRTstar::setPaper(bool paper)
{
    informedFraction_ = paper ? 0.0 : defaultInformedFraction;
    pruning_ = !paper;
    arrivalSearch_ = !paper;
    refinementShare_ = paper ? 0.0 : defaultRefinementShare;
    shareSet_ = paper;  // (paper mode's 0 stays when another addition is then switched on)
    collisionNodeFraction_ = paper ? 1.0 : defaultCollisionNodeFraction;
    restartAfter_ = paper ? 0 : defaultRestartAfter;
    if (validator_)
        setup_ = false;  // (setup() derives the sampling defaults from it)
}

bool cirrt::CIRRTstar::getPaper() const
{
    return informedFraction_ == 0.0 && !pruning_ && !arrivalSearch_ && refinementShare_ == 0.0 &&
           collisionNodeFraction_ == 1.0 && restartAfter_ == 0;
}

void cirrt::CIRRTstar::setInformedFraction(double fraction)
{
    informedFraction_ = probability("informed_fraction", fraction);
}

void cirrt::CIRRTstar::setCollisionNodeFraction(double fraction)
{
    collisionNodeFraction_ = probability("collision_node_fraction", fraction);
}

void cirrt::CIRRTstar::setPruning(bool pruning)
{
    pruning_ = pruning;
    updatePruning();  // (the bound of the tree there is)
}

void cirrt::CIRRTstar::setArrivalSearch(bool arrivalSearch)
{
    arrivalSearch_ = arrivalSearch;
}

void cirrt::CIRRTstar::setRefinementShare(double share)
{
    if (!(share >= 0.0 && share <= 0.9))
        throw std::invalid_argument(getName() + ": refinement_share must be in [0, 0.9], got " + formatNumber(share));
    refinementShare_ = share;
    shareSet_ = true;
}

void cirrt::CIRRTstar::setSeed(std::uint_fast32_t seed)
{
    rng_.setLocalSeed(seed);
    for (const std::unique_ptr<CIRRTstar> &w : team_)  // (the other threads' from this one's)
        w->setSeed(static_cast<std::uint_fast32_t>(rng_.uniformInt(0, 0x7fffffff)));
}

void cirrt::CIRRTstar::setThreads(unsigned int threads)
{
    if (threads > 1024)
        throw std::invalid_argument(getName() + ": threads must be in [0, 1024] (0: the hardware's cores), got " +
                                    std::to_string(threads));
    threads_ = threads;
}

unsigned int cirrt::CIRRTstar::getThreadCount() const
{
    return threads_ > 0 ? threads_ : std::max(1U, std::thread::hardware_concurrency());
}

void cirrt::CIRRTstar::setExchangeIterations(unsigned int iterations)
{
    if (iterations > 10000000)
        throw std::invalid_argument(getName() + ": exchange_iterations must be in [0, 10^7], got " +
                                    std::to_string(iterations));
    exchangeIterations_ = iterations;
}

void cirrt::CIRRTstar::setPropagationPathBias(double bias)
{
    propagationPathBias_ = probability("propagation_path_bias", bias);
}

double cirrt::CIRRTstar::probability(const char *parameter, double value) const
{
    if (!(value >= 0.0 && value <= 1.0))
        throw std::invalid_argument(getName() + ": " + parameter + " must be in [0, 1], got " + formatNumber(value));
    return value;
}

void cirrt::CIRRTstar::setCollisionInclusive(bool collisionInclusive)
{
    collisionInclusive_ = collisionInclusive;
    if (validator_)
        setup_ = false;  // (setup() decides from it whether the bounds on time hold)
}

void cirrt::CIRRTstar::setTimeHorizon(double timeHorizon)
{
    if (!(timeHorizon >= 0.0 && timeHorizon <= 1e6))
        throw std::invalid_argument(getName() + ": time_horizon must be in [0, 1e6] s (0: the state space's), got " +
                                    formatNumber(timeHorizon));
    timeHorizon_ = timeHorizon;
}

void cirrt::CIRRTstar::setPrescreen(bool prescreen)
{
    prescreen_ = prescreen;
}

void cirrt::CIRRTstar::setNeighbourIndex(bool neighbourIndex)
{
    neighbourIndex_ = neighbourIndex;
    if (!neighbourIndex_ && indexed_)
        useLinearScans();
}

void cirrt::CIRRTstar::setNeighbourIndexMinNodes(unsigned int nodes)
{
    neighbourIndexMinNodes_ = nodes;
    if (indexed_ && nodes_.size() < neighbourIndexMinNodes_)
        useLinearScans();
}

void cirrt::CIRRTstar::setContactTimeTolerance(double tolerance)
{
    if (!(tolerance >= 1e-6 && tolerance <= 1.0))
        throw std::invalid_argument(getName() + ": contact_time_tolerance must be in [1e-6, 1] s, got " +
                                    formatNumber(tolerance));
    contactTimeTolerance_ = tolerance;
    if (validator_)
        setup_ = false;  // the detector is rebuilt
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
    // The planner's own detector, with its contact time tolerance, on the same world, vehicle and model.
    const RapidCollisionDetector &d = validator->getDetector();
    validator_ = std::make_shared<MulticopterMotionValidator>(
        si_, std::make_shared<RapidCollisionDetector>(d.getWorld(), d.getVehicleRadius(), contactTimeTolerance_),
        validator->getInputFeasibilityChecker(), validator->getCollisionModel());
    const unsigned int n = space_->getSpatialDimension();
    const auto box = validator_->getInputFeasibilityChecker().getJerkBox(n);
    jerkLow_ = box.first;
    jerkHigh_ = box.second;
    // the refinement of the inputs under explicit jerk bounds that make a finite box (the box that thrust and body
    // rates imply is too loose for bang-bang profiles to be near the fastest: on the tunnel they made the 1 s median
    // 19 % longer)
    profiling_ = validator_->getInputFeasibilityChecker().hasJerkBounds() && jerkLow_.head(n).allFinite() &&
                 jerkHigh_.head(n).allFinite();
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
    reachability_ = ReachabilityTest(n, bounds(false), bounds(true),
                                     validator_->getInputFeasibilityChecker().getMinJerk(),
                                     validator_->getInputFeasibilityChecker().getMaxJerk());
    searches_.reset();  // (built by solve() on these bounds)
    indexed_ = false;
    // Defaults derived from the problem: under jerk bounds almost no uniform full state is reachable (0.1 % joined
    // the tree on hysst_tunnel.cfg), so most samples come from the reachable set and half of the rest fix only a
    // position and a time (the settings the HySST problem was tuned with; without jerk bounds the paper's samples)
    const bool jerkBounded = validator_->getInputFeasibilityChecker().hasJerkBounds();
    // (and free-end samples everywhere but in the paper's algorithm: they join the tree with gentle primitives where
    // a random full state's would hit the floor or a wall, 1 s medians 1-3 % lower on every problem)
    if (!samplingSet_[0])
        freeEndFraction_ = jerkBounded || !getPaper() ? 0.5 : 0.0;
    if (!samplingSet_[1])
        propagationFraction_ = jerkBounded ? 0.8 : 0.0;
    // (and under a jerk box the refinement of the inputs, JerkProfileRefiner, is worth more of the checks: 1 s
    // medians on hysst_tunnel 4.49 / 4.38 / 4.23 / 4.36 / 4.20 s at shares 0.3 / 0.5 / 0.7 / 0.8 / 0.9, 30 seeds)
    if (!shareSet_ && !getPaper())
        refinementShare_ = profiling_ ? jerkBoxRefinementShare : defaultRefinementShare;
    if (collisionInclusive_ && !validator_->getCollisionModel())
        throw ompl::Exception(getName() + ": collision_inclusive needs a collision model in the motion validator");
    // The bounds on time hold through contacts only when the collision model keeps the position
    boundsHold_ = !collisionInclusive_ || validator_->getCollisionModel()->keepsPosition();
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

void cirrt::CIRRTstar::freeMemory()
{
    for (Node &n : nodes_)
    {
        if (n.omplState != nullptr)
            si_->freeState(n.omplState);
        if (n.omplPost != nullptr)
            si_->freeState(n.omplPost);
    }
    nodes_.clear();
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
    dropTeam();
    best_ = nullptr;
    collisionNodes_ = 0;
    iterations_ = 0;
    primitives_ = 0;
    checks_ = 0;
    haveGoal_ = false;
    published_ = nullptr;
    publishedTime_ = std::numeric_limits<double>::infinity();
    shortcutDone_ = refused_ = nullptr;
    pruneAt_ = std::numeric_limits<double>::infinity();
    liveNodes_ = 0;
    refinerChecks_ = 0;
    refinements_ = 0;
    restarts_ = 0;
    lastRestart_ = lastImprovement_ = 0;
    lastBestTime_ = std::numeric_limits<double>::infinity();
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

bool cirrt::CIRRTstar::GoalSpecification::operator==(const GoalSpecification &other) const
{
    return sameState(state, other.state) && tolerance == other.tolerance && constraint == other.constraint;
}

bool cirrt::CIRRTstar::inGoal(const KinematicState &s) const
{
    return MulticopterGoalRegion::contains(goal_.state, goal_.tolerance, goal_.constraint, s,
                                           space_->getSpatialDimension());
}

std::size_t cirrt::CIRRTstar::prescreenCount() const
{
    const double k = 2.0 * std::exp(1.0) * std::log(static_cast<double>(std::max<std::size_t>(liveCount(), 1)));
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(k)));
}

bool cirrt::CIRRTstar::feasible(const MinimumJerkPrimitive &primitive)
{
    ++checks_;
    return validator_->isValid(primitive);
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
        ++collisionNodes_;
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
    if (indexed_ || !neighbourIndex_ || nodes_.size() < neighbourIndexMinNodes_)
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
    Candidate c;
    searches_->beginParents(sampled.state, sampled.time, sampled.constraint, false, false);
    const bool found = searches_->next(c);
    primitives_ += searches_->getCostCount();
    return found ? &nodes_[c.id] : nullptr;
}

bool cirrt::CIRRTstar::collisionNode(Node &sampled)
{
    const Node *closest = closestNode(sampled);
    if (closest == nullptr)
        return false;
    const MinimumJerkPrimitive p =
        connect(closest->departure(), closest->time, sampled.state, sampled.time, sampled.constraint);
    ++checks_;
    const CollisionResult hit = validator_->getDetector().firstContact(p);
    if (hit.status != CollisionStatus::Contact)
        return true;  // the sample itself
    // Alg. 2: a collision node at the first contact (whatever else the primitive does: connections to the node
    // are checked in full), with the post-collision node of the collision model
    if (collisionNodeFraction_ < 1.0 && !(rng_.uniform01() < collisionNodeFraction_))
        return true;  // the sample itself, connected as the collision-exclusive planner would
    const Contact &contact = hit.contact;
    if (!(contact.time > minimumDuration))
        return false;  // in contact at once
    const std::optional<KinematicState> post =
        validator_->getCollisionModel()->postCollisionState(contact.preContact, contact.normal);
    if (!post)
        return false;  // not survivable: the sample is discarded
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
    searches_->beginParents(node.state, node.time, node.constraint, !prescreen_, true);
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
        const MinimumJerkPrimitive p = connect(parent.departure(), parent.time, node.state, node.time, node.constraint);
        if (!feasible(p))
            continue;
        if (node.constraint != EndStateConstraint::PositionVelocityAcceleration)
            arrival = p.endState();
        node.parent = &parent;
        node.cost = parent.cost + c.primitiveCost;
        node.edgeCost = c.primitiveCost;
        if (!prescreen_ || ++feasibleCount >= k)
            break;
    }
    primitives_ += searches_->getCostCount();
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
    const std::size_t k = prescreen_ ? prescreenCount() : std::numeric_limits<std::size_t>::max();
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
        if (!feasible(p))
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
    primitives_ += searches_->getCostCount();
}

bool cirrt::CIRRTstar::readGoal(GoalSpecification &goal) const
{
    goal = GoalSpecification{};  // (a goal state has no tolerance and fixes the whole end state)
    if (const auto *state = dynamic_cast<const ompl::base::GoalState *>(pdef_->getGoal().get()))
    {
        goal.state = state->getState()->as<MulticopterStateSpace::StateType>()->kinematicState();
        return true;
    }
    if (const auto *region = dynamic_cast<const MulticopterGoalRegion *>(pdef_->getGoal().get()))
    {
        // the region itself, reached exactly (its threshold is for planners that cannot)
        goal.state = region->getGoalState();
        goal.tolerance = region->getPositionTolerance();
        goal.constraint = region->getEndStateConstraint();
        return true;
    }
    return false;
}

void cirrt::CIRRTstar::retarget()
{
    // the goal nodes are those in the new region
    best_ = nullptr;
    progress_.bestTime.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
    shortcutDone_ = refused_ = nullptr;
    pruneAt_ = std::numeric_limits<double>::infinity();
    withdrawSolution();  // our trajectory to the old goal solves nothing now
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

void cirrt::CIRRTstar::iterate(const NodeSampler::Settings &settings, const ompl::base::PlannerTerminationCondition &ptc)
{
    // Sample() (Sec. III-C)
    const NodeSampler::Sample sampled = sampler_.sample(rng_, settings, tEnd_, SampledTree(*this));
    const bool goalSample = sampled.goal;
    Node n;
    n.state = sampled.state;
    n.time = sampled.time + nodes_.front().time;
    n.constraint = sampled.constraint;
    n.leaf = sampled.leaf;
    // GetCollisionNode (Alg. 2), for samples that are not the goal
    if (!goalSample && collisionInclusive_ && !collisionNode(n))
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
    // what issue 21 added: the earliest arrival from the new node, and the refinement of the best trajectory
    if (arrivalSearch_ && !added->goal && !added->leaf)
        searchArrival(*added, ptc);
    if (refinementShare_ > 0.0 && best_ != nullptr)
        refineBest();
}

void cirrt::CIRRTstar::noteProgress()
{
    if (best_ != nullptr && best_->time != lastBestTime_)
    {
        lastBestTime_ = best_->time;
        lastImprovement_ = iterations_;
    }
    // the k-th restart after restart_after x 2^k iterations without improvement: runs of any length restart a few
    // times, and a tree that the pruning bound keeps small (every sample cut) is not restarted again and again
    const std::uint64_t patience = static_cast<std::uint64_t>(restartAfter_) << std::min<std::uint64_t>(restarts_, 20);
    if (restartAfter_ > 0 && best_ != nullptr && iterations_ - std::max(lastImprovement_, lastRestart_) >= patience)
        restart();
}

std::optional<ompl::base::PlannerStatus> cirrt::CIRRTstar::prepare(bool log)
{
    checkValidity();
    if (!opt_ || pdef_->getOptimizationObjective() != opt_)
        useObjective();  // (a problem definition or objective set after setup())
    if (!readGoal(goal_))
    {
        OMPL_ERROR("%s: the goal must be an ompl::base::GoalState or a cirrt::MulticopterGoalRegion",
                   getName().c_str());
        return ompl::base::PlannerStatus(ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    const bool newGoal = haveGoal_ && !(goal_ == previousGoal_);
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
    const NodeSampler::Settings settings{goalBias_, freeEndFraction_, propagationFraction_, propagationPathBias_,
                                         informedFraction_};
    for (std::uint64_t k = 0; k < iterations && !ptc() && !objectiveSatisfied(); ++k)
    {
        progress_.iterations.store(++iterations_, std::memory_order_relaxed);  // (the iteration under way counts)
        iterate(settings, ptc);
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
        solveTeam(ptc, threads);
    else
    {
        dropTeam();
        runIterations(ptc, iterationLimit_ > 0 ? iterationLimit_ : std::numeric_limits<std::uint64_t>::max());
    }

    // Rewiring may since have lowered the jerk cost of the path to the best goal node (its time, the cost, stays):
    // the trajectory in the problem definition, its only solution (reportBest()), becomes the current one (updated
    // in place: solve() is over)
    if (best_ != nullptr && published_ != nullptr)
        published_->assign(*getBestTrajectory());
    OMPL_DEBUG("%s: %llu refined trajectories taken (%llu of %llu checks), %llu restarts, %zu live nodes",
               getName().c_str(), static_cast<unsigned long long>(refinements_),
               static_cast<unsigned long long>(refinerChecks_), static_cast<unsigned long long>(checks_),
               static_cast<unsigned long long>(restarts_), liveCount());
    OMPL_INFORM("%s: %zu nodes (%zu collision nodes) after %llu iterations; best trajectory time %g s",
                getName().c_str(), getNodeCount(), getCollisionNodeCount(),
                static_cast<unsigned long long>(getIterationCount()), getBestTime());
    return best_ == nullptr ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void cirrt::CIRRTstar::solveTeam(const ompl::base::PlannerTerminationCondition &ptc, unsigned int threads)
{
    syncTeam(threads);
    solveStart_ = getIterationCount();
    std::vector<CIRRTstar *> planners{this};
    for (const std::unique_ptr<CIRRTstar> &w : team_)
        planners.push_back(w.get());
    std::vector<std::uint64_t> quotas;
    teamSatisfied_ = objectiveSatisfied();
    if (!teamSatisfied_ && nextQuotas(planners.size(), quotas))
    {
        // the caller's condition, or a trajectory of any thread that meets the objective (publish())
        const ompl::base::PlannerTerminationCondition satisfied([this] { return teamSatisfied_.load(); });
        ThreadTeam team(threads);
        team.run(
            ompl::base::plannerOrTerminationCondition(ptc, satisfied),
            [&](unsigned int i, const ompl::base::PlannerTerminationCondition &stop) {
                planners[i]->runIterations(
                    ompl::base::PlannerTerminationCondition([&] { return stop() || teamSatisfied_.load(); }),
                    quotas[i]);
            },
            [&] {
                shareBest(planners, false);
                return !teamSatisfied_ && nextQuotas(planners.size(), quotas);
            });
        OMPL_DEBUG("%s: %u threads, %llu rounds, %.3g s waiting at their ends", getName().c_str(), threads,
                   static_cast<unsigned long long>(team.getRounds()), team.getWaitTime());
    }
    shareBest(planners, true);  // (this planner's tree holds the earliest trajectory)
}

bool cirrt::CIRRTstar::nextQuotas(std::size_t planners, std::vector<std::uint64_t> &quotas) const
{
    const std::uint64_t done = getIterationCount() - solveStart_;
    const std::uint64_t left = iterationLimit_ == 0       ? std::numeric_limits<std::uint64_t>::max()
                               : iterationLimit_ > done ? iterationLimit_ - done
                                                        : 0;
    if (left == 0)
        return false;
    const std::uint64_t round =
        exchangeIterations_ > 0 ? exchangeIterations_ : std::numeric_limits<std::uint64_t>::max() / planners;
    quotas.assign(planners, round);
    if (left / planners < round)
        for (std::size_t i = 0; i < planners; ++i)
            quotas[i] = left / planners + (i < left % planners ? 1 : 0);  // the last round: the rest, in fixed shares
    return true;
}

void cirrt::CIRRTstar::dropTeam()
{
    const std::lock_guard<std::mutex> lock(teamMutex_);
    team_.clear();
}

void cirrt::CIRRTstar::syncTeam(unsigned int threads)
{
    {
        const std::lock_guard<std::mutex> lock(teamMutex_);
        while (team_.size() + 1 > threads)
            team_.pop_back();
        while (team_.size() + 1 < threads)
        {
            auto worker = std::make_unique<CIRRTstar>(si_, collisionInclusive_, getName());
            worker->setSeed(static_cast<std::uint_fast32_t>(rng_.uniformInt(0, 0x7fffffff)));
            worker->parent_ = this;
            team_.push_back(std::move(worker));
        }
    }
    for (const std::unique_ptr<CIRRTstar> &w : team_)
    {
        copySettingsTo(*w);
        const Node &root = nodes_.front();
        if (!w->pdef_ || (!w->nodes_.empty() && !(w->nodes_.front().time == root.time &&
                                                  sameState(w->nodes_.front().state, root.state))))
        {
            // a problem definition of its own, its start this planner's root (a tree from another start is dropped)
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si_);
            pdef->addStartState(root.omplState);
            w->clear();
            w->setProblemDefinition(pdef);
        }
        w->pdef_->setGoal(pdef_->getGoal());
        w->pdef_->setOptimizationObjective(pdef_->getOptimizationObjective());
        if (w->setups_ < setups_ || !w->isSetup())
        {
            w->setup_ = false;
            w->setup();
            w->setups_ = setups_;
        }
        if (w->prepare(false))
            throw ompl::Exception(getName() + ": a planning thread could not start on the problem");
    }
}

void cirrt::CIRRTstar::copySettingsTo(CIRRTstar &w) const
{
    // every declared parameter but threads (tests/test_parallel.cpp compares them all), and the record of which of
    // the derived defaults were set
    w.goalBias_ = goalBias_;
    w.collisionInclusive_ = collisionInclusive_;
    w.timeHorizon_ = timeHorizon_;
    w.prescreen_ = prescreen_;
    w.contactTimeTolerance_ = contactTimeTolerance_;
    w.freeEndFraction_ = freeEndFraction_;
    w.propagationFraction_ = propagationFraction_;
    w.shareSet_ = shareSet_;
    w.samplingSet_[0] = samplingSet_[0];
    w.samplingSet_[1] = samplingSet_[1];
    w.propagationPathBias_ = propagationPathBias_;
    w.informedFraction_ = informedFraction_;
    w.arrivalSearch_ = arrivalSearch_;
    w.refinementShare_ = refinementShare_;
    w.collisionNodeFraction_ = collisionNodeFraction_;
    w.restartAfter_ = restartAfter_;
    w.exchangeIterations_ = exchangeIterations_;
    // (the setters that update the tree's searches)
    w.setPruning(pruning_);
    w.setNeighbourIndex(neighbourIndex_);
    w.setNeighbourIndexMinNodes(neighbourIndexMinNodes_);
}

void cirrt::CIRRTstar::shareBest(const std::vector<CIRRTstar *> &planners, bool firstOnly)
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

void cirrt::CIRRTstar::adoptShared(const std::vector<Waypoint> &chain, const CIRRTstar &source)
{
    if (!(chain.front().time == nodes_.front().time && sameState(chain.front().state, nodes_.front().state)))
        throw ompl::Exception(getName() + ": a shared trajectory from another start");  // (syncTeam() prevents it)
    Node *last = insertChain(chain, 1, &nodes_.front());
    updateIndex();
    offerGoal(last);
    publishProgress();
    // (not an improvement of this tree: its restarts stay on their own schedule, as without the exchange; counted,
    // the forest's 1 s median with 2 threads and exchanges every 20 iterations was 5.14 s, not counted 4.83 s)
    if (best_ != nullptr)
        lastBestTime_ = best_->time;
    if (best_ != last || source.shortcutDone_ != source.best_)
        return;  // (the source has not begun refining it: this planner starts on its own)
    // the source's refinement of it goes on here too, from the same chain, profile and step sizes, with this
    // planner's own moves: started again from the chain, the refinements of the threads would restart at every
    // exchange (tunnel, 0.1 s with 2 threads: the more frequent the exchanges, the later the trajectories)
    refined_ = source.refined_;
    profile_ = source.profile_;
    profileScore_ = source.profileScore_;
    refiner_.setStep(source.refiner_.getStep());
    profileRefiner_.setStepScale(source.profileRefiner_.getStepScale());
    shortcutDone_ = best_;
    refused_ = source.refused_ == source.best_ ? best_ : nullptr;
}

void cirrt::CIRRTstar::publishProgress()
{
    constexpr auto relaxed = std::memory_order_relaxed;
    progress_.iterations.store(iterations_, relaxed);
    progress_.nodes.store(nodes_.size(), relaxed);
    progress_.collisionNodes.store(collisionNodes_, relaxed);
    progress_.primitives.store(primitives_, relaxed);
    progress_.checks.store(checks_, relaxed);
    progress_.refinements.store(refinements_, relaxed);
    progress_.restarts.store(restarts_, relaxed);
    progress_.bestTime.store(ownBestTime(), relaxed);
}

std::uint64_t cirrt::CIRRTstar::overTeam(std::atomic<std::uint64_t> Progress::*count) const
{
    std::uint64_t sum = (progress_.*count).load(std::memory_order_relaxed);
    const std::lock_guard<std::mutex> lock(teamMutex_);
    for (const std::unique_ptr<CIRRTstar> &w : team_)
        sum += (w->progress_.*count).load(std::memory_order_relaxed);
    return sum;
}

std::size_t cirrt::CIRRTstar::getNodeCount() const
{
    return static_cast<std::size_t>(overTeam(&Progress::nodes));
}

std::size_t cirrt::CIRRTstar::getCollisionNodeCount() const
{
    return static_cast<std::size_t>(overTeam(&Progress::collisionNodes));
}

std::uint64_t cirrt::CIRRTstar::getIterationCount() const
{
    return overTeam(&Progress::iterations);
}

std::uint64_t cirrt::CIRRTstar::getPrimitiveCount() const
{
    return overTeam(&Progress::primitives);
}

std::uint64_t cirrt::CIRRTstar::getRefinementCount() const
{
    return overTeam(&Progress::refinements);
}

std::uint64_t cirrt::CIRRTstar::getRestartCount() const
{
    return overTeam(&Progress::restarts);
}

std::uint64_t cirrt::CIRRTstar::getCollisionCheckCount() const
{
    return overTeam(&Progress::checks);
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
    refiner_ = TrajectoryRefiner(validator_.get(), reachability_, bounds_, d, minimumDuration);
    profileRefiner_ = JerkProfileRefiner(validator_.get(), reachability_, bounds_, jerkLow_, jerkHigh_, d,
                                         {goal_.state, goal_.tolerance, goal_.constraint}, collisionInclusive_,
                                         horizon(), minimumDuration);
    sampler_ = NodeSampler(space_, goal_.state, goal_.tolerance, goal_.constraint, bounds_, boundsHold_, jerkLow_,
                           jerkHigh_, minimumDuration);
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
    return timeHorizon_ > 0.0 ? std::min(timeHorizon_, bound) : bound;
}

void cirrt::CIRRTstar::updatePruning()
{
    pruneAt_ = pruning_ && boundsHold_ && best_ != nullptr ? best_->time : std::numeric_limits<double>::infinity();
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
    const std::optional<double> T =
        earliestFeasibleDuration(earliest, latest * (1 - 1e-9), arrivalScan, [&](double duration) {
            if (!reachable(from, to, duration, goal_.constraint))
                return false;
            ++primitives_;
            return feasible(connect(from, node.time, to, node.time + duration, goal_.constraint));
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
    std::vector<Waypoint> chain;
    for (const Node *n = best_; n != nullptr; n = n->parent)
    {
        Waypoint w;
        w.state = n->state;
        w.time = n->time;
        // the intermediate states are fixed whole (their free components were taken from their primitives)
        w.constraint = n == best_ ? n->constraint : EndStateConstraint::PositionVelocityAcceleration;
        w.collision = n->collision;
        w.post = n->post;
        w.obstacle = n->obstacle;
        w.point = n->point;
        w.normal = n->normal;
        chain.push_back(w);
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

void cirrt::CIRRTstar::refineBest()
{
    // within the share of the checks: refinement checks <= share / (1 - share) x the tree's checks
    const double allowed = refinementShare_ / (1.0 - refinementShare_) * static_cast<double>(checks_ - refinerChecks_);
    if (static_cast<double>(refinerChecks_) >= allowed || best_ == refused_)
        return;  // (the check refused what the refiner made of this best: wait for a new one)
    const auto spent = [this] {
        return refiner_.getCheckCount() + profileRefiner_.getCheckCount();
    };
    const std::uint64_t start = spent();
    const auto within = [&] { return static_cast<double>(refinerChecks_ + spent() - start) < allowed; };
    if (shortcutDone_ != best_)
    {
        // a new best trajectory from the tree: its segments at their earliest, then shortcuts
        refined_ = bestChain();
        refiner_.retime(refined_);
        refiner_.shortcut(refined_);
        refiner_.resetStep();
        if (profiling_)
        {
            // its input, from which the profile's moves start
            profile_ = profileRefiner_.profileOf(refined_, profilePieces);
            profileRefiner_.simulate(refined_.front(), profile_, profileScore_);
            profileRefiner_.resetStep();
        }
    }
    else if (!profiling_ && (refiner_.converged() || refined_.size() < 3) &&
             refiner_.subdivide(refined_, mostWaypoints))
        refiner_.resetStep();  // more freedom for the perturbations (a single segment has none to move)
    bool improved = false;
    for (int k = 0; k < 16 && within(); ++k)
        improved = (profiling_ ? profileRefiner_.improve(refined_.front(), profile_, profileScore_, rng_)
                               : refiner_.perturb(refined_, rng_)) ||
                   improved;
    // the refined chain, or under a jerk box the earlier of the retimed chain and the profile's flight
    std::vector<Waypoint> candidate = refined_;
    bool fromProfile = false;
    if (profiling_ && improved && profileScore_ < std::min(best_->time, refined_.back().time))
    {
        candidate = profileRefiner_.simulate(refined_.front(), profile_, profileScore_);
        fromProfile = true;
    }
    const std::uint64_t used = spent() - start;
    refinerChecks_ += used;
    checks_ += used;
    if (candidate.size() >= 2 && candidate.back().time < best_->time)
    {
        if (!adoptChain(candidate))
        {
            // refused by the check: refining the same best again would give the same (the profile's moves would
            // not: they start again from the best)
            if (!fromProfile)
                refused_ = best_;
            shortcutDone_ = nullptr;
            return;
        }
        if (fromProfile)
            refined_ = std::move(candidate);  // (the chain of the new nodes, as the refiner's chain after an adoption)
    }
    shortcutDone_ = best_;
}

bool cirrt::CIRRTstar::adoptChain(const std::vector<Waypoint> &chain)
{
    // checked as the trajectory it is, independently of the refiner's tests
    MulticopterTrajectory trajectory(si_);
    const World &world = *validator_->getDetector().getWorld();
    for (std::size_t k = 1; k < chain.size(); ++k)
    {
        std::optional<TrajectoryCollision> collision;
        if (chain[k].collision)
            collision = TrajectoryCollision{chain[k].time, chain[k].point, chain[k].normal, chain[k].state,
                                            chain[k].post, world.getObstacleName(chain[k].obstacle)};
        trajectory.append(chain[k - 1].time, TrajectoryRefiner::segment(chain, k), collision);
    }
    if (!trajectory.check())
        return false;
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
    ++refinements_;
    // the earliest of the new nodes in the goal region becomes the best (a moved waypoint may have entered it)
    for (Node *n = last; n != old[k - 1]; n = n->parent)
        offerGoal(n);
    return true;
}

cirrt::CIRRTstar::Node *cirrt::CIRRTstar::insertChain(const std::vector<Waypoint> &chain, std::size_t from,
                                                      Node *parent)
{
    for (std::size_t k = from; k < chain.size(); ++k)
    {
        const Waypoint &w = chain[k];
        Node n;
        n.state = w.state;
        n.time = w.time;
        n.constraint = w.constraint;
        n.leaf = k + 1 == chain.size() && w.constraint != EndStateConstraint::PositionVelocityAcceleration;
        n.collision = w.collision;
        n.post = w.post;
        n.obstacle = w.obstacle;
        n.point = w.point;
        n.normal = w.normal;
        n.parent = parent;
        n.edgeCost = TrajectoryRefiner::segment(chain, k).getCost();
        n.cost = parent->cost + n.edgeCost;
        n.goal = k + 1 == chain.size() || inGoal(n.state);
        parent = addNode(n);
    }
    return parent;
}

void cirrt::CIRRTstar::restart()
{
    // a new tree that holds the root and the best trajectory (already refined), the pruning bound its time: the
    // samples explore again, now only where an earlier arrival may be (CForest's trees share the best cost; here
    // they follow each other)
    const std::vector<Waypoint> chain = bestChain();
    const bool refining = shortcutDone_ == best_;  // (refined_ belongs to this best)
    for (Node &n : nodes_)
    {
        si_->freeState(n.omplState);
        if (n.omplPost != nullptr)
            si_->freeState(n.omplPost);
    }
    nodes_.clear();
    collisionNodes_ = 0;
    liveNodes_ = 0;
    best_ = nullptr;
    useLinearScans();
    Node root;
    root.state = chain.front().state;
    root.time = chain.front().time;
    best_ = insertChain(chain, 1, addNode(root));
    shortcutDone_ = refining ? best_ : nullptr;
    refused_ = nullptr;
    updatePruning();
    ++restarts_;
    lastRestart_ = iterations_;
}

void cirrt::CIRRTstar::reportBest()
{
    tEnd_ = best_->time - nodes_.front().time;
    progress_.bestTime.store(ownBestTime(), std::memory_order_relaxed);
    updatePruning();
    // reported at once, so that a termination condition on the solution (or a user watching the problem
    // definition) sees it (an other thread's through this planner)
    (parent_ != nullptr ? *parent_ : *this).publish(*this);
}

void cirrt::CIRRTstar::publish(const CIRRTstar &from)
{
    const std::lock_guard<std::mutex> lock(publishMutex_);
    const double time = from.ownBestTime();
    if (!(time < publishedTime_))
        return;  // (another thread's is earlier)
    // in place of the earlier one (addSolutionPath() appends: the problem definition would otherwise hold every
    // improvement)
    withdrawSolution();
    published_ = from.getBestTrajectory();
    publishedTime_ = time;
    const bool satisfied = satisfies(time);
    ompl::base::PlannerSolution solution(published_);
    solution.setPlannerName(getName());
    solution.setOptimized(opt_, ompl::base::Cost(time), satisfied);
    pdef_->addSolutionPath(solution);
    if (const auto &callback = pdef_->getIntermediateSolutionCallback())
    {
        std::vector<const ompl::base::State *> states;
        for (const Node *k = from.best_; k != nullptr; k = k->parent)
            states.push_back(k->omplState);
        std::reverse(states.begin(), states.end());
        callback(this, states, ompl::base::Cost(time));
    }
    if (satisfied)
        teamSatisfied_ = true;
}

void cirrt::CIRRTstar::withdrawSolution()
{
    if (published_ == nullptr)
        return;
    // the problem definition can only clear all its solutions: the others (another planner's) go back
    std::vector<ompl::base::PlannerSolution> others;
    for (const ompl::base::PlannerSolution &s : pdef_->getSolutions())
        if (s.path_ != published_)
            others.push_back(s);
    pdef_->clearSolutionPaths();
    for (const ompl::base::PlannerSolution &s : others)
        pdef_->addSolutionPath(s);
    published_ = nullptr;
    publishedTime_ = std::numeric_limits<double>::infinity();
}

double cirrt::CIRRTstar::ownBestTime() const
{
    return best_ == nullptr ? std::numeric_limits<double>::infinity() : best_->time - nodes_.front().time;
}

double cirrt::CIRRTstar::getBestTime() const
{
    double best = progress_.bestTime.load(std::memory_order_relaxed);
    const std::lock_guard<std::mutex> lock(teamMutex_);
    for (const std::unique_ptr<CIRRTstar> &w : team_)
        best = std::min(best, w->progress_.bestTime.load(std::memory_order_relaxed));
    return best;
}

cirrt::MulticopterTrajectoryPtr cirrt::CIRRTstar::getBestTrajectory() const
{
    if (best_ == nullptr)
        return nullptr;
    std::vector<const Node *> chain;
    for (const Node *n = best_; n != nullptr; n = n->parent)
        chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    auto trajectory = std::make_shared<MulticopterTrajectory>(si_);
    const World &world = *validator_->getDetector().getWorld();
    for (std::size_t i = 1; i < chain.size(); ++i)
    {
        const Node &from = *chain[i - 1], &to = *chain[i];
        std::optional<TrajectoryCollision> collision;
        if (to.collision)
        {
            TrajectoryCollision c;
            c.time = to.time;
            c.point = to.point;
            c.normal = to.normal;
            c.before = to.state;
            c.after = to.post;
            c.obstacle = world.getObstacleName(to.obstacle);
            collision = c;
        }
        trajectory->append(from.time, connect(from.departure(), from.time, to.state, to.time, to.constraint),
                           collision);
    }
    return trajectory;
}

void cirrt::CIRRTstar::getPlannerData(ompl::base::PlannerData &data) const
{
    ompl::base::Planner::getPlannerData(data);
    addTreeTo(data);
    for (const std::unique_ptr<CIRRTstar> &w : team_)
        w->addTreeTo(data);  // (every thread's tree: a forest of as many start vertices)
    data.properties["iterations INTEGER"] = std::to_string(getIterationCount());
    data.properties["nodes INTEGER"] = std::to_string(getNodeCount());
    data.properties["collision nodes INTEGER"] = std::to_string(getCollisionNodeCount());
    data.properties["primitives INTEGER"] = std::to_string(getPrimitiveCount());
    data.properties["collision checks INTEGER"] = std::to_string(getCollisionCheckCount());
    data.properties["refinements INTEGER"] = std::to_string(getRefinementCount());
    data.properties["restarts INTEGER"] = std::to_string(getRestartCount());
    data.properties["threads INTEGER"] = std::to_string(team_.size() + 1);
}

void cirrt::CIRRTstar::addTreeTo(ompl::base::PlannerData &data) const
{
    // every node's vertex: collision nodes have a post-collision vertex joined by a zero-cost edge, and their
    // children leave from it
    const auto vertexOf = [](const Node &n) { return n.collision ? n.omplPost : n.omplState; };
    for (const Node &n : nodes_)
    {
        const ompl::base::PlannerDataVertex v(n.omplState, n.collision ? COLLISION : REGULAR);
        if (n.parent == nullptr)
            data.addStartVertex(v);
        else if (n.goal)
            data.addGoalVertex(v);
        else
            data.addVertex(v);
        if (n.collision)
            data.addEdge(v, ompl::base::PlannerDataVertex(n.omplPost, POST_COLLISION), ompl::base::PlannerDataEdge(),
                         ompl::base::Cost(0.0));
    }
    for (const Node &n : nodes_)
        if (n.parent != nullptr)
            data.addEdge(
                ompl::base::PlannerDataVertex(vertexOf(*n.parent), n.parent->collision ? POST_COLLISION : REGULAR),
                ompl::base::PlannerDataVertex(n.omplState, n.collision ? COLLISION : REGULAR),
                ompl::base::PlannerDataEdge(), ompl::base::Cost(n.edgeCost));
}
