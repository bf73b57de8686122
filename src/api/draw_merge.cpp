// DrawMerge: the index triples of each merged draw, its vertices appended to
// the slot's copy, and the merged draw's input written once at the end.
#include "api/draw_merge.h"

#include <array>
#include <cstring>

#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::api {

namespace {

size_t indexOffset(size_t vertexBytes) { return (vertexBytes + 15) & ~size_t(15); }

// Triangle i's corners as positions in its draw's vertex sequence, the
// provoking vertex first, as primitive assembly takes them
// (primitive_assembly.cpp): strips' odd triangles (i, i+2, i+1) keep their
// winding; fans (i+1, i+2, 0).
std::array<uint32_t, 3> triangleCorners(D3DPRIMITIVETYPE type, uint32_t i) {
    if (type == D3DPT_TRIANGLESTRIP) {
        const uint32_t odd = i & 1;
        return {i, i + 1 + odd, i + 2 - odd};
    }
    if (type == D3DPT_TRIANGLEFAN) return {i + 1, i + 2, 0};
    return {3 * i, 3 * i + 1, 3 * i + 2};
}

}  // namespace

bool DrawMerge::takes(const DrawRequest& request) {
    const D3DPRIMITIVETYPE type = request.primitiveType;
    return (!request.indexed || request.userIndices != nullptr) &&
           (type == D3DPT_TRIANGLELIST || type == D3DPT_TRIANGLESTRIP || type == D3DPT_TRIANGLEFAN);
}

bool DrawMerge::canStart(const DrawRequest& request, const pipeline::DrawCall& draw, const uint8_t* slotCopy,
                         bool clipCodesFree) {
    const pipeline::GeometryInput& in = draw.input;
    // Small (a big draw gains nothing and would wait for the next call), drawn
    // at all (the layout converted); a UP draw's arrays in the slot's copy (not the ring).
    if (!takes(request) || slotCopy == nullptr || request.primitiveCount >= pipeline::DrawQueue::kBigDrawPrimitives ||
        in.primitiveCount != request.primitiveCount || (request.indexed && !clipCodesFree))
        return false;
    if (!request.userVertices) return true;
    return in.streams[0].data == slotCopy && in.copiedBytes == 0;
}

void DrawMerge::start(const DrawRequest& request, pipeline::DrawCall& draw, uint8_t* slotCopy, size_t extent,
                      bool clipCodesFree) {
    m_draw = &draw;
    m_copy = slotCopy;
    m_draws = 1;
    m_fromBuffers = request.userVertices == nullptr;
    m_clipCodesFree = clipCodesFree;
    m_firstVertex = request.firstVertex;
    m_stride = request.userStride;
    m_vertices = request.vertexCount;
    m_vertexBytes = m_fromBuffers ? 0 : draw.input.streams[0].size;
    m_indexCount = 0;
    // A vertex reaching past the stride overlaps the next one: appending
    // at the stride would overwrite what the last one reads.
    const bool overlapping = !m_fromBuffers && extent > m_stride;
    const bool indexed = request.indexed ? addUserIndices(request, 0)
                                         : addIndices(request.primitiveType, request.primitiveCount, 0);
    if (overlapping || m_vertices > 0x10000 || !indexed) m_draws = 0;
}

bool DrawMerge::addUserIndices(const DrawRequest& request, uint32_t base) {
    const UINT primitives = request.primitiveCount;
    if (m_indexCount + uint64_t(primitives) * 3 > kMaxIndices) return false;
    const bool strip = request.primitiveType == D3DPT_TRIANGLESTRIP, fan = request.primitiveType == D3DPT_TRIANGLEFAN;
    const uint32_t count = strip || fan ? primitives + 2 : primitives * 3;
    const auto* bytes = static_cast<const uint8_t*>(request.userIndices);
    const bool wide = request.userIndexFormat == D3DFMT_INDEX32;
    // The sequence relative to the range (the copy holds MinVertexIndex ..
    // + NumVertices, as freezeGeometry copies it).
    std::array<uint16_t, kMaxIndices + 2> sequence;
    for (uint32_t k = 0; k < count; ++k) {
        uint32_t index = 0;
        if (wide) {
            std::memcpy(&index, bytes + 4 * size_t(k), 4);
        } else {
            uint16_t narrow;
            std::memcpy(&narrow, bytes + 2 * size_t(k), 2);
            index = narrow;
        }
        if (index < request.firstVertex || index - request.firstVertex >= request.vertexCount) return false;
        sequence[k] = uint16_t(base + (index - request.firstVertex));
    }
    uint16_t* out = m_indices.data() + m_indexCount;
    for (uint32_t i = 0; i < primitives; ++i)
        for (const uint32_t corner : triangleCorners(request.primitiveType, i)) *out++ = sequence[corner];
    m_indexCount += primitives * 3;
    return true;
}

