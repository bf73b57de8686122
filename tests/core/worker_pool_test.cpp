// The worker pool: the caller runs each job, a worker at most once (it may be
// skipped if the caller finished first), run() returns only after every call
// that began, and the pool shuts down cleanly.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/worker_pool.h"

namespace d3d8cpu::core {
namespace {

TEST(WorkerPool, OneParticipantRunsTheJobOnTheCaller) {
    WorkerPool pool(1);
    EXPECT_EQ(pool.participants(), 1u);
    const std::thread::id caller = std::this_thread::get_id();
    std::thread::id ran;
    unsigned index = 99;
    auto job = [&](unsigned participant) {
        ran = std::this_thread::get_id();
        index = participant;
    };
    pool.run(job);
    EXPECT_EQ(ran, caller);
    EXPECT_EQ(index, 0u);
}

TEST(WorkerPool, ZeroParticipantsMeansOne) { EXPECT_EQ(WorkerPool(0).participants(), 1u); }

TEST(WorkerPool, CallerRunsEachJobAndWorkersAtMostOnce) {
    for (unsigned n : {2u, 3u, 8u}) {
        WorkerPool pool(n);
        ASSERT_EQ(pool.participants(), n);
        for (int round = 0; round < 200; ++round) {
            std::vector<std::atomic<int>> calls(n);
            auto job = [&](unsigned participant) { calls[participant].fetch_add(1); };
            pool.run(job);
            // run() has returned: every call is complete and visible.
            EXPECT_EQ(calls[0].load(), 1);
            for (unsigned p = 1; p < n; ++p) ASSERT_LE(calls[p].load(), 1) << "participant " << p;
        }
    }
}

TEST(WorkerPool, WorkersJoinAJobThatLastsAndRunReturnsAfterThem) {
    // The caller's call waits until every worker has joined, so each one
    // runs it; run() then returns after all calls, their writes visible.
    for (unsigned n : {2u, 3u, 8u}) {
        WorkerPool pool(n);
        for (int round = 0; round < 20; ++round) {
            std::atomic<unsigned> joined{0};
            std::vector<int> wrote(n, 0);
            auto job = [&](unsigned participant) {
                joined.fetch_add(1);
                if (participant == 0) {
                    while (joined.load() < n) std::this_thread::yield();
                } else {
                    std::this_thread::sleep_for(std::chrono::microseconds(200));
                }
                wrote[participant] = round + 1;
            };
            pool.run(job);
            for (unsigned p = 0; p < n; ++p) ASSERT_EQ(wrote[p], round + 1) << "participant " << p;
        }
    }
}

TEST(WorkerPool, AJobDoneBeforeTheWorkersWakeDoesNotWaitForThem) {
    // Workers asleep (long after the last job) are skipped when the caller
    // finishes first; the next job still finds them.
    WorkerPool pool(2);
    std::atomic<int> calls{0};
    auto job = [&](unsigned) { calls.fetch_add(1); };
    for (int round = 0; round < 50; ++round) {
        std::this_thread::sleep_for(std::chrono::microseconds(300));
        calls = 0;
        pool.run(job);
        ASSERT_GE(calls.load(), 1);
        ASSERT_LE(calls.load(), 2);
    }
}

TEST(WorkerPool, SharedCounterCoversAllItemsExactlyOnce) {
    WorkerPool pool(4);
    constexpr unsigned kItems = 10000;
    std::vector<int> hits(kItems, 0);
    std::atomic<unsigned> next{0};
    auto job = [&](unsigned) {
        for (unsigned i; (i = next.fetch_add(1)) < kItems;) ++hits[i];
    };
    pool.run(job);
    for (unsigned i = 0; i < kItems; ++i) ASSERT_EQ(hits[i], 1) << i;
}

TEST(WorkerPool, DestroyedWhileIdleAndRightAfterAJob) {
    { WorkerPool idle(3); }
    WorkerPool pool(3);
    std::atomic<int> total{0};
    std::atomic<unsigned> joined{0};
    auto job = [&](unsigned participant) {
        joined.fetch_add(1);
        while (participant == 0 && joined.load() < 3) std::this_thread::yield();  // every worker joins
        total += int(participant) + 1;
    };
    pool.run(job);
    EXPECT_EQ(total.load(), 1 + 2 + 3);
}

TEST(ResolveThreadCount, DefaultIsEveryCoreAndValuesAreClamped) {
    const unsigned cores = std::thread::hardware_concurrency();
    EXPECT_EQ(resolveThreadCount(0), cores == 0 ? 1u : std::min(cores, kMaxThreads));
    EXPECT_EQ(resolveThreadCount(1), 1u);
    EXPECT_EQ(resolveThreadCount(8), 8u);
    EXPECT_EQ(resolveThreadCount(1000), kMaxThreads);
}

}  // namespace
}  // namespace d3d8cpu::core
