// NB_MODULE(_cirrt): OMPL_VERSION, the exception translator and the calls of the binding parts.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The module cirrt._cirrt: the library's errors as Python exceptions, then the bindings of each layer.

#include "Bindings.h"

#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <string>

NB_MODULE(_cirrt, m)
{
    m.doc() = "cirrt's C++ library (collision-inclusive RRT* for multicopters, on OMPL); import cirrt to use it.";
    // the OMPL the module was compiled against (OMPL 1.5.2's OMPL_VERSION is empty: its parts are not)
    const std::string omplVersion = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                                    "." + std::to_string(OMPL_PATCH_VERSION);
    m.attr("OMPL_VERSION") = nanobind::str(omplVersion.c_str());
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
                // messages may echo bytes of a file that are not UTF-8: they are kept as \xNN escapes
                const std::string what = e.what();
                PyObject *message = PyUnicode_DecodeUTF8(what.data(), static_cast<Py_ssize_t>(what.size()),
                                                         "backslashreplace");
                if (message == nullptr)
                    return;  // the decoding error is the pending exception
                PyErr_SetObject(PyExc_ValueError, message);
                Py_DECREF(message);
            }
        });
    // OMPL's informational messages (a planner's progress) stay quiet in Python, as in cirrt_plan; warnings and
    // errors go to standard error. This is OMPL's process-wide level: ompl.util.setLogLevel (or
    // ompl::msg::setLogLevel) changes it back.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    cirrt_python::bindPrimitive(m);
    cirrt_python::bindCollision(m);
    cirrt_python::bindPlanning(m);
}
