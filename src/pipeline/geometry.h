// The geometry half of the pipeline: a frozen draw's vertices to screen-space
// primitives ready for set-up (see screen_primitives.h).
#pragma once

#include <cstdint>
#include <vector>

#include "core/worker_pool.h"
#include "pipeline/draw_call.h"
#include "pipeline/primitive/primitive_assembly.h"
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

// A draw's primitive stage left for later: assemblePart runs it on a range
// of the draw's primitives, so that threads can assemble, clip and cull parts
// of one draw at the same time.
struct DeferredAssembly {
    AssemblyInput input;  // input.primitiveCount 0: nothing to assemble
    ClipPlanes planes;
    const PrimitiveState* state = nullptr;
    const ClipSpaceVertices* vertices = nullptr;
};

// Fetches the referenced vertex range once, transforms and lights it, then
// assembles, clips, culls and projects the primitives into `out` (cleared
// first). Never reads outside the draw's streams and indices.
// With `pool`, big draws have their vertices transformed and projected in
// parts, one per participant (the same bits: each vertex is processed alone).
// With `deferred`, the primitive stage is not run: `out` receives the
// projected rows, layout and clip codes only, `deferred` what assemblePart
// needs (it reads `scratch`, which must stay as it is meanwhile).
void processGeometry(const DrawCall& draw, ScreenPrimitives& out, GeometryScratch& scratch,
                     core::WorkerPool* pool = nullptr, DeferredAssembly* deferred = nullptr);

// Assembles, clips and culls primitives [first, last) of a deferred draw into
// `part` (cleared first), whose rows beyond `shared`'s are those its clipping
// made; the same primitives, in the same order, as the whole draw's stage.
void assemblePart(const DeferredAssembly& deferred, const ScreenPrimitives& shared, uint32_t first, uint32_t last,
                  ScreenPrimitives& part);
void processGeometry(const DrawCall& draw, ScreenPrimitives& out);

// The vertex stage alone, for ProcessVertices: vertices first .. first+count
// of the draw's streams, transformed, lit and clip-flagged (`layout` receives
// the attribute offsets). Returns false when the streams do not hold them.
bool processVertexRange(const DrawCall& draw, uint32_t first, uint32_t count, ClipSpaceVertices& out, VertexLayout& layout);

}  // namespace d3d8cpu::pipeline
