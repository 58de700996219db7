// percentiles(), simulationToJson() and the simulation CSV writers.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/SimulationOutput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
    nlohmann::json vector(const Eigen::Vector3d &v)
    {
        return nlohmann::json::array({v.x(), v.y(), v.z()});
    }

    template <typename T>
    nlohmann::json optional(const std::optional<T> &value)
    {
        return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
    }

    nlohmann::json text(const std::string &s)
    {
        return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s);
    }

    nlohmann::json contactToJson(const cirrt::SimulatedContact &c)
    {
        return {{"time", c.time},
                {"position", vector(c.position)},
                {"point", vector(c.point)},
                {"normal", vector(c.normal)},
                {"normal_speed", c.normalSpeed},
                {"planned_time", optional(c.plannedTime)},
                {"sensed_time", optional(c.sensedTime)},
                {"survivable", c.survivable}};
    }

    nlohmann::json runToJson(const cirrt::SimulationRun &r)
    {
        nlohmann::json contacts = nlohmann::json::array(), replans = nlohmann::json::array();
        for (const auto &c : r.contacts)
            contacts.push_back(contactToJson(c));
        for (const auto &e : r.replans)
            replans.push_back(
                {{"time", e.time}, {"solved", e.solved}, {"duration", e.duration}, {"reason", text(e.reason)},
                 {"iterations", e.iterations}});
        return {{"seed", r.seed},
                {"reached_goal", r.reachedGoal},
                {"survived", r.survived},
                {"success", r.success()},
                {"failure", text(r.failure)},
                {"final_position_error", r.finalPositionError},
                {"final_speed", r.finalSpeed},
                {"duration", r.duration},
                {"goal_time", optional(r.goalTime)},
                {"max_tracking_error", r.maxTrackingError},
                {"rms_tracking_error", r.rmsTrackingError},
                {"restitution", r.restitution},
                {"kappa", r.kappa},
                {"damping", r.calibration.parameters.damping},
                {"friction", r.calibration.parameters.friction},
                {"contacts", contacts},
                {"sensed_impacts", r.sensedImpacts},
                {"replans", replans}};
    }

    nlohmann::json settingsToJson(const cirrt::TrajectorySimulator &simulator)
    {
        const cirrt::SimulationSettings &s = simulator.getSettings();
        const cirrt::ContactCalibration &c = simulator.getCalibration();
        const auto &p = s.perturbation;
        const auto &g = s.gains;
        return {{"timestep", s.timestep},
                {"control_rate", s.controlRate},
                {"settle_time", s.settleTime},
                {"impact_threshold", s.impactThreshold},
                {"perturb", s.perturb},
                {"replan", s.replan},
                {"replan_planner", s.replanPlanner},
                {"replan_budget", s.replanBudget},
                {"replan_iterations", optional(s.replanIterations)},
                {"gains",
                 {{"position", g.position},
                  {"velocity", g.velocity},
                  {"attitude", g.attitude},
                  {"rate", g.rate},
                  {"boost_factor", g.boostFactor},
                  {"boost_duration", g.boostDuration},
                  {"boost_thrust_fraction", g.boostThrustFraction}}},
                {"perturbation",
                 {{"restitution_spread", p.restitutionSpread},
                  {"kappa_spread", p.kappaSpread},
                  {"position_error", p.positionError},
                  {"attitude_error", p.attitudeError},
                  {"position_noise", p.positionNoise},
                  {"velocity_noise", p.velocityNoise},
                  {"attitude_noise", p.attitudeNoise},
                  {"gyro_noise", p.gyroNoise},
                  {"accelerometer_noise", p.accelerometerNoise}}},
                {"calibration",
                 {{"damping", c.parameters.damping},
                  {"friction", c.parameters.friction},
                  {"stiffness", c.parameters.stiffness},
                  {"restitution", c.restitution},
                  {"restitution_residual", c.restitutionResidual},
                  {"tangential_residual", c.tangentialResidual}}}};
    }

    nlohmann::json percentilesToJson(const cirrt::Percentiles &p)
    {
        return {{"median", p.median}, {"p95", p.p95}};
    }
}  // namespace

