// Helpers for the fused-kernel tests: random triangles, a target of random
// pixels, rendering a draw through the batch path (the oracle) or a fused
// kernel build, and bit-for-bit comparison of two surfaces.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

#include "output_test_support.h"
#include "pixel_test_support.h"
#include "pipeline/draw_call.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/pixel_stages.h"
#include "raster_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace fused {

using format::Format;
using kernels::FusedFill;

inline constexpr int32_t kWidth = 150, kHeight = 133;  // partial tiles at the right and bottom

inline DrawCall diffuseDraw(Format color, bool blend, BlendFactor src, BlendFactor dst) {
    DrawCall d;
    d.raster = rasterState(kWidth, kHeight);
    d.raster.needsDepth = false;
    TextureStage& s = d.pixel.stages[0];
    s.colorOp = TextureOp::SelectArg1;
    s.colorArg[1].source = ArgSource::Diffuse;
    s.alphaOp = TextureOp::SelectArg1;
    s.alphaArg[1].source = ArgSource::Diffuse;
    d.output.color = makeSurface(color, kWidth, kHeight, 0);
    d.output.blend = blend;
    d.output.srcBlend = src;
    d.output.destBlend = dst;
    return d;
}

// Random triangles: most inside the target, some far beyond it, some thin;
// with `uv`, texture coordinates of set 0 in [-1.5, 2.5].
inline ScreenPrimitives randomTriangles(uint32_t seed, bool perspective, bool withDiffuse, bool uv = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-20.0f, float(kWidth) + 20.0f), far(-400.0f, 600.0f);
    std::uniform_real_distribution<float> color(-0.25f, 1.25f), rhw(0.1f, 3.0f), z(-0.1f, 1.1f), coord(-1.5f, 2.5f);
    ScreenPrimitives p;
    if (withDiffuse) p.layout.diffuse = p.layout.add(4);
    if (uv) {
        p.layout.texCoord[0] = p.layout.add(2);
        p.layout.texCoordSize[0] = 2;
    }
    for (int t = 0; t < 60; ++t) {
        for (int v = 0; v < 3; ++v) {
            const bool big = t % 7 == 0;
            std::vector<float> row = {big ? far(rng) : pos(rng), big ? far(rng) : pos(rng), z(rng),
                                      perspective ? rhw(rng) : 1.0f};
            if (withDiffuse) {
                for (int c = 0; c < 4; ++c) row.push_back(color(rng));
            }
            if (uv) {
                row.push_back(coord(rng));
                row.push_back(coord(rng));
            }
            const uint32_t i = p.vertexCount();
            p.vertices.insert(p.vertices.end(), row.begin(), row.end());
            p.triangles.push_back(i);
        }
    }
    return p;
}

inline void fillRandom(const RenderTargetView& v, uint32_t seed) {
    std::mt19937 rng(seed);
    for (int32_t y = 0; y < kHeight; ++y) {
        for (int32_t x = 0; x < kWidth; ++x) {
            const uint32_t raw = rng();
            std::memcpy(v.bits() + size_t(y) * v.pitch + size_t(x) * 4, &raw, 4);
        }
    }
}

enum class Path { Generic, FusedSse2, FusedAvx2, FusedAvx512 };

