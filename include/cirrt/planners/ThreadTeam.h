// ThreadTeam: workers in lockstep rounds with an exchange between rounds (the schedule of the planner's threads).
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_THREAD_TEAM_
#define CIRRT_PLANNERS_THREAD_TEAM_

#include <ompl/base/PlannerTerminationCondition.h>

#include <chrono>
#include <cstdint>
#include <functional>

namespace cirrt
{
    /** \brief Workers that run in lockstep rounds, with an exchange between rounds while every worker waits: the
        schedule of CIRRTstar's threads (setThreads()), so that what the workers exchange, and when, does not depend
        on the threads' speeds.

        run() starts one thread per worker; the calling thread evaluates the caller's termination condition (only
        there: OMPL's conditions, Python's signal check and an iteration count are not meant for other threads) every
        poll interval and then stops the workers through their own condition, which they evaluate as often as the
        single-threaded planner does. A worker's exception stops the others and is rethrown by run() once every thread
        has ended (the lowest worker's, if several threw); no thread outlives run(). */
    class ThreadTeam
    {
    public:
        /** \brief One round of worker \e worker; \e stop becomes true once the team stops (the caller's condition,
            another worker's exception). */
        using Round = std::function<void(unsigned int worker, const ompl::base::PlannerTerminationCondition &stop)>;

        /** \brief Runs after every round, in one of the workers' threads while the others wait; false ends the run. */
        using Exchange = std::function<bool()>;

        /** \brief \e workers workers (at least 1); the caller's condition evaluated every \e poll. */
        explicit ThreadTeam(unsigned int workers, std::chrono::microseconds poll = std::chrono::microseconds(1000));

        /** \brief Rounds until exchange() returns false or \e ptc becomes true; a worker's exception is rethrown.
            Returns whether \e ptc ended the run. */
        bool run(const ompl::base::PlannerTerminationCondition &ptc, const Round &round, const Exchange &exchange);

        /** \brief Of the last run(): the rounds begun, and the workers' time waiting for the slowest at the end of
            the rounds (summed over the workers, s), the cost of the lockstep. */
        std::uint64_t getRounds() const
        {
            return rounds_;
        }
        double getWaitTime() const
        {
            return waitTime_;
        }

    private:
        unsigned int workers_;
        std::chrono::microseconds poll_;
        std::uint64_t rounds_{0};
        double waitTime_{0.0};
    };
}  // namespace cirrt

#endif
