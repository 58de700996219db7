/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// cirrt.State, cirrt.MinimumJerkPrimitive and cirrt.InputFeasibilityChecker (include/cirrt/primitive/).

#include "Bindings.h"
#include "Conversions.h"

#include "cirrt/primitive/InputFeasibilityChecker.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace nanobind::literals;

namespace cirrt_python
{
    namespace
    {
        using Primitive = cirrt::MinimumJerkPrimitive;
        using Vector3 = Eigen::Vector3d;

        /** f(t) of the primitive at every time of \e t: a (3,) array for a number, an (N, 3) array for N times. */
        /** The times of \e t, each in [0, T] of the primitive (1e-12 T of slack). \throws nb::value_error. */
        std::vector<double> primitiveTimes(const nb::handle &t, double T)
        {
            std::vector<double> times = toTimes(t, "t");
            for (double &x : times)
            {
                if (x < -1e-12 * T || x > T * (1.0 + 1e-12))
                    throw nb::value_error(("t: every time must be in [0, duration] = [0, " + std::to_string(T) +
                                           "], got " + std::to_string(x))
                                              .c_str());
                x = std::clamp(x, 0.0, T);
            }
            return times;
        }

        template <typename F>
        nb::object sampleVectors(const nb::handle &t, double T, F f)
        {
            const std::vector<double> times = primitiveTimes(t, T);
            std::vector<double> values(3 * times.size());
            {
                nb::gil_scoped_release release;
                for (std::size_t i = 0; i < times.size(); ++i)
                {
                    const Vector3 v = f(times[i]);
                    values[3 * i] = v.x();
                    values[3 * i + 1] = v.y();
                    values[3 * i + 2] = v.z();
                }
            }
            if (nb::isinstance<nb::float_>(t) || nb::isinstance<nb::int_>(t))
                return nb::cast(toArray(std::move(values), {3}));
            return nb::cast(toArray(std::move(values), {times.size(), 3}));
        }

        /** f(t) of the primitive at every time of \e t: a float for a number, an (N,) array for N times. */
        template <typename F>
        nb::object sampleScalars(const nb::handle &t, double T, F f)
        {
            const std::vector<double> times = primitiveTimes(t, T);
            std::vector<double> values(times.size());
            for (std::size_t i = 0; i < times.size(); ++i)
                values[i] = f(times[i]);
            if (nb::isinstance<nb::float_>(t) || nb::isinstance<nb::int_>(t))
                return nb::float_(values[0]);
            return nb::cast(toArray(std::move(values), {times.size()}));
        }

        std::string stateRepr(const cirrt::KinematicState &s)
        {
            const auto v = [](const Vector3 &x)
            { return "[" + std::to_string(x.x()) + ", " + std::to_string(x.y()) + ", " + std::to_string(x.z()) + "]"; };
            return "State(position=" + v(s.position) + ", velocity=" + v(s.velocity) +
                   ", acceleration=" + v(s.acceleration) + ")";
        }
    }  // namespace

