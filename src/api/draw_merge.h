// Consecutive DrawPrimitiveUP (or DrawPrimitive) triangle draws under the
// same frozen state, merged into one queued draw (issue 6: small draws): one
// queue slot, one front end, one binning and one pass over the tiles for the run.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <d3d8.h>

#include "api/draw_request.h"
#include "pipeline/draw_call.h"

namespace d3d8cpu::api {

// The merged draw is an indexed triangle list: over the UP draws' vertices,
// laid end to end in the slot's copy buffer; or over the vertex buffers'
// vertices of DrawPrimitive calls that follow each other (each starting
// where the last ended, the streams unchanged), the indices in the copy
// buffer. Its index triples are the very triangles primitive assembly makes
// of each draw, corners in the same order (strips: odd triangles (n, n+2,
// n+1); fans: (n+1, n+2, 0)), so that set-up, culling, flat shading's
// provoking vertex and the tiles' submission order are what the separate
// draws give. Every vertex of a list, strip or fan is referenced and the
// draws' ranges are contiguous, so the draw's clip codes fold over the same
// vertices. DrawIndexedPrimitiveUP calls join only where there are no clip
// codes (pre-transformed vertices, or D3DRS_CLIPPING FALSE): they need not
// reference every vertex of their range, whose codes would then count.
class DrawMerge {
public:
    // Whether `draw`, just frozen for `request`, may start a merge: a
    // triangle draw from the vertex buffers, or with its UP arrays in
    // `slotCopy`; indexed (UP) only when `clipCodesFree`.
    static bool canStart(const DrawRequest& request, const pipeline::DrawCall& draw, const uint8_t* slotCopy,
                         bool clipCodesFree);
    // Whether `request` is of the kind a merge takes (the state is the caller's to compare).
    static bool takes(const DrawRequest& request);

    bool pending() const { return m_draw != nullptr; }
    const pipeline::DrawCall& draw() const { return *m_draw; }

    // `draw` (frozen by canStart's rules, not yet committed) becomes the merge.
    void start(const DrawRequest& request, pipeline::DrawCall& draw, uint8_t* slotCopy, size_t extent,
               bool clipCodesFree);
    // Appends the next draw (same frozen state: the caller checked the
    // versions; and for a DrawPrimitive, that the streams are the merged
    // draw's); false, changing nothing, when it does not fit.
    bool append(const DrawRequest& request, size_t extent);
    // Writes the merged draw's input (a single draw stays as it was frozen);
    // the draw is then the caller's to commit.
    void finish();

private:
    static constexpr size_t kMaxIndices = 1536;  // 512 triangles: more than the copy buffer holds vertices for

    bool addIndices(D3DPRIMITIVETYPE type, UINT primitives, uint32_t base);
    // A DrawIndexedPrimitiveUP's triangles, its indices made relative to its
    // range; false (nothing added) if one lies outside the range.
    bool addUserIndices(const DrawRequest& request, uint32_t base);

    pipeline::DrawCall* m_draw = nullptr;
    uint8_t* m_copy = nullptr;
    unsigned m_draws = 0;
    bool m_fromBuffers = false;  // DrawPrimitive calls: the vertices stay in the vertex buffers
    bool m_clipCodesFree = false;  // the draws have no clip codes (indexed UP draws may join)
    UINT m_firstVertex = 0;      // ... from this one
    UINT m_stride = 0;
    uint32_t m_vertices = 0;   // vertices merged so far
    size_t m_vertexBytes = 0;  // their bytes (the last vertex as far as its elements reach)
    uint32_t m_indexCount = 0;
    std::array<uint16_t, kMaxIndices> m_indices{};
};

}  // namespace d3d8cpu::api
