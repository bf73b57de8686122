// A validated draw: frozen (geometry, pixel, output) into a DrawCall that
// holds everything it reads and writes, then rendered; its vertices' clip
// codes go into the device's clip status. The REF device renders with the
// generic kernels only, on one thread.
#include "api/device.h"
#include "api/surface.h"
#include "pipeline/draw_call.h"
#include "pipeline/renderer.h"

namespace d3d8cpu::api {

HRESULT Device::submitDraw(const DrawRequest& request) {
    pipeline::DrawCall draw;
    if (!freezeOutput(draw)) return D3D_OK;  // nothing the draw could change
    freezeGeometry(request, draw);
    freezePixel(draw);
    if (!m_renderer) {
        m_renderer = std::make_shared<pipeline::Renderer>(
            pipeline::RendererOptions{m_creation.DeviceType == D3DDEVTYPE_REF, m_threads});
    }
    const pipeline::DrawOutcome outcome = m_renderer->draw(draw);
    // D3DCLIPSTATUS8: the union ORs the draw's vertex clip codes in, the
    // intersection ANDs them in; with D3DRS_CLIPPING FALSE both are zero.
    using ClipCodes = pipeline::ScreenPrimitives::ClipCodes;
    if (outcome.clipCodes == ClipCodes::Computed) {
        m_state.clipStatus.ClipUnion |= outcome.clipUnion;
        m_state.clipStatus.ClipIntersection &= outcome.clipIntersection;
    } else if (outcome.clipCodes == ClipCodes::Disabled) {
        m_state.clipStatus = D3DCLIPSTATUS8{0, 0};
    }
    // Texture levels rendered into tell their texture (caches, dirty state).
    const pipeline::PixelRect& r = draw.raster.scissor;
    const TexelBox box{uint32_t(r.left), uint32_t(r.top), 0, uint32_t(r.right), uint32_t(r.bottom), 1};
    m_renderTarget->contentsChanged(box);
    if (draw.output.depthStencil) m_depthStencil->contentsChanged(box);
    return D3D_OK;
}

}  // namespace d3d8cpu::api
