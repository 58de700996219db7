// ImpactSensor: impacts sensed from the IMU, as spikes of the specific force over the modelled thrust.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_IMPACT_SENSOR_
#define CIRRT_SIM_IMPACT_SENSOR_

#include <Eigen/Core>

namespace cirrt
{
    /** \brief Senses impacts from the IMU, as a real vehicle would (the seed paper's vehicle raises its gains
        after a collision, Sec. V-B; it must know when one happened without a map of the contact).

        The accelerometer measures the specific force, thrust plus contact force over mass, in the body frame.
        Without contact it is the rotors' thrust along body z, which the vehicle knows from its own commands
        through the motors' first-order model. An impact is a spike: a residual |f_measured - f_thrust e_3|
        above \e threshold (m/s^2). A cage contact of normal speed v on the calibrated contacts peaks at about
        150 v m/s^2, so the default 20 m/s^2 senses impacts from 0.15 m/s while staying far above the
        accelerometer noise and the error of the motor model in aggressive flight. Consecutive spikes closer than
        \e quietTime belong to one impact. */
    class ImpactSensor
    {
    public:
        /** \throws ompl::Exception for a non-positive or non-finite threshold or negative quiet time. */
        explicit ImpactSensor(double threshold = 20.0, double quietTime = 0.05);

        /** \brief What one reading showed. */
        struct Reading
        {
            /** \brief The residual of this reading (m/s^2). */
            double residual{0.0};
            /** \brief The residual is above the threshold. */
            bool spike{false};
            /** \brief This spike starts a new impact (none within the quiet time before it). */
            bool impactStarted{false};
            /** \brief The first reading without a spike after an impact's spikes. */
            bool impactEnded{false};
        };

        /** \brief Take the reading at time \e t (non-decreasing): the measured specific force (body frame) and
            the mass-normalised thrust the rotors are believed to give. */
        Reading update(double t, const Eigen::Vector3d &specificForce, double modelThrust);

        double getThreshold() const
        {
            return threshold_;
        }

    private:
        double threshold_, quietTime_;
        double lastSpike_;
        bool inImpact_{false};
    };
}  // namespace cirrt

#endif