// `chosen`: a fused fill chosen earlier for this draw, used as it is.
inline void render(const ScreenPrimitives& primitives, const DrawCall& draw, Path path,
                   const FusedFill* chosen = nullptr) {
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, draw.raster);
    raster::SetupBuffer setup;
    raster::setupPrimitives(primitives, draw.raster, interpolation, setup);
    raster::Bins bins;
    bins.build(setup, uint32_t(kWidth), uint32_t(kHeight), 1);

    const PixelShading shading(draw.pixel);
    const output::OutputStage output(draw.output, true);
    PixelStages stages{&shading, &output};
    raster::TileRasterizer tiles(setup, interpolation, draw.raster, pixelStagesSink(stages));
    raster::fillBatchDefaults(primitives.layout, false, tiles.batch());
    std::optional<FusedFill> fused;
    if (chosen) {
        tiles.setFusedFill(chosen);
    } else if (path != Path::Generic) {
        fused = FusedFill::choose(draw, interpolation, false);
        ASSERT_TRUE(fused.has_value());
        const kernels::FusedIsa isa = path == Path::FusedSse2   ? kernels::FusedIsa::Sse2
                                      : path == Path::FusedAvx2 ? kernels::FusedIsa::Avx2
                                                                : kernels::FusedIsa::Avx512;
        ASSERT_TRUE(fused->useIsa(isa));
        tiles.setFusedFill(&*fused);
    }
    for (uint32_t t = 0; t < bins.tileCount(); ++t) {
        if (!bins.primitives(t).empty()) tiles.renderTile(bins.tileRect(t), bins.primitives(t));
    }
}

// The fused builds this CPU runs (SSE2 always).
inline std::vector<Path> supportedPaths() {
    std::vector<Path> paths = {Path::FusedSse2};
    if (kernels::cpuSupports(kernels::FusedIsa::Avx2)) paths.push_back(Path::FusedAvx2);
    if (kernels::cpuSupports(kernels::FusedIsa::Avx512)) paths.push_back(Path::FusedAvx512);
    return paths;
}

struct Key {
    Format format;
    bool blend;
    BlendFactor src, dst;
};

inline const Key kKeys[] = {
    {Format::X8R8G8B8, false, BlendFactor::One, BlendFactor::Zero},
    {Format::A8R8G8B8, false, BlendFactor::One, BlendFactor::Zero},
    {Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::InvSrcAlpha},
    {Format::A8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::InvSrcAlpha},
    {Format::X8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::One},
    {Format::A8R8G8B8, true, BlendFactor::SrcAlpha, BlendFactor::One},
    {Format::X8R8G8B8, true, BlendFactor::One, BlendFactor::One},
    {Format::A8R8G8B8, true, BlendFactor::One, BlendFactor::One},
};

struct Depth {
    bool test;
    CompareFunc func;
    bool write;
    Format format;
};

inline const Depth kNoDepth{false, CompareFunc::Always, false, Format::D24S8};
inline const Depth kDepths[] = {
    {true, CompareFunc::Less, true, Format::D24S8},
    {true, CompareFunc::LessEqual, true, Format::D24X8},
    {true, CompareFunc::Less, false, Format::D24S8},
    {true, CompareFunc::LessEqual, false, Format::D24X4S4},
};

inline void expectSameSurface(const RenderTargetView& generic, const RenderTargetView& fused, const char* what) {
    int mismatches = 0;
    for (int32_t y = 0; y < kHeight && mismatches < 5; ++y) {
        for (int32_t x = 0; x < kWidth && mismatches < 5; ++x) {
            const uint32_t a = pixelOf(generic, uint32_t(x), uint32_t(y));
            const uint32_t b = pixelOf(fused, uint32_t(x), uint32_t(y));
            if (a != b) {
                ++mismatches;
                ADD_FAILURE() << what << " " << x << "," << y << std::hex << ": generic 0x" << a << ", fused 0x" << b;
            }
        }
    }
}

// REF against a fast path: every channel within tolerance (of 255); the
// first five pixels further apart are reported.
inline void expectNearReference(const RenderTargetView& reference, const RenderTargetView& fused, int tolerance) {
    int far = 0;
    for (int32_t y = 0; y < kHeight; ++y) {
        for (int32_t x = 0; x < kWidth; ++x) {
            const uint32_t a = pixelOf(reference, uint32_t(x), uint32_t(y));
            const uint32_t b = pixelOf(fused, uint32_t(x), uint32_t(y));
            if (!channelsNear(a, b, tolerance) && far++ < 5) {
                ADD_FAILURE() << "REF " << x << "," << y << std::hex << ": 0x" << a << ", fused 0x" << b;
            }
        }
    }
}

}  // namespace fused
}  // namespace d3d8cpu::pipeline::test
