// Batch interpolation built with -mavx2 (chosen at run time by
// interpolateBatch): the source of the SSE2 build, one register per eight
// lanes instead of two, the same bits.
#include "pipeline/raster/batch_interpolator_impl.h"

namespace d3d8cpu::pipeline::raster {

void interpolateBatchAvx2(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                          const RasterState& state, PixelBatch& batch, SampleBatch& samples) {
    interpolate(primitive, planes, layout, state, batch, samples);
}

}  // namespace d3d8cpu::pipeline::raster
