/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

#include "cirrt/planners/ThreadTeam.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

cirrt::ThreadTeam::ThreadTeam(unsigned int workers, std::chrono::microseconds poll) : workers_(workers), poll_(poll)
{
    if (workers_ == 0)
        throw ompl::Exception("ThreadTeam: at least one worker is needed");
}

bool cirrt::ThreadTeam::run(const ompl::base::PlannerTerminationCondition &ptc, const Round &round,
                            const Exchange &exchange)
{
    std::mutex mutex;
    std::condition_variable changed;
    std::atomic<bool> stop{false};
    bool finished = false;                    // exchange() ended the run
    unsigned int arrived = 0, exited = 0;     // at the end of this round; threads ended
    std::uint64_t generation = 0, rounds = 1;
    double waited = 0.0;
    std::vector<std::exception_ptr> errors(workers_);

    const auto requestStop = [&] {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            stop = true;
        }
        changed.notify_all();
    };
    // the end of a round: the last to arrive runs the exchange; false when the run is over
    const auto arrive = [&]() -> bool {
        std::unique_lock<std::mutex> lock(mutex);
        if (stop || finished)
            return false;
        if (++arrived == workers_)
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
    };

    std::vector<std::thread> threads;
    threads.reserve(workers_);
    const auto joinAll = [&] {
        for (std::thread &t : threads)
            t.join();
    };
    std::exception_ptr callerError;  // (a thread that could not start, or the caller's condition throwing)
    try
    {
        for (unsigned int i = 0; i < workers_; ++i)
            threads.emplace_back([&, i] {
                // (each worker its own condition object: OMPL's keeps a flag that it writes when it turns true)
                const ompl::base::PlannerTerminationCondition own(
                    [&stop] { return stop.load(std::memory_order_relaxed); });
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
            });
    }
    catch (...)
    {
        callerError = std::current_exception();
        requestStop();
        joinAll();
        std::rethrow_exception(callerError);
    }

    // the caller's condition, in the caller's thread
    bool stoppedByCondition = false;
    {
        std::unique_lock<std::mutex> lock(mutex);
        while (exited < workers_)
        {
            changed.wait_for(lock, poll_);
            if (exited == workers_ || stop)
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
    }
    joinAll();
    rounds_ = rounds;
    waitTime_ = waited;
    if (callerError)
        std::rethrow_exception(callerError);
    for (const std::exception_ptr &e : errors)
        if (e)
            std::rethrow_exception(e);
    return stoppedByCondition;
}
