// SignalCheck: Python's pending signals checked from a planner's termination condition.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// Ctrl+C while a plan runs without the GIL.

#ifndef CIRRT_PYTHON_INTERRUPT_
#define CIRRT_PYTHON_INTERRUPT_

#include <ompl/base/PlannerTerminationCondition.h>

#include <memory>

namespace cirrt_python
{
    /** \brief Python's pending signals, checked from a planner's termination condition.

        Python runs signal handlers only in the main thread, between bytecodes; while a planner runs with the GIL
        released nothing would run them. condition() returns a termination condition that, every 10 ms of the
        planner's own evaluations, takes the GIL and calls PyErr_CheckSignals(): a handler that raises (SIGINT's
        default raises KeyboardInterrupt) stops the planner, and rethrow() raises that exception once the GIL is
        held again. Evaluated from other threads (a planner's helpers) it only reports a stop already seen; a plan run
        from a thread other than Python's main thread is not checked at all (signal handlers run only in the main
        thread; taking the GIL from a daemon thread while the interpreter shuts down would end that thread inside
        the planner). */
    class SignalCheck
    {
    public:
        SignalCheck();
        ~SignalCheck();
        SignalCheck(const SignalCheck &) = delete;
        SignalCheck &operator=(const SignalCheck &) = delete;

        /** \brief The termination condition (it refers to this object, which must outlive it). */
        ompl::base::PlannerTerminationCondition condition();

        /** \brief With the GIL held: raise the exception a signal handler raised, if any (nb::python_error). */
        void rethrow();

    private:
        struct State;
        std::shared_ptr<State> state_;
    };
}  // namespace cirrt_python

#endif
