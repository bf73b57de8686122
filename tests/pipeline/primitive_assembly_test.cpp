// Assembly of transformed geometry: culling each way by screen winding
// (clockwise is the front), fill modes, flat versus Gouraud provoking
// vertices (reference test_shademode) also through the clipper, the viewport
// transform (reference test_viewport, test_filling_convention's XYZ path,
// MinZ/MaxZ), indexed draws over the referenced range only with the base
// vertex index and 0xFFFF as an ordinary index (reference test_max_index16).
#include <gtest/gtest.h>

#include "vertex_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

struct V {
    float x, y, z;
    uint32_t color;
};

DrawCall draw(const std::vector<V>& v, PrimitiveType type, uint32_t count) {
    DrawCall d = fixedFunctionDraw(v.data(), v.size() * sizeof(V), sizeof(V), uint32_t(v.size()));
    d.input.primitiveType = type;
    d.input.primitiveCount = count;
    addElement(d.input.layout, Semantic::Diffuse, ElementType::Color, 12);
    return d;
}

// reference test_shademode's strip: v0 (-1,-1) red, v1 (-1,1) green, v2 (1,-1) blue, v3 (1,1) white
const std::vector<V> kStrip = {{-1, -1, 0.5f, 0xFFFF0000}, {-1, 1, 0.5f, 0xFF00FF00}, {1, -1, 0.5f, 0xFF0000FF},
                               {1, 1, 0.5f, 0xFFFFFFFF}};

TEST(PrimitiveAssembly, CullingEachWay) {
    // triangle 0 (v0 v1 v2) runs clockwise on screen; so does triangle 1 in
    // its strip winding (v2 v1 v3)
    for (CullMode cull : {CullMode::None, CullMode::Clockwise, CullMode::CounterClockwise}) {
        DrawCall d = draw(kStrip, PrimitiveType::TriangleStrip, 2);
        d.primitive.cull = cull;
        ScreenPrimitives out;
        processGeometry(d, out);
        EXPECT_EQ(out.triangles.size(), cull == CullMode::Clockwise ? 0u : 6u) << int(cull);
    }
    // the same triangle wound the other way
    std::vector<V> ccw = {kStrip[0], kStrip[2], kStrip[1]};
    DrawCall d = draw(ccw, PrimitiveType::TriangleList, 1);
    d.primitive.cull = CullMode::CounterClockwise;
    ScreenPrimitives out;
    processGeometry(d, out);
    EXPECT_TRUE(out.triangles.empty());
    d.primitive.cull = CullMode::Clockwise;
    processGeometry(d, out);
    EXPECT_EQ(out.triangles.size(), 3u);
}

TEST(PrimitiveAssembly, FlatShadingProvokingVertices) {
    // strip: triangle n starts at vertex n (red, then green); list: at 3n
    ScreenPrimitives out;
    DrawCall d = draw(kStrip, PrimitiveType::TriangleStrip, 2);
    d.primitive.shade = ShadeMode::Flat;
    processGeometry(d, out);
    ASSERT_EQ(out.triangles.size(), 6u);
    EXPECT_EQ(out.vertex(out.triangles[0])[out.layout.diffuse], 1.0f);      // red
    EXPECT_EQ(out.vertex(out.triangles[3])[out.layout.diffuse + 1], 1.0f);  // green
    EXPECT_EQ(out.vertex(out.triangles[3])[out.layout.diffuse], 0.0f);

    std::vector<V> list = {kStrip[0], kStrip[1], kStrip[2], kStrip[2], kStrip[1], kStrip[3]};
    d = draw(list, PrimitiveType::TriangleList, 2);
    d.primitive.shade = ShadeMode::Flat;
    processGeometry(d, out);
    EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(out.vertex(out.triangles[3])[out.layout.diffuse + 2], 1.0f);  // blue
}

TEST(PrimitiveAssembly, FlatShadingSurvivesClipping) {
    // the provoking vertex is cut away by the near plane: the clipped
    // polygon's first vertex still carries its colour
    const std::vector<V> v = {{0, 0.5f, -0.5f, 0xFFFF0000}, {-0.5f, -0.5f, 0.5f, 0xFF00FF00}, {0.5f, -0.5f, 0.5f, 0xFF0000FF}};
    for (ShadeMode shade : {ShadeMode::Flat, ShadeMode::Gouraud}) {
        DrawCall d = draw(v, PrimitiveType::TriangleList, 1);
        d.primitive.shade = shade;
        ScreenPrimitives out;
        processGeometry(d, out);
        ASSERT_EQ(out.triangles.size(), 6u);
        for (size_t t = 0; t < out.triangles.size(); t += 3) {
            const float* c = out.vertex(out.triangles[t]) + out.layout.diffuse;
            if (shade == ShadeMode::Flat) {
                EXPECT_EQ(c[0], 1.0f);
                EXPECT_EQ(c[1], 0.0f);
                EXPECT_EQ(c[2], 0.0f);
            } else {
                // Gouraud: the first vertex of the fan is the near-plane cut
                // on edge 0-1 (t = 0.5): half red, half green
                EXPECT_NEAR(c[0], 0.5f, 1e-6);
                EXPECT_NEAR(c[1], 0.5f, 1e-6);
            }
        }
    }
}

