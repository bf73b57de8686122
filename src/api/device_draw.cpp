// IDirect3DDevice8: the draw calls. Each validates what the runtime validates
// -- primitive type, counts against the caps, index ranges, the user arrays --
// then hands a DrawRequest to submitDraw. Deliberately lenient where the
// runtime is (reference §2.2): 0 primitives draw nothing and succeed, and a
// draw with no index buffer or no stream bound succeeds without drawing.
// Vertex ranges are not checked against the bound buffers; the pipeline clamps
// its reads (see draw_request.h). Draws are accepted outside
// BeginScene/EndScene, as the retail runtime does.
#include <cstdint>

#include "api/api_error.h"
#include "api/buffers.h"
#include "api/device.h"
#include "api/raw_value.h"
#include "api/vertex_declaration.h"
#include "core/debug_log.h"

namespace d3d8cpu::api {

namespace {

bool isPrimitiveType(DWORD type) { return type >= D3DPT_POINTLIST && type <= D3DPT_TRIANGLEFAN; }

// The vertices (or indices) that `count` primitives of `type` use.
uint64_t verticesFor(D3DPRIMITIVETYPE type, UINT count) {
    switch (type) {
        case D3DPT_POINTLIST: return count;
        case D3DPT_LINELIST: return uint64_t{count} * 2;
        case D3DPT_LINESTRIP: return uint64_t{count} + 1;
        case D3DPT_TRIANGLELIST: return uint64_t{count} * 3;
        default: return uint64_t{count} + 2;  // strips and fans
    }
}

// The streams the current vertex shader reads: stream 0 for an FVF code, the
// declaration's streams for a shader, none for FVF 0.
uint32_t streamsRead(const DeviceState& state, const ShaderTable& shaders) {
    if (!ShaderTable::isVertexShaderHandle(state.vertexShader)) return state.vertexShader != 0 ? 1u : 0u;
    const auto* shader = shaders.vertexShader(state.vertexShader);
    return shader ? (*shader)->streams : 0u;
}

// True when every stream the vertex shader reads is bound; otherwise the draw
// is dropped (and still succeeds).
bool streamsBound(const char* method, const DeviceState& state, const ShaderTable& shaders) {
    const uint32_t needed = streamsRead(state, shaders);
    uint32_t bound = 0;
    for (unsigned i = 0; i < kStreamCount; ++i) {
        if (state.streams[i].buffer) bound |= 1u << i;
    }
    if (needed != 0 && (needed & ~bound) == 0) return true;
    core::debugLog("%s: %s; nothing drawn", method,
                   needed == 0 ? "no vertex shader or FVF is set" : "a stream the vertex shader reads is not bound");
    return false;
}

}  // namespace

HRESULT Device::DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount) {
    auto guard = lock();
    if (!isPrimitiveType(rawValue(PrimitiveType))) {
        return invalidCall("DrawPrimitive: %u is not a D3DPRIMITIVETYPE", rawValue(PrimitiveType));
    }
    if (PrimitiveCount > m_caps.MaxPrimitiveCount) {
        return invalidCall("DrawPrimitive: %u primitives, MaxPrimitiveCount is %u", PrimitiveCount,
                           m_caps.MaxPrimitiveCount);
    }
    const uint64_t vertices = verticesFor(PrimitiveType, PrimitiveCount);
    if (StartVertex + vertices > UINT32_MAX) {
        return invalidCall("DrawPrimitive: vertices %u..%llu overflow", StartVertex,
                           static_cast<unsigned long long>(StartVertex + vertices - 1));
    }
    if (PrimitiveCount == 0 || !streamsBound("DrawPrimitive", m_state, m_shaders)) return D3D_OK;

    DrawRequest request;
    request.primitiveType = PrimitiveType;
    request.primitiveCount = PrimitiveCount;
    request.firstVertex = StartVertex;
    request.vertexCount = static_cast<UINT>(vertices);
    return submitDraw(request);
}

