// calibrateContact(): simulated wall impacts; damping by regula falsi, friction by golden section.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/ContactCalibration.h"

#include "cirrt/collision/RestitutionCollisionModel.h"
#include "cirrt/collision/World.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/sim/SimulationModel.h"

#include <boost/math/constants/constants.hpp>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
    /** The velocity change of one impact of the cage on the wall x = 0 (outward normal -x). */
    struct Impact
    {
        /** -v_n+ / v_n- */
        double restitution;
        /** (|v_t-| - |v_t+|) / |v_n-| */
        double tangential;
    };

    /** Throws the cage at the wall at normal speed \e speed and incidence angle \e angle (no gravity, rotors
        off), starting (2 + phase) steps' travel from it. */
    Impact throwAtWall(cirrt::SimulationModel &sim, double speed, double angle, double phase)
    {
        sim.reset();
        const double r = sim.getVehicle().cageRadius;
        const Eigen::Vector3d before(speed, speed * std::tan(angle), 0.0);
        sim.setVehicleState(Eigen::Vector3d(-r - (2.0 + phase) * speed * sim.getTimestep(), 0.0, 0.0), before);
        bool touched = false;
        const int steps = static_cast<int>(std::ceil(1.0 / sim.getTimestep()));
        for (int i = 0; i < steps; ++i)
        {
            sim.step();
            const bool touching = sim.getCageContactCount() > 0;
            if (touched && !touching)
            {
                const Eigen::Vector3d after = sim.getVelocity();
                return {-after.x() / before.x(), (before.y() - std::abs(after.y())) / before.x()};
            }
            touched = touched || touching;
        }
        throw ompl::Exception("calibrateContact: the cage did not leave the wall within 1 s (stiffness too low?)");
    }

    /** The collision model's tangential velocity change over the normal speed, |dv_t| / |v_n|, at incidence
        \e angle (seed paper Sec. V-A, Eq. 4): from RestitutionCollisionModel itself, the one place of the law. */
    double kappaLaw(double e, double kappa, double angle)
    {
        const cirrt::RestitutionCollisionModel model(e, kappa, std::numeric_limits<double>::max());
        cirrt::KinematicState pre;
        pre.velocity = Eigen::Vector3d(std::sin(angle), -std::cos(angle), 0.0);  // into a wall of normal +y
        const auto post = model.postCollisionState(pre, Eigen::Vector3d::UnitY());
        return std::abs(pre.velocity.x() - post->velocity.x()) / std::cos(angle);
    }

    /** The impact averaged over where in a time step the contact begins: the engine detects a contact at the
        start of a step, so the cage has penetrated by a fraction of a step's travel when the contact force first
        acts, and the restitution falls linearly with that fraction (by 0.04 over a step at 1 ms and e = 0.43;
        the phase of a real impact is arbitrary). */
    Impact averageImpact(cirrt::SimulationModel &sim, double speed, double angle)
    {
        // the restitution is linear in the phase, so the mean over the midpoints of four quarters is exact
        constexpr int kPhases = 4;
        Impact mean{0.0, 0.0};
        for (int i = 0; i < kPhases; ++i)
        {
            const Impact impact = throwAtWall(sim, speed, angle, (i + 0.5) / kPhases);
            mean.restitution += impact.restitution / kPhases;
            mean.tangential += impact.tangential / kPhases;
        }
        return mean;
    }

    /** The root of f, continuous and falling on [lo, hi] with f(lo) >= 0 >= f(hi), by the Illinois variant of
        regula falsi (superlinear; the restitution is smooth in the damping), to |f| < tolerance. */
    template <typename F>
    double fallingRoot(F f, double lo, double hi, double flo, double fhi, double tolerance)
    {
        double x = lo;
        int side = 0;
        for (int i = 0; i < 100; ++i)
        {
            x = (lo * fhi - hi * flo) / (fhi - flo);
            const double fx = f(x);
            if (std::abs(fx) < tolerance)
                break;
            if (fx > 0.0)
            {
                lo = x;
                flo = fx;
                if (side == -1)
                    fhi /= 2.0;
                side = -1;
            }
            else
            {
                hi = x;
                fhi = fx;
                if (side == 1)
                    flo /= 2.0;
                side = 1;
            }
        }
        return x;
    }
}  // namespace

