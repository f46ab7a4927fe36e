#include "coexplore/util/worker_thread.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace coex {

// A posted task runs on the worker's own thread; after wait() its writes are visible.
TEST(WorkerThread, RunsAPostedTaskOnItsOwnThreadAndWaitSeesItsResult) {
    WorkerThread w;
    std::thread::id ran_on;
    int value = 0;
    w.post([&] {
        ran_on = std::this_thread::get_id();
        value = 42;
    });
    w.wait();
    EXPECT_EQ(value, 42);
    EXPECT_NE(ran_on, std::this_thread::get_id());
    w.wait();  // nothing posted: returns at once
}

// What a task throws comes out of wait(), once; the worker runs the next task as before.
TEST(WorkerThread, RethrowsWhatATaskThrewAndStaysUsable) {
    WorkerThread w;
    w.post([] { throw std::runtime_error("boom"); });
    EXPECT_THROW(w.wait(), std::runtime_error);
    EXPECT_NO_THROW(w.wait());
    int value = 0;
    w.post([&] { value = 1; });
    w.wait();
    EXPECT_EQ(value, 1);
}

// One task at a time: a second post() before wait() is refused; the first still runs.
TEST(WorkerThread, PostBeforeTheLastTaskWasWaitedForIsALogicError) {
    WorkerThread w;
    std::atomic<bool> release{false};
    int value = 0;
    w.post([&] {
        while (!release.load()) std::this_thread::yield();
        value = 7;
    });
    EXPECT_THROW(w.post([] {}), std::logic_error);
    release = true;
    w.wait();
    EXPECT_EQ(value, 7);
}

// Without a worker, run_both runs the first, then the second, on this thread; with one, the
// second here and the first on the worker when it has begun it by the time the second is done
// (a second half of 20 ms leaves it time), else here too.
TEST(WorkerThread, RunBothRunsBothHalvesWithOrWithoutAWorker) {
    std::vector<int> order;
    run_both(nullptr, [&] { order.push_back(1); }, [&] { order.push_back(2); });
    EXPECT_EQ(order, (std::vector<int>{1, 2}));
    WorkerThread w;
    std::thread::id first_on, second_on;
    run_both(
        &w, [&] { first_on = std::this_thread::get_id(); },
        [&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            second_on = std::this_thread::get_id();
        });
    EXPECT_NE(first_on, std::this_thread::get_id());
    EXPECT_EQ(second_on, std::this_thread::get_id());
    int runs = 0;
    run_both(&w, [&] { ++runs; }, [] {});  // the first may run on either thread, once
    EXPECT_EQ(runs, 1);
}

// When the half on this thread throws, run_both waits for the worker's half before it passes the
// exception on (the half's captures are still alive while it runs); the worker's exception comes
// out when it alone throws.
TEST(WorkerThread, RunBothWaitsForTheWorkersHalfWhenEitherThrows) {
    WorkerThread w;
    std::atomic<bool> finished{false};
    EXPECT_THROW(run_both(
                     &w,
                     [&] {
                         std::this_thread::sleep_for(std::chrono::milliseconds(20));
                         finished = true;
                     },
                     [] { throw std::runtime_error("second"); }),
                 std::runtime_error);
    EXPECT_TRUE(finished.load());
    EXPECT_THROW(run_both(&w, [] { throw std::invalid_argument("first"); }, [] {}), std::invalid_argument);
    int value = 0;
    run_both(&w, [&] { value = 3; }, [] {});
    EXPECT_EQ(value, 3);
}

// wake() is a hint: before a post, twice, without any post at all (the worker goes back to
// sleep), and before the destructor.
TEST(WorkerThread, WakeChangesNothingButTheTiming) {
    WorkerThread w;
    int value = 0;
    w.wake();
    w.wake();
    w.post([&] { value = 5; });
    w.wake();  // while the task may run
    w.wait();
    EXPECT_EQ(value, 5);
    w.wake();
    std::this_thread::sleep_for(WorkerThread::kSpinAfterWake + std::chrono::milliseconds(5));
    run_both(&w, [&] { value = 6; }, [] {});
    EXPECT_EQ(value, 6);
    WorkerThread idle;
    idle.wake();  // destroyed while it spins
}

// Many hand-overs in a row, some after a sleep longer than the worker's spin (it blocks), each
// half adding to its own counter: every task runs exactly once.
TEST(WorkerThread, EveryTaskOfManyHandOversRunsOnce) {
    WorkerThread w;
    long first = 0, second = 0;
    for (int k = 0; k < 2000; ++k) {
        if (k % 500 == 0) std::this_thread::sleep_for(WorkerThread::kSpinAfterTask + std::chrono::milliseconds(2));
        run_both(&w, [&] { first += k; }, [&] { second += 2 * k; });
    }
    EXPECT_EQ(first, 1999L * 2000 / 2);
    EXPECT_EQ(second, 1999L * 2000);
}

// wait_or_run() right after post(): the task runs exactly once, on the worker or, when it had
// not begun, on this thread; what it throws comes out either way; the worker runs the next
// task as before.
TEST(WorkerThread, WaitOrRunRunsAPostedTaskOnceOnEitherThread) {
    WorkerThread w;
    int runs = 0, here = 0;
    for (int k = 0; k < 1000; ++k) {
        std::thread::id ran_on;
        w.post([&] {
            ++runs;
            ran_on = std::this_thread::get_id();
        });
        w.wait_or_run();
        here += ran_on == std::this_thread::get_id();
    }
    EXPECT_EQ(runs, 1000);
    EXPECT_LE(here, 1000);
    for (int k = 0; k < 100; ++k) {
        w.post([] { throw std::runtime_error("boom"); });
        EXPECT_THROW(w.wait_or_run(), std::runtime_error);
    }
    int value = 0;
    w.post([&] { value = 9; });
    w.wait();
    EXPECT_EQ(value, 9);
}

TEST(WorkerThread, TakeChunksRunsEveryItemOnceOnTwoThreads) {
    // The two threads share the counter: every item of [0, n) in exactly one chunk, chunks of
    // the given size (the last one shorter), none beyond n; also for n = 0 and a chunk larger
    // than n.
    WorkerThread w;
    for (const std::pair<std::size_t, std::size_t>& c : {std::pair<std::size_t, std::size_t>{1000, 7}, {0, 4}, {5, 16}, {64, 1}}) {
        const std::size_t n = c.first, chunk = c.second;
        std::vector<int> runs(n, 0);
        std::atomic<std::size_t> next{0};
        std::atomic<int> bad_chunks{0};
        auto take = [&] {
            take_chunks(next, n, chunk, [&](std::size_t from, std::size_t to) {
                if (!(from < to && to <= n && (to - from == chunk || to == n))) ++bad_chunks;
                for (std::size_t k = from; k < to; ++k) ++runs[k];  // each chunk by one thread
            });
        };
        run_both(&w, take, take);
        EXPECT_EQ(bad_chunks.load(), 0) << n;
        for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(runs[k], 1) << "item " << k << " of " << n;
    }
}

}  // namespace coex
