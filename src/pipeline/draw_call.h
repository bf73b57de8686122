// A draw call frozen for the pipeline: everything it needs, in the pipeline's
// own terms (no COM, no D3D enums), valid after the API call returns. Each
// stage owns the part of the state it reads, declared in its own folder.
#pragma once

#include "pipeline/output/output_state.h"
#include "pipeline/pixel/pixel_state.h"
#include "pipeline/primitive/primitive_state.h"
#include "pipeline/raster/raster_state.h"
#include "pipeline/vertex/vertex_state.h"

namespace d3d8cpu::pipeline {

// Which frozen contents a draw's state groups hold. The device numbers what it
// freezes: equal non-zero versions mean equal contents, so the renderer keeps
// what it built from a group (TnlSetup, PixelShading, OutputStage, the fused
// fill) while the version stays. 0 (a draw built by hand): built every time.
struct StateVersions {
    uint64_t geometry = 0;  // input.layout, vertex, primitive
    uint64_t pixel = 0;     // pixel, its textures included
    uint64_t output = 0;    // output (its targets included) and raster
};

struct DrawCall {
    GeometryInput input;        // vertex/: streams, declaration, indices, primitive type and ranges
    VertexState vertex;         // vertex/: transforms, lighting, fog, texture coordinates, point size
    PrimitiveState primitive;   // primitive/: clipping, culling, fill mode, viewport
    RasterState raster;         // raster/: scissor, shading and point rules, samples, depth source
    PixelState pixel;           // pixel/: shading mode, texture stages and samplers, fog blending
    OutputState output;         // output/: render targets, alpha test, depth, stencil, blending
    StateVersions versions;
};

}  // namespace d3d8cpu::pipeline
