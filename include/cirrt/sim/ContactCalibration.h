// ContactCalibration and calibrateContact(): MuJoCo contact damping and friction fitted to the model.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_CONTACT_CALIBRATION_
#define CIRRT_SIM_CONTACT_CALIBRATION_

#include "cirrt/sim/ContactParameters.h"
#include "cirrt/sim/VehicleParameters.h"

#include <vector>

namespace cirrt
{
    /** \brief The contact parameters found for a collision model, and how well the engine then follows it. */
    struct ContactCalibration
    {
        /** \brief The calibrated parameters (stiffness and impedance as given, damping and friction found). */
        ContactParameters parameters;
        /** \brief Restitution of a normal impact in the engine with these parameters (the mean over where in
            a time step the contact begins), and its error from the model's e. */
        double restitution{0.0}, restitutionResidual{0.0};
        /** \brief Incidence angles (rad) at which the tangential velocity change was measured, the change
            over the normal speed, |dv_t| / |v_n|, in the engine and by the model (seed paper Sec. V-A:
            kappa (1 + e) theta), one entry per angle. */
        std::vector<double> angles, tangentialEngine, tangentialModel;
        /** \brief Largest |engine - model| of the tangential change over the normal speed. */
        double tangentialResidual{0.0};
    };

    /** \brief Find the contact damping for which a normal impact of the cage on a wall gives the restitution
        \e e of the collision model, and the friction coefficient in [0, 1] for which the tangential velocity
        change follows the kappa law x_t+ = x_t - kappa (1 + e) theta |x_n| (seed paper, Sec. V-A) most
        closely: the smallest largest error over incidence angles of 15, 30, 45, 60 and 75 degrees (Coulomb
        friction cannot follow a law linear in the angle: it slides, then the cage rolls; the residual is
        reported). kappa = 0 gives no friction.

        Each trial throws the vehicle's cage, without gravity or thrust, at a wall at the normal speed
        \e impactSpeed in a SimulationModel with \e base's stiffness and impedance and the given time step, and
        reads the velocity of the body before and after the contact; the velocity changes are averaged over
        four starting distances spread over one step's travel, because the engine's restitution depends on
        where in a step the contact begins (linearly: +-0.02 about the mean at 1 ms, +-0.005 at 0.25 ms; it does
        not depend on the speed). The damping is found by regula falsi (restitution falls as damping grows),
        the friction by a scan and a golden-section search.
        \throws ompl::Exception for e outside (0, 1), negative kappa, bad vehicle or base parameters, a
        non-positive speed or time step, or when no damping in [0, min(20 sqrt(stiffness), 0.5 / timestep)]
        gives e (above that the explicit step overshoots and the restitution is no longer monotonic). */
    ContactCalibration calibrateContact(double e, double kappa, const VehicleParameters &vehicle,
                                        const ContactParameters &base = ContactParameters{},
                                        double impactSpeed = 3.0, double timestep = 1e-3);
}  // namespace cirrt

#endif
