/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/sim/ContactCalibration.h"

#include "cirrt/collision/World.h"
#include "cirrt/sim/SimulationModel.h"
#include "cirrt/util/Format.h"

#include <boost/math/constants/constants.hpp>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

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

    double kappaLaw(double e, double kappa, double angle)
    {
        // seed paper Sec. V-A, |dv_t| / |v_n|, stopped at v_t+ = 0
        return std::min(kappa * (1.0 + e) * angle, std::tan(angle));
    }

    /** The impact averaged over where in a time step the contact begins: the engine detects a contact at the
        start of a step, so the cage has penetrated by a fraction of a step's travel when the contact force first
        acts, and the restitution falls linearly with that fraction (by 0.04 over a step at 1 ms and e = 0.43;
        the phase of a real impact is arbitrary). */
    Impact averageImpact(cirrt::SimulationModel &sim, double speed, double angle)
    {
        constexpr int kPhases = 8;
        Impact mean{0.0, 0.0};
        for (int i = 0; i < kPhases; ++i)
        {
            const Impact impact = throwAtWall(sim, speed, angle, (i + 0.5) / kPhases);
            mean.restitution += impact.restitution / kPhases;
            mean.tangential += impact.tangential / kPhases;
        }
        return mean;
    }

    template <typename F>
    double bisect(double lo, double hi, F increasing)
    {
        for (int i = 0; i < 50 && hi - lo > 1e-7 * (1.0 + hi); ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (increasing(mid) ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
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
    // rotors off: the thrust range starts at 0, so that no force but the contact's acts on the cage
    VehicleParameters unpowered = vehicle;
    unpowered.thrustMin = 0.0;
    SimulationModel sim(wall, unpowered, contact, 0.0, timestep);

    const auto restitutionAt = [&](double damping)
    {
        contact.damping = damping;
        sim.setContact(contact);
        return averageImpact(sim, impactSpeed, 0.0).restitution;
    };
    // beyond damping ~ 1 / (2 dt) the explicit step overshoots and the restitution grows again: search below it
    const double dampingMax = std::min(20.0 * std::sqrt(base.stiffness), 0.5 / timestep);
    if (restitutionAt(0.0) < e || restitutionAt(dampingMax) > e)
        throw ompl::Exception("calibrateContact: no damping in [0, " + formatNumber(dampingMax) +
                              "] gives the restitution " + formatNumber(e) + " at stiffness " +
                              formatNumber(base.stiffness));
    contact.damping = bisect(0.0, dampingMax, [&](double b) { return restitutionAt(b) < e; });

    ContactCalibration result;
    result.restitution = restitutionAt(contact.damping);
    result.restitutionResidual = result.restitution - e;

    const double pi = boost::math::constants::pi<double>();
    const double reference = pi / 4.0;
    const auto tangentialAt = [&](double friction, double angle)
    {
        contact.friction = friction;
        sim.setContact(contact);
        return averageImpact(sim, impactSpeed, angle).tangential;
    };
    const double target = kappaLaw(e, kappa, reference);
    contact.friction =
        kappa == 0.0 ? 0.0 : bisect(0.0, 2.0, [&](double mu) { return tangentialAt(mu, reference) > target; });
    for (double degrees : {15.0, 30.0, 45.0, 60.0, 75.0})
    {
        const double angle = degrees * pi / 180.0;
        result.angles.push_back(angle);
        result.tangentialEngine.push_back(tangentialAt(contact.friction, angle));
        result.tangentialModel.push_back(kappaLaw(e, kappa, angle));
        const double error = std::abs(result.tangentialEngine.back() - result.tangentialModel.back());
        result.tangentialResidual = std::max(result.tangentialResidual, error);
    }
    result.parameters = contact;
    return result;
}
