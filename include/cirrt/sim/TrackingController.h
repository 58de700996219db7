// TrackingController: cascaded SO(3) position and attitude control (Lee et al.), its gains and outputs.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_TRACKING_CONTROLLER_
#define CIRRT_SIM_TRACKING_CONTROLLER_

#include "cirrt/sim/VehicleParameters.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace cirrt
{
    /** \brief A point of the trajectory to track: position, velocity, acceleration and jerk (world frame). */
    struct TrackingReference
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()}, velocity{Eigen::Vector3d::Zero()};
        Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()}, jerk{Eigen::Vector3d::Zero()};
    };

    /** \brief What the controller knows of the vehicle: position and velocity (world frame), attitude (body to
        world) and body rates (body frame). */
    struct VehicleEstimate
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()}, velocity{Eigen::Vector3d::Zero()};
        Eigen::Matrix3d attitude{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d bodyRates{Eigen::Vector3d::Zero()};
    };

    /** \brief Gains of TrackingController, per unit mass and inertia (so they are natural frequencies squared and
        damping terms, independent of the vehicle's size). The defaults: position loop 4 rad/s, damping 0.9;
        attitude loop 18 rad/s, damping 0.8 (a third of the bandwidth the 0.03 s rotor lag allows is left as
        margin); boost x2 on both attitude gains for 0.3 s after a contact (seed paper, Sec. V-B). */
    struct TrackingGains
    {
        /** \brief Position and velocity gains (1/s^2, 1/s). */
        double position{16.0}, velocity{7.2};
        /** \brief Attitude and body rate gains (1/s^2, 1/s). */
        double attitude{324.0}, rate{28.8};
        /** \brief Factor on the attitude and rate gains while boosted, and how long a boost lasts (s). */
        double boostFactor{2.0}, boostDuration{0.3};
        /** \brief While boosted, the collective is at least this fraction of the vehicle's thrustMax (0: no floor).
            An impact spins the cage (friction at the contact point: 10-25 rad/s about a horizontal axis when the
            tangential velocity has a vertical part), and the projected collective f . R e_3 of the tilted body
            falls to thrustMin, where the rotors near idle have little differential thrust to stop the spin. The
            roll and pitch authority of an X quadrotor grows with the collective up to half of thrustMax (each
            rotor mid-range). Default 0.35: the plans of make bench-flights (issue 33) flown again with and
            without it, perturbed successes 687 -> 713 of 800 (corridor3d 84 -> 91, hairpin3d 54 -> 68, none
            worse), on held-out perturbation seeds 690 -> 722; 0.5 lost hairpin flights (out of the plane), 0.25
            helped less. */
        double boostThrustFraction{0.35};
        /** \brief Largest tilt of the commanded thrust axis from vertical (rad). */
        double maxTilt{1.2};

        /** \brief \throws ompl::Exception naming the first non-positive or non-finite gain (boostFactor >= 1,
            boostDuration >= 0, boostThrustFraction in [0, 1], maxTilt in (0, pi/2)). */
        void validate() const;
    };

    /** \brief The commands of one control step and the terms they came from. */
    struct ControlOutput
    {
        /** \brief Thrust of each rotor (N), rotors as in SimulationModel, clamped to the rotor's range. */
        std::array<double, 4> rotorThrusts{};
        /** \brief Commanded mass-normalised collective thrust (m/s^2) and thrust vector (world frame). */
        double thrust{0.0};
        Eigen::Vector3d thrustVector{Eigen::Vector3d::Zero()};
        /** \brief Desired attitude (body to world) and the attitude error e_R (body frame). */
        Eigen::Matrix3d attitude{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d attitudeError{Eigen::Vector3d::Zero()};
    };

    /** \brief Cascaded position and attitude control on SO(3) of a quadrotor (Lee, Leok and McClamroch, CDC
        2010) with the flatness feed-forward of the trajectory: the acceleration in the thrust vector, the
        jerk as body rates (FlatOutputs), the collective thrust along the present body z axis. The seed paper
        (Sec. V) tracks its plans with a cascaded controller of this kind and raises the attitude and rate
        gains for 0.3 s after a collision; compute()'s \e boosted does that.

        Per control step, with e_p = p - p_r, e_v = v - v_r:
        - thrust vector f = a_r - g - k_p e_p - k_v e_v (tilt limited to maxTilt), collective c = f . R e_3, when
          boosted at least boostThrustFraction of thrustMax (the rotors' roll and pitch authority to stop an
          impact's spin);
        - desired attitude R_d: body z along f, body x toward the present body x (attitudeFromThrustAxis()): the
          plans have no yaw and the caged vehicle no heading to keep, so the yaw angle is left free and only
          the yaw rate is damped (a contact's friction spins the vehicle about z, seed paper Sec. V-B, and the
          rotors' drag has too little authority to turn it back quickly);
        - e_R = vee(R_d^T R - R^T R_d) / 2, e_w = w - R^T R_r w_r with R_r, w_r the reference's flat attitude and body rates (at the present
          heading);
        - moment tau = J (-k_R e_R - k_w e_w) + w x J w, with k_R, k_w multiplied by boostFactor when boosted;
        - spin compensation of the roll and pitch moment: a contact's friction can spin the caged vehicle about
          its z axis at 10-30 rad/s, and then a moment fixed in the world turns at -w_z in the body frame, where
          the rotors' first-order lag (time constant tau) delays it by atan(w_z tau) and shrinks it by
          1 / sqrt(1 + (w_z tau)^2); the command is turned back by that phase and scaled by that gain (at most
          2). Without it the attitude loop loses the tilt at spins above about 8 rad/s (test
          SimTracking.SpinningHoverKeepsItsTilt);
        - rotor thrusts from (m c, tau) by the inverse of the X mixer (arm a / sqrt(2), yaw moment ratio), with
          the thrust first, roll and pitch next and yaw last when the rotors saturate (allocate(): the spin a
          contact's friction gives would otherwise ask for more yaw moment than the drag can give, and the
          saturated rotors would climb).

        Stateless: every method is const and thread-safe. */
    class TrackingController
    {
    public:
        explicit TrackingController(const VehicleParameters &vehicle, const TrackingGains &gains = TrackingGains{},
                                    double gravity = 9.81);

        /** \brief The rotor thrusts for \e reference given \e estimate; \e boosted raises the attitude gains. */
        ControlOutput compute(const TrackingReference &reference, const VehicleEstimate &estimate,
                              bool boosted) const;

        /** \brief Rotor thrusts within the rotors' range that give \e thrust and \e moment with priorities: the
            thrust (clamped to the range), then the roll and pitch moment (scaled down until it fits), then the
            yaw moment (scaled likewise). Without saturation: exactly \e thrust and \e moment. */
        std::array<double, 4> allocate(double thrust, const Eigen::Vector3d &moment) const;

        const TrackingGains &getGains() const
        {
            return gains_;
        }

        const VehicleParameters &getVehicle() const
        {
            return vehicle_;
        }

    private:
        VehicleParameters vehicle_;
        TrackingGains gains_;
        Eigen::Vector3d gravity_;
        /** \brief Inverse of the map from rotor thrusts to (total thrust, moment). */
        Eigen::Matrix4d unmix_;
    };
}  // namespace cirrt

#endif
