// ProcessVertices: software vertex processing into a destination vertex
// buffer, in the layout of its FVF. As documented: vertices go through world,
// view and projection, then the viewport; with clipping on, a vertex outside
// the frustum keeps its projection-space coordinates (x, y, z, w) and the
// clip status takes its clip codes. Components of the destination that the
// processing does not produce are left as they are.
#include <cmath>
#include <cstring>

#include "api/api_error.h"
#include "api/buffers.h"
#include "api/device.h"
#include "api/vertex_input_layout.h"
#include "pipeline/draw_call.h"
#include "pipeline/geometry.h"
#include "pipeline/primitive/viewport_transform.h"

namespace d3d8cpu::api {

namespace {

using namespace d3d8cpu::pipeline;

uint32_t toColor(const float* c) {
    auto channel = [](float v) {
        const float clamped = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
        return uint32_t(std::floor(clamped * 255.0f + 0.5f));
    };
    return channel(c[3]) << 24 | channel(c[0]) << 16 | channel(c[1]) << 8 | channel(c[2]);
}

void writeFloats(uint8_t* vertex, const VertexElement& e, const float* values, unsigned available) {
    const unsigned count = std::min(componentCount(e.type), available);
    std::memcpy(vertex + e.offset, values, count * sizeof(float));
}

}  // namespace

HRESULT Device::processVertices(UINT srcStartIndex, UINT destIndex, UINT vertexCount, VertexBuffer& destination,
                                DWORD flags) {
    VertexInputLayout out;
    if (!fvfInputLayout(destination.desc().FVF, out)) {
        return invalidCall("ProcessVertices: destination FVF 0x%x has no position", destination.desc().FVF);
    }
    DrawRequest request;
    request.primitiveType = out[Semantic::PointSize].present ? D3DPT_POINTLIST : D3DPT_TRIANGLELIST;
    request.primitiveCount = vertexCount;
    request.firstVertex = srcStartIndex;
    request.vertexCount = vertexCount;
    DrawCall draw;
    freezeGeometry(request, draw, nullptr);
    for (unsigned set = 0; set < kMaxTextureStages; ++set)
        if (out[Semantic(unsigned(Semantic::TexCoord0) + set)].present) draw.vertex.stages[set].used = true;
    if (draw.input.primitiveCount == 0) {
        return invalidCall("ProcessVertices: the current vertex shader has no fixed-function layout");
    }
    ClipSpaceVertices vertices;
    VertexLayout layout;
    if (!processVertexRange(draw, srcStartIndex, vertexCount, vertices, layout)) {
        return invalidCall("ProcessVertices: vertices %u..%u are not all in the bound streams", srcStartIndex,
                           srcStartIndex + vertexCount - 1);
    }

    const bool clipping = draw.primitive.clipping && !vertices.screenSpace;
    const bool copyAll = (flags & D3DPV_DONOTCOPYDATA) == 0;
    const bool colorsComputed = draw.vertex.lighting && !vertices.screenSpace;
    const ViewportTransform viewport(draw.primitive.viewport);
    const std::shared_ptr<core::ResourceMemory>& memory = destination.memory();
    const UINT stride = fvfVertexSize(destination.desc().FVF);
    uint32_t unionCodes = 0, intersection = clip::kFrustum | clip::kUserPlanes;

    for (UINT i = 0; i < vertexCount; ++i) {
        uint8_t* v = memory->data() + size_t(destIndex + i) * stride;
        float clip[4] = {vertices.component(0)[i], vertices.component(1)[i], vertices.component(2)[i],
                         vertices.component(3)[i]};
        const uint32_t codes = vertices.clipCodes[i] & (clip::kFrustum | clip::kUserPlanes);
        float position[4];
        if (vertices.screenSpace || (clipping && codes != 0)) {
            std::memcpy(position, clip, sizeof position);
        } else {
            viewport.apply(clip, position);
        }
        if (clipping) {
            unionCodes |= codes;
            intersection &= codes;
        }
        writeFloats(v, out[Semantic::Position], position, 4);

        auto attribute = [&](uint8_t offset, unsigned k) { return vertices.component(offset + k)[i]; };
        if (out[Semantic::Diffuse].present && (copyAll || colorsComputed)) {
            const float c[4] = {attribute(layout.diffuse, 0), attribute(layout.diffuse, 1), attribute(layout.diffuse, 2),
                                attribute(layout.diffuse, 3)};
            const uint32_t packed = toColor(c);
            std::memcpy(v + out[Semantic::Diffuse].offset, &packed, 4);
        }
        if (out[Semantic::Specular].present) {
            // vertex fog goes to the specular alpha
            float c[4] = {0, 0, 0, 0};
            if (layout.specular != VertexLayout::kAbsent)
                for (unsigned k = 0; k < 4; ++k) c[k] = attribute(layout.specular, k);
            if (layout.fog != VertexLayout::kAbsent) c[3] = attribute(layout.fog, 0);
            if (copyAll || colorsComputed || layout.fog != VertexLayout::kAbsent) {
                const uint32_t packed = toColor(c);
                std::memcpy(v + out[Semantic::Specular].offset, &packed, 4);
            }
        }
        if (out[Semantic::PointSize].present && layout.pointSize != VertexLayout::kAbsent) {
            const float size = attribute(layout.pointSize, 0);
            writeFloats(v, out[Semantic::PointSize], &size, 1);
        }
        for (unsigned set = 0; set < kMaxTextureStages; ++set) {
            const VertexElement& e = out[Semantic(unsigned(Semantic::TexCoord0) + set)];
            if (!e.present || layout.texCoord[set] == VertexLayout::kAbsent) continue;
            const TextureStageCoords& tc = draw.vertex.stages[set];
            const bool computed = tc.source != TexCoordSource::PassThru || tc.transformCount != 0;
            if (!copyAll && !computed) continue;
            float t[4];
            for (unsigned k = 0; k < layout.texCoordSize[set]; ++k) t[k] = attribute(layout.texCoord[set], k);
            writeFloats(v, e, t, layout.texCoordSize[set]);
        }
    }
    memory->markChanged();
    if (clipping) {
        m_state.clipStatus.ClipUnion |= unionCodes;
        m_state.clipStatus.ClipIntersection &= intersection;
    }
    return D3D_OK;
}

}  // namespace d3d8cpu::api
