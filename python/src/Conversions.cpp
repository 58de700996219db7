// cirrt_python's conversions: owning NumPy arrays, Times, vector arguments and the in-use mark of worlds.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "Conversions.h"

#include <nanobind/stl/string.h>

#include <cmath>

using namespace nanobind::literals;

namespace cirrt_python
{
    Array toArray(std::vector<double> values, std::initializer_list<std::size_t> shape)
    {
        auto *data = new std::vector<double>(std::move(values));
        nb::capsule owner(data, [](void *p) noexcept { delete static_cast<std::vector<double> *>(p); });
        return Array(data->data(), shape.size(), shape.begin(), owner);
    }

    Array coefficientsArray(const cirrt::MinimumJerkPrimitive &p)
    {
        const cirrt::MinimumJerkPrimitive::Coefficients c = p.getPositionCoefficients();
        std::vector<double> values(18);
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 6; ++k)
                values[6 * i + k] = c(i, k);
        return toArray(std::move(values), {3, 6});
    }

    nb::ndarray<nb::numpy, std::int64_t> toIndexArray(std::vector<std::int64_t> values)
    {
        auto *data = new std::vector<std::int64_t>(std::move(values));
        nb::capsule owner(data, [](void *p) noexcept { delete static_cast<std::vector<std::int64_t> *>(p); });
        const std::size_t shape[1] = {data->size()};
        return nb::ndarray<nb::numpy, std::int64_t>(data->data(), 1, shape, owner);
    }

    Array toArray(const std::vector<Eigen::Vector3d> &vectors)
    {
        std::vector<double> values;
        values.reserve(3 * vectors.size());
        for (const Eigen::Vector3d &v : vectors)
            values.insert(values.end(), {v.x(), v.y(), v.z()});
        return toArray(std::move(values), {vectors.size(), 3});
    }

    Array toArray(const Eigen::Vector3d &v)
    {
        return toArray(std::vector<double>{v.x(), v.y(), v.z()}, {3});
    }

    namespace
    {
        /** numpy.asarray(value, dtype=float64) as a C-contiguous array. */
        nb::ndarray<const double, nb::c_contig, nb::device::cpu> asDoubles(const nb::handle &value, const char *what)
        {
            nb::module_ numpy = nb::module_::import_("numpy");
            nb::object array;
            try
            {
                array = numpy.attr("ascontiguousarray")(value, "dtype"_a = "float64");
            }
            catch (const nb::python_error &e)
            {
                throw nb::value_error((std::string(what) + ": expected numbers, got " +
                                       nb::cast<std::string>(nb::repr(value)))
                                          .c_str());
            }
            return nb::cast<nb::ndarray<const double, nb::c_contig, nb::device::cpu>>(array);
        }
    }  // namespace

    Times::Times(const nb::handle &t, const char *what)
      : array_(asDoubles(t, what)), scalar_(nb::cast<int>(nb::module_::import_("numpy").attr("ndim")(t)) == 0)
    {
        if (array_.ndim() > 1)
            throw nb::value_error((std::string(what) + ": expected a number or a 1-D array of times, got an array of " +
                                   std::to_string(array_.ndim()) + " dimensions")
                                      .c_str());
    }

    namespace
    {
        std::string shapeOf(const nb::ndarray<const double, nb::c_contig, nb::device::cpu> &a)
        {
            std::string shape;
            for (std::size_t i = 0; i < a.ndim(); ++i)
                shape += (i == 0 ? "" : ", ") + std::to_string(a.shape(i));
            return "(" + shape + (a.ndim() == 1 ? ",)" : ")");
        }
    }  // namespace

    std::vector<Eigen::Vector3d> toVectors(const nb::handle &v, const char *what)
    {
        const auto a = asDoubles(v, what);
        if (a.ndim() != 2 || a.shape(1) != 3)
            throw nb::value_error((std::string(what) + ": expected an (N, 3) array, got shape " + shapeOf(a)).c_str());
        std::vector<Eigen::Vector3d> vectors(a.shape(0));
        for (std::size_t i = 0; i < vectors.size(); ++i)
            vectors[i] = Eigen::Vector3d(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
        return vectors;
    }

    Eigen::Vector3d toVector(const nb::handle &v, const char *what)
    {
        const auto a = asDoubles(v, what);
        if (a.ndim() != 1 || (a.shape(0) != 3 && a.shape(0) != 2))
        {
            const std::string shape = shapeOf(a);
            throw nb::value_error((std::string(what) + ": expected 3 numbers (or 2 for a planar problem), got shape " + shape)
                                      .c_str());
        }
        return {a.data()[0], a.data()[1], a.shape(0) == 3 ? a.data()[2] : 0.0};
    }

    namespace
    {
        constexpr const char *inUseAttribute = "_cirrt_in_use";
    }

    void markInUse(const nb::handle &world)
    {
        nb::setattr(world, inUseAttribute, nb::bool_(true));
    }

    void requireMutable(const cirrt::World &world)
    {
        const nb::handle self = nb::find(&world);
        if (self.is_valid() && nb::hasattr(self, inUseAttribute))
            throw nb::value_error("World: this world is read by a RapidCollisionDetector or a Problem, which query it "
                                  "without the GIL, and cannot change any more; build a new World (World.load, "
                                  "World.parse or World())");
    }
}  // namespace cirrt_python
