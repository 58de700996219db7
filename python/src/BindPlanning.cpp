// bindPlanning(): the nanobind bindings of problems, plans, trajectories and trees.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt.Problem (a problem file), Problem.plan() -> cirrt.Plan with its cirrt.Trajectory (cirrt.Segment,
// cirrt.TrajectoryContact) and cirrt.Tree. Plans run through cirrt::solvePlanner(), as cirrt_plan's do.

#include "Bindings.h"
#include "Conversions.h"
#include "Interrupt.h"

#include "cirrt/io/PlanFile.h"
#include "cirrt/io/ProblemFile.h"
#include "cirrt/io/TrajectoryJson.h"
#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/planners/TrajectorySampleGrid.h"
#include "cirrt/primitive/Format.h"
#include "cirrt/setup/PlannerRegistry.h"
#include "cirrt/setup/PlannerSetup.h"
#include "cirrt/setup/PlanningRun.h"
#include "cirrt/setup/ProblemSetup.h"
#include "cirrt/spaces/MulticopterStateSpace.h"

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>
#include <utility>
#include <vector>

using namespace nanobind::literals;

namespace cirrt_python
{
    namespace
    {
        /** A trajectory and what its JSON needs besides (planner, solved, gravity). */
        struct Trajectory
        {
            std::shared_ptr<const cirrt::MulticopterTrajectory> path;
            std::string planner;
            bool solved{false};
            Eigen::Vector3d gravity{0.0, 0.0, -9.81};
        };

        /** The planner's tree as arrays. */
        struct Tree
        {
            std::vector<cirrt::KinematicState> states;
            std::vector<double> times;
            std::vector<std::int64_t> tags, parents;
        };

        /** A finished planning run of a problem. */
        struct Plan
        {
            cirrt::Problem problem;
            std::shared_ptr<cirrt::PlanningRun> run;
            /** Wall-clock seconds of the C++ part of plan(): the planner's entry, set-up and solve. */
            double planningTime{0.0};
        };

        Eigen::Vector3d gravityOf(const cirrt::Problem &problem)
        {
            return {0.0, 0.0, -problem.gravity};
        }

        /** The vertices and parents of the planner data (the source of a vertex's incoming edge; -1 for roots). */
        Tree treeOf(const ompl::base::PlannerData &data)
        {
            Tree tree;
            const unsigned int n = data.numVertices();
            tree.parents.assign(n, -1);
            std::vector<unsigned int> targets;
            for (unsigned int i = 0; i < n; ++i)
            {
                const ompl::base::PlannerDataVertex &v = data.getVertex(i);
                const auto *s = v.getState()->as<cirrt::MulticopterStateSpace::StateType>();
                tree.states.push_back(s->kinematicState());
                tree.times.push_back(s->getTime());
                tree.tags.push_back(v.getTag());
                targets.clear();
                data.getEdges(i, targets);
                for (unsigned int j : targets)
                    tree.parents[j] = i;
            }
            return tree;
        }

        /** One component of the tree's states as an (N, 3) array. */
        Array column(const Tree &tree, Eigen::Vector3d cirrt::KinematicState::*component)
        {
            std::vector<Eigen::Vector3d> v;
            v.reserve(tree.states.size());
            for (const cirrt::KinematicState &s : tree.states)
                v.push_back(s.*component);
            return toArray(v);
        }

        /** cirrt_plan's refusal to write a control planner's plan as minimum-jerk trajectories. */
        void requireMinimumJerk(const Plan &plan, const char *what)
        {
            if (cirrt::isControlPlanner(plan.run->setup.type))
                throw nb::value_error((std::string(what) + ": control planner '" + plan.run->setup.type +
                                       "' returns piecewise-constant jerk, not minimum-jerk trajectories (its figures "
                                       "and tree are in the Plan; cirrt_benchmark compares it)")
                                          .c_str());
        }

        /** The plan file cirrt_plan --json writes, as text (the same bytes: 2-space indent, final newline). */
        std::string planText(const Plan &plan, std::size_t inlineObstacles)
        {
            requireMinimumJerk(plan, "Plan.to_json");
            const cirrt::PlanningRun &run = *plan.run;
            const nlohmann::json json = cirrt::planToJson(plan.problem, run.setup.si, run.trajectory.get(),
                                                          run.setup.planner->getName(), run.solved, *run.tree,
                                                          inlineObstacles);
            return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
        }

