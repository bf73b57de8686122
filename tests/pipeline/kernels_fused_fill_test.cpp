// The fused colour fill against its oracle, the generic path (batches,
// PixelShading, the generic output kernel): the same random triangles --
// overlapping, crossing tiles and the target's edges, colours outside [0, 1]
// -- drawn both ways into the same starting pixels must give the same bits,
// and the same depth buffer, for every key (format, blend, depth test,
// affine or perspective planes, Gouraud or flat, absent diffuse) and for the
// SSE2, AVX2 and AVX-512 builds (those the CPU runs). Also which states
// choose it.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

#include "fused_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

using format::Format;
using kernels::FusedFill;
using namespace fused;

// Renders with the generic path and with `path`, same start, and compares.
void expectSameBits(const Key& key, bool perspective, bool flat, bool withDiffuse, Path path, uint32_t seed,
                    const Depth& depth = kNoDepth) {
    const ScreenPrimitives primitives = randomTriangles(seed, perspective, withDiffuse);
    DrawCall generic = diffuseDraw(key.format, key.blend, key.src, key.dst);
    generic.raster.flatShading = flat;
    if (depth.test) {
        generic.raster.needsDepth = true;
        generic.output.depthTest = true;
        generic.output.depthFunc = depth.func;
        generic.output.depthWrite = depth.write;
        generic.output.depthStencil = makeSurface(depth.format, kWidth, kHeight, 0);
    }
    DrawCall fast = generic;
    fast.output.color = makeSurface(key.format, kWidth, kHeight, 0);
    fillRandom(generic.output.color, seed + 1);
    fillRandom(fast.output.color, seed + 1);
    if (depth.test) {
        fast.output.depthStencil = makeSurface(depth.format, kWidth, kHeight, 0);
        fillRandom(generic.output.depthStencil, seed + 2);
        fillRandom(fast.output.depthStencil, seed + 2);
    }
    render(primitives, generic, Path::Generic);
    render(primitives, fast, path);
    expectSameSurface(generic.output.color, fast.output.color, "pixel");
    if (depth.test) expectSameSurface(generic.output.depthStencil, fast.output.depthStencil, "depth");
}

TEST(FusedFill, GivesTheGenericPathsBitsForEveryKey) {
    uint32_t seed = 1;
    for (const Key& key : kKeys) {
        for (const bool perspective : {false, true}) {
            for (const bool flat : {false, true}) {
                SCOPED_TRACE(testing::Message() << "format " << unsigned(key.format) << " blend " << key.blend << " "
                                                << unsigned(key.src) << "/" << unsigned(key.dst) << " perspective "
                                                << perspective << " flat " << flat);
                for (const Path path : supportedPaths()) expectSameBits(key, perspective, flat, true, path, seed++);
            }
        }
    }
}

TEST(FusedFill, GivesTheGenericPathsBitsWithADepthTest) {
    uint32_t seed = 200;
    for (const Depth& depth : kDepths) {
        for (const Key& key : {kKeys[0], kKeys[3]}) {
            for (const bool perspective : {false, true}) {
                SCOPED_TRACE(testing::Message() << "depth " << unsigned(depth.func) << " write " << depth.write
                                                << " blend " << key.blend << " perspective " << perspective);
                for (const Path path : supportedPaths()) {
                    expectSameBits(key, perspective, false, true, path, seed++, depth);
                }
            }
        }
    }
}

TEST(FusedFill, AbsentDiffuseIsWhite) {
    for (const Key& key : kKeys) {
        for (const bool perspective : {false, true}) {
            for (const Path path : supportedPaths()) expectSameBits(key, perspective, false, false, path, 100);
        }
    }
}

// Stage 0 MODULATE(TEXTURE, DIFFUSE) of a random texture: wrapped (32x16) or
// clamped (20x12, not a power of two), point or bilinear.
struct TextureKey {
    Format format;
    bool clamp;
    TextureFilter filter;
    TextureOp alphaOp;
    ArgSource alphaArg;  // of SELECTARG1
    bool oneColour = false;  // every texel the same r, g, b (random alphas)
};

void setTexture(DrawCall& d, const TextureKey& t, uint32_t seed) {
    std::mt19937 rng(seed);
    const uint32_t w = t.clamp ? 20 : 32, h = t.clamp ? 12 : 16;
    std::vector<uint32_t> texels(size_t(w) * h);
    const uint32_t colour = rng() & 0xFFFFFFu;
    for (uint32_t& texel : texels) texel = t.oneColour ? (rng() & 0xFF000000u) | colour : rng();
    TextureStage& s = d.pixel.stages[0];
    s.texture = makeTexture(TextureType::Texture2D, t.format, {level32(w, h, texels)});
    s.colorOp = TextureOp::Modulate;
    s.colorArg[1].source = ArgSource::Texture;
    s.colorArg[2].source = ArgSource::Diffuse;
    s.alphaOp = t.alphaOp;
    s.alphaArg[1].source = t.alphaOp == TextureOp::Modulate ? ArgSource::Diffuse : t.alphaArg;
    s.alphaArg[2].source = ArgSource::Texture;
    s.sampler.magFilter = s.sampler.minFilter = t.filter;
    s.sampler.addressU = s.sampler.addressV = t.clamp ? AddressMode::Clamp : AddressMode::Wrap;
}