cirrt::ContactCalibration cirrt::calibrateContact(double e, double kappa, const VehicleParameters &vehicle,
                                                  const ContactParameters &base, double impactSpeed,
                                                  double timestep)
{
    if (!std::isfinite(e) || e <= 0.0 || e >= 1.0)
        throw ompl::Exception("calibrateContact: the restitution e must be in (0, 1), got " + formatNumber(e));
    if (!std::isfinite(kappa) || kappa < 0.0)
        throw ompl::Exception("calibrateContact: kappa must be non-negative and finite, got " +
                              formatNumber(kappa));
    if (!std::isfinite(impactSpeed) || impactSpeed <= 0.0)
        throw ompl::Exception("calibrateContact: the impact speed must be positive and finite, got " +
                              formatNumber(impactSpeed));
    base.validate();

    World wall;
    wall.addObstacle(ConvexObstacle::box("wall", Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(2.0, 20.0, 20.0)));
    ContactParameters contact = base;
    contact.friction = 0.0;
    // no gravity and idle rotors (reset's commands of 0): no force but the contact's acts on the cage
    SimulationModel sim(wall, vehicle, contact, 0.0, timestep);

    const auto restitutionAt = [&](double damping)
    {
        contact.damping = damping;
        sim.setContact(contact);
        return averageImpact(sim, impactSpeed, 0.0).restitution;
    };
    // beyond damping ~ 1 / (2 dt) the explicit step overshoots and the restitution grows again: search below it
    const double dampingMax = std::min(20.0 * std::sqrt(base.stiffness), 0.5 / timestep);
    const double elastic = restitutionAt(0.0), dampest = restitutionAt(dampingMax);
    if (elastic < e || dampest > e)
        throw ompl::Exception("calibrateContact: no damping in [0, " + formatNumber(dampingMax) +
                              "] gives the restitution " + formatNumber(e) + " at stiffness " +
                              formatNumber(base.stiffness));
    contact.damping = fallingRoot([&](double b) { return restitutionAt(b) - e; }, 0.0, dampingMax, elastic - e,
                                  dampest - e, 1e-6);

    ContactCalibration result;
    result.restitution = restitutionAt(contact.damping);
    result.restitutionResidual = result.restitution - e;

    const double pi = boost::math::constants::pi<double>();
    for (double degrees : {15.0, 30.0, 45.0, 60.0, 75.0})
    {
        result.angles.push_back(degrees * pi / 180.0);
        result.tangentialModel.push_back(kappaLaw(e, kappa, result.angles.back()));
    }
    const auto tangentialAt = [&](double friction)
    {
        contact.friction = friction;
        sim.setContact(contact);
        std::vector<double> changes;
        double worst = 0.0;
        for (std::size_t i = 0; i < result.angles.size(); ++i)
        {
            changes.push_back(averageImpact(sim, impactSpeed, result.angles[i]).tangential);
            worst = std::max(worst, std::abs(changes.back() - result.tangentialModel[i]));
        }
        return std::make_pair(worst, changes);
    };
    const auto worstAt = [&](double friction) { return tangentialAt(friction).first; };
    // Coulomb friction cannot follow a law linear in the angle (it slides, then the cage rolls), so the friction
    // is the one with the smallest largest error over the angles: a scan of [0, 1] in steps of 0.2, then a
    // golden-section search around the best (beyond 1 friction only adds the soft tangential constraint's
    // spring-back).
    double best = 0.0;
    if (kappa > 0.0)
    {
        double bestError = worstAt(0.0);
        for (int i = 1; i <= 5; ++i)
        {
            const double error = worstAt(0.2 * i);
            if (error < bestError)
                std::tie(best, bestError) = std::make_pair(0.2 * i, error);
        }
        const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
        double lo = std::max(0.0, best - 0.2), hi = std::min(1.0, best + 0.2);
        double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
        double f1 = worstAt(x1), f2 = worstAt(x2);
        for (int i = 0; i < 10; ++i)
        {
            if (f1 < f2)
            {
                hi = x2;
                std::tie(x2, f2) = std::make_pair(x1, f1);
                x1 = hi - ratio * (hi - lo);
                f1 = worstAt(x1);
            }
            else
            {
                lo = x1;
                std::tie(x1, f1) = std::make_pair(x2, f2);
                x2 = lo + ratio * (hi - lo);
                f2 = worstAt(x2);
            }
        }
        const double refined = 0.5 * (lo + hi);
        if (worstAt(refined) < bestError)
            best = refined;
    }
    std::tie(result.tangentialResidual, result.tangentialEngine) = tangentialAt(best);
    result.parameters = contact;
    return result;
}
