// SimulationModel: the world and a caged quadrotor with first-order rotors as a MuJoCo model.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_SIMULATION_MODEL_
#define CIRRT_SIM_SIMULATION_MODEL_

#include "cirrt/collision/World.h"
#include "cirrt/sim/ContactParameters.h"
#include "cirrt/sim/VehicleParameters.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace cirrt
{
    /** \brief A world and a caged quadrotor in MuJoCo: the physics a planned trajectory is flown in (the
        software counterpart of the seed paper's tracking experiment, Sec. V).

        The constructor writes an MJCF model in memory (getMjcf()) and loads it through MuJoCo's virtual file
        system:
        - every obstacle of the World as a geom of the world body: a box (centre, half extents, rotation), a
          sphere, or a convex hull as a mesh geom of the hull's vertices and triangles;
        - the vehicle as a free body with the mass and principal inertia of VehicleParameters, a spherical
          cage geom (the only geom of the vehicle that collides), and four rotor sites at the arm length in an
          X configuration, each driven by an actuator whose force along the body z axis follows its command
          through a first-order filter (time constant VehicleParameters::motorTimeConstant) and whose command
          is clamped to [rotorThrustMin(), rotorThrustMax()] (idle to a quarter of the largest collective); the rotors' drag gives alternating yaw moments;
        - gravity along -z and a fixed time step (Euler integration).

        The contact between the cage and the obstacles uses ContactParameters on both geoms. The model and its
        data are owned (freed in the destructor); the object is movable, not copyable. Not thread-safe. */
    class SimulationModel
    {
    public:
        /** \brief Build the model. \throws ompl::Exception for bad parameters (a non-positive gravity or
            time step, bad vehicle or contact parameters) or when MuJoCo rejects the model (its message). */
        SimulationModel(const World &world, const VehicleParameters &vehicle, const ContactParameters &contact,
                        double gravity = 9.81, double timestep = 1e-3);
        ~SimulationModel();
        SimulationModel(SimulationModel &&) noexcept;
        SimulationModel &operator=(SimulationModel &&) noexcept;
        SimulationModel(const SimulationModel &) = delete;
        SimulationModel &operator=(const SimulationModel &) = delete;

        /** \brief The MJCF text the model was loaded from. */
        const std::string &getMjcf() const
        {
            return mjcf_;
        }

        const VehicleParameters &getVehicle() const
        {
            return vehicle_;
        }

        const ContactParameters &getContact() const
        {
            return contact_;
        }

        /** \brief MuJoCo's model and data, for reading contacts and everything else this class does not wrap. */
        const mjModel_ *getModel() const
        {
            return model_.get();
        }
        mjData_ *getData()
        {
            return data_.get();
        }
        const mjData_ *getData() const
        {
            return data_.get();
        }

        /** \brief Write new contact parameters into every geom (they take effect at the next step).
            \throws ompl::Exception for bad parameters. */
        void setContact(const ContactParameters &contact);

        /** \brief MuJoCo's reset: time 0, the vehicle at the origin at rest, rotor commands 0 (the rotors
            idle). */
        void reset();

        /** \brief Time step (s). */
        double getTimestep() const;

        /** \brief Simulated time (s). */
        double getTime() const;

        /** \brief Place the vehicle: position (m), velocity (m/s, world frame), attitude (body to world) and body
            angular velocity (rad/s); the simulated time and the rotors are left as they are.
            \throws ompl::Exception on non-finite values. */
        void setVehicleState(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                             const Eigen::Quaterniond &attitude = Eigen::Quaterniond::Identity(),
                             const Eigen::Vector3d &bodyRates = Eigen::Vector3d::Zero());

        Eigen::Vector3d getPosition() const;
        /** \brief Linear velocity of the body centre in the world frame (m/s). */
        Eigen::Vector3d getVelocity() const;
        Eigen::Quaterniond getAttitude() const;
        /** \brief Angular velocity in the body frame (rad/s). */
        Eigen::Vector3d getBodyRates() const;

        /** \brief Command the four rotors' thrusts (N); MuJoCo clamps each to the rotor's range. Rotors 0-3
            sit at (+a, +a), (-a, +a), (-a, -a), (+a, -a) in the body x-y plane, a = arm / sqrt(2).
            \throws ompl::Exception on non-finite values. */
        void setRotorCommands(const std::array<double, 4> &thrusts);

        /** \brief Set the rotors' present thrusts (the filter states, N), e.g. to start in a hover. */
        void setRotorThrusts(const std::array<double, 4> &thrusts);

        /** \brief The rotors' present thrusts (N). */
        std::array<double, 4> getRotorThrusts() const;

        /** \brief Advance one time step. */
        void step();

        /** \brief Number of contacts between the cage and an obstacle at the present step. */
        int getCageContactCount() const;

        /** \brief MuJoCo's id of the cage geom. */
        int getCageGeom() const
        {
            return cageGeom_;
        }

    private:
        struct ModelDeleter
        {
            void operator()(mjModel_ *model) const;
        };
        struct DataDeleter
        {
            void operator()(mjData_ *data) const;
        };

        VehicleParameters vehicle_;
        ContactParameters contact_;
        std::string mjcf_;
        std::unique_ptr<mjModel_, ModelDeleter> model_;
        std::unique_ptr<mjData_, DataDeleter> data_;
        int cageGeom_{-1};
    };
}  // namespace cirrt

#endif
