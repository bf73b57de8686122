// The generic pixel stages behind a tile rasteriser: each batch is shaded,
// then goes through the output stage. The renderer's sink, and the one the
// fused kernels' tests and micro-benchmarks compare against.
#pragma once

#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/raster/tile_rasterizer.h"

namespace d3d8cpu::pipeline {

struct PixelStages {
    const PixelShading* shading;
    const output::OutputStage* output;
};

inline void shadeAndOutput(void* context, PixelBatch& batch, SampleBatch& samples) {
    const PixelStages& stages = *static_cast<const PixelStages*>(context);
    stages.shading->shade(batch);
    stages.output->process(batch, samples);
}

// The sink reads stages for as long as the rasteriser renders.
inline raster::BatchSink pixelStagesSink(PixelStages& stages) { return raster::BatchSink{&shadeAndOutput, &stages}; }

}  // namespace d3d8cpu::pipeline
