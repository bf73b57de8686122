// The fused quad kernels against their oracle, the batch path (batches,
// PixelShading with the fast sampler, the output stage): random triangles of
// every size with texture coordinates that minify and magnify, drawn both
// ways into the same random pixels and depth, must give the same bits for
// mip-mapped (LINEAR, POINT, NONE with MAG != MIN) and plain textures, WRAP
// and CLAMP, depth keys, blends, specular, a second MODULATE / MODULATE2X
// stage and vertex fog; and within 1 of 255 of the REF device's generic
// kernels. Also which states choose them.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "fused_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

using format::Format;
using kernels::FusedFill;
using namespace fused;

struct Attributes {
    bool perspective = true;
    bool specular = false;
    bool fog = false;
    bool secondSet = false;
    bool flat = false;  // flat shading: the colours from the first vertex
};

// Random triangles, from a few pixels to far beyond the target (some with
// edge values beyond 32 bits), with
// diffuse, set 0 (and set 1) in [-1.5, 2.5] or, for some, in a smaller
// range (magnified), specular and fog factors in [-0.25, 1.25].
ScreenPrimitives quadTriangles(uint32_t seed, const Attributes& a) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-20.0f, float(kWidth) + 20.0f), far(-400.0f, 600.0f), step(-12.0f, 12.0f),
        huge(-30000.0f, 30000.0f);
    std::uniform_real_distribution<float> color(-0.25f, 1.25f), rhw(0.1f, 3.0f), z(-0.1f, 1.1f), coord(-1.5f, 2.5f),
        near(0.3f, 0.4f);
    ScreenPrimitives p;
    p.layout.diffuse = p.layout.add(4);
    if (a.specular) p.layout.specular = p.layout.add(4);
    if (a.fog) p.layout.fog = p.layout.add(1);
    for (unsigned set = 0; set < (a.secondSet ? 2u : 1u); ++set) {
        p.layout.texCoord[set] = p.layout.add(2);
        p.layout.texCoordSize[set] = 2;
    }
    for (int t = 0; t < 160; ++t) {
        // Huge: edge values beyond 32 bits inside a tile.
        const bool big = t % 11 == 0, huger = t % 23 == 0, small = t % 3 == 0, magnified = t % 5 == 0;
        const float cx = pos(rng), cy = pos(rng);
        for (int v = 0; v < 3; ++v) {
            const float x = huger ? (v == 0 ? pos(rng) : huge(rng)) : big ? far(rng) : small ? cx + step(rng) : pos(rng);
            const float y = huger ? (v == 0 ? pos(rng) : huge(rng)) : big ? far(rng) : small ? cy + step(rng) : pos(rng);
            std::vector<float> row = {x, y, z(rng), a.perspective ? rhw(rng) : 1.0f};
            for (int c = 0; c < 4; ++c) row.push_back(color(rng));
            if (a.specular) {
                for (int c = 0; c < 4; ++c) row.push_back(color(rng));
            }
            if (a.fog) row.push_back(color(rng));
            for (unsigned set = 0; set < (a.secondSet ? 2u : 1u); ++set) {
                row.push_back(magnified ? near(rng) : coord(rng));
                row.push_back(magnified ? near(rng) : coord(rng));
            }
            const uint32_t i = p.vertexCount();
            p.vertices.insert(p.vertices.end(), row.begin(), row.end());
            p.triangles.push_back(i);
        }
    }
    return p;
}

