// TrajectorySimulator::run(): one flight's loop (noise, IMU impacts, re-timing, replans, stops).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/TrajectorySimulator.h"

#include "ParameterChecks.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/sim/FlatOutputs.h"
#include "cirrt/sim/ImpactSensor.h"
#include "cirrt/sim/PlanReference.h"
#include "cirrt/sim/Replanner.h"
#include "cirrt/sim/SimulationModel.h"

#include <mujoco/mujoco.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
    using cirrt::sim_checks::requireNonNegative;
    using cirrt::sim_checks::requirePositive;

    /** A random unit vector. */
    Eigen::Vector3d randomDirection(std::mt19937_64 &rng)
    {
        std::normal_distribution<double> n(0.0, 1.0);
        Eigen::Vector3d d;
        do
            d = Eigen::Vector3d(n(rng), n(rng), n(rng));
        while (d.norm() < 1e-9);
        return d.normalized();
    }

    Eigen::Vector3d noise(std::mt19937_64 &rng, double sigma)
    {
        if (sigma == 0.0)
            return Eigen::Vector3d::Zero();
        std::normal_distribution<double> n(0.0, sigma);
        return {n(rng), n(rng), n(rng)};
    }

    /** The engine's contacts of the cage at this step: the count, and the deepest one's point and the
        obstacle's outward normal. */
    struct CageContact
    {
        int count{0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()}, normal{Eigen::Vector3d::UnitZ()};
    };

    CageContact cageContact(const mjData *data, int cage)
    {
        CageContact c;
        double deepest = std::numeric_limits<double>::infinity();
        for (int i = 0; i < data->ncon; ++i)
        {
            const mjContact &k = data->contact[i];
            if (k.geom1 != cage && k.geom2 != cage)
                continue;
            ++c.count;
            if (k.dist < deepest)
            {
                deepest = k.dist;
                c.point = Eigen::Vector3d(k.pos[0], k.pos[1], k.pos[2]);
                // frame[0..2] points from geom1 to geom2: out of the obstacle when the cage is geom2
                const Eigen::Vector3d n(k.frame[0], k.frame[1], k.frame[2]);
                c.normal = k.geom2 == cage ? n : Eigen::Vector3d(-n);
            }
        }
        return c;
    }

    /** The two separate times a contact is "the same": contacts of one impact (the cage bounces on the
        contact's spring within a step or two) are one. */
    constexpr double kContactGap = 0.02;
}  // namespace

void cirrt::PerturbationSettings::validate() const
{
    const char *owner = "PerturbationSettings";
    requireNonNegative(restitutionSpread, owner, "restitutionSpread");
    requireNonNegative(kappaSpread, owner, "kappaSpread");
    if (restitutionSpread >= 1.0 || kappaSpread >= 1.0)
        throw ompl::Exception("PerturbationSettings: the spreads must be below 1");
    requireNonNegative(positionError, owner, "positionError");
    requireNonNegative(attitudeError, owner, "attitudeError");
    requireNonNegative(positionNoise, owner, "positionNoise");
    requireNonNegative(velocityNoise, owner, "velocityNoise");
    requireNonNegative(attitudeNoise, owner, "attitudeNoise");
    requireNonNegative(gyroNoise, owner, "gyroNoise");
    requireNonNegative(accelerometerNoise, owner, "accelerometerNoise");
}

void cirrt::SimulationSettings::validate() const
{
    const char *owner = "SimulationSettings";
    requirePositive(timestep, owner, "timestep");
    requirePositive(controlRate, owner, "controlRate");
    const double ratio = 1.0 / (controlRate * timestep);
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
        throw ompl::Exception("SimulationSettings: the time step (" + formatNumber(timestep) +
                              " s) must divide the control period (" + formatNumber(1.0 / controlRate) + " s)");
    requireNonNegative(settleTime, owner, "settleTime");
    gains.validate();
    requirePositive(impactThreshold, owner, "impactThreshold");
    requirePositive(contactWindow, owner, "contactWindow");
    requirePositive(matchDistance, owner, "matchDistance");
    requirePositive(goalRadius, owner, "goalRadius");
    requirePositive(goalSpeed, owner, "goalSpeed");
    perturbation.validate();
    requirePositive(replanBudget, owner, "replanBudget");
    if (replanIterations && *replanIterations == 0)
        throw ompl::Exception("SimulationSettings: replanIterations must be positive");
}

