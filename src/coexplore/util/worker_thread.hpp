#pragma once
// A second thread for the independent halves of a planning call (the team's decisions): one
// task at a time, handed over and waited for. The thread lives as long as the object, so that
// the working memory its tasks keep (thread_local buffers) survives from one call to the next.
// No decision depends on which thread ran a task: run_both's two tasks must touch disjoint
// state, and then their results are the same, bit for bit, as run one after the other.
//
// Waking a sleeping thread took 40-150 us here (2026-12-24, the 2-core virtual machine: the
// longer the worker slept, the longer; 110 us after 0.1 s), as much as a tenth of a UAV call.
// So both sides spin for a short while before they sleep: the worker for kSpinAfterTask after
// each task (a planning call hands over twice within a millisecond) and for kSpinAfterWake after
// wake(), which a caller sends ahead of a post() it expects (the coordinator at the start of a
// frame in which a UAV plans); the waiting thread for kSpinWait. Then they block (std::atomic
// wait), so that an idle worker costs nothing.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>

namespace coex {

class WorkerThread {
public:
    static constexpr std::chrono::microseconds kSpinAfterTask{1000};
    static constexpr std::chrono::microseconds kSpinAfterWake{10000};
    static constexpr std::chrono::microseconds kSpinWait{500};

    WorkerThread();
    ~WorkerThread();
    WorkerThread(const WorkerThread&) = delete;
    WorkerThread& operator=(const WorkerThread&) = delete;

    /// Runs task on the worker; the call returns at once. One task at a time: post() after a
    /// post() without wait() in between is a logic error (throws).
    void post(std::function<void()> task);
    /// Until the posted task has run (at once when none is); rethrows what it threw.
    void wait();
    /// The same, but a task the worker has not yet begun is taken back and run on this thread
    /// (a worker that is still waking, or whose core another program holds, delays nothing: the
    /// call then costs what the two halves cost one after the other).
    void wait_or_run();
    /// A post() is expected soon: the worker wakes now and spins for it (kSpinAfterWake), so
    /// that the task starts without the wake-up's delay. Only a hint: nothing else changes.
    void wake();

private:
    enum State : int { kIdle, kWake, kPosted, kStop };
    void loop();

    std::atomic<int> state_{kIdle};  // kPosted: task_ waits for the worker; kWake: wake() was called
    std::atomic<bool> busy_{false};  // a task posted and not yet finished
    std::function<void()> task_;
    std::exception_ptr error_;
    std::thread thread_;  // last: started once the members above exist
};

/// first() on the worker and second() on this thread at once, then waits for both; with no
/// worker, first() then second(). When the worker has not begun first() by the time second()
/// returns, this thread runs it (WorkerThread::wait_or_run). The two must not share mutable
/// state (nor depend on which thread runs them). When both throw, the second's exception is the
/// one rethrown (after the first has finished).
template <typename First, typename Second>
void run_both(WorkerThread* worker, First&& first, Second&& second) {
    if (!worker) {
        first();
        second();
        return;
    }
    worker->post(std::function<void()>(std::forward<First>(first)));
    try {
        second();
    } catch (...) {
        try {
            worker->wait();
        } catch (...) {
        }
        throw;
    }
    worker->wait_or_run();
}

/// The work of [0, n) in chunks of `chunk` items taken from a shared counter: each thread that
/// calls this with the same counter (from 0) runs each(from, to) for the chunks it takes, until
/// none is left, so that a thread that starts late or runs slow does less. Every chunk is run
/// once, by one of them.
template <typename Each>
void take_chunks(std::atomic<std::size_t>& next, std::size_t n, std::size_t chunk, Each&& each) {
    for (;;) {
        const std::size_t from = next.fetch_add(chunk, std::memory_order_relaxed);
        if (from >= n) return;
        each(from, std::min(from + chunk, n));
    }
}

}  // namespace coex
