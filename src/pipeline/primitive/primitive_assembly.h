// Primitive assembly over the post-transform array: lists, strips and fans
// into triangles, lines and points with the provoking vertex first (flat
// shading: triangle i of a list starts at vertex 3i, of a strip at vertex i,
// of a fan at vertex i + 1; D3DSHADEMODE), trivial accept and reject by clip
// codes, clipping of the rest, culling by screen winding, fill mode.
#pragma once

#include <cstdint>

#include "pipeline/primitive/polygon_clipper.h"
#include "pipeline/primitive/primitive_state.h"
#include "pipeline/primitive/viewport_transform.h"
#include "pipeline/screen_primitives.h"
#include "pipeline/vertex/vertex_state.h"

namespace d3d8cpu::pipeline {

struct ClipSpaceVertices;

constexpr uint32_t kNoVertex = 0xFFFFFFFFu;

// Vertices a draw of `count` primitives of `type` reads (0 for count 0).
uint64_t verticesForPrimitives(PrimitiveType type, uint64_t count);

struct AssemblyInput {
    PrimitiveType type = PrimitiveType::TriangleList;
    // Primitives firstPrimitive .. firstPrimitive + primitiveCount of the
    // draw (a part of it assembled on its own thread starts further on).
    uint32_t firstPrimitive = 0;
    uint32_t primitiveCount = 0;
    // The draw's vertex sequence as indices into the post-transform array
    // (kNoVertex: unreadable, the primitive is dropped); nullptr means
    // 0, 1, 2, ... (a non-indexed draw).
    const uint32_t* sequence = nullptr;
    uint32_t sequenceLength = 0;
};

// Appends the draw's primitives to `out`, whose vertex rows 0 .. vertices.count
// already hold the projected post-transform array.
void assemblePrimitives(const AssemblyInput& input, const PrimitiveState& state, const ClipPlanes& planes,
                        const ClipSpaceVertices& vertices, ScreenPrimitives& out);

}  // namespace d3d8cpu::pipeline
