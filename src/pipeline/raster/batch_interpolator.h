// Fills a batch's interpolated values from a primitive's planes: depth at
// every sample, then the attributes at the pixel centres (perspective-correct:
// a/w and 1/w are linear on the screen, a is their quotient).
#pragma once

#include "pipeline/output/sample_batch.h"
#include "pipeline/pixel/pixel_batch.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::raster {

// Reads the lanes' x and y from `batch`. Runs the AVX2 build where the CPU
// has AVX2, else the SSE2 one; both give the same bits.
void interpolateBatch(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                      const RasterState& state, PixelBatch& batch, SampleBatch& samples);

// The two builds, for tests (the AVX2 one only where the CPU has AVX2).
void interpolateBatchSse2(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                          const RasterState& state, PixelBatch& batch, SampleBatch& samples);
void interpolateBatchAvx2(const PrimitiveSetup& primitive, const Plane* planes, const InterpolationLayout& layout,
                          const RasterState& state, PixelBatch& batch, SampleBatch& samples);

}  // namespace d3d8cpu::pipeline::raster
