// The simulation results' JSON "cirrt.simulation.v1", their CSV samples, and percentiles().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_SIMULATION_OUTPUT_
#define CIRRT_SIM_SIMULATION_OUTPUT_

#include "cirrt/sim/TrajectorySimulator.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The name of the simulation results' JSON format, the value of its key "format". */
    constexpr const char *SIMULATION_JSON_FORMAT = "cirrt.simulation.v1";

    /** \brief The median and the 95th percentile (linear interpolation between order statistics, as NumPy's
        default) of \e values; both 0 for none. */
    struct Percentiles
    {
        double median{0.0}, p95{0.0};
    };
    Percentiles percentiles(std::vector<double> values);

    /** \brief The results of flying a plan \e runs.size() times, as JSON of the format "cirrt.simulation.v1":
        \code{.json}
        {"format": "cirrt.simulation.v1", "problem": "benchmark_configs/tunnel.cfg", "problem_name": "tunnel",
         "plan": "plan.json",   (null when the plan was made by the simulating tool)
         "settings": {"timestep": 0.001, "control_rate": 500, "settle_time": 1, "perturb": false,
                      "replan": false, "replan_planner": "cirrtstar", "replan_budget": 0.05,
                      "replan_iterations": null, "impact_threshold": 20,
                      "gains": {..}, "perturbation": {..},
                      "calibration": {"damping": .., "friction": .., "stiffness": .., "restitution": ..,
                                      "restitution_residual": .., "tangential_residual": ..}},
         "runs": [{"seed": 1, "reached_goal": true, "survived": true, "success": true, "failure": null,
                   "final_position_error": 0.01, "final_speed": 0.02, "duration": 4.5, "goal_time": 3.6,
                   "max_tracking_error": 0.04, "rms_tracking_error": 0.014, "restitution": 0.43, "kappa": 0.2,
                   "damping": 84.3, "friction": 0.2,
                   "contacts": [{"time": 1.588, "position": [..], "point": [..], "normal": [..], "normal_speed": 1.02,
                                 "planned_time": 1.586, "sensed_time": 1.59, "survivable": true}],
                   "sensed_impacts": [1.59],
                   "replans": [{"time": 1.62, "solved": true, "duration": 1.9, "reason": null,
                                "iterations": 1200}]}],
         "summary": {"runs": 1, "success_rate": 1, "reached_goal_rate": 1,
                     "max_tracking_error": {"median": .., "p95": ..},
                     "rms_tracking_error": {"median": .., "p95": ..}}}
        \endcode
        Units: s, m, m/s. Times are simulated times (the plan's times at the start; a contact's planned_time is
        the plan's). "calibration" is the contact calibrated for the problem's own collision model; each run
        has the damping and friction it flew with (recalibrated when perturbed). */
    nlohmann::json simulationToJson(const std::string &problemPath, const std::string &problemName,
                                    const std::optional<std::string> &planPath, const TrajectorySimulator &simulator,
                                    const std::vector<SimulationRun> &runs);

    /** \brief The runs' samples (SimulationRun::samples) as CSV, one row per control step per run, with the
        header
        \code
        run,t,x,y,z,vx,vy,vz,ref_x,ref_y,ref_z,plan_x,plan_y,plan_z,tracking_error,roll,pitch,yaw,wx,wy,wz,thrust,contact,boost
        \endcode
        run: index into \e runs; the executed state (position, velocity, attitude as Z-Y-X Euler angles (rad),
        body rates), the reference tracked and the original plan at that time, the distance from the reference,
        the commanded mass-normalised thrust, the engine's cage contacts, 1 while the gains are boosted. Numbers
        with 10 significant digits. */
    void writeSimulationCsv(const std::vector<SimulationRun> &runs, std::ostream &out);

    /** \brief The CSV of writeSimulationCsv() a run at a time, for runs too many to keep: the header line, then
        the rows of each run with its index. */
    void writeSimulationCsvHeader(std::ostream &out);
    void writeSimulationCsvRows(const SimulationRun &run, std::size_t index, std::ostream &out);
}  // namespace cirrt

#endif
