// IDirect3DDevice8: surface copies (CopyRects, UpdateTexture) and the render
// target and depth-stencil bindings (reference §2.2, §2.8, §1.4.9).
#include <algorithm>
#include <vector>

#include "api/api_error.h"
#include "api/base_texture.h"
#include "api/device.h"
#include "api/lock_rules.h"
#include "api/multisample.h"
#include "api/surface.h"
#include "api/surface_copy.h"

namespace d3d8cpu::api {

namespace {

struct CopyOperation {
    TexelBox source;
    uint32_t x, y;
};

// A multisampled source is resolved on the way: each destination pixel is the
// mean of the source pixel's samples (api/multisample.h). Same format on
// both sides (CopyRects does not convert).
void resolveInto(const Surface& source, const TexelBox& box, const Surface& destination, uint32_t x, uint32_t y) {
    if (!source.isMultisampled()) {
        copyBlocks(source.formatInfo(), source.storage(), box, destination.storage(), x, y, 0);
        return;
    }
    const SurfaceStorage target = destination.storage();
    resolveSurface(source, box.left, box.top, box.right - box.left, box.bottom - box.top,
                   target.bits() + size_t(y) * target.pitch + size_t(x) * destination.formatInfo().blockBytes,
                   target.pitch);
}

bool alignedPoint(const format::FormatInfo& format, uint32_t x, uint32_t y) {
    return x % format.blockWidth == 0 && y % format.blockHeight == 0;
}

// Rounds a box outwards to whole blocks, within a level of the given size.
TexelBox blockBox(const format::FormatInfo& format, TexelBox box, uint32_t width, uint32_t height) {
    box.left -= box.left % format.blockWidth;
    box.top -= box.top % format.blockHeight;
    box.right = std::min(width, (box.right + format.blockWidth - 1) / format.blockWidth * format.blockWidth);
    box.bottom = std::min(height, (box.bottom + format.blockHeight - 1) / format.blockHeight * format.blockHeight);
    return box;
}

}  // namespace

// No stretching, clipping or format conversion: every rectangle must lie in
// both surfaces (CopyRects in the DirectX 8 reference). All rectangles are
// checked before the first is copied, so a refused call changes nothing.
HRESULT Device::CopyRects(IDirect3DSurface8* src_surface, const RECT* src_rects, UINT rect_count, IDirect3DSurface8* dst_surface, const POINT* dst_points) {
    auto guard = lock();
    flushRendering();  // either surface may be used by queued draws
    Surface* source = find<Surface>(src_surface);
    Surface* destination = find<Surface>(dst_surface);
    if (source == nullptr || destination == nullptr) return invalidCall("CopyRects: not a surface of this device");
    if (source == destination) return invalidCall("CopyRects: source and destination are the same surface");
    if (source->isDepthStencil() || destination->isDepthStencil())
        return invalidCall("CopyRects: depth-stencil surfaces cannot be copied");
    if (source->desc().Format != destination->desc().Format)
        return invalidCall("CopyRects: %s to %s: the formats must match", source->formatInfo().name,
                           destination->formatInfo().name);
    if (source->isLocked() || destination->isLocked()) return invalidCall("CopyRects: a surface is locked");

    const format::FormatInfo& format = source->formatInfo();
    const D3DSURFACE_DESC& from = source->desc();
    const D3DSURFACE_DESC& to = destination->desc();
    std::vector<CopyOperation> copies;
    if (src_rects == nullptr) {
        if (dst_points && (dst_points[0].x < 0 || dst_points[0].y < 0))
            return invalidCall("CopyRects: negative destination point");
        const uint32_t x = dst_points ? uint32_t(dst_points[0].x) : 0;
        const uint32_t y = dst_points ? uint32_t(dst_points[0].y) : 0;
        copies.push_back({source->wholeBox(), x, y});
    } else {
        copies.reserve(rect_count);
        for (UINT i = 0; i < rect_count; ++i) {
            const std::optional<TexelBox> box = boxFromRect(src_rects[i]);
            const LONG px = dst_points ? dst_points[i].x : src_rects[i].left;
            const LONG py = dst_points ? dst_points[i].y : src_rects[i].top;
            if (!box || box->empty() || box->right > from.Width || box->bottom > from.Height || px < 0 || py < 0)
                return invalidCall("CopyRects: rect %u {%d,%d,%d,%d} is empty or outside the %ux%u source", i,
                                   int(src_rects[i].left), int(src_rects[i].top), int(src_rects[i].right),
                                   int(src_rects[i].bottom), from.Width, from.Height);
            copies.push_back({*box, uint32_t(px), uint32_t(py)});
        }
    }
    for (const CopyOperation& copy : copies) {
        if (uint64_t(copy.x) + copy.source.width() > to.Width || uint64_t(copy.y) + copy.source.height() > to.Height)
            return invalidCall("CopyRects: a %ux%u rect at (%u,%u) leaves the %ux%u destination", copy.source.width(),
                               copy.source.height(), copy.x, copy.y, to.Width, to.Height);
        if (!isBlockAligned(format, copy.source, from.Width, from.Height) || !alignedPoint(format, copy.x, copy.y))
            return invalidCall("CopyRects: rects of %s must cover whole blocks", format.name);
    }
    for (const CopyOperation& copy : copies) {
        resolveInto(*source, copy.source, *destination, copy.x, copy.y);
        destination->contentsChanged(
            TexelBox{copy.x, copy.y, 0, copy.x + copy.source.width(), copy.y + copy.source.height(), 1});
    }
    return D3D_OK;
}

// SYSTEMMEM source to DEFAULT destination only. The source's dirty region
// is copied and then cleared (reference §1.4.9). Levels are matched by size:
// when the destination is smaller, the source level of the destination's
// size is its level 0 (visual test_updatetexture); mismatched formats are
// converted where the format layer can, instead of a raw memcpy.
HRESULT Device::UpdateTexture(IDirect3DBaseTexture8* pSourceTexture, IDirect3DBaseTexture8* pDestinationTexture) {
    auto guard = lock();
    flushRendering();  // queued draws may sample the destination
    BaseTexture* source = find<BaseTexture>(pSourceTexture);
    BaseTexture* destination = find<BaseTexture>(pDestinationTexture);
    if (source == nullptr || destination == nullptr) return invalidCall("UpdateTexture: not a texture of this device");
    if (source->pool() != D3DPOOL_SYSTEMMEM || destination->pool() != D3DPOOL_DEFAULT)
        return invalidCall("UpdateTexture: only a SYSTEMMEM source and a DEFAULT destination (pools %u -> %u)",
                           unsigned(source->pool()), unsigned(destination->pool()));
    if (source->type() != destination->type())
        return invalidCall("UpdateTexture: the source and destination are different kinds of texture");

    const format::SurfaceLayout& top = destination->levelLayout(0);
    UINT first = 0;
    while (first + 1 < source->levelCount() &&
           (source->levelLayout(first).width > top.width || source->levelLayout(first).height > top.height ||
            source->levelLayout(first).depth > top.depth))
        ++first;

    for (UINT face = 0; face < destination->faceCount(); ++face) {
        DirtyRegion& dirty = source->dirtyRegion(face);
        for (UINT level = 0; level < destination->levelCount() && first + level < source->levelCount(); ++level) {
            const format::SurfaceLayout& from = source->levelLayout(first + level);
            const format::SurfaceLayout& to = destination->levelLayout(level);
            TexelBox box = dirty.forLevel(first + level, from.width, from.height, from.depth);
            box.right = std::min(box.right, to.width);
            box.bottom = std::min(box.bottom, to.height);
            box.back = std::min(box.back, to.depth);
            if (box.empty()) continue;
            box = blockBox(source->formatInfo(), box, std::min(from.width, to.width), std::min(from.height, to.height));
            convertBlocks(source->formatInfo(), source->storage(face, first + level), box, destination->formatInfo(),
                          destination->storage(face, level), box.left, box.top, box.front);
            destination->contentsChanged(face, level, box);
        }
        dirty.clear();
    }
    return D3D_OK;
}

HRESULT Device::SetRenderTarget(IDirect3DSurface8* pRenderTarget, IDirect3DSurface8* pNewZStencil) {
    auto guard = lock();
    Surface* target = m_renderTarget.get();
    if (pRenderTarget != nullptr) {
        target = find<Surface>(pRenderTarget);
        if (target == nullptr) return invalidCall("SetRenderTarget: the render target is not a surface of this device");
        if ((target->desc().Usage & D3DUSAGE_RENDERTARGET) == 0)
            return invalidCall("SetRenderTarget: the surface was not created with D3DUSAGE_RENDERTARGET");
    }
    Surface* depth = nullptr;
    if (pNewZStencil != nullptr) {
        depth = find<Surface>(pNewZStencil);
        if (depth == nullptr) return invalidCall("SetRenderTarget: the depth-stencil is not a surface of this device");
        if ((depth->desc().Usage & D3DUSAGE_DEPTHSTENCIL) == 0)
            return invalidCall("SetRenderTarget: the surface was not created with D3DUSAGE_DEPTHSTENCIL");
        if (depth->desc().Width < target->desc().Width || depth->desc().Height < target->desc().Height)
            return invalidCall("SetRenderTarget: the %ux%u depth-stencil is smaller than the %ux%u render target",
                               depth->desc().Width, depth->desc().Height, target->desc().Width, target->desc().Height);
        if (depth->desc().MultiSampleType != target->desc().MultiSampleType)
            return invalidCall("SetRenderTarget: the render target has %u samples, the depth-stencil %u",
                               unsigned(target->desc().MultiSampleType), unsigned(depth->desc().MultiSampleType));
    }
    m_renderTarget.reset(target);
    m_depthStencil.reset(depth);
    // Even with the same target and while a state block records (reference §2.9).
    resetViewport();
    return D3D_OK;
}

HRESULT Device::GetRenderTarget(IDirect3DSurface8** ppRenderTarget) {
    auto guard = lock();
    if (ppRenderTarget == nullptr) return invalidCall("GetRenderTarget: NULL output pointer");
    m_renderTarget->AddRef();
    *ppRenderTarget = m_renderTarget.get();
    return D3D_OK;
}

HRESULT Device::GetDepthStencilSurface(IDirect3DSurface8** ppZStencilSurface) {
    auto guard = lock();
    if (ppZStencilSurface == nullptr) return invalidCall("GetDepthStencilSurface: NULL output pointer");
    if (!m_depthStencil) {
        *ppZStencilSurface = nullptr;
        return failWith(D3DERR_NOTFOUND, "GetDepthStencilSurface: no depth-stencil surface is bound");
    }
    m_depthStencil->AddRef();
    *ppZStencilSurface = m_depthStencil.get();
    return D3D_OK;
}

}  // namespace d3d8cpu::api