cirrt::TrajectorySimulator::TrajectorySimulator(const Problem &problem,
                                                std::shared_ptr<const MulticopterTrajectory> plan,
                                                const SimulationSettings &settings)
  : problem_(problem), plan_(std::move(plan)), settings_(settings), vehicle_(VehicleParameters::fromProblem(problem))
{
    settings.validate();
    if (!plan_ || plan_->getSegments().empty())
        throw ompl::Exception("TrajectorySimulator: the plan has no segments");
    if (!problem_.world)
        throw ompl::Exception("TrajectorySimulator: the problem has no world");
    if (settings.replan)
        Replanner(problem_, settings.replanPlanner, settings.replanBudget, settings.replanIterations);  // checks
    calibration_ = calibrateContact(problem.restitution, problem.kappa, vehicle_, ContactParameters{}, 3.0,
                                    settings.timestep);
}

namespace
{
    /** One flight: the state of the loop of TrajectorySimulator::run() and its named steps. */
    class Flight
    {
    public:
        Flight(const cirrt::Problem &problem, const std::shared_ptr<const cirrt::MulticopterTrajectory> &plan,
               const cirrt::SimulationSettings &settings, const cirrt::VehicleParameters &vehicle,
               const cirrt::ContactCalibration &nominal, std::uint64_t seed)
          : problem_(problem)
          , settings_(settings)
          , vehicle_(vehicle)
          , rng_(seed)
          , plan_(plan)
          , reference_(plan, 0.0, settings.contactWindow)
          , controller_(vehicle, settings.gains, problem.gravity)
          , sensor_(settings.impactThreshold)
          , gravity_(0.0, 0.0, -problem.gravity)
        {
            run_.seed = seed;
            drawContact(nominal);
            model_.emplace(*problem.world, vehicle, run_.calibration.parameters, problem.gravity, settings.timestep);
            if (settings.replan)
                replanner_.emplace(problem, settings.replanPlanner, settings.replanBudget, settings.replanIterations);
            placeAtStart();
        }

        cirrt::SimulationRun fly()
        {
            const auto stepsPerControl =
                static_cast<int>(std::lround(1.0 / (settings_.controlRate * settings_.timestep)));
            const double period = stepsPerControl * settings_.timestep;
            const double motorGain = 1.0 - std::exp(-period / vehicle_.motorTimeConstant);
            const double cap = 2.0 * plan_->getDuration() + settings_.settleTime + 5.0;
            double sumSquares = 0.0;
            int tracked = 0;
            while (run_.failure.empty() && time() < std::min(reference_.endTime() + settings_.settleTime, cap))
            {
                const double t = time();
                const cirrt::VehicleEstimate estimate = measure();
                senseImpacts(t);
                switchToNewPlan(t);
                const cirrt::TrackingReference reference = reference_.update(t);
                const bool boosted = t < boostUntil_;
                const cirrt::ControlOutput out = controller_.compute(reference, estimate, boosted);
                model_->setRotorCommands(out.rotorThrusts);
                double commanded = 0.0;
                for (double f : out.rotorThrusts)
                    commanded += f;
                modelThrust_ += motorGain * (commanded / vehicle_.mass - modelThrust_);

                const double error = (model_->getPosition() - reference.position).norm();
                if (t <= reference_.endTime())
                {
                    run_.maxTrackingError = std::max(run_.maxTrackingError, error);
                    sumSquares += error * error;
                    ++tracked;
                }
                if (settings_.recordSamples)
                    record(t, reference, out.thrust, error, boosted);
                for (int i = 0; i < stepsPerControl && run_.failure.empty(); ++i)
                    step();
                checkGoal();
            }
            run_.rmsTrackingError = tracked > 0 ? std::sqrt(sumSquares / tracked) : 0.0;
            run_.duration = time();
            const cirrt::KinematicState goal = problem_.goal;
            run_.finalPositionError = (model_->getPosition() - goal.position).norm();
            run_.finalSpeed = model_->getVelocity().norm();
            run_.reachedGoal = run_.failure.empty() && inGoal();
            if (!run_.reachedGoal)
                run_.goalTime.reset();
            matchContacts();
            return std::move(run_);
        }

