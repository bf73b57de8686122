// The worker pool: every participant runs each job exactly once, run()
// returns only after all of them, and the pool shuts down cleanly.
#include <gtest/gtest.h>

#include <atomic>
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

TEST(WorkerPool, EveryParticipantRunsEachJobOnce) {
    for (unsigned n : {2u, 3u, 8u}) {
        WorkerPool pool(n);
        ASSERT_EQ(pool.participants(), n);
        for (int round = 0; round < 200; ++round) {
            std::vector<std::atomic<int>> calls(n);
            auto job = [&](unsigned participant) { calls[participant].fetch_add(1); };
            pool.run(job);
            // run() has returned: every call is complete and visible.
            for (unsigned p = 0; p < n; ++p) ASSERT_EQ(calls[p].load(), 1) << "participant " << p;
        }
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
    auto job = [&](unsigned participant) { total += int(participant) + 1; };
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
