// Rasterisation of one screen tile: the pixels of each binned primitive in
// submission order, as 2x2 quads packed four to a PixelBatch (quads of one
// primitive only), interpolated and handed to a sink (pixel shading and
// output). One TileRasterizer per worker: it owns all the mutable state a
// tile needs, and tiles share nothing mutable.
#pragma once

#include <cstdint>
#include <span>

#include "pipeline/kernels/fused_fill_kernel.h"
#include "pipeline/output/sample_batch.h"
#include "pipeline/pixel/pixel_batch.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::kernels {
class FusedFill;
}

namespace d3d8cpu::pipeline::raster {

// Called once per batch (16 lanes); lanes without coverage are helper pixels
// for the quads' derivatives and must not be written.
struct BatchSink {
    void (*consume)(void* context, PixelBatch& batch, SampleBatch& samples);
    void* context;
};

class TileRasterizer {
public:
    TileRasterizer(const SetupBuffer& setup, const DrawInterpolation& interpolation, const RasterState& state,
                   BatchSink sink);

    // The batch whose attribute defaults (fillBatchDefaults) persist between batches.
    PixelBatch& batch() { return m_batch; }

    // Triangles go to `fused` (the draw's fused fill, shared read-only by
    // every worker) instead of the batches, unless it declines one (small
    // ones); null: the batch path.
    void setFusedFill(const kernels::FusedFill* fused);
    // fillBatchDefaults(layout, pointSprites, batch()) before the first
    // primitive that takes the batch path, not at all when the fused fill
    // takes every one (`layout` must outlive the rendering).
    void deferBatchDefaults(const VertexLayout& layout, bool pointSprites) {
        m_defaultsLayout = &layout;
        m_defaultsPointSprites = pointSprites;
    }

    void renderTile(const PixelRect& tile, std::span<const uint32_t> primitives);

private:
    template <class Coverage>
    void quads(const PixelRect& r, const Coverage& coverage);
    void triangle(const PrimitiveSetup& p, const PixelRect& r);
    // One sample per pixel: edge values stepped along each row of groups,
    // quads appended from the lane mask.
    void triangleSingleSample(const PrimitiveSetup& p, const PixelRect& r);
    void rectangle(const PrimitiveSetup& p, const PixelRect& r);
    void line(const PrimitiveSetup& p, const PixelRect& r);

    // Appends quad (qx, qy) (even coordinates) with per-sample lane masks
    // (4 bits each); flushes when the batch is full.
    void addQuad(int32_t qx, int32_t qy, const uint32_t* sampleBits);
    void addQuadSingleSample(int32_t qx, int32_t qy, uint32_t bits);
    void flush();

    const SetupBuffer& m_setup;
    const DrawInterpolation& m_interpolation;
    const RasterState& m_state;
    BatchSink m_sink;
    const kernels::FusedFill* m_fused = nullptr;
    // The quad kernels' pixels carried between the pieces of a tile
    // (FusedFill::triangle); empty whenever renderTile returns.
    kernels::FusedQuadCarry m_carry{};
    const VertexLayout* m_defaultsLayout = nullptr;  // batch defaults still to fill
    bool m_defaultsPointSprites = false;

    const PrimitiveSetup* m_primitive = nullptr;
    const InterpolationLayout* m_layout = nullptr;
    unsigned m_quads = 0;
    PixelBatch m_batch;
    SampleBatch m_samples;
};

}  // namespace d3d8cpu::pipeline::raster
