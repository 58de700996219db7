// IncumbentRefiner: one step of refinement of the best trajectory within its share of the checks.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/IncumbentRefiner.h"

#include "cirrt/collision/MulticopterMotionValidator.h"
#include "cirrt/planners/MulticopterTrajectory.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace
{
    /** The profile of a new incumbent for JerkProfileRefiner: about this many pieces of constant jerk. */
    constexpr std::size_t profilePieces = 6;

    /** TrajectoryRefiner::subdivide() splits segments up to this many waypoints. */
    constexpr std::size_t mostWaypoints = 32;

    /** Moves of one refine() call (fewer when the share is spent). */
    constexpr int movesPerCall = 16;
}  // namespace

cirrt::IncumbentRefiner::IncumbentRefiner(ompl::base::SpaceInformationPtr si)
  : si_(std::move(si)), profileScore_(std::numeric_limits<double>::infinity())
{
}

void cirrt::IncumbentRefiner::configure(const TrajectoryRefiner &waypoints, const JerkProfileRefiner &inputs,
                                        bool moveInputs)
{
    waypoints_ = waypoints;
    inputs_ = inputs;
    moveInputs_ = moveInputs;
}

void cirrt::IncumbentRefiner::start(std::vector<Waypoint> chain)
{
    // its segments at their earliest, then shortcuts; under a jerk box, its input, from which the moves start
    refined_ = std::move(chain);
    waypoints_.retime(refined_);
    waypoints_.shortcut(refined_);
    waypoints_.resetStep();
    if (moveInputs_)
    {
        profile_ = inputs_.profileOf(refined_, profilePieces);
        inputs_.simulate(refined_.front(), profile_, profileScore_);
        inputs_.resetStep();
    }
}

std::optional<std::vector<cirrt::Waypoint>>
cirrt::IncumbentRefiner::refine(Key best, double bestTime, const std::function<std::vector<Waypoint>()> &chainOf,
                                double share, std::uint64_t &checks, ompl::RNG &rng)
{
    // refinement checks <= share / (1 - share) x the other checks
    const double allowed = share / (1.0 - share) * static_cast<double>(checks - checks_);
    if (static_cast<double>(checks_) >= allowed || best == refused_)
        return std::nullopt;  // (the check refused what the waypoint moves made of this incumbent: wait for another)
    const std::uint64_t before = spent();
    const auto within = [&] { return static_cast<double>(checks_ + spent() - before) < allowed; };
    if (done_ != best)
        start(chainOf());
    else if (!moveInputs_ && (waypoints_.converged() || refined_.size() < 3) &&
             waypoints_.subdivide(refined_, mostWaypoints))
        waypoints_.resetStep();  // more freedom for the perturbations (a single segment has none to move)
    bool improved = false;
    for (int k = 0; k < movesPerCall && within(); ++k)
        improved = (moveInputs_ ? inputs_.improve(refined_.front(), profile_, profileScore_, rng)
                                : waypoints_.perturb(refined_, rng)) ||
                   improved;
    // the refined chain, or under a jerk box the earlier of it and the profile's flight
    std::vector<Waypoint> candidate = refined_;
    bool fromProfile = false;
    if (moveInputs_ && improved && profileScore_ < std::min(bestTime, refined_.back().time))
    {
        candidate = inputs_.simulate(refined_.front(), profile_, profileScore_);
        fromProfile = true;
    }
    const std::uint64_t used = spent() - before;
    checks_ += used;
    checks += used;
    if (candidate.size() < 2 || !(candidate.back().time < bestTime))
    {
        done_ = best;
        return std::nullopt;
    }
    if (!passes(candidate))
    {
        // the waypoint moves would make the same again from this incumbent (the profile's would not: they start
        // again from it)
        if (!fromProfile)
            refused_ = best;
        done_ = nullptr;
        return std::nullopt;
    }
    if (fromProfile)
        refined_ = candidate;  // (the refiner goes on from the chain the tree takes)
    return candidate;
}

bool cirrt::IncumbentRefiner::passes(const std::vector<Waypoint> &chain) const
{
    const auto *validator = dynamic_cast<const MulticopterMotionValidator *>(si_->getMotionValidator().get());
    if (validator == nullptr)
        throw ompl::Exception("IncumbentRefiner: the motion validator must be a cirrt::MulticopterMotionValidator");
    return MulticopterTrajectory::fromChain(si_, chain, *validator->getDetector().getWorld())->check();
}

void cirrt::IncumbentRefiner::continueFrom(const IncumbentRefiner &source, Key sourceBest, Key best)
{
    refined_ = source.refined_;
    profile_ = source.profile_;
    profileScore_ = source.profileScore_;
    waypoints_.setStep(source.waypoints_.getStep());
    inputs_.setStepScale(source.inputs_.getStepScale());
    done_ = best;
    refused_ = source.refused_ == sourceBest ? best : nullptr;
}
