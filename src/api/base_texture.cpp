// Texture memory, dirty regions and the managed device copy (see
// base_texture.h for the pool rules).
#include "api/base_texture.h"

#include "api/api_error.h"
#include "api/device.h"
#include "api/surface_copy.h"

namespace d3d8cpu::api {

HRESULT BaseTexture::allocate(const char* method, Device& device, const TextureCreation& creation,
                              TextureAllocation& out) {
    const format::FormatInfo* info = format::findFormat(uint32_t(creation.format));
    const LevelPacking packing = creation.pool == D3DPOOL_DEFAULT ? LevelPacking::Aligned : LevelPacking::Contiguous;
    if (info)
        out.layout = TextureLayout::create(*info, creation.width, creation.height, creation.depth, creation.levels,
                                           creation.faces, packing);
    if (!out.layout)
        return failWith(E_OUTOFMEMORY, "%s: %ux%ux%u %s with %u levels is too large", method, creation.width,
                        creation.height, creation.depth, format::formatName(uint32_t(creation.format)),
                        creation.levels);
    const size_t bytes = out.layout->totalBytes();
    if (creation.pool == D3DPOOL_DEFAULT) {
        if (!device.reserveVideoMemory(bytes))
            return failWith(D3DERR_OUTOFVIDEOMEMORY, "%s: %zu bytes exceed the available video memory", method,
                            bytes);
        out.videoMemory = bytes;
    }
    out.memory = core::ResourceMemory::allocate(bytes);
    if (!out.memory) {
        device.releaseVideoMemory(out.videoMemory);
        out.videoMemory = 0;
        return failWith(E_OUTOFMEMORY, "%s: cannot allocate %zu bytes", method, bytes);
    }
    return D3D_OK;
}

BaseTexture::BaseTexture(Device& device, const TextureCreation& creation, TextureAllocation allocation)
    : Resource(device, RefPolicy::Standalone, creation.type, creation.pool, creation.usage), m_creation(creation),
      m_layout(std::move(*allocation.layout)), m_memory(std::move(allocation.memory)),
      m_videoMemory(allocation.videoMemory) {
    // A new texture is dirty all over (reference §1.4.9 item 1).
    for (DirtyRegion& region : m_dirty) region.addAll();
}

BaseTexture::~BaseTexture() { device().releaseVideoMemory(m_videoMemory); }

SurfaceStorage BaseTexture::storage(UINT face, UINT level) const {
    const SubresourceLayout& sub = m_layout.at(face, level);
    return SurfaceStorage{m_memory, sub.offset, sub.layout.rowPitch, sub.layout.slicePitch};
}

SurfaceAddress BaseTexture::storageAddress(UINT face, UINT level) const {
    const SubresourceLayout& sub = m_layout.at(face, level);
    return SurfaceAddress{m_memory.get(), sub.offset, sub.layout.rowPitch};
}

SurfaceStorage BaseTexture::sampledStorage(UINT face, UINT level) const {
    if (!m_deviceMemory) return storage(face, level);
    const SubresourceLayout& sub = m_layout.at(face, level);
    return SurfaceStorage{m_deviceMemory, sub.offset, sub.layout.rowPitch, sub.layout.slicePitch};
}

void BaseTexture::prepareForDraw() {
    if (pool() != D3DPOOL_MANAGED) return;
    if (!m_deviceMemory) {
        const size_t bytes = m_layout.totalBytes();
        // Without video memory to spare the draw samples the application's copy.
        if (!device().reserveVideoMemory(bytes)) return;
        m_deviceMemory = core::ResourceMemory::allocate(bytes);
        if (!m_deviceMemory) {
            device().releaseVideoMemory(bytes);
            return;
        }
        m_videoMemory = bytes;
        for (DirtyRegion& region : m_dirty) region.addAll();
    }
    bool changed = false;
    for (UINT face = 0; face < faceCount(); ++face) {
        DirtyRegion& region = m_dirty[face];
        if (region.isEmpty()) continue;
        // The upload writes the device copy queued draws may sample.
        if (!changed) device().flushRendering();
        for (UINT level = 0; level < levelCount(); ++level) {
            const format::SurfaceLayout& layout = m_layout.at(face, level).layout;
            const TexelBox box = region.forLevel(level, layout.width, layout.height, layout.depth);
            copyBlocks(formatInfo(), storage(face, level), box, sampledStorage(face, level), box.left, box.top,
                       box.front);
        }
        region.clear();
        changed = true;
    }
    if (changed) m_deviceMemory->markChanged();
}

void BaseTexture::evictDeviceCopy() {
    if (!m_deviceMemory) return;
    m_deviceMemory.reset();
    device().releaseVideoMemory(m_videoMemory);
    m_videoMemory = 0;
}

void BaseTexture::lockedForWrite(UINT face, UINT level, const TexelBox& box, DWORD flags) {
    if (flags & (D3DLOCK_READONLY | D3DLOCK_NO_DIRTY_UPDATE)) return;
    m_dirty[face].add(box, level);
}

void BaseTexture::copyToDeviceCopy(UINT face, UINT level, const TexelBox& box) {
    copyBlocks(formatInfo(), storage(face, level), box, sampledStorage(face, level), box.left, box.top, box.front);
    m_deviceMemory->markChanged();
}

// CopyRects into a SYSTEMMEM texture dirties it; into a MANAGED one it
// updates both copies (reference §1.4.9 items 6 and 7).
void BaseTexture::contentsChanged(UINT face, UINT level, const TexelBox& box) {
    m_memory->markChanged();
    if (pool() == D3DPOOL_SYSTEMMEM) m_dirty[face].add(box, level);
    if (pool() == D3DPOOL_MANAGED && m_deviceMemory) copyToDeviceCopy(face, level, box);
}

HRESULT BaseTexture::addDirty(const char* method, UINT face, const TexelBox* box) {
    if (box == nullptr) {
        m_dirty[face].addAll();
        return D3D_OK;
    }
    const format::SurfaceLayout& top = levelLayout(0);
    if (box->empty() || box->right > top.width || box->bottom > top.height || box->back > top.depth)
        return invalidCall("%s: box {%u,%u,%u - %u,%u,%u} is empty or outside the %ux%ux%u level 0", method,
                           box->left, box->top, box->front, box->right, box->bottom, box->back, top.width,
                           top.height, top.depth);
    m_dirty[face].add(*box, 0);
    return D3D_OK;
}

DWORD BaseTexture::setLod(DWORD lod) {
    if (pool() != D3DPOOL_MANAGED) return 0;
    const DWORD previous = m_lod;
    m_lod = lod < levelCount() ? lod : levelCount() - 1;
    return previous;
}

}  // namespace d3d8cpu::api
