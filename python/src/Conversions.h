/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// What the binding files share: NumPy arrays made from C++ values, and the conversion of time arguments.

#ifndef CIRRT_PYTHON_CONVERSIONS_
#define CIRRT_PYTHON_CONVERSIONS_

#include <Eigen/Core>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <string>
#include <vector>

namespace cirrt_python
{
    namespace nb = nanobind;

    /** \brief A NumPy array of doubles that owns its data. */
    using Array = nb::ndarray<nb::numpy, double>;

    /** \brief A NumPy array of \e shape (at most 2 dimensions) holding \e values (row-major), moved in. */
    Array toArray(std::vector<double> values, std::initializer_list<std::size_t> shape);

    /** \brief A NumPy array of int64 that owns its data, of \e shape (1 dimension). */
    nb::ndarray<nb::numpy, std::int64_t> toIndexArray(std::vector<std::int64_t> values);

    /** \brief An (N, 3) array of \e vectors. */
    Array toArray(const std::vector<Eigen::Vector3d> &vectors);

    /** \brief A (3,) array. */
    Array toArray(const Eigen::Vector3d &v);

    /** \brief Times given as a float or a 1-D array of floats (anything NumPy converts: lists, arrays of any
        float or integer dtype). \throws nb::value_error naming \e what for other shapes or NaN. */
    std::vector<double> toTimes(const nb::handle &t, const char *what);

    /** \brief A 3-vector given as a sequence or array of 3 numbers (2 numbers: z = 0, for planar problems).
        \throws nb::value_error naming \e what and the shape for anything else. */
    Eigen::Vector3d toVector(const nb::handle &v, const char *what);
    /** \brief An (N, 3) array of numbers (anything NumPy converts) as vectors. \throws nb::value_error naming
        \e what and the shape for anything else. */
    std::vector<Eigen::Vector3d> toVectors(const nb::handle &v, const char *what);
}  // namespace cirrt_python

#endif
