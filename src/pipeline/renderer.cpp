// One draw, as in the pipeline diagram: geometry, set-up, binning, then each
// tile's primitives in submission order through rasterisation, pixel shading
// and the output stage.
#include "pipeline/renderer.h"

#include "pipeline/geometry.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/coordinate_wrap.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/raster/setup.h"
#include "pipeline/raster/tile_rasterizer.h"

namespace d3d8cpu::pipeline {
namespace {

struct PixelStages {
    const PixelShading* shading;
    const output::OutputStage* output;
};

void shadeAndOutput(void* context, PixelBatch& batch, SampleBatch& samples) {
    const PixelStages& stages = *static_cast<const PixelStages*>(context);
    stages.shading->shade(batch);
    stages.output->process(batch, samples);
}

}  // namespace

void Renderer::draw(const DrawCall& draw) {
    const OutputState& target = draw.output;
    if (!target.color || draw.raster.scissor.empty()) return;

    processGeometry(draw, m_primitives);  // vertex and primitive stages
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(m_primitives.layout, draw.raster);
    m_setup.clear();
    const PixelState* wrap = hasCoordinateWrap(draw.pixel) ? &draw.pixel : nullptr;  // D3DRS_WRAPn
    raster::setupPrimitives(m_primitives, draw.raster, interpolation, m_setup, wrap);
    if (m_setup.primitives.empty()) return;
    m_bins.build(m_setup, target.color.width, target.color.height, draw.raster.samples);

    const PixelShading shading(draw.pixel);  // kernels chosen once per draw
    const output::OutputStage output(target, m_reference);
    PixelStages stages{&shading, &output};
    raster::TileRasterizer tiles(m_setup, interpolation, draw.raster, raster::BatchSink{&shadeAndOutput, &stages});
    raster::fillBatchDefaults(m_primitives.layout, draw.raster.pointSprite, tiles.batch());
    const auto fused = kernels::FusedFill::choose(draw, interpolation, m_reference);  // none: the batch path
    if (fused) tiles.setFusedFill(&*fused);
    for (uint32_t tile = 0; tile < m_bins.tileCount(); ++tile) {
        const auto primitives = m_bins.primitives(tile);
        if (!primitives.empty()) tiles.renderTile(m_bins.tileRect(tile), primitives);
    }

    target.color.memory->markChanged();
    if (target.depthStencil) target.depthStencil.memory->markChanged();
}

}  // namespace d3d8cpu::pipeline