// A w x h texture with its full mip chain of random texels.
std::shared_ptr<SampledTexture> mipTexture(Format f, uint32_t w, uint32_t h, uint32_t seed, bool mips = true) {
    std::mt19937 rng(seed);
    std::vector<LevelBytes> levels;
    for (;;) {
        std::vector<uint32_t> texels(size_t(w) * h);
        for (uint32_t& texel : texels) texel = rng();
        levels.push_back(level32(w, h, texels));
        if (!mips || (w == 1 && h == 1)) break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    return makeTexture(TextureType::Texture2D, f, std::move(levels));
}

struct Sampling {
    Format format = Format::A8R8G8B8;
    MipFilter mip = MipFilter::Linear;
    TextureFilter mag = TextureFilter::Linear, min = TextureFilter::Linear;
    AddressMode address = AddressMode::Wrap;
    float lodBias = 0.0f;
    uint32_t maxMipLevel = 0;
    uint32_t width = 64, height = 32;
};

void setStage(TextureStage& s, const Sampling& t, uint32_t seed) {
    s.texture = mipTexture(t.format, t.width, t.height, seed, t.mip != MipFilter::None || t.mag != t.min);
    s.sampler.mipFilter = t.mip;
    s.sampler.magFilter = t.mag;
    s.sampler.minFilter = t.min;
    s.sampler.addressU = s.sampler.addressV = t.address;
    s.sampler.lodBias = t.lodBias;
    s.sampler.maxMipLevel = t.maxMipLevel;
}

struct Shading {
    TextureOp alphaOp = TextureOp::SelectArg1;  // of TEXTURE
    bool specular = false;
    bool fog = false;
    TextureOp second = TextureOp::Disable;  // stage 1 (TEXTURE, CURRENT)
};

DrawCall quadDraw(const Key& key, const Depth& depth, const Sampling& sampling, const Shading& shading, uint32_t seed) {
    DrawCall d = diffuseDraw(key.format, key.blend, key.src, key.dst);
    TextureStage& s0 = d.pixel.stages[0];
    setStage(s0, sampling, seed);
    s0.colorOp = TextureOp::Modulate;
    s0.colorArg[1].source = ArgSource::Texture;
    s0.colorArg[2].source = ArgSource::Diffuse;
    s0.alphaOp = shading.alphaOp;
    s0.alphaArg[1].source = ArgSource::Texture;
    s0.alphaArg[2].source = ArgSource::Diffuse;
    if (shading.second != TextureOp::Disable) {
        TextureStage& s1 = d.pixel.stages[1];
        Sampling plain;
        plain.mip = MipFilter::None;
        plain.width = plain.height = 16;
        setStage(s1, plain, seed + 7);
        s1.colorOp = shading.second;
        s1.colorArg[1].source = ArgSource::Texture;
        s1.colorArg[2].source = ArgSource::Current;
        s1.alphaOp = TextureOp::Disable;
    }
    d.pixel.specularEnable = shading.specular;
    if (shading.fog) {
        d.pixel.fog.mode = FogBlendMode::Vertex;
        d.pixel.fog.color = rgba(0x00808090u);
    }
    if (depth.test) {
        d.raster.needsDepth = true;
        d.output.depthTest = true;
        d.output.depthFunc = depth.func;
        d.output.depthWrite = depth.write;
        d.output.depthStencil = makeSurface(depth.format, kWidth, kHeight, 0);
    }
    return d;
}

// The batch path, the quad kernels and REF from the same start.
void expectQuadBitsOf(const ScreenPrimitives& primitives, const Key& key, const Depth& depth,
                      const Sampling& sampling, const Shading& shading, const Attributes& attributes, uint32_t seed) {
    DrawCall batches = quadDraw(key, depth, sampling, shading, seed + 3);
    batches.raster.flatShading = attributes.flat;
    DrawCall fused = batches, reference = batches;
    reference.pixel.genericKernels = true;
    fused.output.color = makeSurface(key.format, kWidth, kHeight, 0);
    reference.output.color = makeSurface(key.format, kWidth, kHeight, 0);
    if (depth.test) {
        fused.output.depthStencil = makeSurface(depth.format, kWidth, kHeight, 0);
        reference.output.depthStencil = makeSurface(depth.format, kWidth, kHeight, 0);
    }
    for (const DrawCall* d : {&batches, &fused, &reference}) {
        fillRandom(d->output.color, seed + 1);
        if (depth.test) fillRandom(d->output.depthStencil, seed + 2);
    }
    {
        const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, fused.raster);
        const std::optional<FusedFill> chosen = FusedFill::choose(fused, interpolation, false);
        ASSERT_TRUE(chosen.has_value());
        ASSERT_TRUE(chosen->quads());
    }
    render(primitives, batches, Path::Generic);
    render(primitives, reference, Path::Generic);
    render(primitives, fused, Path::FusedAvx2);
    expectSameSurface(batches.output.color, fused.output.color, "pixel");
    if (depth.test) expectSameSurface(batches.output.depthStencil, fused.output.depthStencil, "depth");
    expectNearReference(reference.output.color, fused.output.color, 1);
}

