// TrajectorySimulator: a plan flown in MuJoCo (tracking, impact sensing, perturbation, replanning).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_TRAJECTORY_SIMULATOR_
#define CIRRT_SIM_TRAJECTORY_SIMULATOR_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/sim/ContactCalibration.h"
#include "cirrt/sim/TrackingController.h"
#include "cirrt/sim/VehicleParameters.h"

#include <Eigen/Geometry>
#include <boost/math/constants/constants.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief What --perturb draws per run (uniformly: the factors; fixed magnitude, random direction: the
        initial errors) and the sensor noise it adds (white, Gaussian, standard deviations per axis, at the
        control rate). The noise magnitudes are those of a motion-capture arena (the seed paper's experiment,
        Sec. V) and a MEMS IMU filtered at the control rate. */
    struct PerturbationSettings
    {
        /** \brief The engine's restitution is the model's times a factor in [1 - s, 1 + s] (then kept in
            [0.01, 0.99]); kappa likewise. A run whose restitution cannot be calibrated fails with the reason. */
        double restitutionSpread{0.2}, kappaSpread{0.5};
        /** \brief Initial position error (m) and attitude error (rad, about a random axis). */
        double positionError{0.02}, attitudeError{2.0 * boost::math::constants::degree<double>()};
        /** \brief Noise of the position (m), velocity (m/s) and attitude (rad, a small rotation) estimates. */
        double positionNoise{0.002}, velocityNoise{0.02}, attitudeNoise{0.5 * boost::math::constants::degree<double>()};
        /** \brief Noise of the gyroscope (rad/s) and the accelerometer (m/s^2). */
        double gyroNoise{0.02}, accelerometerNoise{0.3};

        /** \brief \throws ompl::Exception naming the first negative or non-finite value (spreads below 1). */
        void validate() const;
    };

    /** \brief How a plan is flown: the engine, the controller, the contact sensing, the goal test. */
    struct SimulationSettings
    {
        /** \brief Engine time step (s) and control rate (Hz): the step must divide the control period. */
        double timestep{1e-3}, controlRate{500.0};
        /** \brief Time flown after the plan's end (s) before the goal is checked. */
        double settleTime{1.0};
        TrackingGains gains;
        /** \brief The IMU residual that is an impact (m/s^2, ImpactSensor). */
        double impactThreshold{20.0};
        /** \brief How far (s) a sensed contact may be from a planned one to re-time the reference
            (PlanReference), and to match an engine contact with a planned one in the results (together with
            matchDistance, m). */
        double contactWindow{0.15}, matchDistance{0.3};
        /** \brief Goal reached: within the problem's goal.tolerance of the goal position, or within goalRadius
            when the goal position is exact, at a speed below goalSpeed. */
        double goalRadius{0.2}, goalSpeed{0.5};
        /** \brief Draw the perturbation of PerturbationSettings per run. */
        bool perturb{false};
        PerturbationSettings perturbation;
        /** \brief Replan when an impact ends, from the measured state, with \e replanPlanner for \e replanBudget
            seconds of planner time (and at most replanIterations iterations when given); the simulation
            advances by the budget meanwhile: the new plan starts from the state predicted at its end (the
            measured position moved on at the measured velocity, acceleration 0) and takes over then. */
        bool replan{false};
        std::string replanPlanner{"cirrtstar"};
        double replanBudget{0.05};
        std::optional<std::uint64_t> replanIterations;
        /** \brief Keep the state of every control step in SimulationRun::samples. */
        bool recordSamples{true};

        /** \brief \throws ompl::Exception naming the first bad value. */
        void validate() const;
    };

    /** \brief A contact of the cage in the engine (MuJoCo's contacts: the truth, not what the vehicle senses). */
    struct SimulatedContact
    {
        /** \brief Time of the first step in contact (s). */
        double time{0.0};
        /** \brief The vehicle's centre then (as a plan's collision "position"), MuJoCo's contact point (the middle
            of the penetration, within a millimetre of the obstacle's surface: a plan's collision "point") and the
            obstacle's outward normal, of the deepest contact of the step. */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()}, point{Eigen::Vector3d::Zero()};
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        /** \brief Speed toward the obstacle just before the contact (m/s). */
        double normalSpeed{0.0};
        /** \brief Time of the planned contact it is matched to (within contactWindow and matchDistance). */
        std::optional<double> plannedTime;
        /** \brief When the IMU sensed it (the first impact that started within contactWindow after it). */
        std::optional<double> sensedTime;
        /** \brief normalSpeed is within the collision model's collision.max_normal_speed. */
        bool survivable{true};
    };

    /** \brief One replanning attempt. */
    struct ReplanEvent
    {
        /** \brief When the impact ended and planning began (s), and the new plan's duration (0 if none). */
        double time{0.0};
        bool solved{false};
        double duration{0.0};
        std::string reason;
        /** \brief Iterations the planner ran. */
        std::uint64_t iterations{0};
    };

    /** \brief The state at one control step. */
    struct SimulationSample
    {
        double time{0.0};
        Eigen::Vector3d position, velocity, bodyRates;
        Eigen::Quaterniond attitude;
        /** \brief The reference tracked (re-timed, replanned) and the original plan at this time. */
        Eigen::Vector3d reference, planned;
        double trackingError{0.0};
        /** \brief Commanded mass-normalised thrust (m/s^2). */
        double thrust{0.0};
        int contacts{0};
        bool boosted{false};
    };

    /** \brief One flight of a plan. */
    struct SimulationRun
    {
        std::uint64_t seed{0};
        bool reachedGoal{false};
        /** \brief Every contact survivable. */
        bool survived{true};
        /** \brief Why the run was stopped early (flipped over, left the workspace, the engine diverged), or empty. */
        std::string failure;
        double finalPositionError{0.0}, finalSpeed{0.0};
        /** \brief Simulated time (s), and the time from which the goal test held to the end (if it did). */
        double duration{0.0};
        std::optional<double> goalTime;
        /** \brief Largest and RMS distance from the tracked reference, up to the plan's end (m). */
        double maxTrackingError{0.0}, rmsTrackingError{0.0};
        /** \brief The engine's restitution and kappa of this run (perturbed or the model's), and the
            calibrated contact. */
        double restitution{0.0}, kappa{0.0};
        ContactCalibration calibration;
        std::vector<SimulatedContact> contacts;
        std::vector<double> sensedImpacts;
        std::vector<ReplanEvent> replans;
        std::vector<SimulationSample> samples;

        /** \brief Reached the goal, survived every contact, not stopped. */
        bool success() const
        {
            return reachedGoal && survived && failure.empty();
        }
    };

    /** \brief Flies a plan in MuJoCo (seed paper Sec. V in software): a SimulationModel of the problem's world
        and vehicle, its contact calibrated from the problem's collision model (calibrateContact()), the
        TrackingController at the control rate on the PlanReference, impacts sensed by the ImpactSensor from
        the accelerometer (they raise the gains for TrackingGains::boostDuration and re-time the reference), and
        optionally replanning (Replanner) after each impact.

        The vehicle starts at the plan's start state, its attitude and rotor thrusts those of the flat outputs
        of the start acceleration; it flies until settleTime after the plan's (re-timed, or replanned) end, or
        until stopped: attitude upside down, 1 m outside the volume (or the plane of a planar problem), or the
        engine diverged (non-finite state, or MuJoCo's warning of a bad position, velocity or acceleration, after
        which it resets its data). Exceptions in a run (a perturbed contact that cannot be calibrated) end that
        run with the reason as its failure.
        run() builds its own model: it is const and thread-safe; runs depend only on the seed (replanning with
        an iteration budget; with a time budget the new plans depend on the machine's speed). */
    class TrajectorySimulator
    {
    public:
        /** \throws ompl::Exception for bad settings, an empty plan, or a calibration that fails. */
        TrajectorySimulator(const Problem &problem, std::shared_ptr<const MulticopterTrajectory> plan,
                            const SimulationSettings &settings = SimulationSettings{});

        /** \brief One flight with the random draws (perturbation, noise, replanning seeds) of \e seed. */
        SimulationRun run(std::uint64_t seed) const;

        /** \brief The contact calibrated for the problem's own restitution and kappa. */
        const ContactCalibration &getCalibration() const
        {
            return calibration_;
        }

        const SimulationSettings &getSettings() const
        {
            return settings_;
        }

        const VehicleParameters &getVehicle() const
        {
            return vehicle_;
        }

    private:
        Problem problem_;
        std::shared_ptr<const MulticopterTrajectory> plan_;
        SimulationSettings settings_;
        VehicleParameters vehicle_;
        ContactCalibration calibration_;
    };
}  // namespace cirrt

#endif
