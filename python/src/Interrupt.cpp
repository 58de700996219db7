// SignalCheck: a termination condition that takes the GIL every 10 ms for PyErr_CheckSignals(), and rethrow().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "Interrupt.h"

#include <nanobind/nanobind.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace nb = nanobind;

struct cirrt_python::SignalCheck::State
{
    /** The thread the plan runs in (it called plan()), and whether it is Python's main thread: only there do
        signal handlers run; elsewhere the condition never takes the GIL (a daemon thread taking it while the
        interpreter shuts down would be ended inside the planner). */
    std::thread::id caller{std::this_thread::get_id()};
    bool pythonMainThread{false};
    std::chrono::steady_clock::time_point next{std::chrono::steady_clock::now()};
    std::atomic<bool> stopped{false};
    PyObject *type{nullptr}, *value{nullptr}, *traceback{nullptr};
};

cirrt_python::SignalCheck::SignalCheck() : state_(std::make_shared<State>())
{
    // constructed with the GIL held, in the thread that calls plan()
    const nb::module_ threading = nb::module_::import_("threading");
    state_->pythonMainThread = threading.attr("current_thread")().is(threading.attr("main_thread")());
}

cirrt_python::SignalCheck::~SignalCheck()
{
    if (state_->type != nullptr)  // not rethrown (an exception from the planner came first): drop it
    {
        nb::gil_scoped_acquire gil;
        Py_XDECREF(state_->type);
        Py_XDECREF(state_->value);
        Py_XDECREF(state_->traceback);
    }
}

ompl::base::PlannerTerminationCondition cirrt_python::SignalCheck::condition()
{
    std::shared_ptr<State> state = state_;
    return ompl::base::PlannerTerminationCondition(
        [state]
        {
            if (state->stopped.load(std::memory_order_relaxed))
                return true;
            if (!state->pythonMainThread || std::this_thread::get_id() != state->caller)
                return false;
            const auto now = std::chrono::steady_clock::now();
            if (now < state->next)
                return false;
            state->next = now + std::chrono::milliseconds(10);
            nb::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() == 0)
                return false;
            PyErr_Fetch(&state->type, &state->value, &state->traceback);
            state->stopped = true;
            return true;
        });
}

void cirrt_python::SignalCheck::rethrow()
{
    if (state_->type == nullptr)
        return;
    PyErr_Restore(state_->type, state_->value, state_->traceback);
    state_->type = state_->value = state_->traceback = nullptr;
    throw nb::python_error();
}
