// A draw whose front end ran apart (DrawFrontEnd::prepare, as the frame
// scene's API thread runs it) renders the same bits and reports the same clip
// codes as the draw rendered whole, mixed in any order with whole draws.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "output_test_support.h"
#include "pipeline/draw_front_end.h"
#include "pipeline/renderer.h"
#include "raster_test_support.h"
#include "vertex_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

constexpr uint32_t kWidth = 150, kHeight = 133;  // partial tiles at the right and bottom

struct TlVertex {
    float x, y, z, rhw;
    uint32_t color;
};
struct ClipVertex {
    float x, y, z;
    uint32_t color;
};

// Blended (so that the order of draws shows), pre-transformed triangle
// strips of random quads, some beyond the target's edges, one covering it
// (its tiles go to the pool), one with an empty scissor; every fifth draw's
// quad is in clip space (identity transforms), some partly outside the
// frustum, so that its clip codes are computed.
std::vector<DrawCall> drawSequence() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-30.0f, float(kWidth) + 30.0f), size(2.0f, 24.0f), z(0.0f, 1.0f);
    std::vector<DrawCall> draws;
    for (int i = 0; i < 40; ++i) {
        DrawCall d = basicDraw(PrimitiveType::TriangleStrip, 2);
        d.primitive.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
        d.input.layout.preTransformed = true;
        addElement(d.input.layout, Semantic::Position, ElementType::Float4, 0);
        addElement(d.input.layout, Semantic::Diffuse, ElementType::Color, 16);
        const float x = pos(rng), y = pos(rng);
        const float w = i == 20 ? float(kWidth) + 40.0f : size(rng), h = i == 20 ? float(kHeight) + 40.0f : size(rng);
        const float x0 = i == 20 ? -20.0f : x, y0 = i == 20 ? -20.0f : y;
        std::vector<TlVertex> v = {{x0, y0, z(rng), 1.0f, uint32_t(rng())},
                                   {x0 + w, y0, z(rng), 1.0f, uint32_t(rng())},
                                   {x0, y0 + h, z(rng), 1.0f, uint32_t(rng())},
                                   {x0 + w, y0 + h, z(rng), 1.0f, uint32_t(rng())}};
        d.input.streams[0] = streamOf(v);
        d.input.vertexCount = 4;
        if (i % 5 == 4) {
            std::uniform_real_distribution<float> clipXy(-1.4f, 1.4f), clipZ(0.1f, 0.9f), clipSize(0.02f, 0.5f);
            d.input.layout = {};
            addElement(d.input.layout, Semantic::Position, ElementType::Float3, 0);
            addElement(d.input.layout, Semantic::Diffuse, ElementType::Color, 12);
            const float cx = clipXy(rng), cy = clipXy(rng), cs = clipSize(rng);
            const std::vector<ClipVertex> c = {{cx, cy, clipZ(rng), uint32_t(rng())},
                                               {cx + cs, cy, clipZ(rng), uint32_t(rng())},
                                               {cx, cy + cs, clipZ(rng), uint32_t(rng())},
                                               {cx + cs, cy + cs, clipZ(rng), uint32_t(rng())}};
            d.input.streams[0] = streamOf(c);
        }
        d.raster = rasterState(int32_t(kWidth), int32_t(kHeight));
        d.raster.needsDepth = false;
        if (i == 30) d.raster.scissor = PixelRect{10, 10, 10, 40};
        TextureStage& s = d.pixel.stages[0];
        s.colorOp = TextureOp::SelectArg1;
        s.colorArg[1].source = ArgSource::Diffuse;
        s.alphaOp = TextureOp::SelectArg1;
        s.alphaArg[1].source = ArgSource::Diffuse;
        d.output.blend = true;
        d.output.srcBlend = BlendFactor::SrcAlpha;
        d.output.destBlend = BlendFactor::InvSrcAlpha;
        // Equal versions, equal contents (but the geometry's streams, which
        // are not part of a version): the renderers keep what they built.
        d.versions = {i % 5 == 4 ? 4u : 1u, 1, i == 30 ? 3u : 2u};
        draws.push_back(std::move(d));
    }
    return draws;
}

struct Result {
    std::vector<uint8_t> pixels;
    std::vector<DrawOutcome> outcomes;
};

// Renders the sequence into a fresh target; draw i's front end runs apart
// when prepareAhead(i).
template <class PrepareAhead>
Result render(unsigned threads, PrepareAhead prepareAhead) {
    const RenderTargetView target = makeSurface(format::Format::X8R8G8B8, kWidth, kHeight, 0x00204060u);
    Renderer renderer(RendererOptions{false, threads});
    DrawFrontEnd frontEnd;
    PreparedDraw prepared;
    Result result;
    for (size_t i = 0; const DrawCall& source : drawSequence()) {
        DrawCall d = source;
        d.output.color = target;
        if (prepareAhead(i++)) {
            frontEnd.prepare(d, prepared);
            result.outcomes.push_back(renderer.draw(d, prepared));
        } else {
            result.outcomes.push_back(renderer.draw(d));
        }
    }
    result.pixels.assign(target.bits(), target.bits() + size_t(target.pitch) * kHeight);
    return result;
}

void expectSame(const Result& a, const Result& b) {
    ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
    for (size_t i = 0; i < a.outcomes.size(); ++i) {
        EXPECT_EQ(a.outcomes[i].clipCodes, b.outcomes[i].clipCodes) << "draw " << i;
        EXPECT_EQ(a.outcomes[i].clipUnion, b.outcomes[i].clipUnion) << "draw " << i;
        EXPECT_EQ(a.outcomes[i].clipIntersection, b.outcomes[i].clipIntersection) << "draw " << i;
    }
    EXPECT_TRUE(a.pixels == b.pixels);
}

TEST(DrawFrontEnd, PreparedDrawsRenderTheWholeDrawsBits) {
    const Result whole = render(1, [](size_t) { return false; });
    // Clip codes were computed, and not all inside.
    bool outside = false;
    for (const DrawOutcome& o : whole.outcomes)
        outside |= o.clipCodes == ScreenPrimitives::ClipCodes::Computed && o.clipUnion != 0;
    EXPECT_TRUE(outside);
    // The sequence draws something: not the clear colour everywhere.
    const RenderTargetView clear = makeSurface(format::Format::X8R8G8B8, kWidth, kHeight, 0x00204060u);
    EXPECT_NE(std::memcmp(whole.pixels.data(), clear.bits(), whole.pixels.size()), 0);
    for (unsigned threads : {1u, 2u}) {
        SCOPED_TRACE(threads);
        expectSame(whole, render(threads, [](size_t) { return true; }));
        expectSame(whole, render(threads, [](size_t i) { return i % 3 != 0; }));
        expectSame(whole, render(threads, [](size_t i) { return i % 2 == 0; }));
    }
}

TEST(DrawFrontEnd, SmallDrawsOnly) {
    DrawCall d = basicDraw(PrimitiveType::TriangleList, DrawFrontEnd::kMaxPrimitives - 1);
    EXPECT_TRUE(DrawFrontEnd::suits(d));
    d.input.primitiveCount = DrawFrontEnd::kMaxPrimitives;
    EXPECT_FALSE(DrawFrontEnd::suits(d));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