bool DrawMerge::addIndices(D3DPRIMITIVETYPE type, UINT primitives, uint32_t base) {
    if (m_indexCount + uint64_t(primitives) * 3 > kMaxIndices) return false;
    uint16_t* out = m_indices.data() + m_indexCount;
    for (uint32_t i = 0; i < primitives; ++i)
        for (const uint32_t corner : triangleCorners(type, i)) *out++ = uint16_t(base + corner);
    m_indexCount += primitives * 3;
    return true;
}

bool DrawMerge::append(const DrawRequest& request, size_t extent) {
    if (m_draws == 0 || !takes(request) || m_fromBuffers != (request.userVertices == nullptr)) return false;
    if (uint64_t(m_vertices) + request.vertexCount > 0x10000) return false;  // 16-bit indices
    const uint64_t indices = m_indexCount + uint64_t(request.primitiveCount) * 3;
    if (m_fromBuffers) {
        if (request.firstVertex != uint64_t(m_firstVertex) + m_vertices ||
            indices * 2 > pipeline::DrawQueue::kSlotCopyBytes ||
            !addIndices(request.primitiveType, request.primitiveCount, m_vertices))
            return false;
    } else {
        if (request.userStride != m_stride || extent > m_stride || extent == 0 || request.vertexCount == 0 ||
            (request.indexed && !m_clipCodesFree))
            return false;
        const size_t at = size_t(m_vertices) * m_stride;
        const size_t bytes = size_t(request.vertexCount - 1) * m_stride + extent;
        if (indexOffset(at + bytes) + indices * 2 > pipeline::DrawQueue::kSlotCopyBytes) return false;
        if (request.indexed ? !addUserIndices(request, m_vertices)
                            : !addIndices(request.primitiveType, request.primitiveCount, m_vertices))
            return false;
        // An indexed draw's range from MinVertexIndex on.
        const auto* vertices = static_cast<const uint8_t*>(request.userVertices) +
                               (request.indexed ? size_t(request.firstVertex) * m_stride : 0);
        std::memcpy(m_copy + at, vertices, bytes);
        m_vertexBytes = at + bytes;
    }
    m_vertices += request.vertexCount;
    ++m_draws;
    return true;
}

void DrawMerge::finish() {
    pipeline::DrawCall& draw = *m_draw;
    m_draw = nullptr;
    if (m_draws < 2) return;
    const size_t offset = m_fromBuffers ? 0 : indexOffset(m_vertexBytes);
    std::memcpy(m_copy + offset, m_indices.data(), size_t(m_indexCount) * 2);
    pipeline::GeometryInput& in = draw.input;
    in.primitiveType = pipeline::PrimitiveType::TriangleList;
    in.primitiveCount = m_indexCount / 3;
    if (!m_fromBuffers) in.streams[0].size = m_vertexBytes;
    // Vertex firstVertex + index: the first draw's StartVertex for the
    // buffers, 0 in the copy.
    in.firstVertex = m_fromBuffers ? m_firstVertex : 0;
    in.baseVertexIndex = in.firstVertex;
    in.vertexCount = m_vertices;
    in.indices.data = m_copy + offset;
    in.indices.count = m_indexCount;
    in.indices.indexSize = 2;
}

}  // namespace d3d8cpu::api
