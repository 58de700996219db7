// bindPrimitive(): the nanobind bindings of the primitive layer.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// cirrt.State, cirrt.MinimumJerkPrimitive and cirrt.InputFeasibilityChecker (include/cirrt/primitive/).

#include "Bindings.h"
#include "Conversions.h"

#include "cirrt/primitive/Format.h"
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

        /** \e f(t) at every time of \e t (a number or a 1-D array of times in [0, T], 1e-12 T of slack), as
            \e width numbers each: a float or a (width,) array for a number, an (N,) or (N, width) array for N
            times. The times are read in place and the output is written once (no copies, no zeroing), without the
            GIL. \throws nb::value_error for other shapes, NaN, or a time outside [0, T]. */
        template <std::size_t width, typename F>
        nb::object sample(const nb::handle &t, double T, F f)
        {
            const Times times(t, "t");
            const std::size_t n = times.size();
            auto [result, out] = emptyArray<double>(times.scalar() ? nb::cast(width)
                                                    : width == 1   ? nb::cast(n)
                                                                   : nb::object(nb::make_tuple(n, width)));
            const double low = -1e-12 * T, high = T * (1.0 + 1e-12);
            std::size_t bad = n;
            {
                nb::gil_scoped_release release;
                const double *in = times.data();
                for (std::size_t i = 0; i < n; ++i)
                {
                    const double x = in[i];
                    if (!(x >= low && x <= high))  // NaN too
                    {
                        bad = i;
                        break;
                    }
                    f(std::clamp(x, 0.0, T), out + width * i);
                }
            }
            if (bad < n && std::isnan(times.data()[bad]))
                throw nb::value_error("t: a time is NaN");
            if (bad < n)
                throw nb::value_error(("t: every time must be in [0, duration] = [0, " + cirrt::formatNumber(T, 17) +
                                       "], got " + cirrt::formatNumber(times.data()[bad], 17))
                                          .c_str());
            if (times.scalar() && width == 1)
                return nb::float_(out[0]);
            return result;
        }

        /** A vector-valued f(t) written as 3 numbers. */
        template <typename F>
        nb::object sampleVectors(const nb::handle &t, double T, F f)
        {
            // f copied in (with the primitive): the compiler then knows the output does not alias it
            return sample<3>(t, T,
                             [f](double s, double *out)
                             {
                                 const Vector3 v = f(s);
                                 out[0] = v.x();
                                 out[1] = v.y();
                                 out[2] = v.z();
                             });
        }

        /** A scalar f(t). */
        template <typename F>
        nb::object sampleScalars(const nb::handle &t, double T, F f)
        {
            return sample<1>(t, T, [f](double s, double *out) { *out = f(s); });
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
                nb::sig("def __init__(self, position: numpy.typing.ArrayLike = (0.0, 0.0, 0.0), velocity: "
                        "numpy.typing.ArrayLike = (0.0, 0.0, 0.0), acceleration: numpy.typing.ArrayLike = "
                        "(0.0, 0.0, 0.0)) -> None"),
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
                [](const Primitive &p) { return coefficientsArray(p); },
                "Position polynomial coefficients, a (3, 6) array: row i is axis i, column k the coefficient of t^k.", nb::rv_policy::move)
            .def_prop_ro(
                "start", [](const Primitive &p) { return p.stateAt(0.0); },
                "The start state.")
            .def_prop_ro(
                "end", [](const Primitive &p) { return p.endState(); },
                "The end state.")
            .def(
                "position", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [q = p](double s) { return q.position(s); }); },
                "t"_a, nb::sig("def position(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Position at time t in [0, duration]: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "velocity", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [q = p](double s) { return q.velocity(s); }); },
                "t"_a, nb::sig("def velocity(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Velocity at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "acceleration", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [q = p](double s) { return q.acceleration(s); }); },
                "t"_a, nb::sig("def acceleration(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Acceleration at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "jerk", [](const Primitive &p, const nb::handle &t)
                { return sampleVectors(t, p.getDuration(), [q = p](double s) { return q.jerk(s); }); },
                "t"_a, nb::sig("def jerk(self, t: float | numpy.typing.ArrayLike) -> numpy.ndarray"),
                "Jerk at time t: a (3,) array for a number, an (N, 3) array for N times.")
            .def(
                "thrust",
                [](const Primitive &p, const nb::handle &t, const nb::handle &gravity)
                {
                    const Vector3 g = toVector(gravity, "gravity");
                    return sampleScalars(t, p.getDuration(), [q = p, g](double s) { return q.thrust(s, g); });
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
                    return sampleScalars(t, p.getDuration(), [q = p, g](double s) { return q.bodyRateBound(s, g); });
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
                {
                    // the test's work grows as duration / min_section: a tiny section would hold the GIL for ever
                    if (!(minSection >= 1e-6 && minSection <= 1.0))
                        throw nb::value_error(("InputFeasibilityChecker: min_section must be in [1e-6, 1] s, got " +
                                               cirrt::formatNumber(minSection))
                                                  .c_str());
                    new (c) cirrt::InputFeasibilityChecker(thrustMin, thrustMax, rateMax, minSection,
                                                           toVector(gravity, "gravity"));
                },
                "thrust_min"_a, "thrust_max"_a, "rate_max"_a, "min_section"_a = 0.002,
                "gravity"_a = nb::make_tuple(0.0, 0.0, -9.81),
                nb::sig("def __init__(self, thrust_min: float, thrust_max: float, rate_max: float, min_section: float "
                        "= 0.002, gravity: numpy.typing.ArrayLike = (0.0, 0.0, -9.81)) -> None"),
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