HRESULT Device::DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT minIndex, UINT NumVertices,
                                     UINT startIndex, UINT primCount) {
    auto guard = lock();
    if (!isPrimitiveType(rawValue(PrimitiveType))) {
        return invalidCall("DrawIndexedPrimitive: %u is not a D3DPRIMITIVETYPE", rawValue(PrimitiveType));
    }
    if (primCount > m_caps.MaxPrimitiveCount) {
        return invalidCall("DrawIndexedPrimitive: %u primitives, MaxPrimitiveCount is %u", primCount,
                           m_caps.MaxPrimitiveCount);
    }
    if (primCount == 0) return D3D_OK;
    if (!m_state.indices) {
        core::debugLog("DrawIndexedPrimitive: no index buffer is set; nothing drawn");
        return D3D_OK;
    }
    if (!streamsBound("DrawIndexedPrimitive", m_state, m_shaders)) return D3D_OK;

    const IndexBuffer& indexBuffer = *m_state.indices.get();
    const uint64_t available = indexBuffer.desc().Size / indexBuffer.indexSize();
    const uint64_t indices = verticesFor(PrimitiveType, primCount);
    if (startIndex + indices > available) {
        return invalidCall("DrawIndexedPrimitive: indices %u..%llu, the index buffer holds %llu", startIndex,
                           static_cast<unsigned long long>(startIndex + indices - 1),
                           static_cast<unsigned long long>(available));
    }

    DrawRequest request;
    request.primitiveType = PrimitiveType;
    request.primitiveCount = primCount;
    request.firstVertex = minIndex;
    request.vertexCount = NumVertices;
    request.indexed = true;
    request.startIndex = startIndex;
    return submitDraw(request);
}

// After the draw stream 0 is unbound with stride 0; this acts on the device
// even while a state block is recorded (reference §2.5, §2.9).
HRESULT Device::DrawPrimitiveUP(D3DPRIMITIVETYPE primitive_type, UINT primitive_count, const void* data, UINT stride) {
    auto guard = lock();
    if (!isPrimitiveType(rawValue(primitive_type))) {
        return invalidCall("DrawPrimitiveUP: %u is not a D3DPRIMITIVETYPE", rawValue(primitive_type));
    }
    if (primitive_count == 0) return D3D_OK;
    if (data == nullptr) return invalidCall("DrawPrimitiveUP: NULL vertex data");
    if (primitive_count > m_caps.MaxPrimitiveCount) {
        return invalidCall("DrawPrimitiveUP: %u primitives, MaxPrimitiveCount is %u", primitive_count,
                           m_caps.MaxPrimitiveCount);
    }
    if (stride > m_caps.MaxStreamStride) {
        return invalidCall("DrawPrimitiveUP: stride %u, MaxStreamStride is %u", stride, m_caps.MaxStreamStride);
    }
    if (stride == 0) {
        core::debugLog("DrawPrimitiveUP: stride 0; nothing drawn");
        return D3D_OK;
    }

    DrawRequest request;
    request.primitiveType = primitive_type;
    request.primitiveCount = primitive_count;
    request.vertexCount = static_cast<UINT>(verticesFor(primitive_type, primitive_count));
    request.userVertices = data;
    request.userStride = stride;
    const HRESULT hr = submitDraw(request);

    m_state.streams[0].buffer.reset(nullptr);
    m_state.streams[0].stride = 0;
    return hr;
}

// Indices are absolute offsets into the vertex array (reference §5 item 33).
// After the draw stream 0 and the indices are unbound, stride and base vertex
// index 0, acting on the device even while recording.
HRESULT Device::DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE primitive_type, UINT min_vertex_idx, UINT vertex_count,
                                       UINT primitive_count, const void* index_data, D3DFORMAT index_format,
                                       const void* data, UINT stride) {
    auto guard = lock();
    if (!isPrimitiveType(rawValue(primitive_type))) {
        return invalidCall("DrawIndexedPrimitiveUP: %u is not a D3DPRIMITIVETYPE", rawValue(primitive_type));
    }
    if (primitive_count == 0) return D3D_OK;
    if (index_data == nullptr) return invalidCall("DrawIndexedPrimitiveUP: NULL index data");
    if (data == nullptr) return invalidCall("DrawIndexedPrimitiveUP: NULL vertex data");
    if (rawValue(index_format) != D3DFMT_INDEX16 && rawValue(index_format) != D3DFMT_INDEX32) {
        return invalidCall("DrawIndexedPrimitiveUP: index format %u is neither INDEX16 nor INDEX32",
                           rawValue(index_format));
    }
    if (primitive_count > m_caps.MaxPrimitiveCount) {
        return invalidCall("DrawIndexedPrimitiveUP: %u primitives, MaxPrimitiveCount is %u", primitive_count,
                           m_caps.MaxPrimitiveCount);
    }
    if (uint64_t{min_vertex_idx} + vertex_count > uint64_t{m_caps.MaxVertexIndex} + 1) {
        return invalidCall("DrawIndexedPrimitiveUP: vertices %u..%llu, MaxVertexIndex is %u", min_vertex_idx,
                           static_cast<unsigned long long>(uint64_t{min_vertex_idx} + vertex_count) - 1,
                           m_caps.MaxVertexIndex);
    }
    if (stride > m_caps.MaxStreamStride) {
        return invalidCall("DrawIndexedPrimitiveUP: stride %u, MaxStreamStride is %u", stride, m_caps.MaxStreamStride);
    }
    if (stride == 0) {
        core::debugLog("DrawIndexedPrimitiveUP: stride 0; nothing drawn");
        return D3D_OK;
    }

    DrawRequest request;
    request.primitiveType = primitive_type;
    request.primitiveCount = primitive_count;
    request.firstVertex = min_vertex_idx;
    request.vertexCount = vertex_count;
    request.indexed = true;
    request.userVertices = data;
    request.userStride = stride;
    request.userIndices = index_data;
    request.userIndexFormat = index_format;
    const HRESULT hr = submitDraw(request);

    m_state.streams[0].buffer.reset(nullptr);
    m_state.streams[0].stride = 0;
    m_state.indices.reset(nullptr);
    m_state.baseVertexIndex = 0;
    return hr;
}

