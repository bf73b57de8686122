// Renderer::prepare: a draw whose front end another renderer made ahead (the
// API thread's, draw_queue.h) renders the very bits, and reports the same
// clip codes, as the draw rendered whole.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "output_test_support.h"
#include "pipeline/renderer.h"
#include "raster_test_support.h"
#include "vertex_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

constexpr uint32_t kWidth = 200, kHeight = 150;  // partial tiles at the right and bottom

struct ColoredVertex {
    float x, y, z, w;
    uint32_t color;
};

// Random triangles over and beyond the target (`preTransformed`: screen
// positions and rhw; otherwise clip-space positions, identity transforms).
DrawCall randomDraw(uint32_t seed, bool preTransformed, PrimitiveType type, uint32_t primitives) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> screenX(-30.0f, kWidth + 30.0f), screenY(-30.0f, kHeight + 30.0f);
    std::uniform_real_distribution<float> clip(-1.3f, 1.3f), depth(0.0f, 1.0f), rhw(0.2f, 2.0f);
    std::vector<ColoredVertex> vertices(verticesForPrimitives(type, primitives));
    for (ColoredVertex& v : vertices) {
        v = preTransformed ? ColoredVertex{screenX(rng), screenY(rng), depth(rng), rhw(rng), uint32_t(rng())}
                           : ColoredVertex{clip(rng), clip(rng), depth(rng), 1.0f, uint32_t(rng())};
    }
    DrawCall d = basicDraw(type, primitives);
    d.primitive.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    d.primitive.clipping = true;
    d.input.layout.preTransformed = preTransformed;
    addElement(d.input.layout, Semantic::Position, preTransformed ? ElementType::Float4 : ElementType::Float3, 0);
    addElement(d.input.layout, Semantic::Diffuse, ElementType::Color, 16);
    d.input.streams[0] = streamOf(vertices);
    d.input.vertexCount = uint32_t(vertices.size());
    d.raster = rasterState(int32_t(kWidth), int32_t(kHeight));
    d.raster.needsDepth = false;
    TextureStage& s = d.pixel.stages[0];
    s.colorOp = TextureOp::SelectArg1;
    s.colorArg[1].source = ArgSource::Diffuse;
    s.alphaOp = TextureOp::SelectArg1;
    s.alphaArg[1].source = ArgSource::Diffuse;
    d.output.color = makeSurface(format::Format::X8R8G8B8, kWidth, kHeight, 0x00123456u);
    return d;
}

std::vector<uint8_t> bytesOf(const RenderTargetView& v) {
    return std::vector<uint8_t>(v.bits(), v.bits() + v.samplePitch);
}

TEST(RendererPrepared, SameBitsAndClipCodesAsTheWholeDraw) {
    for (unsigned threads : {1u, 2u}) {
        RendererOptions options;
        options.threads = threads;
        Renderer whole(options), rendering(options), preparing;
        Renderer::Part prepared;
        uint32_t seed = 1;
        for (bool preTransformed : {true, false}) {
            for (PrimitiveType type : {PrimitiveType::TriangleList, PrimitiveType::TriangleStrip, PrimitiveType::TriangleFan}) {
                for (uint32_t primitives : {1u, 20u, 300u}) {
                    DrawCall a = randomDraw(seed, preTransformed, type, primitives);
                    DrawCall b = randomDraw(seed, preTransformed, type, primitives);
                    ++seed;
                    ASSERT_TRUE(Renderer::preparable(b));
                    const DrawOutcome expected = whole.draw(a);
                    preparing.prepare(b, prepared);
                    const DrawOutcome got = rendering.draw(b, &prepared);
                    SCOPED_TRACE(testing::Message() << threads << " threads, seed " << seed - 1);
                    EXPECT_EQ(got.clipCodes, expected.clipCodes);
                    EXPECT_EQ(got.clipUnion, expected.clipUnion);
                    EXPECT_EQ(got.clipIntersection, expected.clipIntersection);
                    EXPECT_EQ(bytesOf(b.output.color), bytesOf(a.output.color));
                    // Something was drawn: the comparison is not of two untouched targets.
                    EXPECT_NE(bytesOf(a.output.color),
                              bytesOf(makeSurface(format::Format::X8R8G8B8, kWidth, kHeight, 0x00123456u)));
                }
            }
        }
    }
}

TEST(RendererPrepared, BigDrawsAreLeftToTheRenderer) {
    DrawCall d = basicDraw(PrimitiveType::TriangleList, 1024);
    EXPECT_FALSE(Renderer::preparable(d));
    d.input.primitiveCount = 1023;
    EXPECT_TRUE(Renderer::preparable(d));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
