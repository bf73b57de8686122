// Freezing the geometry half of a draw: the streams (vertex buffer memory or
// a copy of the UP call's user data), the indices, the vertex layout from the
// FVF or the declaration, and every transform, lighting, fog, texture
// coordinate, point size, clipping, culling and viewport state, translated
// from the SDK's enums into the pipeline's.
#include <cstring>
#include <memory>
#include <vector>

#include "api/buffers.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/vertex_input_layout.h"
#include "pipeline/draw_call.h"
#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::api {

namespace {

using namespace d3d8cpu::pipeline;

float asFloat(DWORD bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

Matrix4 matrix(const D3DMATRIX& m) {
    Matrix4 r;
    std::memcpy(r.m, &m, sizeof r.m);
    return r;
}

Color4 color(const D3DCOLORVALUE& c) { return {c.r, c.g, c.b, c.a}; }

Color4 color(D3DCOLOR c) {
    return {float((c >> 16) & 0xFF) / 255.0f, float((c >> 8) & 0xFF) / 255.0f, float(c & 0xFF) / 255.0f,
            float(c >> 24) / 255.0f};
}

PrimitiveType primitiveType(D3DPRIMITIVETYPE type) {
    switch (type) {
        case D3DPT_POINTLIST: return PrimitiveType::PointList;
        case D3DPT_LINELIST: return PrimitiveType::LineList;
        case D3DPT_LINESTRIP: return PrimitiveType::LineStrip;
        case D3DPT_TRIANGLESTRIP: return PrimitiveType::TriangleStrip;
        case D3DPT_TRIANGLEFAN: return PrimitiveType::TriangleFan;
        default: return PrimitiveType::TriangleList;
    }
}

ColorSource colorSource(DWORD value) {
    if (value == D3DMCS_COLOR1) return ColorSource::Color1;
    if (value == D3DMCS_COLOR2) return ColorSource::Color2;
    return ColorSource::Material;
}

FogMode fogMode(DWORD value) {
    switch (value) {
        case D3DFOG_EXP: return FogMode::Exp;
        case D3DFOG_EXP2: return FogMode::Exp2;
        case D3DFOG_LINEAR: return FogMode::Linear;
        default: return FogMode::None;
    }
}

VertexBlend vertexBlend(DWORD value) {
    switch (value) {
        case D3DVBF_1WEIGHTS: return VertexBlend::Weights1;
        case D3DVBF_2WEIGHTS: return VertexBlend::Weights2;
        case D3DVBF_3WEIGHTS: return VertexBlend::Weights3;
        case D3DVBF_TWEENING: return VertexBlend::Tweening;
        case D3DVBF_0WEIGHTS: return VertexBlend::Weights0;
        default: return VertexBlend::Disable;
    }
}

Light light(const D3DLIGHT8& l) {
    Light r;
    r.type = l.Type == D3DLIGHT_POINT ? LightType::Point : l.Type == D3DLIGHT_SPOT ? LightType::Spot : LightType::Directional;
    r.diffuse = color(l.Diffuse);
    r.specular = color(l.Specular);
    r.ambient = color(l.Ambient);
    r.position = {l.Position.x, l.Position.y, l.Position.z};
    r.direction = {l.Direction.x, l.Direction.y, l.Direction.z};
    r.range = l.Range;
    r.falloff = l.Falloff;
    r.attenuation0 = l.Attenuation0;
    r.attenuation1 = l.Attenuation1;
    r.attenuation2 = l.Attenuation2;
    r.theta = l.Theta;
    r.phi = l.Phi;
    return r;
}

// Bytes from the start of a vertex to the end of the last element in `stream`.
size_t vertexExtent(const VertexInputLayout& layout, unsigned stream) {
    size_t extent = 0;
    static constexpr size_t kSizes[] = {4, 8, 12, 16, 4, 4, 4, 8};
    for (const VertexElement& e : layout.elements)
        if (e.present && e.stream == stream) extent = std::max(extent, size_t(e.offset) + kSizes[unsigned(e.type)]);
    return extent;
}

// `bytes` of user memory copied into `buffer`, which is reused once no
// queued draw holds it any more (no allocation per draw in the steady state);
// a big buffer is not kept for small copies.
const uint8_t* copyUserBytes(const uint8_t* data, size_t bytes, std::shared_ptr<std::vector<uint8_t>>& buffer) {
    constexpr size_t kKeptBytes = 256 * 1024;
    if (!buffer || buffer.use_count() != 1 || (buffer->capacity() > kKeptBytes && bytes < buffer->capacity() / 4))
        buffer = std::make_shared<std::vector<uint8_t>>();
    buffer->assign(data, data + bytes);
    return buffer->data();
}

// The indices that `count` primitives of `type` read.
uint64_t indicesFor(D3DPRIMITIVETYPE type, UINT count) {
    switch (type) {
        case D3DPT_POINTLIST: return count;
        case D3DPT_LINELIST: return uint64_t(count) * 2;
        case D3DPT_LINESTRIP: return uint64_t(count) + 1;
        case D3DPT_TRIANGLELIST: return uint64_t(count) * 3;
        default: return uint64_t(count) + 2;
    }
}

// A UP draw's arrays: `count` vertices, the last one read only as far as its
// elements reach (nothing past the array is read), and the indices.
struct UserArrays {
    const uint8_t* vertices;
    UINT stride;
    UINT count;
    size_t extent;
    const uint8_t* indices;
    size_t indexBytes;
};

// Copies the arrays (the application's are valid only during the call) into
// the queue slot's own buffer when they fit: no reference count changes, as
// the slot is the API thread's again only once the draw is rendered. Else
// into buffers of the device's ring, which the draw holds (and the queue's
// byte budget counts). Sets stream 0; returns the indices' copy.
template <class NextBuffer>
const uint8_t* copyUserArrays(const UserArrays& a, uint8_t* slotCopy, GeometryInput& in, NextBuffer nextBuffer) {
    const size_t vertexBytes = a.count == 0 || a.extent == 0 ? 0 : size_t(a.count - 1) * a.stride + a.extent;
    const size_t indexOffset = (vertexBytes + 15) & ~size_t(15);
    StreamInput& s = in.streams[0];
    if (slotCopy && indexOffset + a.indexBytes <= pipeline::DrawQueue::kSlotCopyBytes) {
        if (vertexBytes) {
            std::memcpy(slotCopy, a.vertices, vertexBytes);
            s.data = slotCopy;
            s.size = vertexBytes;
            s.stride = a.stride;
        }
        if (a.indexBytes == 0) return nullptr;
        std::memcpy(slotCopy + indexOffset, a.indices, a.indexBytes);
        return slotCopy + indexOffset;
    }
    if (vertexBytes) {
        std::shared_ptr<std::vector<uint8_t>>& buffer = nextBuffer();
        s.data = copyUserBytes(a.vertices, vertexBytes, buffer);
        s.size = vertexBytes;
        s.stride = a.stride;
        s.keepAlive = buffer;
        in.copiedBytes += vertexBytes;
    }
    if (a.indexBytes == 0) return nullptr;
    std::shared_ptr<std::vector<uint8_t>>& buffer = nextBuffer();
    const uint8_t* indices = copyUserBytes(a.indices, a.indexBytes, buffer);
    in.indices.keepAlive = buffer;
    in.copiedBytes += a.indexBytes;
    return indices;
}

// `in` as a default GeometryInput, field by field: assigning a temporary
// built and moved sixteen streams and their references per draw. (A field
// added to GeometryInput must be reset here too: the size check says so.)
static_assert(sizeof(void*) != 8 || sizeof(GeometryInput) == 816, "resetInput: reset the new fields");
void resetInput(GeometryInput& in) {
    // Written only where not already reset: the render thread has read the
    // slot, and a store to a cache line it holds takes the line from its core.
    for (StreamInput& s : in.streams) {
        if (s.keepAlive) s.keepAlive.reset();
        if (s.data) s.data = nullptr;
        if (s.size) s.size = 0;
        if (s.stride) s.stride = 0;
    }
    if (in.indices.keepAlive) in.indices.keepAlive.reset();
    in.indices.data = nullptr;
    in.indices.count = 0;
    in.indices.indexSize = 0;
    in.firstVertex = 0;
    in.vertexCount = 0;
    in.baseVertexIndex = 0;
    in.copiedBytes = 0;
}

}  // namespace

std::shared_ptr<std::vector<uint8_t>>& Device::nextUserCopy() const {
    std::shared_ptr<std::vector<uint8_t>>& buffer = m_userCopies[m_nextUserCopy];
    m_nextUserCopy = (m_nextUserCopy + 1) % m_userCopies.size();
    return buffer;
}

const FrozenGeometry& Device::currentGeometry() const {
    FrozenState& frozen = frozenState();
    if (frozen.changed & kFrozenGeometry) {
        freezeGeometryState(frozen.geometry);
        frozen.geometry.version = frozen.nextVersion();
        frozen.changed &= ~unsigned(kFrozenGeometry);
    }
    return frozen.geometry;
}

void Device::freezeGeometry(const DrawRequest& request, pipeline::DrawCall& draw, uint8_t* slotCopy) const {
    const FrozenGeometry& g = currentGeometry();
    const DeviceState& st = m_state;
    GeometryInput& in = draw.input;
    resetInput(in);
    in.primitiveType = primitiveType(request.primitiveType);
    in.primitiveCount = g.layoutOk ? request.primitiveCount : 0;
    in.layout = g.layout;

    // streams
    const uint64_t indexCount = request.indexed ? indicesFor(request.primitiveType, request.primitiveCount) : 0;
    const uint8_t* userIndices = nullptr;  // the copy of a UP draw's indices
    if (request.userVertices) {
        const size_t extent = g.stream0Extent;
        const auto* bytes = static_cast<const uint8_t*>(request.userVertices);
        // Indices address the array absolutely (reference
        // test_drawindexedprimitiveup): copy MinVertexIndex .. + NumVertices
        // and shift the indices back by MinVertexIndex.
        if (request.indexed) {
            bytes += size_t(request.firstVertex) * request.userStride;
            in.baseVertexIndex = -int64_t(request.firstVertex);
        }
        const UserArrays arrays{bytes, request.userStride, request.vertexCount, extent,
                                static_cast<const uint8_t*>(request.userIndices),
                                indexCount * (request.userIndexFormat == D3DFMT_INDEX32 ? 4 : 2)};
        userIndices = copyUserArrays(arrays, slotCopy, in, [this]() -> auto& { return nextUserCopy(); });
    } else {
        for (unsigned s = 0; s < kMaxStreams; ++s) {
            const StreamBinding& b = st.streams[s];
            if (!b.buffer) continue;
            const std::shared_ptr<core::ResourceMemory>& memory = b.buffer->memory();
            StreamInput& si = in.streams[s];
            si.data = memory->data();
            si.size = memory->size();
            si.stride = b.stride;
            si.keepAlive = memory;
        }
        in.firstVertex = request.firstVertex;
        in.baseVertexIndex = st.baseVertexIndex;
    }
    in.vertexCount = request.vertexCount;

    // indices
    if (request.indexed) {
        IndexInput& ii = in.indices;
        if (request.userIndices) {
            ii.indexSize = request.userIndexFormat == D3DFMT_INDEX32 ? 4 : 2;
            ii.data = userIndices;
            ii.count = indexCount;
        } else if (st.indices) {
            const IndexBuffer& ib = *st.indices.get();
            ii.indexSize = uint8_t(ib.indexSize());
            const std::shared_ptr<core::ResourceMemory>& memory = ib.memory();
            const size_t start = size_t(request.startIndex) * ii.indexSize;
            if (start <= memory->size()) {
                ii.data = memory->data() + start;
                ii.count = (memory->size() - start) / ii.indexSize;
                ii.keepAlive = memory;
            }
        } else {
            in.primitiveCount = 0;
        }
    }

    // The state: copied only into a slot that does not hold this version.
    if (draw.versions.geometry != g.version) {
        draw.vertex = g.vertex;
        draw.primitive = g.primitive;
        draw.versions.geometry = g.version;
    }
}

// The vertex layout (an FVF code, or a declaration-only vertex shader), every
// transform, lighting, fog, texture coordinate, point size, clipping, culling
// and viewport state, translated from the SDK's enums into the pipeline's.
void Device::freezeGeometryState(FrozenGeometry& g) const {
    const DeviceState& st = m_state;
    const auto rs = [&st](D3DRENDERSTATETYPE s) { return st.renderStates[s]; };
    g.layout = VertexInputLayout{};
    g.layoutOk = false;
    if (ShaderTable::isVertexShaderHandle(st.vertexShader)) {
        const auto* shader = m_shaders.vertexShader(st.vertexShader);
        // Programmable shaders run in the shader VM, which is not written yet.
        if (shader && (*shader)->function.empty())
            g.layoutOk = declarationInputLayout((*shader)->declaration.data(), (*shader)->declaration.size(), g.layout);
    } else {
        g.layoutOk = fvfInputLayout(st.vertexShader, g.layout);
    }
    g.stream0Extent = vertexExtent(g.layout, 0);

    // vertex processing
    VertexState& v = g.vertex;
    v = VertexState{};
    v.vertexBlend = vertexBlend(rs(D3DRS_VERTEXBLEND));
    v.indexedVertexBlend = rs(D3DRS_INDEXEDVERTEXBLENDENABLE) != FALSE;
    v.tweenFactor = asFloat(rs(D3DRS_TWEENFACTOR));
    const size_t worldCount = v.indexedVertexBlend ? kWorldMatrixCount : kMaxBlendMatrices;
    v.world.resize(worldCount);
    for (size_t k = 0; k < worldCount; ++k) v.world[k] = matrix(st.world[k]);
    v.view = matrix(st.view);
    v.projection = matrix(st.projection);

    v.lighting = rs(D3DRS_LIGHTING) != FALSE;
    v.specularEnable = rs(D3DRS_SPECULARENABLE) != FALSE;
    v.localViewer = rs(D3DRS_LOCALVIEWER) != FALSE;
    v.normalizeNormals = rs(D3DRS_NORMALIZENORMALS) != FALSE;
    v.colorVertex = rs(D3DRS_COLORVERTEX) != FALSE;
    v.diffuseSource = colorSource(rs(D3DRS_DIFFUSEMATERIALSOURCE));
    v.specularSource = colorSource(rs(D3DRS_SPECULARMATERIALSOURCE));
    v.ambientSource = colorSource(rs(D3DRS_AMBIENTMATERIALSOURCE));
    v.emissiveSource = colorSource(rs(D3DRS_EMISSIVEMATERIALSOURCE));
    v.ambient = color(D3DCOLOR(rs(D3DRS_AMBIENT)));
    v.material.diffuse = color(st.material.Diffuse);
    v.material.ambient = color(st.material.Ambient);
    v.material.specular = color(st.material.Specular);
    v.material.emissive = color(st.material.Emissive);
    v.material.power = st.material.Power;
    if (v.lighting)
        for (const auto& [index, slot] : st.lights)
            if (slot.enabled) v.lights.push_back(light(slot.light));

    v.fogEnable = rs(D3DRS_FOGENABLE) != FALSE;
    v.vertexFogMode = fogMode(rs(D3DRS_FOGVERTEXMODE));
    v.tableFogMode = fogMode(rs(D3DRS_FOGTABLEMODE));
    v.rangeFog = rs(D3DRS_RANGEFOGENABLE) != FALSE;
    v.fogStart = asFloat(rs(D3DRS_FOGSTART));
    v.fogEnd = asFloat(rs(D3DRS_FOGEND));
    v.fogDensity = asFloat(rs(D3DRS_FOGDENSITY));

    // Texture coordinates for the stages that can read them: the enabled
    // stages up to the first COLOROP DISABLE, or every stage under a pixel shader.
    // (ProcessVertices marks the sets its destination holds.)
    bool enabled = true;
    for (unsigned s = 0; s < kTextureStageCount; ++s) {
        const auto& tss = st.textureStageStates[s];
        if (st.pixelShader == 0 && tss[D3DTSS_COLOROP] == D3DTOP_DISABLE) enabled = false;
        TextureStageCoords& tc = v.stages[s];
        tc.used = enabled;
        const DWORD index = tss[D3DTSS_TEXCOORDINDEX];
        tc.inputSet = uint8_t(index & 0xFFFF);
        switch (index & 0xFFFF0000) {
            case D3DTSS_TCI_CAMERASPACENORMAL: tc.source = TexCoordSource::CameraSpaceNormal; break;
            case D3DTSS_TCI_CAMERASPACEPOSITION: tc.source = TexCoordSource::CameraSpacePosition; break;
            case D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR: tc.source = TexCoordSource::CameraSpaceReflectionVector; break;
            default: tc.source = TexCoordSource::PassThru; break;
        }
        const DWORD flags = tss[D3DTSS_TEXTURETRANSFORMFLAGS];
        const DWORD count = flags & 0xFF;
        tc.transformCount = uint8_t(count >= D3DTTFF_COUNT1 && count <= D3DTTFF_COUNT4 ? count : 0);
        tc.projected = (flags & D3DTTFF_PROJECTED) != 0;
        tc.transform = matrix(st.textureTransforms[s]);
    }

    v.pointSize = asFloat(rs(D3DRS_POINTSIZE));
    v.pointSizeMin = asFloat(rs(D3DRS_POINTSIZE_MIN));
    v.pointSizeMax = std::min(asFloat(rs(D3DRS_POINTSIZE_MAX)), m_caps.MaxPointSize);
    v.pointScaleEnable = rs(D3DRS_POINTSCALEENABLE) != FALSE;
    v.pointScaleA = asFloat(rs(D3DRS_POINTSCALE_A));
    v.pointScaleB = asFloat(rs(D3DRS_POINTSCALE_B));
    v.pointScaleC = asFloat(rs(D3DRS_POINTSCALE_C));

    // primitives
    PrimitiveState& p = g.primitive;
    p = PrimitiveState{};
    const DWORD cull = rs(D3DRS_CULLMODE);
    p.cull = cull == D3DCULL_NONE ? CullMode::None : cull == D3DCULL_CW ? CullMode::Clockwise : CullMode::CounterClockwise;
    const DWORD fill = rs(D3DRS_FILLMODE);
    p.fill = fill == D3DFILL_POINT ? FillMode::Point : fill == D3DFILL_WIREFRAME ? FillMode::Wireframe : FillMode::Solid;
    p.shade = rs(D3DRS_SHADEMODE) == D3DSHADE_FLAT ? ShadeMode::Flat : ShadeMode::Gouraud;
    p.viewport = {st.viewport.X, st.viewport.Y, st.viewport.Width, st.viewport.Height, st.viewport.MinZ, st.viewport.MaxZ};
    p.clipping = rs(D3DRS_CLIPPING) != FALSE;
    p.clipPlaneEnable = uint8_t(rs(D3DRS_CLIPPLANEENABLE) & 0x3F);
    for (unsigned k = 0; k < kUserClipPlaneCount; ++k) p.clipPlanes[k] = st.clipPlanes[k];
}

}  // namespace d3d8cpu::api