    private:
        double time() const
        {
            return model_->getTime();
        }

        /** The engine's restitution and kappa for this run (perturbed or the model's), and its contact. */
        void drawContact(const cirrt::ContactCalibration &nominal)
        {
            run_.restitution = problem_.restitution;
            run_.kappa = problem_.kappa;
            if (!settings_.perturb)
            {
                run_.calibration = nominal;
                return;
            }
            const auto &p = settings_.perturbation;
            std::uniform_real_distribution<double> e(1.0 - p.restitutionSpread, 1.0 + p.restitutionSpread);
            std::uniform_real_distribution<double> k(1.0 - p.kappaSpread, 1.0 + p.kappaSpread);
            run_.restitution = std::clamp(problem_.restitution * e(rng_), 0.01, 0.99);
            run_.kappa = problem_.kappa * k(rng_);
            run_.calibration =
                cirrt::calibrateContact(run_.restitution, run_.kappa, vehicle_, cirrt::ContactParameters{}, 3.0,
                                        settings_.timestep);
        }

        /** The plan's start state, the attitude and rotor thrusts of its flat outputs, and the initial errors. */
        void placeAtStart()
        {
            const cirrt::KinematicState start = plan_->stateAt(plan_->getStartTime());
            const cirrt::FlatOutputs flat =
                cirrt::flatOutputs(start.acceleration, plan_->jerkAt(plan_->getStartTime()), gravity_);
            Eigen::Vector3d position = start.position;
            Eigen::Quaterniond attitude(flat.attitude);
            if (settings_.perturb)
            {
                const auto &p = settings_.perturbation;
                position += p.positionError * randomDirection(rng_);
                attitude = attitude * Eigen::AngleAxisd(p.attitudeError, randomDirection(rng_));
            }
            model_->setVehicleState(position, start.velocity, attitude, Eigen::Vector3d::Zero());
            const double rotor = vehicle_.mass * flat.thrust / 4.0;
            model_->setRotorCommands({rotor, rotor, rotor, rotor});
            model_->setRotorThrusts({rotor, rotor, rotor, rotor});
            modelThrust_ = flat.thrust;
        }

        /** What the vehicle measures: the true state with noise (none without --perturb). */
        cirrt::VehicleEstimate measure()
        {
            cirrt::VehicleEstimate e;
            e.position = model_->getPosition();
            e.velocity = model_->getVelocity();
            e.attitude = model_->getAttitude().normalized().toRotationMatrix();
            e.bodyRates = model_->getBodyRates();
            // the accelerometer: specific force in the body frame, from the engine's acceleration of the last step
            const mjData *d = model_->getData();
            const Eigen::Vector3d acceleration(d->qacc[0], d->qacc[1], d->qacc[2]);
            specificForce_ = e.attitude.transpose() * (acceleration - gravity_);
            if (settings_.perturb)
            {
                const auto &p = settings_.perturbation;
                e.position += noise(rng_, p.positionNoise);
                e.velocity += noise(rng_, p.velocityNoise);
                const Eigen::Vector3d tilt = noise(rng_, p.attitudeNoise);
                if (tilt.norm() > 0.0)
                    e.attitude = e.attitude * Eigen::AngleAxisd(tilt.norm(), tilt.normalized()).toRotationMatrix();
                e.bodyRates += noise(rng_, p.gyroNoise);
                specificForce_ += noise(rng_, p.accelerometerNoise);
            }
            estimate_ = e;
            return e;
        }

