// TnlSetupCache: a kept setup takes each draw's stream addresses and strides,
// and is rebuilt when which inputs have a stream, the version or the point
// rule changes; every answer equals a setup built from scratch.
#include <gtest/gtest.h>

#include <vector>

#include "pipeline/vertex/tnl_setup.h"
#include "vertex_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

// Position (float3) in stream 0, diffuse (D3DCOLOR) in stream 1.
DrawCall twoStreamDraw(const std::vector<uint8_t>& positions, uint32_t positionStride,
                       const std::vector<uint8_t>& colours, uint32_t colourStride) {
    DrawCall d = basicDraw(PrimitiveType::TriangleList, 1);
    addElement(d.input.layout, Semantic::Position, ElementType::Float3, 0, 0);
    addElement(d.input.layout, Semantic::Diffuse, ElementType::Color, 4, 1);
    d.input.streams[0] = streamOf(positions.data(), positions.size(), positionStride);
    if (!colours.empty()) d.input.streams[1] = streamOf(colours.data(), colours.size(), colourStride);
    d.input.vertexCount = 3;
    return d;
}

void expectSameInputs(const TnlSetup& kept, const TnlSetup& fresh) {
    for (unsigned e = 0; e < kSemanticCount; ++e) {
        SCOPED_TRACE(e);
        EXPECT_EQ(kept.inputs[e].present, fresh.inputs[e].present);
        EXPECT_EQ(kept.inputs[e].fetch, fresh.inputs[e].fetch);
        EXPECT_EQ(kept.inputs[e].base, fresh.inputs[e].base);
        EXPECT_EQ(kept.inputs[e].stride, fresh.inputs[e].stride);
    }
}

TEST(TnlSetupCache, KeptSetupTakesEachDrawsStreams) {
    const std::vector<uint8_t> a(64), b(96), colours(48);
    TnlSetupCache cache;
    const DrawCall first = twoStreamDraw(a, 12, colours, 8);
    expectSameInputs(cache.setup(first.input, first.vertex, first.primitive, 7),
                     makeTnlSetup(first.input, first.vertex, first.primitive));
    // The same version (the same layout and state), other buffers and strides.
    const DrawCall second = twoStreamDraw(b, 16, colours, 12);
    const TnlSetup& kept = cache.setup(second.input, second.vertex, second.primitive, 7);
    EXPECT_EQ(kept.inputs[unsigned(Semantic::Position)].base, second.input.streams[0].data);
    EXPECT_EQ(kept.inputs[unsigned(Semantic::Position)].stride, 16u);
    EXPECT_EQ(kept.inputs[unsigned(Semantic::Diffuse)].base, second.input.streams[1].data + 4);
    EXPECT_EQ(kept.inputs[unsigned(Semantic::Diffuse)].stride, 12u);
    expectSameInputs(kept, makeTnlSetup(second.input, second.vertex, second.primitive));
}

TEST(TnlSetupCache, StreamWithoutDataRebuilds) {
    const std::vector<uint8_t> a(64), colours(48);
    TnlSetupCache cache;
    const DrawCall withColour = twoStreamDraw(a, 12, colours, 8);
    cache.setup(withColour.input, withColour.vertex, withColour.primitive, 3);
    // The same version, but stream 1 has no data now: diffuse is absent.
    const DrawCall without = twoStreamDraw(a, 12, {}, 0);
    const TnlSetup& setup = cache.setup(without.input, without.vertex, without.primitive, 3);
    expectSameInputs(setup, makeTnlSetup(without.input, without.vertex, without.primitive));
    // ... and back.
    expectSameInputs(cache.setup(withColour.input, withColour.vertex, withColour.primitive, 3),
                     makeTnlSetup(withColour.input, withColour.vertex, withColour.primitive));
}

TEST(TnlSetupCache, OtherVersionOrPointsRebuild) {
    const std::vector<uint8_t> a(64), colours(48);
    TnlSetupCache cache;
    DrawCall d = twoStreamDraw(a, 12, colours, 8);
    cache.setup(d.input, d.vertex, d.primitive, 3);
    // Another layout under another version: only position.
    DrawCall positionOnly = d;
    positionOnly.input.layout[Semantic::Diffuse].present = false;
    expectSameInputs(cache.setup(positionOnly.input, positionOnly.vertex, positionOnly.primitive, 4),
                     makeTnlSetup(positionOnly.input, positionOnly.vertex, positionOnly.primitive));
    // Points under the same version.
    positionOnly.input.primitiveType = PrimitiveType::PointList;
    const TnlSetup& points = cache.setup(positionOnly.input, positionOnly.vertex, positionOnly.primitive, 4);
    expectSameInputs(points, makeTnlSetup(positionOnly.input, positionOnly.vertex, positionOnly.primitive));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
