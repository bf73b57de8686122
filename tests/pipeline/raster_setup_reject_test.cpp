// Set-up drops tiny triangles that contain no sample (the seed's "Triangle
// Rasterization Rules": pixel centres at integer coordinates, top-left rule)
// and keeps every one that contains one, so dropping changes no pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "raster_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

size_t setUpCount(const ScreenPrimitives& primitives, const RasterState& state) {
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, state);
    raster::SetupBuffer setup;
    raster::setupPrimitives(primitives, state, interpolation, setup);
    return setup.primitives.size();
}

ScreenPrimitives one(float x0, float y0, float x1, float y1, float x2, float y2) {
    ScreenPrimitives p;
    addTriangle(p, {x0, y0, 0.5f, 1.0f}, {x1, y1, 0.5f, 1.0f}, {x2, y2, 0.5f, 1.0f});
    return p;
}

TEST(RasterSetupReject, TriangleBetweenPixelCentresIsDropped) {
    // Its bounds hold the centre (3, 3), the triangle (x + y <= 5.9) does not.
    EXPECT_EQ(setUpCount(one(2.6f, 2.6f, 3.3f, 2.6f, 2.6f, 3.3f), rasterState(8, 8)), 0u);
    EXPECT_EQ(setUpCount(one(2.6f, 2.6f, 3.5f, 2.6f, 2.6f, 3.5f), rasterState(8, 8)), 1u);
}

TEST(RasterSetupReject, CentreOnTopEdgeIsKeptOnBottomEdgeDropped) {
    // Pixel centre (3, 3) on a horizontal edge: a top edge (triangle below)
    // covers it, a bottom edge (triangle above) does not.
    const RasterState state = rasterState(8, 8);
    EXPECT_EQ(setUpCount(one(2.6f, 3.0f, 3.4f, 3.0f, 3.0f, 3.4f), state), 1u);
    EXPECT_EQ(setUpCount(one(2.6f, 3.0f, 3.0f, 2.6f, 3.4f, 3.0f), state), 0u);
    EXPECT_EQ(coverage(one(2.6f, 3.0f, 3.4f, 3.0f, 3.0f, 3.4f), state, 8, 8).hitsAt(3, 3), 1);
}

TEST(RasterSetupReject, CentreOnLeftEdgeIsKeptOnRightEdgeDropped) {
    const RasterState state = rasterState(8, 8);
    // Vertical edge x = 5 through the centre (5, 5): the triangle to its right
    // (a left edge) covers it, the one to its left does not.
    EXPECT_EQ(setUpCount(one(5.0f, 4.6f, 5.4f, 5.0f, 5.0f, 5.4f), state), 1u);
    EXPECT_EQ(setUpCount(one(5.0f, 4.6f, 5.0f, 5.4f, 4.6f, 5.0f), state), 0u);
}

TEST(RasterSetupReject, SampleAwayFromTheCentreKeepsTheTriangle) {
    // No pixel centre inside, but the sample at (+1/4, +1/4) of pixel (3, 3).
    RasterState state = rasterState(8, 8);
    const ScreenPrimitives p = one(3.1f, 3.1f, 3.45f, 3.1f, 3.1f, 3.45f);
    EXPECT_EQ(setUpCount(p, state), 0u);
    state.samples = 2;
    state.sampleOffsets[0] = SampleOffset{-64, -64};
    state.sampleOffsets[1] = SampleOffset{64, 64};
    EXPECT_EQ(setUpCount(p, state), 1u);
}

// The rule stated geometrically (as the seed puts it): a centre strictly
// inside is covered; one on an edge only if that edge is a top edge
// (horizontal, the triangle below it) or a left edge (the triangle to its
// right). Exact in double for vertices on the 1/256 grid.
bool centreCovered(const double x[3], const double y[3], double px, double py) {
    for (int e = 0; e < 3; ++e) {
        const int s = e, t = (e + 1) % 3, o = (e + 2) % 3;
        auto side = [&](double qx, double qy) { return (x[t] - x[s]) * (qy - y[s]) - (y[t] - y[s]) * (qx - x[s]); };
        const double inside = side(x[o], y[o]), here = side(px, py);
        if (here == 0.0) {
            const bool topOrLeft = y[s] == y[t] ? y[o] > y[s] : x[o] > x[s] + (y[o] - y[s]) * (x[t] - x[s]) / (y[t] - y[s]);
            if (!topOrLeft) return false;
        } else if ((here > 0) != (inside > 0)) {
            return false;
        }
    }
    return true;
}

TEST(RasterSetupReject, RandomTinyTrianglesKeptExactlyWhenTheyCoverAPixel) {
    // Vertices on the 1/256 grid (set-up's snapping leaves them alone), either
    // winding (set-up does not cull). Spans of at most one pixel must be
    // decided exactly; bigger triangles may be kept without a sample, never
    // dropped with one.
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int> corner(4 * 256, 6 * 256), offset(-384, 384);
    const RasterState state = rasterState(12, 12);
    int kept = 0, dropped = 0;
    for (int i = 0; i < 4000; ++i) {
        const int cx = corner(rng), cy = corner(rng);
        const int X[3] = {cx, cx + offset(rng), cx + offset(rng)}, Y[3] = {cy, cy + offset(rng), cy + offset(rng)};
        if (int64_t(X[1] - X[0]) * (Y[2] - Y[0]) - int64_t(X[2] - X[0]) * (Y[1] - Y[0]) == 0) continue;
        double x[3], y[3];
        for (int k = 0; k < 3; ++k) {
            x[k] = X[k] / 256.0;
            y[k] = Y[k] / 256.0;
        }
        bool any = false;
        for (int py = 0; py < 12 && !any; ++py)
            for (int px = 0; px < 12 && !any; ++px) any = centreCovered(x, y, px, py);
        const size_t count = setUpCount(one(float(x[0]), float(y[0]), float(x[1]), float(y[1]), float(x[2]), float(y[2])), state);
        const bool tiny = std::max({X[0], X[1], X[2]}) - std::min({X[0], X[1], X[2]}) <= 256 &&
                          std::max({Y[0], Y[1], Y[2]}) - std::min({Y[0], Y[1], Y[2]}) <= 256;
        if (any || tiny) {
            EXPECT_EQ(count, any ? 1u : 0u) << i;
        }
        if (tiny) (count ? kept : dropped) += 1;
    }
    EXPECT_GT(kept, 50);
    EXPECT_GT(dropped, 50);
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