    void bindPrimitive(nb::module_ &m)
    {
        nb::class_<cirrt::KinematicState>(m, "State",
                                          "A vehicle state (position, velocity, acceleration) at one instant, as 3-vectors "
                                          "(z = 0 in planar problems): the state s of the seed paper, Sec. III-A.")
            .def(
                "__init__",
                [](cirrt::KinematicState *s, const nb::handle &position, const nb::handle &velocity,
                   const nb::handle &acceleration)
                {
                    new (s) cirrt::KinematicState{toVector(position, "position"), toVector(velocity, "velocity"),
                                                  toVector(acceleration, "acceleration")};
                },
                "position"_a = nb::make_tuple(0.0, 0.0, 0.0), "velocity"_a = nb::make_tuple(0.0, 0.0, 0.0),
                "acceleration"_a = nb::make_tuple(0.0, 0.0, 0.0),
                "A state from 3 numbers each (2 numbers: z = 0).")
            .def_prop_rw(
                "position", [](const cirrt::KinematicState &s) { return toArray(s.position); },
                [](cirrt::KinematicState &s, const nb::handle &v) { s.position = toVector(v, "position"); },
                "Position (m), a (3,) array.", nb::rv_policy::move)
            .def_prop_rw(
                "velocity", [](const cirrt::KinematicState &s) { return toArray(s.velocity); },
                [](cirrt::KinematicState &s, const nb::handle &v) { s.velocity = toVector(v, "velocity"); },
                "Velocity (m/s), a (3,) array.", nb::rv_policy::move)
            .def_prop_rw(
                "acceleration", [](const cirrt::KinematicState &s) { return toArray(s.acceleration); },
                [](cirrt::KinematicState &s, const nb::handle &v) { s.acceleration = toVector(v, "acceleration"); },
                "Acceleration (m/s^2), a (3,) array.", nb::rv_policy::move)
            .def("__repr__", &stateRepr);

        nb::class_<Primitive>(m, "MinimumJerkPrimitive",
                              "The minimum-jerk motion primitive between two states in a given time (Mueller, Hehn and "
                              "D'Andrea, T-RO 2015): the planner's steering function, seed paper Sec. II-A, Eq. (1)-(2). "
                              "Position is a quintic polynomial per axis; time runs from 0 to duration.")
            .def(
                "__init__",
                [](Primitive *p, const cirrt::KinematicState &start, const cirrt::KinematicState &end, double duration)
                {
                    new (p) Primitive(start.position, start.velocity, start.acceleration, end.position, end.velocity,
                                      end.acceleration, duration);
                },
                "start"_a, "end"_a, "duration"_a,
                "The primitive from start to end (position, velocity and acceleration fixed) in duration seconds.\n\n"
                "Raises ValueError for a duration that is not positive and finite, or non-finite states.")
            .def_prop_ro("duration", &Primitive::getDuration, "Duration T (s).")
            .def_prop_ro("cost", &Primitive::getCost, "Jerk cost: the integral of |j(t)|^2 over [0, T] (Eq. 1).")
            .def_prop_ro(
                "coefficients",
                [](const Primitive &p)
                {
                    const Primitive::Coefficients c = p.getPositionCoefficients();
                    std::vector<double> values(18);
                    for (int i = 0; i < 3; ++i)
                        for (int k = 0; k < 6; ++k)
                            values[6 * i + k] = c(i, k);
                    return toArray(std::move(values), {3, 6});
                },
                "Position polynomial coefficients, a (3, 6) array: row i is axis i, column k the coefficient of t^k.", nb::rv_policy::move)
            .def_prop_ro(
                "start", [](const Primitive &p)
                { return cirrt::KinematicState{p.position(0.0), p.velocity(0.0), p.acceleration(0.0)}; },
                "The start state.")
            .def_prop_ro(
                "end",
                [](const Primitive &p)
                {
                    const double T = p.getDuration();
                    return cirrt::KinematicState{p.position(T), p.velocity(T), p.acceleration(T)};
                },
                "The end state.")
            .def(
                "position", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [&p](double s) { return p.position(s); }); },
                "t"_a, nb::sig("def position(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Position at time t in [0, duration]: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "velocity", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [&p](double s) { return p.velocity(s); }); },
                "t"_a, nb::sig("def velocity(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Velocity at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "acceleration", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [&p](double s) { return p.acceleration(s); }); },
                "t"_a, nb::sig("def acceleration(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Acceleration at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "jerk", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [&p](double s) { return p.jerk(s); }); },
                "t"_a, nb::sig("def jerk(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Jerk at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "thrust",
                [](const Primitive &p, const nb::handle &t, const nb::handle &gravity)
                {
                    const Vector3 g = toVector(gravity, "gravity");
                    return sampleScalars(t, p.getDuration(), [&p, &g](double s) { return p.thrust(s, g); });
                },
                "t"_a, "gravity"_a = nb::make_tuple(0.0, 0.0, -9.81),
                nb::sig("def thrust(self, t: float | numpy.typing.ArrayLike, gravity: numpy.typing.ArrayLike = "
                        "(0.0, 0.0, -9.81)) -> float | numpy.ndarray"),
                "Mass-normalised thrust |a(t) - g| (m/s^2): a float for a number, an (N,) array for N times.")
            .def(
                "body_rate_bound",
                [](const Primitive &p, const nb::handle &t, const nb::handle &gravity)
                {
                    const Vector3 g = toVector(gravity, "gravity");
                    return sampleScalars(t, p.getDuration(), [&p, &g](double s) { return p.bodyRateBound(s, g); });
                },
                "t"_a, "gravity"_a = nb::make_tuple(0.0, 0.0, -9.81),
                nb::sig("def body_rate_bound(self, t: float | numpy.typing.ArrayLike, gravity: numpy.typing.ArrayLike "
                        "= (0.0, 0.0, -9.81)) -> float | numpy.ndarray"),
                "The bound |j| / f on the body rate (rad/s) of the feasibility test (T-RO 2015, Eq. 19).")
            .def("__repr__", [](const Primitive &p)
                 { return "MinimumJerkPrimitive(duration=" + std::to_string(p.getDuration()) + ")"; });

        nb::class_<cirrt::InputFeasibilityChecker>(
            m, "InputFeasibilityChecker",
            "The input feasibility test of the seed paper (Sec. II-A): the recursive thrust and body-rate test of "
            "Mueller, Hehn and D'Andrea (T-RO 2015), with optional per-axis jerk bounds.")
            .def(
                "__init__",
                [](cirrt::InputFeasibilityChecker *c, double thrustMin, double thrustMax, double rateMax,
                   double minSection, const nb::handle &gravity)
                { new (c) cirrt::InputFeasibilityChecker(thrustMin, thrustMax, rateMax, minSection,
                                                         toVector(gravity, "gravity")); },
                "thrust_min"_a, "thrust_max"_a, "rate_max"_a, "min_section"_a = 0.002,
                "gravity"_a = nb::make_tuple(0.0, 0.0, -9.81),
                "Thrust in [thrust_min, thrust_max] m/s^2 (mass-normalised), body rate at most rate_max rad/s, "
                "sections no shorter than min_section s. Raises ValueError for bad limits.")
            .def(
                "check", [](const cirrt::InputFeasibilityChecker &c, const Primitive &p)
                { return std::string(cirrt::toString(c.check(p))); },
                "primitive"_a,
                "The verdict: 'feasible', 'thrust too high', 'thrust too low', 'rate too high', 'indeterminate' or "
                "'jerk out of bounds'.")
            .def(
                "is_feasible", [](const cirrt::InputFeasibilityChecker &c, const Primitive &p)
                { return c.check(p) == cirrt::InputFeasibility::Feasible; },
                "primitive"_a, "True when the primitive is proven feasible.")
            .def_prop_ro("thrust_min", &cirrt::InputFeasibilityChecker::getMinThrust)
            .def_prop_ro("thrust_max", &cirrt::InputFeasibilityChecker::getMaxThrust)
            .def_prop_ro("rate_max", &cirrt::InputFeasibilityChecker::getMaxBodyRate);
    }
}  // namespace cirrt_python
