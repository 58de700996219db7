/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// The module cirrt._cirrt: the library's errors as Python exceptions, then the bindings of each layer.

#include "Bindings.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

NB_MODULE(_cirrt, m)
{
    m.doc() = "cirrt's C++ library (collision-inclusive RRT* for multicopters, on OMPL); import cirrt to use it.";
    // The library's bad-input errors (ompl::Exception and cirrt::ProblemFileError, which derives from it) name the
    // file, line, key and value: they become ValueError with that message. nanobind maps std::invalid_argument
    // (the setters' errors) to ValueError itself.
    nanobind::register_exception_translator(
        [](const std::exception_ptr &p, void *)
        {
            try
            {
                std::rethrow_exception(p);
            }
            catch (const ompl::Exception &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
        });
    // OMPL's informational messages stay quiet in Python; warnings and errors go to standard error
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    cirrt_python::bindPrimitive(m);
    cirrt_python::bindCollision(m);
    cirrt_python::bindPlanning(m);
}
