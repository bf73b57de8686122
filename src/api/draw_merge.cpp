// DrawMerge: the index triples of each merged draw, its vertices appended to
// the slot's copy, and the merged draw's input written once at the end.
#include "api/draw_merge.h"

#include <cstring>

#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::api {

namespace {

size_t indexOffset(size_t vertexBytes) { return (vertexBytes + 15) & ~size_t(15); }

}  // namespace

bool DrawMerge::takes(const DrawRequest& request) {
    const D3DPRIMITIVETYPE type = request.primitiveType;
    return !request.indexed && (type == D3DPT_TRIANGLELIST || type == D3DPT_TRIANGLESTRIP || type == D3DPT_TRIANGLEFAN);
}

bool DrawMerge::canStart(const DrawRequest& request, const pipeline::DrawCall& draw, const uint8_t* slotCopy) {
    const pipeline::GeometryInput& in = draw.input;
    // Small (a big draw gains nothing and would wait for the next call), drawn
    // at all (the layout converted); a UP draw's vertices in the slot's copy (not the ring).
    if (!takes(request) || slotCopy == nullptr || request.primitiveCount >= pipeline::DrawQueue::kBigDrawPrimitives ||
        in.primitiveCount != request.primitiveCount)
        return false;
    if (!request.userVertices) return true;
    return in.streams[0].data == slotCopy && in.copiedBytes == 0;
}

void DrawMerge::start(const DrawRequest& request, pipeline::DrawCall& draw, uint8_t* slotCopy, size_t extent) {
    m_draw = &draw;
    m_copy = slotCopy;
    m_draws = 1;
    m_fromBuffers = request.userVertices == nullptr;
    m_firstVertex = request.firstVertex;
    m_stride = request.userStride;
    m_vertices = request.vertexCount;
    m_vertexBytes = m_fromBuffers ? 0 : draw.input.streams[0].size;
    m_indexCount = 0;
    // A vertex reaching past the stride overlaps the next one: appending
    // at the stride would overwrite what the last one reads.
    const bool overlapping = !m_fromBuffers && extent > m_stride;
    if (overlapping || m_vertices > 0x10000 || !addIndices(request.primitiveType, request.primitiveCount, 0))
        m_draws = 0;
}

bool DrawMerge::addIndices(D3DPRIMITIVETYPE type, UINT primitives, uint32_t base) {
    if (m_indexCount + uint64_t(primitives) * 3 > kMaxIndices) return false;
    uint16_t* out = m_indices.data() + m_indexCount;
    const auto b = uint16_t(base);
    // As primitive assembly walks them (primitive_assembly.cpp).
    if (type == D3DPT_TRIANGLESTRIP) {
        for (uint16_t i = 0; i < primitives; ++i, out += 3) {
            const bool odd = i & 1;
            out[0] = uint16_t(b + i);
            out[1] = uint16_t(b + i + 1 + odd);
            out[2] = uint16_t(b + i + 2 - odd);
        }
    } else if (type == D3DPT_TRIANGLEFAN) {
        for (uint16_t i = 0; i < primitives; ++i, out += 3) {
            out[0] = uint16_t(b + i + 1);
            out[1] = uint16_t(b + i + 2);
            out[2] = b;
        }
    } else {
        for (uint16_t i = 0; i < primitives * 3; ++i) out[i] = uint16_t(b + i);
    }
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
        if (request.userStride != m_stride || extent > m_stride || extent == 0) return false;
        const size_t at = size_t(m_vertices) * m_stride;
        const size_t bytes = size_t(request.vertexCount - 1) * m_stride + extent;
        if (indexOffset(at + bytes) + indices * 2 > pipeline::DrawQueue::kSlotCopyBytes ||
            !addIndices(request.primitiveType, request.primitiveCount, m_vertices))
            return false;
        std::memcpy(m_copy + at, request.userVertices, bytes);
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