// The textured fill against the batch path (whose fast sampler has the same
// arithmetic: bit for bit) and against the REF device's generic kernels (the
// fast sampler's single 1/255 scale is within a few float ulps of the
// per-texel division: within 1 of 255 per channel).
void expectTexturedBits(const Key& key, const TextureKey& texture, bool perspective, Path path, uint32_t seed) {
    const ScreenPrimitives primitives = randomTriangles(seed, perspective, true, true);
    DrawCall batches = diffuseDraw(key.format, key.blend, key.src, key.dst);
    setTexture(batches, texture, seed + 3);
    DrawCall fused = batches, reference = batches;
    reference.pixel.genericKernels = true;
    fused.output.color = makeSurface(key.format, kWidth, kHeight, 0);
    reference.output.color = makeSurface(key.format, kWidth, kHeight, 0);
    for (const DrawCall* d : {&batches, &fused, &reference}) fillRandom(d->output.color, seed + 1);
    render(primitives, batches, Path::Generic);
    render(primitives, reference, Path::Generic);
    render(primitives, fused, path);
    expectSameSurface(batches.output.color, fused.output.color, "pixel");
    expectNearReference(reference.output.color, fused.output.color, 1);
}

// The textured kernels exist in the AVX2 build only.
TEST(FusedFill, TexturedGivesTheBatchPathsBits) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    const TextureKey textures[] = {
        {Format::A8R8G8B8, false, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse},
        {Format::A8R8G8B8, true, TextureFilter::Linear, TextureOp::SelectArg1, ArgSource::Texture},
        {Format::X8R8G8B8, false, TextureFilter::Point, TextureOp::SelectArg1, ArgSource::Diffuse},
        {Format::A8R8G8B8, true, TextureFilter::Point, TextureOp::Disable, ArgSource::Diffuse},
        {Format::X8R8G8B8, true, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse},
    };
    uint32_t seed = 500;
    for (const TextureKey& texture : textures) {
        for (const Key& key : {kKeys[0], kKeys[3], kKeys[5], kKeys[6]}) {
            for (const bool perspective : {false, true}) {
                SCOPED_TRACE(testing::Message() << "texture " << unsigned(texture.format) << " clamp " << texture.clamp
                                                << " filter " << unsigned(texture.filter) << " alpha op "
                                                << unsigned(texture.alphaOp) << " target " << unsigned(key.format)
                                                << " blend " << unsigned(key.src) << "/" << unsigned(key.dst)
                                                << " perspective " << perspective);
                expectTexturedBits(key, texture, perspective, Path::FusedAvx2, seed++);
            }
        }
    }
}

// A bilinear texture of one colour (an alpha mask) reads its alphas from
// the table of alpha quads: the batch path's bits still, wrapped and
// clamped, for every blend; the Linear kernels again once its texels change.
TEST(FusedFill, OneColourTexturesGiveTheBatchPathsBits) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    const TextureKey textures[] = {
        {Format::A8R8G8B8, false, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse, true},
        {Format::A8R8G8B8, true, TextureFilter::Linear, TextureOp::SelectArg1, ArgSource::Texture, true},
        {Format::X8R8G8B8, true, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse, true},
    };
    uint32_t seed = 700;
    for (const TextureKey& texture : textures) {
        for (const Key& key : {kKeys[0], kKeys[3], kKeys[4], kKeys[5], kKeys[6]}) {
            for (const bool perspective : {false, true}) {
                SCOPED_TRACE(testing::Message() << "texture " << unsigned(texture.format) << " clamp " << texture.clamp
                                                << " target " << unsigned(key.format) << " blend " << unsigned(key.src)
                                                << "/" << unsigned(key.dst) << " perspective " << perspective);
                DrawCall d = diffuseDraw(key.format, key.blend, key.src, key.dst);
                setTexture(d, texture, seed + 3);
                const ScreenPrimitives primitives = randomTriangles(seed, perspective, true, true);
                const std::optional<FusedFill> f =
                    FusedFill::choose(d, raster::makeInterpolation(primitives.layout, d.raster), false);
                ASSERT_TRUE(f.has_value());
                EXPECT_TRUE(f->alphaQuads());
                expectTexturedBits(key, texture, perspective, Path::FusedAvx2, seed++);
            }
        }
    }
}

