// A validated draw: frozen (geometry, pixel, output) into a DrawCall that
// holds everything it reads and writes, then queued for the render thread
// (rendered at once with one thread, and by the REF device with the generic
// kernels). Runs of UP triangle draws under one frozen state are merged into
// one queued draw first (draw_merge.h). flushRendering commits the merge,
// waits for the queue and takes the draws' clip codes into the device's clip
// status.
#include "api/buffers.h"
#include "api/device.h"
#include "api/draw_merge.h"
#include "api/frozen_state.h"
#include "api/surface.h"
#include "pipeline/draw_call.h"
#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::api {

HRESULT Device::submitDraw(const DrawRequest& request) {
    if (!m_renderer) {
        const bool reference = m_creation.DeviceType == D3DDEVTYPE_REF;
        m_renderer = std::make_shared<pipeline::DrawQueue>(pipeline::RendererOptions{reference, m_threads});
        if (!reference) m_merge = std::make_unique<DrawMerge>();
    }
    if (m_merge && m_merge->pending()) {
        if (mergeDraw(request)) return D3D_OK;
        if (m_merge->pending()) commitMergedDraw();  // unless mergeDraw's texture upload did
    }
    // Frozen in place, into the queue's next slot.
    pipeline::DrawCall& draw = m_renderer->acquire();
    if (!freezeOutput(draw)) return D3D_OK;  // nothing the draw could change
    uint8_t* copy = m_renderer->acquiredCopy();
    freezeGeometry(request, draw, copy);
    freezePixel(draw);
    const pipeline::PixelRect r = draw.raster.scissor;
    const bool depthStencil = bool(draw.output.depthStencil);
    const FrozenGeometry& geometry = frozenState().geometry;
    const bool clipCodesFree = geometry.layout.preTransformed || !geometry.primitive.clipping;
    if (m_merge && DrawMerge::canStart(request, draw, copy, clipCodesFree)) {
        // Committed by the first call that does not merge a draw into it.
        m_merge->start(request, draw, copy, geometry.stream0Extent, clipCodesFree);
    } else {
        m_renderer->commit();
    }
    targetsRenderedInto(r, depthStencil);
    return D3D_OK;
}

// The versions say whether the next draw freezes the merged draw's state; a
// texture upload on the way (currentPixel) commits the merge, as any flush.
bool Device::mergeDraw(const DrawRequest& request) {
    if (!DrawMerge::takes(request)) return false;
    const FrozenOutput& output = currentOutput();
    if (!output.drawable) return false;
    const FrozenGeometry& geometry = currentGeometry();
    const FrozenPixel& pixel = currentPixel();
    if (!m_merge->pending() || !geometry.layoutOk) return false;
    const pipeline::DrawCall& draw = m_merge->draw();
    if (draw.versions.output != output.version || draw.versions.geometry != geometry.version ||
        draw.versions.pixel != pixel.version)
        return false;
    // DrawPrimitive: the same buffers at the same strides (SetStreamSource
    // changes no state group; a buffer's memory is held by the draw, so an
    // equal address is the same memory).
    if (!request.userVertices) {
        for (unsigned s = 0; s < kStreamCount; ++s) {
            const StreamBinding& b = m_state.streams[s];
            const pipeline::StreamInput& frozen = draw.input.streams[s];
            const uint8_t* data = b.buffer ? b.buffer->memory()->data() : nullptr;
            if (data != frozen.data || (data && b.stride != frozen.stride)) return false;
        }
    }
    if (!m_merge->append(request, geometry.stream0Extent)) return false;
    targetsRenderedInto(draw.raster.scissor, bool(draw.output.depthStencil));
    return true;
}

void Device::commitMergedDraw() {
    m_merge->finish();
    m_renderer->commit();
}

// Texture levels rendered into tell their texture (caches, dirty state);
// what a queued draw will write counts as changed from now on. A plain
// surface has nothing to tell but its memory's version, which the renderer
// changes when it renders a batch (Renderer::renderBatch): changing it here too took
// its cache line from the render thread's core every draw.
void Device::targetsRenderedInto(const pipeline::PixelRect& r, bool depthStencil) {
    const TexelBox box{uint32_t(r.left), uint32_t(r.top), 0, uint32_t(r.right), uint32_t(r.bottom), 1};
    if (m_renderTarget->texture()) m_renderTarget->contentsChanged(box);
    if (depthStencil && m_depthStencil->texture()) m_depthStencil->contentsChanged(box);
}

FrozenState& Device::frozenState() const {
    if (!m_frozen) m_frozen = std::make_unique<FrozenState>();
    return *m_frozen;
}

void Device::stateChanged(unsigned groups) {
    if (m_frozen) m_frozen->changed |= groups;
}

void Device::flushRendering() {
    if (!m_renderer) return;
    if (m_merge && m_merge->pending()) commitMergedDraw();
    // D3DCLIPSTATUS8: the union ORs the draws' vertex clip codes in, the
    // intersection ANDs them in; with D3DRS_CLIPPING FALSE both are zero.
    m_renderer->finish().applyTo(m_state.clipStatus.ClipUnion, m_state.clipStatus.ClipIntersection);
}

void Device::forEachRenderBand(uint32_t count, void (*rows)(void* context, uint32_t first, uint32_t end),
                               void* context) {
    if (m_renderer)
        m_renderer->forEachBand(count, rows, context);
    else
        rows(context, 0, count);
}

}  // namespace d3d8cpu::api
