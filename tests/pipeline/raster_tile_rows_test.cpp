// A set-up buffer for one owner's tile rows (the renderer's parted draws):
// set-up keeps exactly the primitives whose pixel bounds touch a tile row r
// with r % owners == owner, in submission order, and sets them up as it
// would for every row.
#include <gtest/gtest.h>

#include <vector>


#include "raster_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

TEST(RasterTileRows, TouchesTileRowsAlternatesRowsByOwner) {
    const raster::SetupBuffer::TileRows all{}, even{0, 2}, odd{1, 2}, third{2, 3};
    EXPECT_TRUE(raster::touchesTileRows(10, 20, all));
    EXPECT_TRUE(raster::touchesTileRows(10, 20, even));    // row 0
    EXPECT_FALSE(raster::touchesTileRows(10, 20, odd));
    EXPECT_FALSE(raster::touchesTileRows(64, 128, even));  // row 1 alone (bottom exclusive)
    EXPECT_TRUE(raster::touchesTileRows(64, 128, odd));
    EXPECT_TRUE(raster::touchesTileRows(63, 65, even));    // rows 0 and 1
    EXPECT_TRUE(raster::touchesTileRows(63, 65, odd));
    EXPECT_FALSE(raster::touchesTileRows(0, 128, third));  // rows 0, 1 of three owners
    EXPECT_TRUE(raster::touchesTileRows(0, 129, third));   // row 2 too
    EXPECT_TRUE(raster::touchesTileRows(200, 400, third)); // three rows or more: every owner
}

TEST(RasterTileRows, SetUpKeepsTheOwnersPrimitivesOnly) {
    ScreenPrimitives p;
    addTriangle(p, {10, 10, 0.5f, 1}, {20, 10, 0.5f, 1}, {10, 20, 0.5f, 1});     // 0: tile row 0
    addTriangle(p, {10, 70, 0.5f, 1}, {20, 70, 0.5f, 1}, {10, 80, 0.5f, 1});     // 1: row 1
    addTriangle(p, {10, 50, 0.5f, 1}, {20, 50, 0.5f, 1}, {10, 90, 0.5f, 1});     // 2: rows 0 and 1
    addTriangle(p, {10, 140, 0.5f, 1}, {20, 140, 0.5f, 1}, {10, 150, 0.5f, 1});  // 3: row 2
    const RasterState state = rasterState(128, 192);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(p.layout, state);
    raster::SetupBuffer all;
    raster::setupPrimitives(p, state, interpolation, all);
    ASSERT_EQ(all.primitives.size(), 4u);
    for (uint32_t owner = 0; owner < 2; ++owner) {
        raster::SetupBuffer part;
        part.rows = {owner, 2};
        raster::setupPrimitives(p, state, interpolation, part);
        // Owner 0 (rows 0, 2): triangles 0, 2, 3; owner 1 (row 1): 1, 2.
        const std::vector<size_t> kept = owner == 0 ? std::vector<size_t>{0, 2, 3} : std::vector<size_t>{1, 2};
        ASSERT_EQ(part.primitives.size(), kept.size()) << owner;
        for (size_t i = 0; i < kept.size(); ++i) {
            const raster::PrimitiveSetup& a = part.primitives[i];
            const raster::PrimitiveSetup& b = all.primitives[kept[i]];
            EXPECT_EQ(a.bounds.top, b.bounds.top);
            EXPECT_EQ(a.bounds.bottom, b.bounds.bottom);
            EXPECT_EQ(a.bounds.left, b.bounds.left);
            EXPECT_EQ(a.bounds.right, b.bounds.right);
            for (int e = 0; e < 3; ++e) {
                EXPECT_EQ(a.edges[e].dx, b.edges[e].dx);
                EXPECT_EQ(a.edges[e].dy, b.edges[e].dy);
            }
        }
    }
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