        /** A planner parameter given in Python as the text OMPL's setParam() reads. */
        std::string parameterText(const std::string &name, const nb::handle &value)
        {
            const nb::module_ numpy = nb::module_::import_("numpy");
            if (nb::isinstance<nb::bool_>(value) || nb::isinstance(value, numpy.attr("bool_")))
                return nb::cast<bool>(nb::bool_(value)) ? "1" : "0";
            if (value.is_none())
                throw nb::value_error(("plan(): parameter '" + name + "' = None: expected a value").c_str());
            if (nb::isinstance<nb::float_>(value) || nb::isinstance(value, numpy.attr("floating")))
                return nb::cast<std::string>(nb::repr(nb::float_(value)));
            return nb::cast<std::string>(nb::str(value));
        }

        /** An integer argument in [0, \e max] (Python int or NumPy integer); None gives nothing. */
        std::optional<unsigned long long> count(const nb::handle &value, const char *what, unsigned long long min,
                                                unsigned long long max)
        {
            if (value.is_none())
                return std::nullopt;
            const nb::module_ numpy = nb::module_::import_("numpy");
            if (nb::isinstance<nb::bool_>(value) ||
                !(nb::isinstance<nb::int_>(value) || nb::isinstance(value, numpy.attr("integer"))))
                throw nb::value_error(("plan(): " + std::string(what) + " must be an integer or None, got " +
                                       nb::cast<std::string>(nb::repr(value)))
                                          .c_str());
            const nb::int_ i(value);
            int overflow = 0;
            const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
            if (overflow != 0 || x < 0 || static_cast<unsigned long long>(x) < min ||
                static_cast<unsigned long long>(x) > max)
                throw nb::value_error(("plan(): " + std::string(what) + " must be in [" + std::to_string(min) + ", " +
                                       std::to_string(max) + "], got " + nb::cast<std::string>(nb::repr(value)))
                                          .c_str());
            return static_cast<unsigned long long>(x);
        }

        /** OMPL's global seed set to \e seed for the RNGs created from now on (those of a new planner and its
            space): OMPL reseeds its seed generator even after RNGs exist, but logs an error then, which is kept quiet.
            cirrt_plan --seed seeds it before any RNG exists, so the planners' RNGs get the same seeds. */
        void seedOmpl(unsigned long long seed)
        {
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
            ompl::msg::setLogLevel(level);
        }

        Plan plan(const cirrt::Problem &problem, const std::string &planner, double time, const nb::handle &seedArg,
                  const nb::handle &iterationsArg, const nb::kwargs &params)
        {
            const auto begin = std::chrono::steady_clock::now();
            if (!(time >= 1e-3 && time <= 1e6))  // cirrt_plan --time's range (NaN too)
                throw nb::value_error(("plan(): time must be in [0.001, 1e6] seconds, got " +
                                       nb::cast<std::string>(nb::repr(nb::float_(time))))
                                          .c_str());
            const std::optional<unsigned long long> seed = count(seedArg, "seed", 0, 999999999999999999ULL);
            const std::optional<unsigned long long> iterations =
                count(iterationsArg, "iterations", 1, 999999999999999999ULL);
            cirrt::PlannerEntry entry = cirrt::findPlannerEntry(problem, planner);
            for (const auto &[key, value] : params)
            {
                const std::string name = nb::cast<std::string>(key);
                if (name == "name")
                {
                    if (!nb::isinstance<nb::str>(value) || nb::cast<std::string>(value).empty())
                        throw nb::value_error(("plan(): name must be a non-empty string, got " +
                                               nb::cast<std::string>(nb::repr(value)))
                                                  .c_str());
                    entry.name = nb::cast<std::string>(value);
                    continue;
                }
                cirrt::setPlannerParameter(entry, name, parameterText(name, value));  // (given in Python: line 0)
            }
            if (seed)
                seedOmpl(*seed);
            Plan result{problem, nullptr, 0.0};
            cirrt::PlannerSetup setup = cirrt::makePlannerSetup(problem, entry);
            SignalCheck signals;
            const std::optional<unsigned long> budget =
                iterations ? std::optional<unsigned long>(static_cast<unsigned long>(*iterations)) : std::nullopt;
            const std::optional<unsigned long> planSeed =
                seed ? std::optional<unsigned long>(static_cast<unsigned long>(*seed)) : std::nullopt;
            const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerOrTerminationCondition(
                cirrt::planningBudget(*setup.planner, time, budget), signals.condition());
            {
                nb::gil_scoped_release release;
                result.run = std::make_shared<cirrt::PlanningRun>(cirrt::solvePlanner(std::move(setup), ptc, planSeed));
            }
            signals.rethrow();
            result.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            return result;
        }

