// Batch interpolation for the SSE2 baseline, and the choice between it and
// the AVX2 build (the same bits) by what the CPU supports.
#include "pipeline/raster/batch_interpolator.h"

#include "pipeline/raster/batch_interpolator_impl.h"

namespace d3d8cpu::pipeline::raster {

void interpolateBatchSse2(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                          const RasterState& state, PixelBatch& batch, SampleBatch& samples) {
    interpolate(primitive, planes, layout, state, batch, samples);
}

void interpolateBatch(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                      const RasterState& state, PixelBatch& batch, SampleBatch& samples) {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) {
        interpolateBatchAvx2(primitive, planes, layout, state, batch, samples);
    } else {
        interpolateBatchSse2(primitive, planes, layout, state, batch, samples);
    }
}

}  // namespace d3d8cpu::pipeline::raster
