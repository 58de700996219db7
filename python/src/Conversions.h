// cirrt_python's Array, toArray(), Times, toVector() and the in-use mark of World objects.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// What the binding files share: NumPy arrays made from C++ values, and the conversion of time arguments.

#ifndef CIRRT_PYTHON_CONVERSIONS_
#define CIRRT_PYTHON_CONVERSIONS_

#include "cirrt/collision/World.h"
#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <Eigen/Core>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <type_traits>
#include <utility>
#include <string>
#include <vector>

namespace cirrt_python
{
    namespace nb = nanobind;

    /** \brief A NumPy array of doubles that owns its data. */
    using Array = nb::ndarray<nb::numpy, double>;

    /** \brief A NumPy array of \e shape (at most 2 dimensions) holding \e values (row-major), moved in. */
    Array toArray(std::vector<double> values, std::initializer_list<std::size_t> shape);

    /** \brief Times given as a float or a 1-D array (anything NumPy converts to float64), read in place. \throws
        nb::value_error naming \e what for other shapes. */
    class Times
    {
    public:
        Times(const nb::handle &t, const char *what);
        const double *data() const
        {
            return array_.data();
        }
        std::size_t size() const
        {
            return array_.ndim() == 0 ? 1 : array_.shape(0);  // a 0-d array holds one number
        }
        /** \brief True when \e t was a number (or a 0-d array). */
        bool scalar() const
        {
            return scalar_;
        }

    private:
        nb::ndarray<const double, nb::c_contig, nb::device::cpu> array_;
        bool scalar_{false};
    };

    /** \brief An uninitialised NumPy array of \e shape (an int or a tuple) and its data, for C++ to fill in place
        (NumPy's allocator keeps large arrays cheap; nothing is zeroed or copied). T: double or std::int64_t. */
    template <typename T>
    std::pair<nb::object, T *> emptyArray(const nb::object &shape)
    {
        static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>, "float64 or int64 arrays");
        nb::object array = nb::module_::import_("numpy").attr("empty")(
            shape, nb::arg("dtype") = std::is_same_v<T, double> ? "float64" : "int64");
        return {array, nb::cast<nb::ndarray<T, nb::c_contig, nb::device::cpu>>(array).data()};
    }

    /** \brief A NumPy array of int64 that owns its data, of \e shape (1 dimension). */
    nb::ndarray<nb::numpy, std::int64_t> toIndexArray(std::vector<std::int64_t> values);

    /** \brief An (N, 3) array of \e vectors. */
    Array toArray(const std::vector<Eigen::Vector3d> &vectors);

    /** \brief A (3,) array. */
    Array toArray(const Eigen::Vector3d &v);

    /** \brief The position polynomial of \e p as a (3, 6) array (row i: axis i; column k: the coefficient of t^k). */
    Array coefficientsArray(const cirrt::MinimumJerkPrimitive &p);

    /** \brief A 3-vector given as a sequence or array of 3 numbers (2 numbers: z = 0, for planar problems).
        \throws nb::value_error naming \e what and the shape for anything else. */
    Eigen::Vector3d toVector(const nb::handle &v, const char *what);
    /** \brief An (N, 3) array of numbers (anything NumPy converts) as vectors. \throws nb::value_error naming
        \e what and the shape for anything else. */
    std::vector<Eigen::Vector3d> toVectors(const nb::handle &v, const char *what);
    /** \brief Mark the Python object of a World as in use (by a RapidCollisionDetector, or as a Problem's world):
        its add_*() and set_bounds() then raise, since planners and detectors read a world without the GIL. */
    void markInUse(const nb::handle &world);

    /** \brief \throws nb::value_error when the Python object of \e world is marked in use. */
    void requireMutable(const cirrt::World &world);
}  // namespace cirrt_python

#endif
