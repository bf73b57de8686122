// takeOwnedFirst: every item of every owner is taken exactly once, a
// participant takes its own items first and in order, and one participant
// alone (the workers woke late) takes the others' too.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "core/worker_pool.h"

namespace d3d8cpu::core {
namespace {

TEST(TakeOwnedFirst, AloneTakesItsOwnItemsFirstThenTheOthers) {
    const std::vector<uint32_t> items = {3, 0, 2};  // owner o has items[o] items
    OwnerCursor cursors[3];
    std::vector<std::pair<unsigned, uint32_t>> taken;
    takeOwnedFirst(cursors, 3, 1, [&](unsigned owner, uint32_t i) {
        if (i >= items[owner]) return false;
        taken.emplace_back(owner, i);
        return true;
    });
    // Participant 1 owns nothing, then its neighbours in turn: 2, then 0.
    const std::vector<std::pair<unsigned, uint32_t>> expected = {{2, 0}, {2, 1}, {0, 0}, {0, 1}, {0, 2}};
    EXPECT_EQ(taken, expected);
}

TEST(TakeOwnedFirst, EveryItemOnceOnThePool) {
    for (unsigned n : {2u, 3u, 8u}) {
        WorkerPool pool(n);
        std::vector<OwnerCursor> cursors(n);
        for (int round = 0; round < 100; ++round) {
            // Uneven owners: owner o has 7 o + round % 5 items.
            std::vector<std::vector<std::atomic<int>>> counts(n);
            for (unsigned o = 0; o < n; ++o) {
                counts[o] = std::vector<std::atomic<int>>(7 * o + round % 5);
                cursors[o].next.store(0);
            }
            auto job = [&](unsigned participant) {
                takeOwnedFirst(cursors.data(), n, participant, [&](unsigned owner, uint32_t i) {
                    if (i >= counts[owner].size()) return false;
                    counts[owner][i].fetch_add(1);
                    return true;
                });
            };
            pool.run(job);
            for (unsigned o = 0; o < n; ++o)
                for (size_t i = 0; i < counts[o].size(); ++i)
                    ASSERT_EQ(counts[o][i].load(), 1) << "owner " << o << " item " << i << " of " << n;
        }
    }
}

}  // namespace
}  // namespace d3d8cpu::core