        /** The IMU's impacts: re-time the reference and boost the gains; replan when one ends. */
        void senseImpacts(double t)
        {
            const cirrt::ImpactSensor::Reading r = sensor_.update(t, specificForce_, modelThrust_);
            if (r.spike)
                boostUntil_ = t + settings_.gains.boostDuration;
            if (r.impactStarted)
            {
                run_.sensedImpacts.push_back(t);
                reference_.onContact(t);
            }
            if (r.impactEnded && replanner_ && !pending_)
                replan(t);
        }

        /** Plan from the state predicted at the end of the budget; the new plan takes over then. */
        void replan(double t)
        {
            const double budget = settings_.replanBudget;
            cirrt::KinematicState start;
            start.position = estimate_.position + budget * estimate_.velocity;
            start.velocity = estimate_.velocity;
            const auto seed = static_cast<std::uint_fast32_t>(run_.seed * 1000003ULL + run_.replans.size() + 1);
            cirrt::ReplanResult result = replanner_->plan(start, seed);
            cirrt::ReplanEvent event;
            event.time = t;
            event.solved = result.trajectory != nullptr;
            event.duration = result.trajectory ? result.trajectory->getDuration() : 0.0;
            event.reason = result.reason;
            event.iterations = result.iterations;
            run_.replans.push_back(event);
            if (result.trajectory)
            {
                pending_ = std::move(result.trajectory);
                pendingAt_ = t + budget;
            }
        }

        void switchToNewPlan(double t)
        {
            if (!pending_ || t + 1e-9 < pendingAt_)
                return;
            reference_ = cirrt::PlanReference(pending_, t, settings_.contactWindow);
            pending_.reset();
        }

        void record(double t, const cirrt::TrackingReference &reference, double thrust, double error, bool boosted)
        {
            cirrt::SimulationSample s;
            s.time = t;
            s.position = model_->getPosition();
            s.velocity = model_->getVelocity();
            s.attitude = model_->getAttitude();
            s.bodyRates = model_->getBodyRates();
            s.reference = reference.position;
            s.planned = plan_->stateAt(std::min(t + plan_->getStartTime(), plan_->getEndTime())).position;
            s.trackingError = error;
            s.thrust = thrust;
            s.contacts = model_->getCageContactCount();
            s.boosted = boosted;
            run_.samples.push_back(s);
        }

        /** One engine step: the contacts it began with, and the checks that stop a flight. */
        void step()
        {
            const Eigen::Vector3d velocityBefore = model_->getVelocity(), positionBefore = model_->getPosition();
            const double t = time();
            const int warnings = engineWarnings();
            model_->step();
            // mj_step's collision detection ran on the state at t
            const CageContact c = cageContact(model_->getData(), model_->getCageGeom());
            if (c.count > 0)
            {
                if (t - lastContact_ > kContactGap)
                {
                    cirrt::SimulatedContact contact;
                    contact.time = t;
                    contact.position = positionBefore;
                    contact.point = c.point;
                    contact.normal = c.normal;
                    contact.normalSpeed = std::max(0.0, -velocityBefore.dot(c.normal));
                    contact.survivable = contact.normalSpeed <= problem_.maxNormalSpeed;
                    run_.survived = run_.survived && contact.survivable;
                    run_.contacts.push_back(contact);
                }
                lastContact_ = t;
            }
            const Eigen::Vector3d p = model_->getPosition();
            const Eigen::Matrix3d r = model_->getAttitude().normalized().toRotationMatrix();
            // MuJoCo resets the data (time 0, the origin) when a position, velocity or acceleration is bad
            if (!p.allFinite() || !model_->getVelocity().allFinite() || engineWarnings() > warnings || time() < t)
                run_.failure = "the engine diverged at t = " + cirrt::formatNumber(t);
            else if (r(2, 2) < 0.0)
                run_.failure = "flipped over at t = " + cirrt::formatNumber(t);
            else if (outsideVolume(p, 1.0))
                run_.failure = "left the workspace at t = " + cirrt::formatNumber(t);
            else if (problem_.dimension == 2 && std::abs(p.z()) > 1.0)
                run_.failure = "left the plane (|z| > 1 m) at t = " + cirrt::formatNumber(t);
        }