TEST(PrimitiveAssembly, FillModes) {
    DrawCall d = draw(kStrip, PrimitiveType::TriangleStrip, 2);
    ScreenPrimitives out;
    d.primitive.fill = FillMode::Wireframe;
    processGeometry(d, out);
    EXPECT_TRUE(out.triangles.empty());
    EXPECT_EQ(out.lines, (std::vector<uint32_t>{0, 1, 1, 2, 2, 0, 1, 3, 3, 2, 2, 1}));
    d.primitive.fill = FillMode::Point;
    processGeometry(d, out);
    EXPECT_EQ(out.points, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_NE(out.layout.pointSize, VertexLayout::kAbsent);
}

TEST(PrimitiveAssembly, LinesAndPoints) {
    DrawCall d = draw(kStrip, PrimitiveType::LineStrip, 3);
    ScreenPrimitives out;
    processGeometry(d, out);
    EXPECT_EQ(out.lines, (std::vector<uint32_t>{0, 1, 1, 2, 2, 3}));
    d = draw(kStrip, PrimitiveType::LineList, 2);
    processGeometry(d, out);
    EXPECT_EQ(out.lines, (std::vector<uint32_t>{0, 1, 2, 3}));
    d = draw(kStrip, PrimitiveType::PointList, 4);
    processGeometry(d, out);
    EXPECT_EQ(out.points, (std::vector<uint32_t>{0, 1, 2, 3}));
}

TEST(PrimitiveAssembly, ViewportMapping) {
    // reference test_viewport: x -1.5..0.5, y -0.5..0.5 covers {0,120,479,359}
    // on (0,0,640,480), {0,60,239,179} on (0,0,320,240), and starts at 100 + ...
    const std::vector<V> v = {{-1.5f, 0.5f, 0.5f, 0}, {0.5f, 0.5f, 0.5f, 0}, {-1.5f, -0.5f, 0.5f, 0}, {0.5f, -0.5f, 0.5f, 0}};
    struct Case {
        Viewport vp;
        float left, top, right, bottom;
    };
    const Case cases[] = {{{0, 0, 640, 480, 0, 1}, -160, 120, 480, 360},
                          {{0, 0, 320, 240, 0, 1}, -80, 60, 240, 180},
                          {{0, 0, 1280, 960, 0, 1}, -320, 240, 960, 720},
                          {{100, 100, 640, 480, 0, 1}, -60, 220, 580, 460}};
    for (const Case& c : cases) {
        DrawCall d = draw(v, PrimitiveType::TriangleStrip, 2);
        d.primitive.viewport = c.vp;
        ScreenPrimitives out;
        processGeometry(d, out);
        ASSERT_EQ(out.vertexCount(), 4u);
        EXPECT_FLOAT_EQ(out.vertex(0)[0], c.left);
        EXPECT_FLOAT_EQ(out.vertex(0)[1], c.top);
        EXPECT_FLOAT_EQ(out.vertex(3)[0], c.right);
        EXPECT_FLOAT_EQ(out.vertex(3)[1], c.bottom);
    }
}

TEST(PrimitiveAssembly, FillingConventionGeometryLandsOnIntegerPixels) {
    // reference §1.4.15: on an 8x8 viewport NDC x = X/4 - 1, y = 1 - Y/4 is
    // screen (X, Y): NDC -1 is the centre of pixel 0
    std::vector<V> v;
    for (int y = 0; y <= 8; y += 4)
        for (int x = 0; x <= 8; x += 2) v.push_back({x / 4.0f - 1, 1 - y / 4.0f, 0.5f, 0});
    DrawCall d = draw(v, PrimitiveType::PointList, uint32_t(v.size()));
    d.primitive.viewport = {0, 0, 8, 8, 0, 1};
    ScreenPrimitives out;
    processGeometry(d, out);
    ASSERT_EQ(out.vertexCount(), v.size());
    for (uint32_t i = 0; i < v.size(); ++i) {
        EXPECT_FLOAT_EQ(out.vertex(i)[0], (v[i].x + 1) * 4);
        EXPECT_FLOAT_EQ(out.vertex(i)[1], (1 - v[i].y) * 4);
    }
}

TEST(PrimitiveAssembly, DepthRangeMapsOntoMinZMaxZ) {
    const std::vector<V> v = {{0, 0, 0, 0}, {0, 0, 0.5f, 0}, {0, 0, 1, 0}};
    DrawCall d = draw(v, PrimitiveType::PointList, 3);
    d.primitive.viewport.minZ = 0.25f;
    d.primitive.viewport.maxZ = 0.75f;
    ScreenPrimitives out;
    processGeometry(d, out);
    EXPECT_FLOAT_EQ(out.vertex(0)[2], 0.25f);
    EXPECT_FLOAT_EQ(out.vertex(1)[2], 0.5f);
    EXPECT_FLOAT_EQ(out.vertex(2)[2], 0.75f);
}

TEST(PrimitiveAssembly, IndexedDrawProcessesOnlyTheReferencedRange) {
    std::vector<V> v(16, V{0, 0, 0.5f, 0});
    for (int i = 0; i < 16; ++i) v[i] = {float(i) / 16, float(i * i % 5) / 5, 0.5f, uint32_t(0xFF000000 | i)};
    DrawCall d = draw(v, PrimitiveType::TriangleList, 2);
    d.input.indices = indicesOf({7, 5, 6, 6, 5, 9});
    d.input.baseVertexIndex = 4;  // vertices 11, 9, 10, 10, 9, 13
    d.primitive.cull = CullMode::None;
    ScreenPrimitives out;
    processGeometry(d, out);
    ASSERT_EQ(out.vertexCount(), 5u);  // 9 .. 13, each once
    EXPECT_EQ(out.triangles, (std::vector<uint32_t>{2, 0, 1, 1, 0, 4}));
    EXPECT_NEAR(out.vertex(0)[out.layout.diffuse + 2], 9 / 255.0, 1e-6);
}

TEST(PrimitiveAssembly, Index0xFFFFIsAnOrdinaryIndex) {
    std::vector<V> v(65536, V{0, 0, 0.5f, 0xFF00FF00});
    v[0] = {-1, -1, 0.5f, 0xFF00FF00};
    v[1] = {-1, 1, 0.5f, 0xFF00FF00};
    v[2] = {1, -1, 0.5f, 0xFF00FF00};
    v[0xFFFF] = {1, 1, 0.5f, 0xFF00FF00};
    DrawCall d = draw(v, PrimitiveType::TriangleStrip, 2);
    d.input.indices = indicesOf({0, 1, 2, 0xFFFF});
    ScreenPrimitives out;
    processGeometry(d, out);
    EXPECT_EQ(out.triangles.size(), 6u);
}

// The referenced range of long index lists (the scan runs eight or four
// indices at a time): the extremes anywhere, also in the tail, with 16-bit
// values above 0x7FFF and a 32-bit one above 0x7FFFFFFF.
TEST(PrimitiveAssembly, ReferencedRangeOfLongIndexLists) {
    std::vector<V> v(40000, V{0, 0, 0.5f, 0xFF00FF00});
    for (size_t low : {size_t(0), size_t(5), size_t(50), size_t(110)}) {
        std::vector<uint16_t> indices(111);
        for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint16_t(33000 + (i * 7) % 500);
        indices[low] = 1000;
        indices[low == 110 ? 0 : 110] = 33600;
        DrawCall d = draw(v, PrimitiveType::TriangleList, 37);
        d.input.indices = indicesOf(indices);
        ScreenPrimitives out;
        processGeometry(d, out);
        EXPECT_EQ(out.vertexCount(), 33600u - 1000u + 1u) << low;
    }
    std::vector<uint32_t> wide(39);
    for (size_t i = 0; i < wide.size(); ++i) wide[i] = uint32_t(10 + (i * 5) % 20);
    wide[3 * 7 + 1] = 0x80000005u;  // outside the 64 vertices: that primitive is dropped
    auto copy = std::make_shared<std::vector<uint8_t>>(wide.size() * 4);
    std::memcpy(copy->data(), wide.data(), copy->size());
    std::vector<V> few(64, V{0, 0, 0.5f, 0xFF00FF00});
    DrawCall d = draw(few, PrimitiveType::TriangleList, 13);
    d.input.indices.data = copy->data();
    d.input.indices.count = wide.size();
    d.input.indices.indexSize = 4;
    d.input.indices.keepAlive = copy;
    ScreenPrimitives out;
    processGeometry(d, out);
    // From the smallest index to the last readable vertex (the largest lies outside).
    EXPECT_EQ(out.vertexCount(), 64u - 10u);
}

TEST(PrimitiveAssembly, IndicesOutsideTheStreamDropTheirPrimitives) {
    DrawCall d = draw(kStrip, PrimitiveType::TriangleList, 2);
    d.input.indices = indicesOf({0, 1, 2, 1, 3, 40});
    ScreenPrimitives out;
    processGeometry(d, out);
    EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