// ProcessVertices is software vertex processing: refused on a pure device
// (DirectX 8 DDK, "Pure Devices") and unless the device processes vertices in
// software. The destination needs an FVF (DirectX 8 documentation) and room
// for the vertices written.
HRESULT Device::ProcessVertices(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount,
                                IDirect3DVertexBuffer8* pDestBuffer, DWORD Flags) {
    auto guard = lock();
    if (isPure()) return invalidCall("ProcessVertices: not available on a pure device");
    flushRendering();  // queued draws may read the destination; the clip status in order
    const DWORD behavior = m_creation.BehaviorFlags;
    const bool software = (behavior & D3DCREATE_SOFTWARE_VERTEXPROCESSING) ||
                          ((behavior & D3DCREATE_MIXED_VERTEXPROCESSING) &&
                           m_state.renderStates[D3DRS_SOFTWAREVERTEXPROCESSING]);
    if (!software) {
        return invalidCall("ProcessVertices: needs software vertex processing (a SOFTWARE device, or MIXED with "
                           "D3DRS_SOFTWAREVERTEXPROCESSING TRUE)");
    }
    VertexBuffer* destination = pDestBuffer ? find<VertexBuffer>(pDestBuffer) : nullptr;
    if (destination == nullptr) return invalidCall("ProcessVertices: no destination vertex buffer of this device");
    const D3DVERTEXBUFFER_DESC& desc = destination->desc();
    if (desc.FVF == 0) return invalidCall("ProcessVertices: the destination buffer has no FVF");
    const uint64_t end = (uint64_t{DestIndex} + VertexCount) * fvfVertexSize(desc.FVF);
    if (end > desc.Size) {
        return invalidCall("ProcessVertices: vertices %u..%llu do not fit in the %u-byte destination", DestIndex,
                           static_cast<unsigned long long>(uint64_t{DestIndex} + VertexCount) - 1, desc.Size);
    }
    if (VertexCount == 0) return D3D_OK;
    return processVertices(SrcStartIndex, DestIndex, VertexCount, *destination, Flags);
}

// High-order patches are not implemented and the caps say so (no
// D3DDEVCAPS_RTPATCHES / NPATCHES): the patch calls are refused.
HRESULT Device::DrawRectPatch(UINT handle, const float* segment_count, const D3DRECTPATCH_INFO* patch_info) {
    (void)segment_count;
    (void)patch_info;
    auto guard = lock();
    return invalidCall("DrawRectPatch: patch %u: RT-patches are not supported (no D3DDEVCAPS_RTPATCHES)", handle);
}

HRESULT Device::DrawTriPatch(UINT handle, const float* segment_count, const D3DTRIPATCH_INFO* patch_info) {
    (void)segment_count;
    (void)patch_info;
    auto guard = lock();
    return invalidCall("DrawTriPatch: patch %u: RT-patches are not supported (no D3DDEVCAPS_RTPATCHES)", handle);
}

HRESULT Device::DeletePatch(UINT Handle) {
    auto guard = lock();
    return invalidCall("DeletePatch: %u is no patch (RT-patches are not supported)", Handle);
}

}  // namespace d3d8cpu::api
