// ThreadTeam: the rounds' barrier, the exchange, the caller's condition in the caller's thread, the errors.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/planners/ThreadTeam.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace
{
    /** What one ThreadTeam::run() shares between its threads: the round's barrier, the stop flag, the errors. */
    struct SharedRun
    {
        SharedRun(unsigned int workers, const cirrt::ThreadTeam::Exchange &exchange)
          : workers(workers), exchange(exchange), errors(workers)
        {
        }

        const unsigned int workers;
        const cirrt::ThreadTeam::Exchange &exchange;
        std::mutex mutex;
        std::condition_variable changed;
        std::atomic<bool> stop{false};
        bool finished = false;                 // exchange() ended the run
        unsigned int arrived = 0, exited = 0;  // at the end of this round; threads ended
        std::uint64_t generation = 0, rounds = 1;
        double waited = 0.0;
        std::vector<std::exception_ptr> errors;

        void requestStop()
        {
            {
                const std::lock_guard<std::mutex> lock(mutex);
                stop = true;
            }
            changed.notify_all();
        }

        /** The end of a round: the last to arrive runs the exchange; false when the run is over. */
        bool arrive()
        {
            std::unique_lock<std::mutex> lock(mutex);
            if (stop || finished)
                return false;
            if (++arrived == workers)
            {
                arrived = 0;
                lock.unlock();
                const bool more = exchange();  // (the others wait for the generation to change)
                lock.lock();
                finished = !more;
                ++generation;
                rounds += more ? 1 : 0;
                lock.unlock();
                changed.notify_all();
                return more && !stop;
            }
            const std::uint64_t mine = generation;
            const auto begin = std::chrono::steady_clock::now();
            changed.wait(lock, [&] { return generation != mine || stop; });
            waited += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            return !finished && !stop;
        }

        /** Worker \e i's thread: its rounds until the run is over, its exception kept. */
        void work(unsigned int i, const cirrt::ThreadTeam::Round &round)
        {
            // (each worker its own condition object: OMPL's keeps a flag that it writes when it turns true)
            const ompl::base::PlannerTerminationCondition own([this] { return stop.load(std::memory_order_relaxed); });
            try
            {
                do
                    round(i, own);
                while (arrive());
            }
            catch (...)
            {
                errors[i] = std::current_exception();
                requestStop();
            }
            {
                const std::lock_guard<std::mutex> lock(mutex);
                ++exited;
            }
            changed.notify_all();
        }

        /** The caller's condition, in the caller's thread, every \e poll until every worker has ended; whether it
            stopped them (\e callerError: what it threw). */
        bool watch(const ompl::base::PlannerTerminationCondition &ptc, std::chrono::microseconds poll,
                   std::exception_ptr &callerError)
        {
            bool stoppedByCondition = false;
            std::unique_lock<std::mutex> lock(mutex);
            while (exited < workers)
            {
                changed.wait_for(lock, poll);
                if (exited == workers || stop)
                    continue;
                lock.unlock();
                bool done = true;
                try
                {
                    done = ptc();
                }
                catch (...)
                {
                    callerError = std::current_exception();
                }
                lock.lock();
                if (done && !stop)
                {
                    stop = true;
                    stoppedByCondition = callerError == nullptr;
                    lock.unlock();
                    changed.notify_all();
                    lock.lock();
                }
            }
            return stoppedByCondition;
        }
    };
}  // namespace

cirrt::ThreadTeam::ThreadTeam(unsigned int workers, std::chrono::microseconds poll) : workers_(workers), poll_(poll)
{
    if (workers_ == 0)
        throw ompl::Exception("ThreadTeam: at least one worker is needed");
}

bool cirrt::ThreadTeam::run(const ompl::base::PlannerTerminationCondition &ptc, const Round &round,
                            const Exchange &exchange)
{
    SharedRun shared(workers_, exchange);
    std::vector<std::thread> threads;
    threads.reserve(workers_);
    const auto joinAll = [&] {
        for (std::thread &t : threads)
            t.join();
    };
    try
    {
        for (unsigned int i = 0; i < workers_; ++i)
            threads.emplace_back([&shared, &round, i] { shared.work(i, round); });
    }
    catch (...)
    {
        // (a thread that could not start)
        shared.requestStop();
        joinAll();
        throw;
    }
    std::exception_ptr callerError;  // (the caller's condition throwing)
    const bool stoppedByCondition = shared.watch(ptc, poll_, callerError);
    joinAll();
    rounds_ = shared.rounds;
    waitTime_ = shared.waited;
    if (callerError)
        std::rethrow_exception(callerError);
    for (const std::exception_ptr &e : shared.errors)
        if (e)
            std::rethrow_exception(e);
    return stoppedByCondition;
}
