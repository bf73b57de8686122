// The geometry half of the pipeline: a frozen draw's vertices to screen-space
// primitives ready for set-up (see screen_primitives.h).
#pragma once

#include <cstdint>
#include <vector>

#include "core/worker_pool.h"
#include "pipeline/draw_call.h"
#include "pipeline/screen_primitives.h"
#include "pipeline/vertex/clip_space_vertices.h"
#include "pipeline/vertex/tnl_setup.h"

namespace d3d8cpu::pipeline {

// Working memory of processGeometry, kept by a caller that draws often so
// that its buffers are allocated once (one per thread).
struct GeometryScratch {
    ClipSpaceVertices vertices;
    std::vector<uint32_t> sequence;
    TnlSetupCache tnl;  // kept while the draws' geometry state is the same
};

// Fetches the referenced vertex range once, transforms and lights it, then
// assembles, clips, culls and projects the primitives into `out` (cleared
// first). Never reads outside the draw's streams and indices.
// With `pool`, big draws have their vertices transformed and projected in
// parts, one per participant (the same bits: each vertex is processed alone).
void processGeometry(const DrawCall& draw, ScreenPrimitives& out, GeometryScratch& scratch,
                     core::WorkerPool* pool = nullptr);
void processGeometry(const DrawCall& draw, ScreenPrimitives& out);

// The vertex stage alone, for ProcessVertices: vertices first .. first+count
// of the draw's streams, transformed, lit and clip-flagged (`layout` receives
// the attribute offsets). Returns false when the streams do not hold them.
bool processVertexRange(const DrawCall& draw, uint32_t first, uint32_t count, ClipSpaceVertices& out, VertexLayout& layout);

}  // namespace d3d8cpu::pipeline