void expectQuadBits(const Key& key, const Depth& depth, const Sampling& sampling, const Shading& shading,
                    const Attributes& attributes, uint32_t seed) {
    expectQuadBitsOf(quadTriangles(seed, attributes), key, depth, sampling, shading, attributes, seed);
}

TEST(FusedQuads, GiveTheBatchPathsBitsForMipMappedTextures) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    Sampling linear;
    Sampling point = linear;
    point.mip = MipFilter::Point;
    point.min = TextureFilter::Point;
    Sampling magPoint = linear;
    magPoint.mag = TextureFilter::Point;
    Sampling noMip = linear;
    noMip.mip = MipFilter::None;
    noMip.min = TextureFilter::Point;
    Sampling clamped = linear;
    clamped.address = AddressMode::Clamp;
    clamped.format = Format::X8R8G8B8;
    Sampling biased = linear;
    biased.lodBias = 0.75f;
    biased.maxMipLevel = 1;
    Sampling odd = linear;
    odd.width = 24;
    odd.height = 20;
    const Sampling samplings[] = {linear, point, magPoint, noMip, clamped, biased, odd};
    uint32_t seed = 900;
    for (const Sampling& sampling : samplings) {
        for (const bool perspective : {false, true}) {
            SCOPED_TRACE(testing::Message() << "sampling " << seed << " perspective " << perspective);
            Attributes a;
            a.perspective = perspective;
            expectQuadBits(kKeys[0], kNoDepth, sampling, Shading{}, a, seed++);
        }
    }
}

TEST(FusedQuads, GiveTheBatchPathsBitsForEveryDepthAndBlendKey) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    uint32_t seed = 1000;
    for (const Depth& depth : kDepths) {
        for (const Key& key : kKeys) {
            SCOPED_TRACE(testing::Message() << "depth " << unsigned(depth.func) << " write " << depth.write
                                            << " target " << unsigned(key.format) << " blend " << unsigned(key.src)
                                            << "/" << unsigned(key.dst));
            Shading shading;
            shading.alphaOp = seed % 2 ? TextureOp::Modulate : TextureOp::SelectArg1;
            expectQuadBits(key, depth, Sampling{}, shading, Attributes{}, seed++);
        }
    }
}

TEST(FusedQuads, GiveTheBatchPathsBitsWithSpecularASecondStageAndFog) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    uint32_t seed = 1100;
    for (const TextureOp second : {TextureOp::Disable, TextureOp::Modulate, TextureOp::Modulate2x}) {
        for (const bool specular : {false, true}) {
            for (const bool fog : {false, true}) {
                for (const bool flat : {false, true}) {
                    SCOPED_TRACE(testing::Message() << "second " << unsigned(second) << " specular " << specular
                                                    << " fog " << fog << " flat " << flat);
                    Shading shading;
                    shading.second = second;
                    shading.specular = specular;
                    shading.fog = fog;
                    Attributes a;
                    a.specular = specular;
                    a.fog = fog;
                    a.secondSet = second != TextureOp::Disable;
                    a.flat = flat;
                    expectQuadBits(kKeys[0], kDepths[1], Sampling{}, shading, a, seed++);
                }
            }
        }
    }
}