cirrt::Percentiles cirrt::percentiles(std::vector<double> values)
{
    Percentiles p;
    if (values.empty())
        return p;
    std::sort(values.begin(), values.end());
    const auto at = [&](double q)
    {
        const double position = q * static_cast<double>(values.size() - 1);
        const auto below = static_cast<std::size_t>(std::floor(position));
        const std::size_t above = std::min(below + 1, values.size() - 1);
        return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
    };
    p.median = at(0.5);
    p.p95 = at(0.95);
    return p;
}

nlohmann::json cirrt::simulationToJson(const std::string &problemPath, const std::string &problemName,
                                       const std::optional<std::string> &planPath,
                                       const TrajectorySimulator &simulator, const std::vector<SimulationRun> &runs)
{
    nlohmann::json list = nlohmann::json::array();
    std::vector<double> maxima, rms;
    std::size_t successes = 0, reached = 0;
    for (const SimulationRun &r : runs)
    {
        list.push_back(runToJson(r));
        maxima.push_back(r.maxTrackingError);
        rms.push_back(r.rmsTrackingError);
        successes += r.success() ? 1 : 0;
        reached += r.reachedGoal ? 1 : 0;
    }
    const double n = runs.empty() ? 1.0 : static_cast<double>(runs.size());
    return {{"format", SIMULATION_JSON_FORMAT},
            {"problem", problemPath},
            {"problem_name", problemName},
            {"plan", optional(planPath)},
            {"settings", settingsToJson(simulator)},
            {"runs", list},
            {"summary",
             {{"runs", runs.size()},
              {"success_rate", static_cast<double>(successes) / n},
              {"reached_goal_rate", static_cast<double>(reached) / n},
              {"max_tracking_error", percentilesToJson(percentiles(maxima))},
              {"rms_tracking_error", percentilesToJson(percentiles(rms))}}}};
}

void cirrt::writeSimulationCsvHeader(std::ostream &out)
{
    out << "run,t,x,y,z,vx,vy,vz,ref_x,ref_y,ref_z,plan_x,plan_y,plan_z,tracking_error,roll,pitch,yaw,wx,wy,wz,"
           "thrust,contact,boost\n";
}

void cirrt::writeSimulationCsvRows(const SimulationRun &run, std::size_t index, std::ostream &out)
{
    char line[64];
    const auto put = [&](double v)
    {
        std::snprintf(line, sizeof(line), ",%.10g", v);
        out << line;
    };
    const auto put3 = [&](const Eigen::Vector3d &v)
    {
        put(v.x());
        put(v.y());
        put(v.z());
    };
    for (const SimulationSample &s : run.samples)
    {
        out << index;
        put(s.time);
        put3(s.position);
        put3(s.velocity);
        put3(s.reference);
        put3(s.planned);
        put(s.trackingError);
        // Z-Y-X Euler angles of the attitude (roll about x, pitch about y, yaw about z)
        const Eigen::Matrix3d r = s.attitude.normalized().toRotationMatrix();
        put(std::atan2(r(2, 1), r(2, 2)));
        put(std::asin(std::clamp(-r(2, 0), -1.0, 1.0)));
        put(std::atan2(r(1, 0), r(0, 0)));
        put3(s.bodyRates);
        put(s.thrust);
        out << ',' << s.contacts << ',' << (s.boosted ? 1 : 0) << '\n';
    }
}

void cirrt::writeSimulationCsv(const std::vector<SimulationRun> &runs, std::ostream &out)
{
    writeSimulationCsvHeader(out);
    for (std::size_t i = 0; i < runs.size(); ++i)
        writeSimulationCsvRows(runs[i], i, out);
}
