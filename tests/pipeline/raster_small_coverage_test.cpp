// Single-sample triangles of at most 4x4 pixels: set-up records which pixels
// of their bounds they cover (PrimitiveSetup::smallCoverage) and the tiles
// emit those without evaluating edges. Both are checked against the seed's
// "Triangle Rasterization Rules" (pixel centres at integer coordinates,
// top-left rule), including bounds split by a tile edge.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "raster_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

// The rule as the seed states it, exact for vertices on the 1/256 grid: a
// centre strictly inside is covered; one on an edge only if that edge is a
// top edge (horizontal, the triangle below it) or a left edge (the triangle
// to its right).
bool centreInside(const int64_t X[3], const int64_t Y[3], int64_t px, int64_t py) {
    for (int e = 0; e < 3; ++e) {
        const int s = e, t = (e + 1) % 3, o = (e + 2) % 3;
        auto side = [&](int64_t x, int64_t y) { return (X[t] - X[s]) * (y - Y[s]) - (Y[t] - Y[s]) * (x - X[s]); };
        const int64_t inside = side(X[o], Y[o]), here = side(px, py);
        if (here == 0) {
            // Left edge: the third vertex lies right of the edge's line at its
            // own height, that is (o.x - edgeX) * (t.y - s.y) has the sign of (t.y - s.y).
            const bool topOrLeft = Y[s] == Y[t] ? Y[o] > Y[s]
                                                : ((X[o] - X[s]) * (Y[t] - Y[s]) - (Y[o] - Y[s]) * (X[t] - X[s])) *
                                                          (Y[t] > Y[s] ? 1 : -1) >
                                                      0;
            if (!topOrLeft) return false;
        } else if ((here > 0) != (inside > 0)) {
            return false;
        }
    }
    return true;
}

ScreenPrimitives one(const int64_t X[3], const int64_t Y[3]) {
    ScreenPrimitives p;
    auto f = [](int64_t v) { return float(double(v) / 256.0); };
    addTriangle(p, {f(X[0]), f(Y[0]), 0.5f, 1.0f}, {f(X[1]), f(Y[1]), 0.5f, 1.0f}, {f(X[2]), f(Y[2]), 0.5f, 1.0f});
    return p;
}

TEST(RasterSmallCoverage, SetUpRecordsTheCoveredPixelsOfTheBounds) {
    // (10, 10), (13, 10), (10, 13): centres with x + y <= 23 from (10, 10);
    // the bounds are 4x4 (x, y in 10..13), the hypotenuse's centres are on a
    // right edge and left out.
    const int64_t X[3] = {10 * 256, 13 * 256, 10 * 256}, Y[3] = {10 * 256, 10 * 256, 13 * 256};
    const ScreenPrimitives p = one(X, Y);
    const RasterState state = rasterState(32, 32);
    raster::SetupBuffer setup;
    raster::setupPrimitives(p, state, raster::makeInterpolation(p.layout, state), setup);
    ASSERT_EQ(setup.primitives.size(), 1u);
    const raster::PrimitiveSetup& s = setup.primitives[0];
    EXPECT_EQ(s.bounds.left, 10);
    EXPECT_EQ(s.bounds.top, 10);
    EXPECT_EQ(s.bounds.right, 14);
    EXPECT_EQ(s.bounds.bottom, 14);
    uint32_t expected = 0;
    for (int64_t row = 0; row < 4; ++row)
        for (int64_t column = 0; column < 4; ++column)
            if (centreInside(X, Y, (10 + column) * 256, (10 + row) * 256)) expected |= 1u << (4 * row + column);
    EXPECT_EQ(expected, 0x137u);  // rows: 3 pixels, 2, 1, none
    EXPECT_EQ(s.smallCoverage, expected);
}

TEST(RasterSmallCoverage, MultisampledTrianglesRecordNothing) {
    const int64_t X[3] = {10 * 256, 13 * 256, 10 * 256}, Y[3] = {10 * 256, 10 * 256, 13 * 256};
    const ScreenPrimitives p = one(X, Y);
    RasterState state = rasterState(32, 32);
    state.samples = 2;
    state.sampleOffsets[0] = SampleOffset{-64, -64};
    state.sampleOffsets[1] = SampleOffset{64, 64};
    raster::SetupBuffer setup;
    raster::setupPrimitives(p, state, raster::makeInterpolation(p.layout, state), setup);
    ASSERT_EQ(setup.primitives.size(), 1u);
    EXPECT_EQ(setup.primitives[0].smallCoverage, 0u);
}

TEST(RasterSmallCoverage, RandomSmallTrianglesAcrossTileEdgesCoverExactlyTheRulesPixels) {
    // Corners near the tile corner (64, 64), so that bounds are split by
    // tile edges in every way; spans up to 4 pixels, either winding, at odd
    // and even bounds origins.
    std::mt19937 rng(2026);
    std::uniform_int_distribution<int64_t> corner(61 * 256, 66 * 256), offset(-4 * 256 + 1, 4 * 256 - 1);
    const int32_t size = 128;
    const RasterState state = rasterState(size, size);
    int recorded = 0;
    for (int i = 0; i < 3000; ++i) {
        const int64_t cx = corner(rng), cy = corner(rng);
        int64_t X[3] = {cx, cx + offset(rng), cx + offset(rng)}, Y[3] = {cy, cy + offset(rng), cy + offset(rng)};
        for (int k = 1; k < 3; ++k) {
            // Keep the spans within 4 pixels of bounds (centres of 4 columns).
            X[k] = std::clamp(X[k], cx - 3 * 256, cx + 3 * 256);
            Y[k] = std::clamp(Y[k], cy - 3 * 256, cy + 3 * 256);
        }
        if ((X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]) == 0) continue;
        const ScreenPrimitives p = one(X, Y);
        raster::SetupBuffer setup;
        raster::setupPrimitives(p, state, raster::makeInterpolation(p.layout, state), setup);
        if (!setup.primitives.empty() && setup.primitives[0].smallCoverage != 0) ++recorded;
        const CoverageMap map = coverage(p, state, size, size);
        for (int32_t y = 56; y < 72; ++y) {
            for (int32_t x = 56; x < 72; ++x) {
                ASSERT_EQ(map.hitsAt(x, y), centreInside(X, Y, int64_t(x) * 256, int64_t(y) * 256) ? 1 : 0)
                    << "triangle " << i << " pixel " << x << "," << y;
            }
        }
        ASSERT_EQ(map.total(), [&] {
            int n = 0;
            for (int32_t y = 56; y < 72; ++y)
                for (int32_t x = 56; x < 72; ++x) n += centreInside(X, Y, int64_t(x) * 256, int64_t(y) * 256);
            return n;
        }()) << "triangle " << i;
    }
    // Most of them took the recorded bits (the rest had bounds over 4).
    EXPECT_GT(recorded, 1500);
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
