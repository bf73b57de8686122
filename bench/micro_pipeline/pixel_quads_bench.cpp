// Micro-benchmarks of the fused quad kernels against the batch path on the
// textured scenes' kind of work: a 512x384 grid of small triangles (two per
// 6x6-pixel cell, perspective planes) textured with MODULATE of a trilinear
// 256x256 A8R8G8B8 texture with its mip chain, depth LESSEQUAL with writes
// into D24S8, X8R8G8B8 target; pixels per second of CPU time.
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

constexpr int32_t kWidth = 512, kHeight = 384, kCell = 6;

std::shared_ptr<SampledTexture> mipTexture() {
    auto t = std::make_shared<SampledTexture>();
    t->type = TextureType::Texture2D;
    t->format = format::findFormat(format::Format::A8R8G8B8);
    uint32_t state = 7;
    for (uint32_t size = 256; size >= 1; size /= 2) {
        auto memory = core::ResourceMemory::allocate(size * size * 4);
        for (uint32_t i = 0; i < size * size; ++i) {
            state = state * 1103515245u + 12345u;
            std::memcpy(memory->data() + 4 * i, &state, 4);
        }
        TextureLevel level;
        level.memory = memory;
        level.pitch = size * 4;
        level.slicePitch = size * size * 4;
        level.width = level.height = size;
        t->levels.push_back(level);
    }
    t->levelCount = uint32_t(t->levels.size());
    return t;
}

RenderTargetView surface(format::Format f) {
    RenderTargetView v;
    v.format = format::findFormat(f);
    v.width = kWidth;
    v.height = kHeight;
    v.pitch = kWidth * 4;
    v.samplePitch = size_t(v.pitch) * kHeight;
    v.memory = core::ResourceMemory::allocate(v.samplePitch);
    return v;
}

void quadsBench(benchmark::State& st, bool fusedPath) {
    ScreenPrimitives p;
    p.layout.diffuse = p.layout.add(4);
    p.layout.texCoord[0] = p.layout.add(2);
    p.layout.texCoordSize[0] = 2;
    // Grid vertices; rhw and uv vary so that the level of detail moves
    // between levels 1 and 2 across the grid.
    const int32_t columns = kWidth / kCell + 1, rows = kHeight / kCell + 1;
    for (int32_t j = 0; j < rows; ++j) {
        for (int32_t i = 0; i < columns; ++i) {
            const float rhw = 0.5f + 0.5f * float(j) / float(rows);
            const float u = float(i) * 0.04f, v = float(j) * 0.04f;
            const float row[10] = {float(i * kCell), float(j * kCell), 0.5f, rhw, 0.9f, 0.8f, 0.7f, 1.0f,
                                   u * rhw, v * rhw};
            p.vertices.insert(p.vertices.end(), row, row + 10);
        }
    }
    for (int32_t j = 0; j + 1 < rows; ++j) {
        for (int32_t i = 0; i + 1 < columns; ++i) {
            const uint32_t a = uint32_t(j * columns + i), b = a + 1, c = a + uint32_t(columns), d = c + 1;
            p.triangles.insert(p.triangles.end(), {a, b, d, a, d, c});
        }
    }

    DrawCall d;
    d.raster.scissor = PixelRect{0, 0, kWidth, kHeight};
    d.raster.needsDepth = true;
    TextureStage& s = d.pixel.stages[0];
    s.texture = mipTexture();
    s.colorOp = TextureOp::Modulate;
    s.colorArg[1].source = ArgSource::Texture;
    s.colorArg[2].source = ArgSource::Diffuse;
    s.alphaOp = TextureOp::SelectArg1;
    s.alphaArg[1].source = ArgSource::Texture;
    s.sampler.magFilter = s.sampler.minFilter = TextureFilter::Linear;
    s.sampler.mipFilter = MipFilter::Linear;
    d.output.color = surface(format::Format::X8R8G8B8);
    d.output.depthStencil = surface(format::Format::D24S8);
    d.output.depthTest = true;
    d.output.depthWrite = true;
    d.output.depthFunc = CompareFunc::LessEqual;

    const raster::DrawInterpolation interpolation = raster::makeInterpolation(p.layout, d.raster);
    raster::SetupBuffer setup;
    raster::setupPrimitives(p, d.raster, interpolation, setup);
    raster::Bins bins;
    bins.build(setup, kWidth, kHeight, 1);
    const PixelShading shading(d.pixel);
    const output::OutputStage output(d.output, false);
    PixelStages stages{&shading, &output};
    raster::TileRasterizer tiles(setup, interpolation, d.raster, pixelStagesSink(stages));
    raster::fillBatchDefaults(p.layout, false, tiles.batch());
    std::optional<kernels::FusedFill> fused;
    if (fusedPath) {
        fused = kernels::FusedFill::choose(d, interpolation, false);
        if (!fused || !fused->quads()) {
            st.SkipWithError("quad kernels not available on this CPU");
            return;
        }
        tiles.setFusedFill(&*fused);
    }
    const uint32_t clearDepth = 0xFFFFFF00u;
    for (auto _ : st) {
        // Depth back to 1 each time (LESSEQUAL passes everywhere).
        st.PauseTiming();
        uint32_t* depth = reinterpret_cast<uint32_t*>(d.output.depthStencil.bits());
        for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i) depth[i] = clearDepth;
        st.ResumeTiming();
        for (uint32_t t = 0; t < bins.tileCount(); ++t) tiles.renderTile(bins.tileRect(t), bins.primitives(t));
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(int64_t(st.iterations()) * kWidth * kHeight);
}

void BM_TexturedQuadsFusedAvx2(benchmark::State& st) { quadsBench(st, true); }
void BM_TexturedQuadsBatches(benchmark::State& st) { quadsBench(st, false); }
BENCHMARK(BM_TexturedQuadsFusedAvx2);
BENCHMARK(BM_TexturedQuadsBatches);

}  // namespace
}  // namespace d3d8cpu::pipeline
