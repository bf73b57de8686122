// Micro-benchmarks of whole fill paths below the API: a full-screen Gouraud
// quad (two triangles) into a 1024x768 X8R8G8B8 target, opaque and with
// SRCALPHA/INVSRCALPHA, through the fused colour fill (SSE2, AVX2, AVX-512), the
// batch path with the output fast path, and the generic path (the REF
// device's), in pixels per second; and the same quad textured (MODULATE of a
// bilinear 64x64 A8R8G8B8 texture, SRCALPHA/ONE as in `particles`) through
// the fused textured fill (AVX2) and the batch path.
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <optional>

#include "core/resource_memory.h"
#include "format/format_info.h"
#include "pipeline/draw_call.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/pixel_stages.h"
#include "pipeline/raster/bins.h"
#include "pipeline/raster/setup.h"
#include "pipeline/raster/tile_rasterizer.h"

namespace d3d8cpu::pipeline {
namespace {

constexpr int32_t kWidth = 1024, kHeight = 768;

enum class FillPath { Generic, Batches, FusedSse2, FusedAvx2, FusedAvx512 };

std::shared_ptr<SampledTexture> noiseTexture() {
    constexpr uint32_t kSize = 64;
    auto memory = core::ResourceMemory::allocate(kSize * kSize * 4);
    uint32_t state = 7;
    for (uint32_t i = 0; i < kSize * kSize; ++i) {
        state = state * 1103515245u + 12345u;
        std::memcpy(memory->data() + 4 * i, &state, 4);
    }
    auto t = std::make_shared<SampledTexture>();
    t->type = TextureType::Texture2D;
    t->format = format::findFormat(format::Format::A8R8G8B8);
    t->levelCount = 1;
    TextureLevel level;
    level.memory = memory;
    level.pitch = kSize * 4;
    level.slicePitch = kSize * kSize * 4;
    level.width = level.height = kSize;
    t->levels.push_back(level);
    return t;
}

void fillBench(benchmark::State& st, FillPath path, bool blend, bool textured = false) {
    ScreenPrimitives p;
    p.layout.diffuse = p.layout.add(4);
    p.layout.texCoord[0] = p.layout.add(2);
    p.layout.texCoordSize[0] = 2;
    const float a = blend ? 0.5f : 1.0f;
    const float rows[4][10] = {{0, 0, 0.5f, 1, 1, 0, 0, a, 0, 0}, {1024, 0, 0.5f, 1, 0, 1, 0, a, 16, 0},
                               {1024, 768, 0.5f, 1, 0, 0, 1, a, 16, 12}, {0, 768, 0.5f, 1, 1, 1, 1, a, 0, 12}};
    for (const auto& r : rows) p.vertices.insert(p.vertices.end(), r, r + 10);
    p.triangles = {0, 1, 2, 0, 2, 3};

    DrawCall d;
    d.raster.scissor = PixelRect{0, 0, kWidth, kHeight};
    d.raster.needsDepth = false;
    TextureStage& s = d.pixel.stages[0];
    s.colorOp = TextureOp::SelectArg1;
    s.colorArg[1].source = ArgSource::Diffuse;
    s.alphaOp = TextureOp::SelectArg1;
    s.alphaArg[1].source = ArgSource::Diffuse;
    RenderTargetView& v = d.output.color;
    v.format = format::findFormat(format::Format::X8R8G8B8);
    v.width = kWidth;
    v.height = kHeight;
    v.pitch = kWidth * 4;
    v.samplePitch = size_t(v.pitch) * kHeight;
    v.memory = core::ResourceMemory::allocate(v.samplePitch);
    d.output.blend = blend;
    d.output.srcBlend = BlendFactor::SrcAlpha;
    d.output.destBlend = textured ? BlendFactor::One : BlendFactor::InvSrcAlpha;
    d.pixel.genericKernels = path == FillPath::Generic;
    if (textured) {
        s.texture = noiseTexture();
        s.colorOp = s.alphaOp = TextureOp::Modulate;
        s.colorArg[1].source = s.alphaArg[1].source = ArgSource::Texture;
        s.colorArg[2].source = s.alphaArg[2].source = ArgSource::Diffuse;
        s.sampler.magFilter = s.sampler.minFilter = TextureFilter::Linear;
    }

    const raster::DrawInterpolation interpolation = raster::makeInterpolation(p.layout, d.raster);
    raster::SetupBuffer setup;
    raster::setupPrimitives(p, d.raster, interpolation, setup);
    raster::Bins bins;
    bins.build(setup, kWidth, kHeight, 1);
    const PixelShading shading(d.pixel);
    const output::OutputStage output(d.output, path == FillPath::Generic);
    PixelStages stages{&shading, &output};
    raster::TileRasterizer tiles(setup, interpolation, d.raster, pixelStagesSink(stages));
    raster::fillBatchDefaults(p.layout, false, tiles.batch());
    std::optional<kernels::FusedFill> fused;
    if (path != FillPath::Generic && path != FillPath::Batches) {
        fused = kernels::FusedFill::choose(d, interpolation, false);
        const kernels::FusedIsa isa = path == FillPath::FusedSse2   ? kernels::FusedIsa::Sse2
                                      : path == FillPath::FusedAvx2 ? kernels::FusedIsa::Avx2
                                                                    : kernels::FusedIsa::Avx512;
        if (!fused || !fused->useIsa(isa)) {
            st.SkipWithError("kernel not available on this CPU");
            return;
        }
        tiles.setFusedFill(&*fused);
    }
    for (auto _ : st) {
        for (uint32_t t = 0; t < bins.tileCount(); ++t) tiles.renderTile(bins.tileRect(t), bins.primitives(t));
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(int64_t(st.iterations()) * kWidth * kHeight);
}

void BM_FillFusedAvx512(benchmark::State& st) { fillBench(st, FillPath::FusedAvx512, false); }
void BM_FillFusedAvx2(benchmark::State& st) { fillBench(st, FillPath::FusedAvx2, false); }
void BM_FillFusedSse2(benchmark::State& st) { fillBench(st, FillPath::FusedSse2, false); }
void BM_FillBatches(benchmark::State& st) { fillBench(st, FillPath::Batches, false); }
void BM_FillGeneric(benchmark::State& st) { fillBench(st, FillPath::Generic, false); }
void BM_FillTexturedFusedAvx2(benchmark::State& st) { fillBench(st, FillPath::FusedAvx2, true, true); }
void BM_FillTexturedBatches(benchmark::State& st) { fillBench(st, FillPath::Batches, true, true); }
void BM_FillBlendFusedAvx512(benchmark::State& st) { fillBench(st, FillPath::FusedAvx512, true); }
void BM_FillBlendFusedAvx2(benchmark::State& st) { fillBench(st, FillPath::FusedAvx2, true); }
void BM_FillBlendFusedSse2(benchmark::State& st) { fillBench(st, FillPath::FusedSse2, true); }
void BM_FillBlendBatches(benchmark::State& st) { fillBench(st, FillPath::Batches, true); }
void BM_FillBlendGeneric(benchmark::State& st) { fillBench(st, FillPath::Generic, true); }
BENCHMARK(BM_FillFusedAvx512);
BENCHMARK(BM_FillFusedAvx2);
BENCHMARK(BM_FillFusedSse2);
BENCHMARK(BM_FillBatches);
BENCHMARK(BM_FillGeneric);
BENCHMARK(BM_FillBlendFusedAvx512);
BENCHMARK(BM_FillBlendFusedAvx2);
BENCHMARK(BM_FillBlendFusedSse2);
BENCHMARK(BM_FillBlendBatches);
BENCHMARK(BM_FillBlendGeneric);
BENCHMARK(BM_FillTexturedFusedAvx2);
BENCHMARK(BM_FillTexturedBatches);

}  // namespace
}  // namespace d3d8cpu::pipeline
