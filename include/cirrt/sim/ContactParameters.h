// ContactParameters: MuJoCo's soft cage-obstacle contact (stiffness, damping, impedance, friction).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_CONTACT_PARAMETERS_
#define CIRRT_SIM_CONTACT_PARAMETERS_

namespace cirrt
{
    /** \brief MuJoCo's soft contact between the cage and the obstacles, written on both geoms of every contact
        (so that MuJoCo's mixing of the two geoms' values leaves them unchanged).

        The contact is a spring-damper in MuJoCo's "direct" form, <tt>solref="-stiffness -damping"</tt>: the
        constraint's reference acceleration is -(damping / d) v - (stiffness / d^2) d r with the impedance d
        (MuJoCo scales both by the impedance; per unit effective mass, so the rebound does not depend on the
        vehicle's mass), blended with the unconstrained acceleration by that constant impedance,
        <tt>solimp="impedance impedance ..."</tt>: with impedance 0.9 the effective stiffness is about 1.2 times
        the given one. calibrateContact() measures the engine's rebound rather than assuming this form. The damping sets the coefficient of
        restitution of the seed paper's collision model (Sec. V-A), the sliding friction its tangential
        impulse; calibrateContact() finds both. */
    struct ContactParameters
    {
        /** \brief Spring constant of the reference acceleration (1/s^2). */
        double stiffness{20000.0};
        /** \brief Damping of the reference acceleration (1/s). */
        double damping{80.0};
        /** \brief Constant constraint impedance in (0, 1). */
        double impedance{0.9};
        /** \brief Coulomb (sliding) friction coefficient. */
        double friction{0.5};

        /** \brief \throws ompl::Exception naming the first bad value (stiffness not positive, damping negative,
            impedance outside (0, 1), friction negative, or any not finite). */
        void validate() const;
    };
}  // namespace cirrt

#endif
