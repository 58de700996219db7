// VehicleParameters: the simulated caged X quadrotor's mass, inertia, arm, rotors and thrust limits.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_VEHICLE_PARAMETERS_
#define CIRRT_SIM_VEHICLE_PARAMETERS_

#include <Eigen/Core>

namespace cirrt
{
    struct Problem;

    /** \brief The simulated quadrotor: a rigid body with a spherical cage and four rotors in an X configuration
        (seed paper, Sec. V: a collision-resilient multicopter whose cage takes the impacts).

        The paper does not give the mass, inertia or arm length of its tensegrity vehicle, so the defaults are
        those of a typical small quadrotor, stated here as assumptions:
        - mass 0.3 kg (the mass of the caged sphere the contact measurements were made with);
        - arm length 0.1 m (rotor centre to body centre);
        - inertia from a point-mass model: four rotor-and-motor masses of 0.04 kg at the arm length, plus a
          central 0.14 kg body taken as a solid sphere of radius 0.05 m: I_xx = I_yy = 2 (0.04) 0.1^2 +
          (2/5) 0.14 (0.05)^2 = 9.4e-4 kg m^2, I_zz = 4 (0.04) 0.1^2 + 1.4e-4 = 1.74e-3 kg m^2;
        - motor time constant 0.03 s (first-order thrust response of small brushless rotors, typically
          0.02-0.05 s);
        - rotor drag torque 0.01 N m per N of thrust (a typical yaw moment coefficient of small propellers).

        Thrust limits are mass-normalised, as in cirrt::Problem (m/s^2 of total thrust over mass); each rotor
        reaches a quarter of the largest total and goes down to idle (rotorThrustMin()). */
    struct VehicleParameters
    {
        /** \brief Mass (kg). */
        double mass{0.3};
        /** \brief Principal moments of inertia about the body axes (kg m^2). */
        Eigen::Vector3d inertia{9.4e-4, 9.4e-4, 1.74e-3};
        /** \brief Distance from the body centre to each rotor (m). */
        double armLength{0.1};
        /** \brief Radius of the spherical cage (m): the problem's vehicle.radius. */
        double cageRadius{kDefaultCageRadius};
        /** \brief Smallest and largest collective thrust over mass (m/s^2): the problem's vehicle.thrust.min/max. */
        double thrustMin{5.0}, thrustMax{30.0};
        /** \brief Time constant of each rotor's first-order thrust response (s). */
        double motorTimeConstant{0.03};
        /** \brief Yaw moment per unit thrust of a rotor (N m / N). */
        double yawMomentRatio{0.01};

        /** \brief The cage a point vehicle (vehicle.radius = 0) is given: 0.1 m, the arm length (the rotor
            centres are on the cage; nothing checks a problem's vehicle.radius against the arm). */
        static constexpr double kDefaultCageRadius = 0.1;

        /** \brief The range of one rotor's thrust (N): from idle, 0, to a quarter of mass * thrustMax. The
            collective stays within [thrustMin, thrustMax] (TrackingController clamps it: the problem's
            vehicle.thrust.min is the margin the planner leaves for attitude control), but one rotor may go down
            to idle to turn the vehicle (at the problem's lower bound per rotor the attitude loop loses a spun-up
            vehicle above about 12 rad/s of yaw, with idle rotors above about 25 rad/s). */
        double rotorThrustMin() const
        {
            return 0.0;
        }
        double rotorThrustMax() const
        {
            return mass * thrustMax / 4.0;
        }

        /** \brief The defaults with the problem's cage radius (the default cage for a point vehicle) and
            thrust limits. */
        static VehicleParameters fromProblem(const Problem &problem);

        /** \brief \throws ompl::Exception naming the first bad value (non-positive or non-finite mass, inertia,
            arm, cage or time constant, inertia violating the triangle inequality, thrust limits not
            0 <= min < max). */
        void validate() const;
    };
}  // namespace cirrt

#endif