TEST(FusedFill, OneColourTablesAreLeftWhenTheTexelsChange) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    const TextureKey texture{Format::A8R8G8B8, false, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse,
                             true};
    const ScreenPrimitives primitives = randomTriangles(31, false, true, true);
    DrawCall batches = diffuseDraw(Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::One);
    setTexture(batches, texture, 32);
    DrawCall fused = batches;
    fused.output.color = makeSurface(Format::X8R8G8B8, kWidth, kHeight, 0);
    const std::optional<FusedFill> f =
        FusedFill::choose(fused, raster::makeInterpolation(primitives.layout, fused.raster), false);
    ASSERT_TRUE(f.has_value());
    ASSERT_TRUE(f->alphaQuads());
    // As Lock and Unlock would: other colours in the same memory, its version bumped.
    const TextureLevel& level = batches.pixel.stages[0].texture->level(0, 0);
    uint8_t* bits = const_cast<uint8_t*>(level.bits());
    for (uint32_t y = 0; y < level.height; ++y) {
        for (uint32_t x = 0; x < level.width; x += 3) bits[size_t(y) * level.pitch + size_t(x) * 4] ^= 0x5Au;
    }
    const_cast<core::ResourceMemory&>(*level.memory).markChanged();
    fillRandom(batches.output.color, 33);
    fillRandom(fused.output.color, 33);
    render(primitives, batches, Path::Generic);
    render(primitives, fused, Path::FusedAvx2, &*f);
    expectSameSurface(batches.output.color, fused.output.color, "pixel");
}

TEST(FusedFill, OnlySmallOneColourTexturesHaveAlphaQuads) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    const ScreenPrimitives primitives = randomTriangles(41, false, true, true);
    DrawCall d = diffuseDraw(Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::One);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, d.raster);
    auto alphaQuads = [&](uint32_t w, uint32_t h, uint32_t second) {
        std::vector<uint32_t> texels(size_t(w) * h, 0x80FFFFFFu);
        texels[1] = second;
        d.pixel.stages[0].texture = argbTexture(w, h, texels);
        const std::optional<FusedFill> f = FusedFill::choose(d, interpolation, false);
        return f.has_value() && f->alphaQuads();
    };
    setTexture(d, {Format::A8R8G8B8, false, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse, true}, 42);
    EXPECT_TRUE(alphaQuads(64, 64, 0x00FFFFFFu));
    EXPECT_FALSE(alphaQuads(64, 64, 0x80FFFFFEu));  // two colours
    EXPECT_FALSE(alphaQuads(128, 4, 0x00FFFFFFu));  // wider than the tables go
    d.pixel.stages[0].sampler.magFilter = d.pixel.stages[0].sampler.minFilter = TextureFilter::Point;
    EXPECT_FALSE(alphaQuads(16, 16, 0x00FFFFFFu));  // one texel per pixel already
}

// The fused kernels' v / 255 without a divide (fused_fill_impl.h's decode):
// v * 65793 / 2^24 plus itself over 2^24, rounded once, is the division's
// float for every 8-bit v.
TEST(FusedFill, TheDestinationDecodeIsTheQuotient) {
    for (uint32_t v = 0; v < 256; ++v) {
        volatile float f = float(v);
        const float s = f * (65793.0f / 16777216.0f);
        const float sum = s + s * (1.0f / 16777216.0f);
        EXPECT_EQ(sum, f / 255.0f) << v;
    }
}

TEST(FusedFill, TexturedIsNotChosenWhereTheSamplerNeedsMore) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    const ScreenPrimitives primitives = randomTriangles(5, false, true, true);
    DrawCall base = diffuseDraw(Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::One);
    setTexture(base, {Format::A8R8G8B8, false, TextureFilter::Linear, TextureOp::Modulate, ArgSource::Diffuse}, 9);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, base.raster);
    std::optional<FusedFill> chosen = FusedFill::choose(base, interpolation, false);
    ASSERT_TRUE(chosen.has_value());
    EXPECT_EQ(chosen->isa(), kernels::FusedIsa::Avx2);
    EXPECT_FALSE(chosen->useIsa(kernels::FusedIsa::Sse2));
    EXPECT_FALSE(chosen->useIsa(kernels::FusedIsa::Avx512));
    // The row kernels decline; the quad kernels (kernels_fused_quads_test.cpp)
    // may take the draw.
    auto rejected = [&](auto change) {
        DrawCall d = base;
        change(d);
        const std::optional<FusedFill> f = FusedFill::choose(d, interpolation, false);
        return !f.has_value() || !f->rows();
    };
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.mipFilter = MipFilter::Point; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.minFilter = TextureFilter::Point; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.addressU = AddressMode::Clamp; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.addressU = d.pixel.stages[0].sampler.addressV =
                                               AddressMode::Mirror; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].projectComponent = 2; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorOp = TextureOp::Modulate2x; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].alphaOp = TextureOp::Add; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorArg[1].complement = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.pixel.stages[1].colorOp = TextureOp::SelectArg1;
        d.pixel.stages[1].colorArg[1].source = ArgSource::Current;
    }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.specularEnable = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.output.depthStencil = makeSurface(Format::D24S8, kWidth, kHeight, 0);
        d.output.depthTest = true;
    }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        std::vector<uint32_t> texels(20 * 12, 0xFF808080u);  // wrapping needs a power-of-two size
        d.pixel.stages[0].texture = argbTexture(20, 12, texels);
    }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.pixel.stages[0].texture =
            makeTexture(TextureType::Texture2D, Format::R5G6B5, {LevelBytes{4, 4, 1, 8, 32, std::vector<uint8_t>(32)}});
    }));
}