        nb::dict figures(const Plan &plan)
        {
            const cirrt::PlanningRun &run = *plan.run;
            nb::dict d;
            d["status"] = run.status();
            d["planner"] = run.setup.logName;
            d["trajectory_time"] = run.trajectory ? run.trajectory->getDuration() : NAN;
            d["jerk_cost"] = run.trajectory ? run.trajectory->getJerkCost() : NAN;
            d["nodes"] = run.nodes;
            d["collision_nodes"] = run.collisionNodes;
            d["contacts"] = run.trajectory ? run.trajectory->getCollisions().size() : 0;
            return d;
        }

        /** The samples as NumPy arrays, written in place without the GIL (no intermediate copy). */
        nb::dict samples(const Trajectory &trajectory, double dt)
        {
            constexpr std::size_t maxSamples = 10000000;
            const cirrt::TrajectorySampleGrid grid(*trajectory.path, dt, trajectory.gravity);
            const std::size_t n = grid.size();
            if (n > maxSamples)
                throw nb::value_error(("sample(): dt = " + cirrt::formatNumber(dt) + " s gives " + std::to_string(n) +
                                       " samples of the " + cirrt::formatNumber(trajectory.path->getDuration()) +
                                       " s trajectory, more than 10^7 (about 140 bytes each)")
                                          .c_str());
            const nb::object vectors = nb::make_tuple(n, 3), scalars = nb::make_tuple(n);
            auto [t, tData] = emptyArray<double>(scalars);
            auto [p, pData] = emptyArray<double>(vectors);
            auto [v, vData] = emptyArray<double>(vectors);
            auto [a, aData] = emptyArray<double>(vectors);
            auto [j, jData] = emptyArray<double>(vectors);
            auto [thrust, thrustData] = emptyArray<double>(scalars);
            auto [rate, rateData] = emptyArray<double>(scalars);
            auto [segment, segmentData] = emptyArray<std::int64_t>(scalars);
            auto [collision, collisionData] = emptyArray<std::int64_t>(scalars);
            std::size_t i = 0;
            {
                nb::gil_scoped_release release;
                for (const cirrt::TrajectorySample &r : grid)  // exactly n samples: the grid's size
                {
                    tData[i] = r.t;
                    for (int k = 0; k < 3; ++k)
                    {
                        pData[3 * i + k] = r.state.position[k];
                        vData[3 * i + k] = r.state.velocity[k];
                        aData[3 * i + k] = r.state.acceleration[k];
                        jData[3 * i + k] = r.jerk[k];
                    }
                    thrustData[i] = r.thrust;
                    rateData[i] = r.bodyRateBound;
                    segmentData[i] = static_cast<std::int64_t>(r.segment);
                    collisionData[i] = r.contacts;
                    ++i;
                }
            }
            nb::dict d;
            d["t"] = t;
            d["p"] = p;
            d["v"] = v;
            d["a"] = a;
            d["j"] = j;
            d["thrust"] = thrust;
            d["body_rate_bound"] = rate;
            d["segment"] = segment;
            d["collision"] = collision;
            return d;
        }

        Trajectory trajectoryFromJson(const std::string &text, const cirrt::Problem &problem)
        {
            nlohmann::json json;
            try
            {
                json = nlohmann::json::parse(text);
            }
            catch (const nlohmann::json::exception &e)  // a syntax error, or a number out of the double range
            {
                // ompl::Exception: its translation keeps bytes of the text that are not UTF-8 as escapes
                throw ompl::Exception(std::string("Trajectory.from_json: not JSON: ") + e.what());
            }
            if (!json.is_object() || !json.contains("format") || json["format"] != cirrt::TRAJECTORY_JSON_FORMAT)
                throw nb::value_error((std::string("Trajectory.from_json: format: expected '") +
                                       cirrt::TRAJECTORY_JSON_FORMAT + "'")
                                          .c_str());
            const cirrt::ProblemSetup setup = cirrt::makeProblemSetup(problem);
            Trajectory t;
            cirrt::TrajectoryFile file = cirrt::trajectoryFromJson(json, setup.si);
            if ((file.gravity - gravityOf(problem)).norm() > 1e-9)  // its thrusts would be another vehicle's
                throw nb::value_error(("Trajectory.from_json: gravity: " + cirrt::formatVector(file.gravity, 3) +
                                       " is not the problem's " + cirrt::formatVector(gravityOf(problem), 3))
                                          .c_str());
            t.path = std::move(file.trajectory);
            t.planner = std::move(file.planner);
            t.solved = file.solved;
            t.gravity = file.gravity;
            return t;
        }
    }  // namespace