// A piece's last pixels wait for the next piece's (FusedQuadCarry): they
// must be written before the later pixels of the tile over them -- in the
// same register (the next pieces' of the quad kernels) and before a piece
// the row kernels draw (a rectangle of kMinPixels or more, no mipmaps, no
// depth test) -- else the earlier colour would win.
TEST(FusedQuads, CarriedPixelsAreWrittenBeforeTheLaterPixelsOverThem) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    Attributes a;
    a.perspective = false;
    ScreenPrimitives p = quadTriangles(1, a);
    p.vertices.clear();
    p.triangles.clear();
    auto vertex = [&](float x, float y, float value) {
        const uint32_t i = p.vertexCount();
        // x, y, z, 1/w, diffuse r g b a, u, v
        p.vertices.insert(p.vertices.end(), {x, y, 0.5f, 1.0f, value, 1.0f - value, value, 1.0f, value, 0.5f});
        p.triangles.push_back(i);
    };
    // Three pixels of a small triangle in a tile, then a huge triangle over
    // some of them (the same winding), then the small one again, then a
    // large one over them that the row kernels draw.
    auto small = [&](float value) {
        vertex(10.0f, 10.0f, value);
        vertex(13.0f, 10.0f, value);
        vertex(10.0f, 12.0f, value);
    };
    small(0.2f);
    // Its long edge through the small one's pixels (set-up clips it to the
    // guard band).
    const float far = 100000.0f;
    vertex(11.0f - far, 11.0f - far, 0.9f);
    vertex(11.0f + far, 11.0f + far, 0.9f);
    vertex(11.0f - far, 11.0f + far, 0.9f);
    small(0.4f);
    vertex(0.0f, 0.0f, 0.6f);
    vertex(40.0f, 0.0f, 0.6f);
    vertex(0.0f, 40.0f, 0.6f);
    Sampling mipMapped;
    expectQuadBitsOf(p, kKeys[0], kNoDepth, mipMapped, Shading{}, a, 7);
    // Without mipmaps and depth, the row kernels draw the large one.
    Sampling plain;
    plain.mip = MipFilter::None;
    expectQuadBitsOf(p, kKeys[0], kNoDepth, plain, Shading{}, a, 8);
}

TEST(FusedQuads, AreNotChosenWhereTheStateNeedsMore) {
    if (!kernels::cpuSupports(kernels::FusedIsa::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU";
    Attributes attributes;
    attributes.secondSet = true;
    const ScreenPrimitives primitives = quadTriangles(5, attributes);
    const DrawCall base = quadDraw(kKeys[0], kDepths[1], Sampling{}, Shading{}, 9);
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, base.raster);
    ASSERT_TRUE(FusedFill::choose(base, interpolation, false).has_value());
    auto rejected = [&](auto change) {
        DrawCall d = base;
        change(d);
        const std::optional<FusedFill> f = FusedFill::choose(d, interpolation, false);
        return !f.has_value() || !f->quads();
    };
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.minFilter = TextureFilter::Anisotropic; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.addressU = AddressMode::Clamp; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].sampler.addressU = d.pixel.stages[0].sampler.addressV =
                                               AddressMode::Mirror; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].projectComponent = 2; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].colorOp = TextureOp::Add; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.stages[0].alphaOp = TextureOp::Add; }));
    EXPECT_TRUE(rejected([](DrawCall& d) { d.pixel.fog.mode = FogBlendMode::TableLinear; }));
    EXPECT_TRUE(rejected([](DrawCall& d) {
        d.pixel.stages[0].texture =
            makeTexture(TextureType::Texture2D, Format::R5G6B5, {LevelBytes{4, 4, 1, 8, 32, std::vector<uint8_t>(32)}});
    }));
    auto second = [&](DrawCall& d) {
        d.pixel.stages[1] = d.pixel.stages[0];
        d.pixel.stages[1].colorOp = TextureOp::Modulate2x;
        d.pixel.stages[1].colorArg[1].source = ArgSource::Texture;
        d.pixel.stages[1].colorArg[2].source = ArgSource::Current;
        d.pixel.stages[1].alphaOp = TextureOp::Disable;
    };
    EXPECT_FALSE(rejected(second));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        second(d);
        d.pixel.stages[1].colorArg[2].source = ArgSource::Diffuse;
    }));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        second(d);
        d.pixel.stages[1].alphaOp = TextureOp::SelectArg1;
    }));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        second(d);
        d.pixel.stages[2] = d.pixel.stages[1];
    }));
    EXPECT_TRUE(rejected([&](DrawCall& d) {
        second(d);
        d.pixel.stages[1].texture = nullptr;
    }));
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
