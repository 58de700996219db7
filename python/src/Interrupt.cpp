/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "Interrupt.h"

#include <nanobind/nanobind.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace nb = nanobind;

struct cirrt_python::SignalCheck::State
{
    std::thread::id mainThread{std::this_thread::get_id()};
    std::chrono::steady_clock::time_point next{std::chrono::steady_clock::now()};
    std::atomic<bool> stopped{false};
    PyObject *type{nullptr}, *value{nullptr}, *traceback{nullptr};
};

cirrt_python::SignalCheck::SignalCheck() : state_(std::make_shared<State>())
{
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
            if (std::this_thread::get_id() != state->mainThread)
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
