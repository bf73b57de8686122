// A validated draw: frozen (geometry, pixel, output) into a DrawCall that
// holds everything it reads and writes, then queued for the render thread
// (rendered at once with one thread, and by the REF device with the generic
// kernels). flushRendering waits for the queue and takes the draws' clip codes
// into the device's clip status.
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/surface.h"
#include "pipeline/draw_call.h"
#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::api {

HRESULT Device::submitDraw(const DrawRequest& request) {
    if (!m_renderer) {
        m_renderer = std::make_shared<pipeline::DrawQueue>(
            pipeline::RendererOptions{m_creation.DeviceType == D3DDEVTYPE_REF, m_threads});
    }
    // Frozen in place, into the queue's next slot.
    pipeline::DrawCall& draw = m_renderer->acquire();
    if (!freezeOutput(draw)) return D3D_OK;  // nothing the draw could change
    freezeGeometry(request, draw, m_renderer->acquiredCopy());
    freezePixel(draw);
    const pipeline::PixelRect r = draw.raster.scissor;
    const bool depthStencil = bool(draw.output.depthStencil);
    m_renderer->commit();
    // Texture levels rendered into tell their texture (caches, dirty state);
    // what a queued draw will write counts as changed from now on. A plain
    // surface has nothing to tell but its memory's version, which the
    // renderer changes when it renders (Renderer::renderTiles): changing it
    // here too took its cache line from the render thread's core every draw.
    const TexelBox box{uint32_t(r.left), uint32_t(r.top), 0, uint32_t(r.right), uint32_t(r.bottom), 1};
    if (m_renderTarget->texture()) m_renderTarget->contentsChanged(box);
    if (depthStencil && m_depthStencil->texture()) m_depthStencil->contentsChanged(box);
    return D3D_OK;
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
    // D3DCLIPSTATUS8: the union ORs the draws' vertex clip codes in, the
    // intersection ANDs them in; with D3DRS_CLIPPING FALSE both are zero.
    m_renderer->finish().applyTo(m_state.clipStatus.ClipUnion, m_state.clipStatus.ClipIntersection);
}

}  // namespace d3d8cpu::api
