// Problem, PlannerEntry and ProblemFileError: the problem file, read by loadProblem() and parseProblem().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_PROBLEM_FILE_
#define CIRRT_IO_PROBLEM_FILE_

#include "cirrt/collision/World.h"
#include "cirrt/primitive/KinematicState.h"

#include <ompl/util/Exception.h>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cirrt
{
    /** \brief Thrown for bad problem files: what() names the file, the line (where there is one) or the key, and
        the bad value, e.g. <tt>tunnel.cfg: line 7: key 'start.x' in [problem]: expected a number, got 'one'</tt>. */
    class ProblemFileError : public ompl::Exception
    {
    public:
        using ompl::Exception::Exception;
    };

    /** \brief One <tt>type.param=value</tt> of a planner entry: the parameter's name as written, its value (the
        text OMPL's setParam() reads) and its line in the file (1-based; 0 when set by a program, such as a
        command-line option or a keyword argument in Python). */
    struct PlannerParameter
    {
        std::string name;
        std::string value;
        int line{0};

        bool operator==(const PlannerParameter &other) const
        {
            return name == other.name && value == other.value && line == other.line;
        }
    };

    /** \brief One planner of the [planner] section of a problem file.

        As in OMPL.app's benchmark configurations, a key without a dot declares a planner (its value is
        ignored) and <tt>type.param=value</tt> sets a parameter of the latest planner of that type declared
        before it:
        \code{.ini}
        [planner]
        cirrtstar=
        cirrtstar.collision_inclusive=0
        cirrtstar.name=CE-RRT*
        \endcode
        The parser does not know the planners: the caller checks the type and the parameters and can name
        the line. */
    struct PlannerEntry
    {
        /** \brief The key, lower-cased: "cirrtstar", "cerrtstar", "geometric_rrtstar", ... */
        std::string type;
        /** \brief Display name: the value of the <tt>type.name</tt> parameter, or empty. */
        std::string name;
        /** \brief Every other <tt>type.param=value</tt> of this planner, in file order, and the overrides set
            since (setPlannerParameter()). */
        std::vector<PlannerParameter> parameters;
        /** \brief Line of the <tt>type=</tt> entry in the file (1-based). */
        int line{0};
    };

    /** \brief A motion planning problem and its benchmark settings, as read from a problem file (an INI file
        in the format of OMPL.app's benchmark configurations, with the sections [problem], [benchmark] and
        [planner]; benchmark_configs/README.md documents every key). Units: m, s, rad. */
    struct Problem
    {
        /** \brief Path of the problem file as given (or the source name given to parseProblem()). */
        std::string source;
        /** \brief [problem] name; default: the stem of \e source. */
        std::string name;
        /** \brief Path of the world YAML file, resolved against the problem file's directory. */
        std::string worldPath;
        /** \brief The world, loaded with World::load(). */
        std::shared_ptr<World> world;
        /** \brief 2 (planar flight in the x-y plane) or 3. */
        unsigned int dimension{3};
        /** \brief Start and goal states; z components are 0 in 2D. */
        KinematicState start, goal;
        /** \brief Position bounds of the state space (x, y and, in 3D, z; the z components are 0 in 2D). */
        Eigen::Vector3d volumeMin{Eigen::Vector3d::Zero()}, volumeMax{Eigen::Vector3d::Zero()};
        /** \brief Per-axis symmetric bounds [-max, max] of velocity (m/s) and acceleration (m/s^2). */
        double velocityMax{10.0}, accelerationMax{20.0};
        /** \brief Vehicle radius (m), mass-normalised thrust limits (m/s^2) and body rate limit (rad/s). */
        double vehicleRadius{0.0}, thrustMin{5.0}, thrustMax{30.0}, rateMax{20.0};
        /** \brief Collision model: coefficient of restitution, tangential constant, largest survivable normal
            impact speed (m/s). */
        double restitution{0.43}, kappa{0.2}, maxNormalSpeed{6.5};
        /** \brief The contact rules (ContactRules): a planned contact strikes with at least this normal speed (m/s),
            key collision.min_normal_speed; and the vehicle passes obstacles it does not strike at least this far
            away (m), key vehicle.clearance. */
        double minNormalSpeed{1.0}, clearance{0.05};
        /** \brief Time bound of the state space (s). */
        double timeHorizon{10.0};
        /** \brief Magnitude of gravity (m/s^2), along -z. */
        double gravity{9.81};
        /** \brief Time tolerance of the contact time (s), key collision.time_tolerance. */
        double contactTimeTolerance{1e-3};
        /** \brief Key goal.threshold: planners that cannot reach the goal exactly (OMPL's stock planners) get
            the goal region widened by this: the states whose MulticopterGoalRegion::distanceGoal() (position
            error beyond goal.tolerance plus the errors of the fixed velocity and acceleration, SI units summed)
            is below it; default 0.5, 0 = the goal region itself. CIRRTstar reaches the goal region exactly. */
        double goalThreshold{0.5};
        /** \brief Key goal.tolerance: the goal position may be anywhere within this distance (m) of the goal's;
            default 0 (the goal position exactly). */
        double goalTolerance{0.0};
        /** \brief Keys goal.velocity and goal.acceleration = free | fixed (default fixed): a free component may
            take any value at the goal (its goal.v* or goal.a* keys must then be absent). */
        bool goalVelocityFree{false}, goalAccelerationFree{false};
        /** \brief Keys vehicle.jerk.min.x|y|z and vehicle.jerk.max.x|y|z: per-axis jerk bounds (m/s^3), absent =
            unbounded (InputFeasibilityChecker::setJerkBounds()). */
        Eigen::Vector3d jerkMin{Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
        Eigen::Vector3d jerkMax{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};
        /** \brief Keys sampling.min.* and sampling.max.*: the box planners sample positions from (inside the
            volume; by default the volume, also when both are left zero in a Problem built in code). Trajectories may
            leave it but never the volume. */
        Eigen::Vector3d samplingMin{Eigen::Vector3d::Zero()}, samplingMax{Eigen::Vector3d::Zero()};
        /** \brief [benchmark] time_limit: time per run (s). */
        double timeLimit{1.0};
        /** \brief [benchmark] mem_limit: memory per run (MB). */
        double memLimit{1000.0};
        /** \brief [benchmark] run_count: runs per planner. */
        unsigned int runCount{10};
        /** \brief [benchmark] output: directory of the results (relative to the problem file's directory);
            empty by default (cirrt_benchmark then writes to its working directory or its --output). */
        std::string output;
        /** \brief The [planner] section, in file order. */
        std::vector<PlannerEntry> planners;
    };

    /** \brief Read a problem file. Relative world paths resolve against the file's directory.
        \throws ProblemFileError for a bad file, or World's ompl::Exception for a bad world file. */
    Problem loadProblem(const std::string &path);

    /** \brief Parse a problem from \e text; \e source names it in messages and gives the default name;
        relative world paths resolve against \e baseDirectory (empty: the working directory).
        \throws ProblemFileError for a bad file, or World's ompl::Exception for a bad world file. */
    Problem parseProblem(const std::string &text, const std::string &source, const std::string &baseDirectory);

}  // namespace cirrt

#endif