        int engineWarnings() const
        {
            const mjData *d = model_->getData();
            return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
                   d->warning[mjWARN_BADQACC].number;
        }

        bool outsideVolume(const Eigen::Vector3d &p, double margin) const
        {
            const unsigned int n = problem_.dimension;
            for (unsigned int i = 0; i < n; ++i)
                if (p[i] < problem_.volumeMin[i] - margin || p[i] > problem_.volumeMax[i] + margin)
                    return true;
            return false;
        }

        bool inGoal() const
        {
            const double radius = problem_.goalTolerance > 0.0 ? problem_.goalTolerance : settings_.goalRadius;
            return (model_->getPosition() - problem_.goal.position).norm() <= radius &&
                   model_->getVelocity().norm() < settings_.goalSpeed;
        }

        /** The goal time: when the goal test began to hold (reset when it stops holding). */
        void checkGoal()
        {
            if (!inGoal())
                run_.goalTime.reset();
            else if (!run_.goalTime)
                run_.goalTime = time();
        }

        /** Engine contacts to planned contacts (in order, within the window and the distance), and to sensed
            impacts. */
        void matchContacts()
        {
            const auto &planned = plan_->getCollisions();
            std::size_t next = 0;
            for (cirrt::SimulatedContact &c : run_.contacts)
            {
                for (std::size_t k = next; k < planned.size(); ++k)
                    if (std::abs(planned[k].time - plan_->getStartTime() - c.time) <= settings_.contactWindow &&
                        (planned[k].point - c.point).norm() <= settings_.matchDistance)
                    {
                        c.plannedTime = planned[k].time;
                        next = k + 1;
                        break;
                    }
                for (double s : run_.sensedImpacts)
                    if (s >= c.time - 1e-9 && s - c.time <= settings_.contactWindow)
                    {
                        c.sensedTime = s;
                        break;
                    }
            }
        }

        const cirrt::Problem &problem_;
        const cirrt::SimulationSettings &settings_;
        const cirrt::VehicleParameters &vehicle_;
        std::mt19937_64 rng_;
        std::shared_ptr<const cirrt::MulticopterTrajectory> plan_;
        cirrt::PlanReference reference_;
        cirrt::TrackingController controller_;
        cirrt::ImpactSensor sensor_;
        Eigen::Vector3d gravity_;
        std::optional<cirrt::SimulationModel> model_;
        std::optional<cirrt::Replanner> replanner_;
        cirrt::SimulationRun run_;
        cirrt::VehicleEstimate estimate_;
        Eigen::Vector3d specificForce_{Eigen::Vector3d::Zero()};
        double modelThrust_{0.0};
        double boostUntil_{-std::numeric_limits<double>::infinity()};
        double lastContact_{-std::numeric_limits<double>::infinity()};
        std::shared_ptr<const cirrt::MulticopterTrajectory> pending_;
        double pendingAt_{0.0};
    };
}  // namespace

cirrt::SimulationRun cirrt::TrajectorySimulator::run(std::uint64_t seed) const
{
    try
    {
        Flight flight(problem_, plan_, settings_, vehicle_, calibration_, seed);
        return flight.fly();
    }
    catch (const ompl::Exception &e)  // a perturbed contact that cannot be calibrated, a replan that failed
    {
        SimulationRun run;
        run.seed = seed;
        run.failure = e.what();
        return run;
    }
}
