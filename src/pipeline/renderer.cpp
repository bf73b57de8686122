// One draw, as in the pipeline diagram: geometry, set-up, binning, then each
// tile's primitives in submission order through rasterisation, pixel shading
// and the output stage, the tiles shared out among the worker threads.
#include "pipeline/renderer.h"

#include <atomic>
#include <optional>
#include <span>

#include "pipeline/geometry.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/coordinate_wrap.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/raster/setup.h"
#include "pipeline/raster/tile_rasterizer.h"

namespace d3d8cpu::pipeline {
namespace {

// Draws whose primitives' bounds cover at most this many pixels in all render
// on the calling thread: waking the workers (a few microseconds) costs more
// than such tiles take (the small_draws scene, whose 8x8 quads straddle tile
// corners now and then).
constexpr int64_t kInlinePixels = 2 * int64_t(raster::kTileSize) * raster::kTileSize;

int64_t boundsArea(const raster::SetupBuffer& setup, int64_t limit) {
    int64_t area = 0;
    for (const raster::PrimitiveSetup& p : setup.primitives) {
        area += int64_t(p.bounds.right - p.bounds.left) * (p.bounds.bottom - p.bounds.top);
        if (area > limit) break;
    }
    return area;
}

struct PixelStages {
    const PixelShading* shading;
    const output::OutputStage* output;
};

void shadeAndOutput(void* context, PixelBatch& batch, SampleBatch& samples) {
    const PixelStages& stages = *static_cast<const PixelStages*>(context);
    stages.shading->shade(batch);
    stages.output->process(batch, samples);
}

// What every thread rendering the draw's tiles reads; nothing in it changes
// while the tiles render.
struct TileWork {
    const raster::SetupBuffer& setup;
    const raster::DrawInterpolation& interpolation;
    const raster::Bins& bins;
    std::span<const uint32_t> tiles;
    const DrawCall& draw;
    const VertexLayout& layout;
    PixelStages stages;
    const kernels::FusedFill* fused;  // null: every primitive through the batch path
    std::atomic<size_t> next{0};

    // Renders tiles until none is left; each thread has its own rasteriser
    // (all the mutable state of a tile), so a tile is one thread's at a time.
    void operator()(unsigned) {
        raster::TileRasterizer rasterizer(setup, interpolation, draw.raster,
                                          raster::BatchSink{&shadeAndOutput, &stages});
        raster::fillBatchDefaults(layout, draw.raster.pointSprite, rasterizer.batch());
        if (fused) rasterizer.setFusedFill(fused);
        for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < tiles.size();) {
            const uint32_t tile = tiles[i];
            rasterizer.renderTile(bins.tileRect(tile), bins.primitives(tile));
        }
    }
};

}  // namespace

Renderer::Renderer(const RendererOptions& options) : m_reference(options.reference) {
    const unsigned threads = options.reference ? 1 : options.threads;
    if (threads > 1) m_pool = std::make_unique<core::WorkerPool>(threads);
}

DrawOutcome Renderer::draw(const DrawCall& draw) {
    const OutputState& target = draw.output;
    if (!target.color || draw.raster.scissor.empty()) return {};

    processGeometry(draw, m_primitives, m_geometry);  // vertex and primitive stages
    const DrawOutcome outcome{m_primitives.clipCodes, m_primitives.clipUnion, m_primitives.clipIntersection};
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(m_primitives.layout, draw.raster);
    m_setup.clear();
    const PixelState* wrap = hasCoordinateWrap(draw.pixel) ? &draw.pixel : nullptr;  // D3DRS_WRAPn
    raster::setupPrimitives(m_primitives, draw.raster, interpolation, m_setup, wrap);
    if (m_setup.primitives.empty()) return outcome;
    m_bins.build(m_setup, target.color.width, target.color.height, draw.raster.samples);

    const PixelShading shading(draw.pixel);  // kernels chosen once per draw, shared read-only
    const output::OutputStage output(target, m_reference);
    const auto fused = kernels::FusedFill::choose(draw, interpolation, m_reference);  // none: the batch path
    TileWork work{m_setup, interpolation, m_bins, m_bins.activeTiles(), draw, m_primitives.layout, {&shading, &output},
                  fused ? &*fused : nullptr};
    if (m_pool && m_bins.activeTiles().size() > 1 && boundsArea(m_setup, kInlinePixels) > kInlinePixels) {
        m_pool->run(work);
    } else {
        work(0);
    }

    target.color.memory->markChanged();
    if (target.depthStencil) target.depthStencil.memory->markChanged();
    return outcome;
}

}  // namespace d3d8cpu::pipeline
