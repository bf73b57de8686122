// IDirect3DDevice8::Clear: the render target, the depth buffer and the
// stencil buffer, over the viewport or a list of rectangles clipped to it
// (reference §1.4.2, §1.4.7).
#include <algorithm>

#include "api/api_error.h"
#include "api/clear_fill.h"
#include "api/multisample.h"
#include "api/device.h"
#include "api/surface.h"
#include "format/convert_rect.h"
#include "format/depth_stencil.h"

namespace d3d8cpu::api {

namespace {

struct ClipRect {
    uint32_t x0, y0, x1, y1;
};

FillTarget fillTarget(const Surface& surface) {
    const SurfaceStorage storage = surface.storage();
    return FillTarget{storage.bits(), storage.pitch, surface.formatInfo().blockBytes};
}

format::Surface colourTarget(const Surface& surface) {
    const SurfaceStorage storage = surface.storage();
    return format::Surface{&surface.formatInfo(), storage.bits(), storage.pitch};
}

}  // namespace

HRESULT Device::Clear(DWORD rect_count, const D3DRECT* rects, DWORD flags, D3DCOLOR color, float z, DWORD stencil) {
    auto guard = lock();
    flushRendering();  // queued draws write the targets first
    Surface* target = m_renderTarget.get();
    Surface* depth = m_depthStencil.get();
    const bool clearTarget = (flags & D3DCLEAR_TARGET) != 0;
    const bool clearDepth = (flags & D3DCLEAR_ZBUFFER) != 0;
    const bool clearStencil = (flags & D3DCLEAR_STENCIL) != 0;
    if ((clearDepth || clearStencil) && depth == nullptr)
        return invalidCall("Clear: D3DCLEAR_ZBUFFER or D3DCLEAR_STENCIL without a depth-stencil surface");
    const format::DepthStencilFields fields =
        depth ? format::depthStencilFields(depth->formatInfo()) : format::DepthStencilFields{};
    if (clearStencil && fields.stencilBits == 0)
        return invalidCall("Clear: D3DCLEAR_STENCIL on %s, which has no stencil", depth->formatInfo().name);

    // Everything is clipped to the viewport, which lies inside the render
    // target; the depth buffer may be larger, but only the render target's
    // part of it is cleared.
    const D3DVIEWPORT8& viewport = m_state.viewport;
    const uint32_t width = target->desc().Width;
    const uint32_t height = target->desc().Height;
    ClipRect area{std::min(viewport.X, width), std::min(viewport.Y, height),
                  uint32_t(std::min<uint64_t>(uint64_t(viewport.X) + viewport.Width, width)),
                  uint32_t(std::min<uint64_t>(uint64_t(viewport.Y) + viewport.Height, height))};
    if (depth) {
        area.x1 = std::min(area.x1, depth->desc().Width);
        area.y1 = std::min(area.y1, depth->desc().Height);
    }

    uint32_t depthPixel = 0;
    uint32_t keep = 0;
    if (depth) {
        depthPixel = format::packDepthStencil(fields, format::depthToInteger(fields, z), stencil & fields.stencilMax);
        const uint32_t written = (clearDepth ? fields.depthMask : 0) | (clearStencil ? fields.stencilMask : 0);
        // Bits of neither depth nor stencil (the X of D24X8) are simply zeroed
        // when both parts are written.
        const uint32_t stored = fields.depthMask | fields.stencilMask;
        keep = (written == stored) ? 0 : (~written & (fields.bytes == 2 ? 0xffffu : 0xffffffffu));
    }
    const format::Surface colour = clearTarget ? colourTarget(*target) : format::Surface{};
    const FillTarget depthTarget = (clearDepth || clearStencil) ? fillTarget(*depth) : FillTarget{};
    const uint32_t colourPlanes = samplePlanes(target->desc().MultiSampleType);
    const uint32_t depthPlanes = depth ? samplePlanes(depth->desc().MultiSampleType) : 0;

    auto clearRect = [&](ClipRect r) {
        r.x0 = std::max(r.x0, area.x0);
        r.y0 = std::max(r.y0, area.y0);
        r.x1 = std::min(r.x1, area.x1);
        r.y1 = std::min(r.y1, area.y1);
        if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
        // Target rows [first, end) of the rectangle's; every pixel is written
        // once whatever the bands, so the bits do not depend on the thread count.
        auto fillRows = [&](uint32_t first, uint32_t end) {
            const uint32_t y0 = std::max(first, r.y0);
            const uint32_t y1 = end;
            if (y0 >= y1) return;
            // Multisampled surfaces: every sample plane (api/multisample.h).
            for (uint32_t plane = 0; clearTarget && plane < colourPlanes; ++plane) {
                format::Surface p = colour;
                p.bits += size_t(plane) * colour.pitch * height;
                format::fillRect(p, format::Rect{r.x0, y0, r.x1 - r.x0, y1 - y0}, color);
            }
            for (uint32_t plane = 0; (clearDepth || clearStencil) && plane < depthPlanes; ++plane) {
                FillTarget p = depthTarget;
                p.bits += size_t(plane) * depthTarget.pitch * depth->desc().Height;
                fillRect(p, r.x0, y0, r.x1, y1, depthPixel, keep);
            }
        };
        using FillRows = decltype(fillRows);
        auto run = [](void* context, uint32_t first, uint32_t end) { (*static_cast<FillRows*>(context))(first, end); };
        // Rows [0, y1) in the renderer's tile-row bands (each on the thread
        // that renders its tiles); those above y0 are skipped.
        forEachRenderBand(r.y1, run, &fillRows);
    };

    // A NULL array clears the whole viewport whatever the count; a count of 0
    // with an array clears nothing; inverted rectangles are skipped (§1.4.2).
    if (rects == nullptr) {
        clearRect(area);
    } else {
        for (DWORD i = 0; i < rect_count; ++i) {
            const D3DRECT& r = rects[i];
            if (r.x1 >= r.x2 || r.y1 >= r.y2) continue;
            auto clampLow = [](LONG v) { return v < 0 ? 0u : uint32_t(v); };
            clearRect(ClipRect{clampLow(r.x1), clampLow(r.y1), clampLow(r.x2), clampLow(r.y2)});
        }
    }
    if (clearTarget) target->contentsChanged(target->wholeBox());
    if (clearDepth || clearStencil) depth->contentsChanged(depth->wholeBox());
    return D3D_OK;
}

}  // namespace d3d8cpu::api