// The draws of the fill and blend scenes: one of them without a texture
// bound takes MODULATE(TEXTURE, CURRENT) as SELECTARG1(CURRENT) at freeze
// time, which is also diffuse.
TEST(FusedFill, IsChosenForDiffuseOnlyCascades) {
    const ScreenPrimitives primitives = randomTriangles(5, false, true);
    DrawCall d = diffuseDraw(Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::InvSrcAlpha);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, d.raster);
    EXPECT_TRUE(FusedFill::choose(d, interpolation, false).has_value());

    DrawCall current = d;
    current.pixel.stages[0].colorArg[1].source = ArgSource::Current;
    current.pixel.stages[0].alphaOp = TextureOp::Disable;
    current.pixel.stages[1].colorOp = TextureOp::SelectArg2;
    current.pixel.stages[1].colorArg[2].source = ArgSource::Current;
    EXPECT_TRUE(FusedFill::choose(current, interpolation, false).has_value());

    DrawCall none = d;
    none.pixel.stages[0].colorOp = TextureOp::Disable;  // stage 0 DISABLE passes diffuse
    EXPECT_TRUE(FusedFill::choose(none, interpolation, false).has_value());
}

TEST(FusedFill, IsNotChosenWhereTheStateNeedsMore) {
    const ScreenPrimitives primitives = randomTriangles(5, false, true);
    const DrawCall base = diffuseDraw(Format::A8R8G8B8, false, BlendFactor::One, BlendFactor::Zero);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, base.raster);
    auto rejected = [&](auto change) {
        DrawCall d = base;
        change(d);
        return !FusedFill::choose(d, interpolation, false).has_value();
    };
    EXPECT_TRUE(!FusedFill::choose(base, interpolation, true).has_value());  // the reference device
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.genericKernels = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorOp = TextureOp::Modulate; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorArg[1].source = ArgSource::TFactor; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorArg[1].complement = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].alphaArg[1].alphaReplicate = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].resultToTemp = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.specularEnable = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.fog.mode = FogBlendMode::Vertex; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.output.alphaTest = true; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.output.colorWriteMask = 0x7; }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.output.blend = true;
        d.output.srcBlend = BlendFactor::DestColor;
    }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.output.blend = true;
        d.output.srcBlend = BlendFactor::SrcAlpha;
        d.output.destBlend = BlendFactor::InvSrcAlpha;
        d.output.blendOp = BlendOp::Subtract;
    }));
    auto withDepth = [](DrawCall& d, Format f, CompareFunc func) {
        d.output.depthStencil = makeSurface(f, kWidth, kHeight, 0);
        d.output.depthTest = true;
        d.output.depthFunc = func;
    };
    EXPECT_FALSE(rejected([&](DrawCall& d) { withDepth(d, Format::D24S8, CompareFunc::LessEqual); }));
    EXPECT_TRUE(rejected([&](DrawCall& d) { withDepth(d, Format::D24S8, CompareFunc::Greater); }));
    EXPECT_TRUE(rejected([&](DrawCall& d) { withDepth(d, Format::D16, CompareFunc::LessEqual); }));
    EXPECT_TRUE(rejected([&](DrawCall& d) { withDepth(d, Format::D32, CompareFunc::LessEqual); }));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        withDepth(d, Format::D24S8, CompareFunc::LessEqual);
        d.raster.wDepth = true;
    }));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        withDepth(d, Format::D24S8, CompareFunc::LessEqual);
        d.output.stencil = true;
    }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.output.color = makeSurface(Format::R5G6B5, kWidth, kHeight, 0); }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.raster.samples = 2; }));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
