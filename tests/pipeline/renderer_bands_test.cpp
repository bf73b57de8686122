// Renderer::forEachBand, Clear's rows: the bands partition [0, count); with
// a pool each band lies in one tile row (kTileSize rows, the rows whose
// tiles one participant renders), so a clear and the draws after it write
// each line on the same thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

#include "pipeline/raster/bins.h"
#include "pipeline/renderer.h"

namespace d3d8cpu::pipeline {
namespace {

struct Collected {
    std::mutex mutex;
    std::vector<std::pair<uint32_t, uint32_t>> bands;
};

std::vector<std::pair<uint32_t, uint32_t>> bandsOf(Renderer& renderer, uint32_t count) {
    Collected collected;
    renderer.forEachBand(
        count,
        [](void* context, uint32_t first, uint32_t end) {
            auto& c = *static_cast<Collected*>(context);
            std::lock_guard lock(c.mutex);
            c.bands.emplace_back(first, end);
        },
        &collected);
    std::sort(collected.bands.begin(), collected.bands.end());
    return collected.bands;
}

TEST(RendererBands, PartitionTheRowsInTileRows) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        RendererOptions options;
        options.threads = threads;
        Renderer renderer(options);
        for (uint32_t count : {1u, 63u, 64u, 65u, 130u, 700u, 768u}) {
            const auto bands = bandsOf(renderer, count);
            uint32_t next = 0;
            for (const auto& [first, end] : bands) {
                EXPECT_EQ(first, next) << count << " rows, " << threads << " threads";
                EXPECT_LT(first, end);
                next = end;
                // Below 64 rows one call does them all; otherwise one tile row each.
                if (threads > 1 && count >= uint32_t(raster::kTileSize)) {
                    EXPECT_EQ(first % raster::kTileSize, 0u);
                    EXPECT_LE(end - first, uint32_t(raster::kTileSize));
                }
            }
            EXPECT_EQ(next, count) << count << " rows, " << threads << " threads";
        }
    }
}

}  // namespace
}  // namespace d3d8cpu::pipeline
