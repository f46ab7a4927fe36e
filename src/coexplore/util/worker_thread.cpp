#include "coexplore/util/worker_thread.hpp"

#include <stdexcept>
#include <utility>

namespace coex {

namespace {

// A pause in a spin loop (x86: PAUSE; elsewhere a plain re-read).
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Spins until done() or `limit` has passed; whether done() became true.
template <typename Done>
bool spin_until(Done&& done, std::chrono::microseconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    for (int k = 0;; ++k) {
        if (done()) return true;
        relax();
        if ((k & 63) == 63 && std::chrono::steady_clock::now() >= until) return done();
    }
}

}  // namespace

WorkerThread::WorkerThread() : thread_([this] { loop(); }) {}

WorkerThread::~WorkerThread() {
    state_.store(kStop, std::memory_order_release);
    state_.notify_one();
    thread_.join();
}

void WorkerThread::post(std::function<void()> task) {
    if (busy_.load(std::memory_order_acquire)) throw std::logic_error("WorkerThread::post: the last task was not waited for");
    task_ = std::move(task);
    error_ = nullptr;
    busy_.store(true, std::memory_order_relaxed);
    state_.store(kPosted, std::memory_order_release);  // publishes task_ and error_
    state_.notify_one();
}

void WorkerThread::wait() {
    if (!spin_until([this] { return !busy_.load(std::memory_order_acquire); }, kSpinWait))
        while (busy_.load(std::memory_order_acquire)) busy_.wait(true, std::memory_order_acquire);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerThread::wait_or_run() {
    int expected = kPosted;
    // kPosted -> kIdle takes the task back, as the worker would take it (one of the two wins).
    if (state_.compare_exchange_strong(expected, kIdle, std::memory_order_acq_rel)) {
        std::function<void()> task = std::move(task_);
        task_ = nullptr;
        busy_.store(false, std::memory_order_release);
        task();  // on this thread: what it throws comes out here
        return;
    }
    wait();
}

void WorkerThread::wake() {
    int expected = kIdle;
    if (state_.compare_exchange_strong(expected, kWake, std::memory_order_acq_rel)) state_.notify_one();
}

void WorkerThread::loop() {
    std::chrono::microseconds spin{0};
    for (;;) {
        auto signalled = [this] { return state_.load(std::memory_order_acquire) != kIdle; };
        if (!spin_until(signalled, spin))
            while (!signalled()) state_.wait(kIdle, std::memory_order_acquire);
        int expected = kWake;
        if (state_.compare_exchange_strong(expected, kIdle, std::memory_order_acq_rel)) {
            spin = kSpinAfterWake;  // a post() is on its way
            continue;
        }
        // kPosted -> kIdle takes the task; kStop stays (a compare, so that a stop is never lost).
        expected = kPosted;
        if (!state_.compare_exchange_strong(expected, kIdle, std::memory_order_acq_rel)) {
            if (expected == kStop) return;
            continue;  // kWake or kIdle meanwhile: look again
        }
        std::function<void()> task = std::move(task_);
        task_ = nullptr;
        try {
            task();
        } catch (...) {
            error_ = std::current_exception();
        }
        busy_.store(false, std::memory_order_release);  // publishes error_
        busy_.notify_one();
        spin = kSpinAfterTask;
    }
}

}  // namespace coex