    void bindPlanning(nb::module_ &m)
    {
        nb::class_<cirrt::TrajectoryCollision>(m, "TrajectoryContact",
                                                "A contact on a trajectory: a segment ends in it and the collision "
                                                "model's post-collision state starts the next (seed paper, Sec. III).")
            .def_ro("time", &cirrt::TrajectoryCollision::time, "Trajectory time of the contact (s).")
            .def_prop_ro(
                "point", [](const cirrt::TrajectoryCollision &c) { return toArray(c.point); },
                "The obstacle surface point at the contact.", nb::rv_policy::move)
            .def_prop_ro(
                "normal", [](const cirrt::TrajectoryCollision &c) { return toArray(c.normal); },
                "Outward unit surface normal there.", nb::rv_policy::move)
            .def_prop_ro(
                "position", [](const cirrt::TrajectoryCollision &c) { return toArray(c.before.position); },
                "The vehicle's position at the contact.", nb::rv_policy::move)
            .def_prop_ro(
                "velocity_before", [](const cirrt::TrajectoryCollision &c) { return toArray(c.before.velocity); },
                "Velocity just before the contact.", nb::rv_policy::move)
            .def_prop_ro(
                "velocity_after", [](const cirrt::TrajectoryCollision &c) { return toArray(c.after.velocity); },
                "Velocity just after it (the collision model's).", nb::rv_policy::move)
            .def_ro("before", &cirrt::TrajectoryCollision::before, "The pre-collision state.")
            .def_ro("after", &cirrt::TrajectoryCollision::after, "The post-collision state.")
            .def_ro("obstacle", &cirrt::TrajectoryCollision::obstacle, "Name of the obstacle hit.")
            .def("__repr__", [](const cirrt::TrajectoryCollision &c)
                 { return "TrajectoryContact(time=" + std::to_string(c.time) + ", obstacle='" + c.obstacle + "')"; });

        nb::class_<cirrt::TrajectorySegment>(m, "Segment",
                                             "One piece of a trajectory: a minimum-jerk primitive from trajectory "
                                             "time t0 to t1.")
            .def_ro("t0", &cirrt::TrajectorySegment::t0, "Start time (s).")
            .def_prop_ro("t1", &cirrt::TrajectorySegment::t1, "End time (s).")
            .def_ro("primitive", &cirrt::TrajectorySegment::primitive,
                    "The MinimumJerkPrimitive (its time runs from 0 at t0).")
            .def_prop_ro(
                "start", [](const cirrt::TrajectorySegment &s) { return s.primitive.stateAt(0.0); },
                "The start state.")
            .def_prop_ro(
                "end", [](const cirrt::TrajectorySegment &s)
                { return s.primitive.endState(); },
                "The end state (before the contact when it ends in one).")
            .def_prop_ro(
                "coefficients",
                [](const cirrt::TrajectorySegment &s) { return coefficientsArray(s.primitive); },
                "Position polynomial, a (3, 6) array: p_i(t) = sum_k c[i, k] (t - t0)^k.", nb::rv_policy::move)
            .def_ro("ends_in_collision", &cirrt::TrajectorySegment::endsInCollision,
                    "True when the segment ends in a contact.");

        nb::class_<Trajectory>(m, "Trajectory",
                               "The piecewise minimum-jerk trajectory of a plan, with its contacts (cirrt::"
                               "MulticopterTrajectory).")
            .def_prop_ro(
                "duration", [](const Trajectory &t) { return t.path->getDuration(); }, "Duration (s).")
            .def_prop_ro(
                "jerk_cost", [](const Trajectory &t) { return t.path->getJerkCost(); },
                "The sum of the segments' jerk costs (Eq. 1).")
            .def_prop_ro(
                "segments", [](const Trajectory &t) { return t.path->getSegments(); }, "The segments, in time order.")
            .def_prop_ro(
                "contacts", [](const Trajectory &t) { return t.path->getCollisions(); }, "The contacts, in time order.")
            .def(
                "state",
                [](const Trajectory &t, double time)
                {
                    if (std::isnan(time))
                        throw nb::value_error("Trajectory.state: t is NaN");
                    return t.path->stateAt(time);
                },
                "t"_a,
                "The state at trajectory time t (clamped to the trajectory; after a contact, the post-collision "
                "state).")
            .def("sample", &samples, "dt"_a = 0.01,
                 "Samples every dt seconds and at the end, as a dict of NumPy arrays with the columns of cirrt_plan "
                 "--csv: t (N,), p, v, a, j (N, 3), thrust, body_rate_bound (N,), segment, collision (N,) int64.\n\n"
                 "Raises ValueError when dt is not positive and finite.")
            .def(
                "to_json",
                [](const Trajectory &t)
                {
                    return cirrt::trajectoryToJson(*t.path, t.planner, t.solved, t.gravity)
                        .dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
                },
                "The trajectory as JSON text in the format cirrt.trajectory.v1 (README 'Planning').")
            .def_static("from_json", &trajectoryFromJson, "text"_a, "problem"_a,
                        "A trajectory from cirrt.trajectory.v1 JSON text (a plan file too) on the problem's state "
                        "space. Raises ValueError naming the key for a bad document.")
            .def("__len__", [](const Trajectory &t) { return t.path->getSegments().size(); })
            .def("__repr__", [](const Trajectory &t)
                 { return "Trajectory(duration=" + std::to_string(t.path->getDuration()) + ", segments=" +
                          std::to_string(t.path->getSegments().size()) + ", contacts=" +
                          std::to_string(t.path->getCollisions().size()) + ")"; });

        nb::class_<Tree>(m, "Tree", "The planner's tree as arrays (one row per node, in the planner data's order).")
            .def_prop_ro(
                "positions", [](const Tree &t) { return column(t, &cirrt::KinematicState::position); },
                "Node positions, (N, 3).", nb::rv_policy::move)
            .def_prop_ro(
                "velocities", [](const Tree &t) { return column(t, &cirrt::KinematicState::velocity); },
                "Node velocities, (N, 3).", nb::rv_policy::move)
            .def_prop_ro(
                "accelerations", [](const Tree &t) { return column(t, &cirrt::KinematicState::acceleration); },
                "Node accelerations, (N, 3).", nb::rv_policy::move)
            .def_prop_ro(
                "times", [](const Tree &t) { return toArray(t.times, {t.times.size()}); }, "Node times (s), (N,).", nb::rv_policy::move)
            .def_prop_ro(
                "tags", [](const Tree &t) { return toIndexArray(t.tags); },
                "Node tags, (N,): 0 regular, 1 collision (pre-collision) node, 2 post-collision node (CIRRTstar).", nb::rv_policy::move)
            .def_prop_ro(
                "parents", [](const Tree &t) { return toIndexArray(t.parents); },
                "Index of each node's parent, (N,); -1 for a root.", nb::rv_policy::move)
            .def_prop_ro_static(
                "REGULAR", [](nb::handle) { return static_cast<int>(cirrt::CIRRTstar::REGULAR); },
                "Tag of a regular node.")
            .def_prop_ro_static(
                "COLLISION", [](nb::handle) { return static_cast<int>(cirrt::CIRRTstar::COLLISION); },
                "Tag of a collision (pre-collision) node.")
            .def_prop_ro_static(
                "POST_COLLISION", [](nb::handle) { return static_cast<int>(cirrt::CIRRTstar::POST_COLLISION); },
                "Tag of a post-collision node.")
            .def("__len__", [](const Tree &t) { return t.states.size(); });

        nb::class_<Plan>(m, "Plan", "The result of Problem.plan(): what cirrt_plan prints and writes.")
            .def_prop_ro(
                "solved", [](const Plan &p) { return p.run->solved || p.run->approximate; },
                "True when the planner found a solution, exact or approximate (OMPL's bool(PlannerStatus)); see exact.")
            .def_prop_ro(
                "exact", [](const Plan &p) { return p.run->solved; },
                "True for an exact solution (CIRRTstar: the goal reached; OMPL's planners: within goal.threshold). This "
                "is what cirrt_plan calls 'solved' (figures['status'], the summary line, exit status 0) and the plan "
                "file's \"solved\".")
            .def_prop_ro(
                "approximate", [](const Plan &p) { return p.run->approximate; },
                "True when the solution is only approximate (figures['status'] == 'approximate').")
            .def_prop_ro(
                "planner", [](const Plan &p) { return p.run->setup.logName; },
                "The planner's name in benchmark logs ('CIRRTstar', 'geometric_RRTstar', ...).")
            .def_prop_ro(
                "trajectory",
                [](const Plan &p) -> std::optional<Trajectory>
                {
                    requireMinimumJerk(p, "Plan.trajectory");
                    if (!p.run->trajectory)
                        return std::nullopt;
                    return Trajectory{p.run->trajectory, p.run->setup.planner->getName(), p.run->solved,
                                      gravityOf(p.problem)};
                },
                "The best trajectory, or None. Raises ValueError for a control planner's plan (piecewise-constant "
                "jerk), as cirrt_plan refuses --json, --csv and --plot for it.")
            .def_prop_ro(
                "tree", [](const Plan &p) { return treeOf(*p.run->tree); }, "The planner's tree (a Tree).")
            .def_prop_ro("figures", &figures,
                         "The numbers cirrt_plan prints: status ('solved', 'approximate', 'not_solved'), planner, "
                         "trajectory_time, jerk_cost (nan without a trajectory), nodes, collision_nodes, contacts.")
            .def_prop_ro(
                "summary", [](const Plan &p) { return p.run->summary(p.problem.name); },
                "cirrt_plan's summary line.")
            .def("to_json", &planText, "inline_obstacles"_a = cirrt::kPlanInlineObstacles,
                 "The plan file cirrt_plan --json writes (the trajectory in cirrt.trajectory.v1 with the world, the "
                 "tree and the problem), as the same text. A world of more than inline_obstacles obstacles (a "
                 "sensor map) is named by its file, size and CRC-32 instead of written (cirrt_plan "
                 "--inline-obstacles); cirrt.plotting.load_plan() reads that file.")
            .def(
                "save", [](const Plan &p, const std::string &path, std::size_t inlineObstacles)
                { cirrt::writeJsonFile(nlohmann::json::parse(planText(p, inlineObstacles)), path); },
                "path"_a, "inline_obstacles"_a = cirrt::kPlanInlineObstacles,
                "Write the plan file (what cirrt_plan --json writes; inline_obstacles as in to_json()).")
            .def_prop_ro(
                "problem", [](const Plan &p) { return p.problem; }, "The problem planned.")
            .def_ro("planning_time", &Plan::planningTime,
                    "Wall-clock seconds plan() spent in the C++ library (the planner's set-up and solve): the rest "
                    "of the call's time is the binding's overhead.")
            .def("__repr__", [](const Plan &p) { return "<Plan " + p.run->summary(p.problem.name) + ">"; });

        nb::class_<cirrt::Problem>(m, "Problem",
                                   "A planning problem as read from a problem file (benchmark_configs/README.md "
                                   "documents every key). Units: m, s, rad.")
            .def_static("load", &cirrt::loadProblem, "path"_a,
                        "Read a problem file. Raises ValueError with cirrt_plan's message (file, line, key, value).")
            .def_static(
                "parse",
                [](const std::string &text, const std::string &name, const std::string &baseDirectory)
                { return cirrt::parseProblem(text, name, baseDirectory); },
                "text"_a, "name"_a = "<string>", "base_directory"_a = "",
                "Parse a problem from text; name names it in messages (and is its default name); world paths "
                "resolve against base_directory (default: the working directory).")
            .def("plan", &plan, "planner"_a = "cirrtstar", "time"_a = 1.0, "seed"_a = 1,
                 "iterations"_a = nb::none(), "params"_a,
                 nb::sig("def plan(self, planner: str = 'cirrtstar', time: float = 1.0, seed: int | None = 1, "
                         "iterations: int | None = None, **params: object) -> Plan"),
                 "Plan with a planner of the problem file's [planner] section (by its name or type), or any "
                 "planner of cirrt_plan --planner with its defaults; params set or override its parameters "
                 "(goal_bias=0.1, collision_inclusive=False, name='CI'). Stops after time seconds, or after "
                 "iterations iterations (CIRRTstar's own count) when given, whichever comes first; with a seed, "
                 "the plan for an iteration budget is the one of cirrt_plan --seed --iterations (CIRRTstar its own "
                 "generator; OMPL's planners OMPL's global seed, set again for each seeded call); seed=None leaves "
                 "the generators as they are. time is in [0.001, 1e6] s as cirrt_plan's --time. The GIL is "
                 "released while planning; called from Python's main thread, Ctrl+C stops the planner and raises "
                 "KeyboardInterrupt.\n\n"
                 "Raises ValueError for an unknown planner, parameter or value (the message of the command line).")
            .def_ro("source", &cirrt::Problem::source, "The problem file's path (or the name given to parse()).")
            .def_ro("name", &cirrt::Problem::name)
            .def_ro("dimension", &cirrt::Problem::dimension, "2 (planar, in the x-y plane) or 3.")
            .def_prop_ro(
                "start", [](const cirrt::Problem &p) { return p.start; }, "The start state (a copy).",
                nb::rv_policy::move)
            .def_prop_ro(
                "goal", [](const cirrt::Problem &p) { return p.goal; }, "The goal state (a copy).",
                nb::rv_policy::move)
            .def_prop_ro(
                "world",
                [](const cirrt::Problem &p)
                {
                    nb::object world = nb::cast(p.world);
                    markInUse(world);  // plans read it without the GIL: it cannot change
                    return world;
                },
                nb::for_getter(nb::sig("def world(self, /) -> World")),
                "The World (read-only: it is the problem's, which its plans read).")
            .def_ro("world_path", &cirrt::Problem::worldPath)
            .def_prop_ro(
                "volume", [](const cirrt::Problem &p)
                { return nb::make_tuple(toArray(p.volumeMin), toArray(p.volumeMax)); },
                "The position bounds of the state space as (low, high) arrays.", nb::rv_policy::move)
            .def_ro("velocity_max", &cirrt::Problem::velocityMax, "Per-axis velocity bound (m/s).")
            .def_ro("acceleration_max", &cirrt::Problem::accelerationMax, "Per-axis acceleration bound (m/s^2).")
            .def_ro("vehicle_radius", &cirrt::Problem::vehicleRadius, "m")
            .def_ro("thrust_min", &cirrt::Problem::thrustMin, "Mass-normalised thrust limit (m/s^2).")
            .def_ro("thrust_max", &cirrt::Problem::thrustMax, "Mass-normalised thrust limit (m/s^2).")
            .def_ro("rate_max", &cirrt::Problem::rateMax, "Body rate limit (rad/s).")
            .def_ro("restitution", &cirrt::Problem::restitution, "Coefficient of restitution e.")
            .def_ro("kappa", &cirrt::Problem::kappa, "Tangential constant of the collision model.")
            .def_ro("max_normal_speed", &cirrt::Problem::maxNormalSpeed, "Largest survivable normal impact speed (m/s).")
            .def_ro("min_normal_speed", &cirrt::Problem::minNormalSpeed,
                    "Slowest normal speed of a planned contact (m/s): a slower touch is no impact.")
            .def_ro("clearance", &cirrt::Problem::clearance,
                    "Closest the vehicle passes an obstacle it does not strike (m).")
            .def_ro("time_horizon", &cirrt::Problem::timeHorizon, "s")
            .def_ro("gravity", &cirrt::Problem::gravity, "Magnitude of gravity along -z (m/s^2).")
            .def_ro("goal_tolerance", &cirrt::Problem::goalTolerance, "m")
            .def_ro("goal_threshold", &cirrt::Problem::goalThreshold)
            .def_prop_ro(
                "planners",
                [](const cirrt::Problem &p)
                {
                    std::vector<std::string> names;
                    for (const auto &e : p.planners)
                        names.push_back(e.name.empty() ? e.type : e.type + "." + e.name);
                    return names;
                },
                "The [planner] section's entries (type, or type.name for a named one).")
            .def("__repr__", [](const cirrt::Problem &p)
                 { return "<Problem '" + p.name + "' from " + p.source + ">"; });
    }
}  // namespace cirrt_python
