// IDirect3DSurface8: creation, containers and the lock rules of reference
// §2.4 (texture levels are not rect-validated, the other kinds are and zero
// the output on failure).
#include "api/surface.h"

#include "api/multisample.h"

#include "api/api_error.h"
#include "api/base_texture.h"
#include "api/device.h"
#include "api/lock_rules.h"
#include "api/multisample.h"
#include "format/surface_layout.h"

namespace d3d8cpu::api {

namespace {

const char* kindName(SurfaceKind kind) {
    switch (kind) {
        case SurfaceKind::TextureLevel: return "texture level";
        case SurfaceKind::CubeFace: return "cube face";
        case SurfaceKind::Image: return "image surface";
        case SurfaceKind::RenderTarget: return "render target";
        case SurfaceKind::DepthStencil: return "depth-stencil surface";
        case SurfaceKind::BackBuffer: return "back buffer";
    }
    return "surface";
}

void zeroLockedRect(D3DLOCKED_RECT* locked) {
    locked->pBits = nullptr;
    locked->Pitch = 0;
}

TexelBox clipToSurface(const RECT& rect, uint32_t width, uint32_t height) {
    auto clamp = [](LONG v, uint32_t limit) { return v < 0 ? 0u : (uint32_t(v) > limit ? limit : uint32_t(v)); };
    return TexelBox{clamp(rect.left, width), clamp(rect.top, height), 0, clamp(rect.right, width),
                    clamp(rect.bottom, height), 1};
}

}  // namespace

HRESULT Surface::create(const char* method, Device& device, RefPolicy policy, SurfaceKind kind,
                        D3DSURFACE_DESC desc, bool lockable, Surface** out) {
    const format::FormatInfo* info = format::findFormat(uint32_t(desc.Format));
    const std::optional<format::SurfaceLayout> layout =
        info ? format::surfaceLayout(*info, desc.Width, desc.Height) : std::nullopt;
    if (!layout)
        return failWith(E_OUTOFMEMORY, "%s: a %ux%u %s %s is too large", method, desc.Width, desc.Height,
                        format::formatName(uint32_t(desc.Format)), kindName(kind));
    // A multisampled surface holds one plane per sample (api/multisample.h).
    const uint64_t bytes = uint64_t(layout->bytes) * samplePlanes(desc.MultiSampleType);
    if (bytes > format::kMaxResourceBytes)
        return failWith(E_OUTOFMEMORY, "%s: a %ux%u %s %s is too large", method, desc.Width, desc.Height,
                        format::formatName(uint32_t(desc.Format)), kindName(kind));
    size_t videoMemory = 0;
    if (desc.Pool == D3DPOOL_DEFAULT) {
        if (!device.reserveVideoMemory(size_t(bytes)))
            return failWith(D3DERR_OUTOFVIDEOMEMORY, "%s: %llu bytes exceed the available video memory", method,
                            static_cast<unsigned long long>(bytes));
        videoMemory = size_t(bytes);
    }
    auto memory = core::ResourceMemory::allocate(size_t(bytes));
    if (!memory) {
        device.releaseVideoMemory(videoMemory);
        return failWith(E_OUTOFMEMORY, "%s: cannot allocate %llu bytes", method, static_cast<unsigned long long>(bytes));
    }
    desc.Size = layout->bytes;
    SurfaceStorage storage{std::move(memory), 0, layout->rowPitch, layout->slicePitch};
    auto* surface = new Surface(device, policy, kind, desc, std::move(storage), lockable, videoMemory);
    device.adoptObject(*surface);
    *out = surface;
    return D3D_OK;
}

Surface::Surface(Device& device, RefPolicy policy, SurfaceKind kind, const D3DSURFACE_DESC& desc,
                 SurfaceStorage storage, bool lockable, size_t videoMemory)
    : DeviceObject(device, policy), m_desc(desc), m_format(format::findFormat(uint32_t(desc.Format))),
      m_kind(kind), m_storage(std::move(storage)), m_lockable(lockable), m_videoMemory(videoMemory) {}

Surface::Surface(Device& device, BaseTexture& container, SurfaceKind kind, const D3DSURFACE_DESC& desc, UINT face,
                 UINT level, bool lockable)
    : DeviceObject(device, RefPolicy::Contained, &container), m_desc(desc),
      m_format(format::findFormat(uint32_t(desc.Format))), m_kind(kind), m_texture(&container), m_face(face),
      m_level(level), m_lockable(lockable) {}

Surface::~Surface() { device().releaseVideoMemory(m_videoMemory); }

SurfaceStorage Surface::storage() const { return m_texture ? m_texture->storage(m_face, m_level) : m_storage; }

SurfaceAddress Surface::storageAddress() const {
    if (m_texture) return m_texture->storageAddress(m_face, m_level);
    return SurfaceAddress{m_storage.memory.get(), m_storage.offset, m_storage.pitch};
}

void Surface::contentsChanged(const TexelBox& box) {
    if (m_texture) {
        m_texture->contentsChanged(m_face, m_level, box);
        return;
    }
    m_storage.memory->markChanged();
}

HRESULT Surface::QueryInterface(REFIID riid, void** ppvObj) {
    return queryInterface(this, riid, ppvObj, {&IID_IDirect3DSurface8});
}

HRESULT Surface::GetDevice(IDirect3DDevice8** ppDevice) {
    if (ppDevice == nullptr) return invalidCall("IDirect3DSurface8::GetDevice: NULL output pointer");
    device().AddRef();
    *ppDevice = &device();
    return D3D_OK;
}

HRESULT Surface::SetPrivateData(REFGUID refguid, const void* data, DWORD data_size, DWORD flags) {
    auto guard = device().lock();
    return privateData().set("IDirect3DSurface8::SetPrivateData", refguid, data, data_size, flags);
}

HRESULT Surface::GetPrivateData(REFGUID refguid, void* pData, DWORD* pSizeOfData) {
    auto guard = device().lock();
    return privateData().get("IDirect3DSurface8::GetPrivateData", refguid, pData, pSizeOfData);
}

HRESULT Surface::FreePrivateData(REFGUID refguid) {
    auto guard = device().lock();
    return privateData().free("IDirect3DSurface8::FreePrivateData", refguid);
}

// Levels and faces answer for their texture (any of its interfaces, the
// surface's own IID gives E_NOINTERFACE); every other surface for the device
// (reference §2.11).
HRESULT Surface::GetContainer(REFIID riid, void** ppContainer) {
    if (ppContainer == nullptr) return invalidCall("IDirect3DSurface8::GetContainer: NULL output pointer");
    if (m_texture) return m_texture->comPointer()->QueryInterface(riid, ppContainer);
    return device().QueryInterface(riid, ppContainer);
}

HRESULT Surface::GetDesc(D3DSURFACE_DESC* pDesc) {
    if (pDesc == nullptr) return invalidCall("IDirect3DSurface8::GetDesc: NULL description pointer");
    *pDesc = m_desc;
    return D3D_OK;
}

HRESULT Surface::LockRect(D3DLOCKED_RECT* locked_rect, const RECT* rect, DWORD flags) {
    auto guard = device().lock();
    device().flushRendering();  // queued draws may render into or sample it
    if (locked_rect == nullptr) return invalidCall("IDirect3DSurface8::LockRect: NULL locked-rect pointer");
    const bool validated = m_kind != SurfaceKind::TextureLevel;
    if (!m_lockable) {
        zeroLockedRect(locked_rect);
        return invalidCall("IDirect3DSurface8::LockRect: this %s (%s pool) is not lockable", kindName(m_kind),
                           m_desc.Pool == D3DPOOL_DEFAULT ? "DEFAULT" : "non-DEFAULT");
    }
    if (m_locked) {
        if (validated) zeroLockedRect(locked_rect);
        return invalidCall("IDirect3DSurface8::LockRect: the %s is already locked", kindName(m_kind));
    }
    TexelBox dirty = wholeBox();
    if (rect != nullptr) {
        const std::optional<TexelBox> box = boxFromRect(*rect);
        const bool inBounds = box && lockBoxValid(*m_format, *box, m_desc.Width, m_desc.Height, 1, LockCheck::InBounds);
        if (validated && !inBounds) {
            zeroLockedRect(locked_rect);
            return invalidCall("IDirect3DSurface8::LockRect: rect {%d,%d,%d,%d} is empty or outside the %ux%u %s",
                               int(rect->left), int(rect->top), int(rect->right), int(rect->bottom), m_desc.Width,
                               m_desc.Height, kindName(m_kind));
        }
        // Partial blocks can only be locked where the runtime keeps a system copy.
        if (m_desc.Pool == D3DPOOL_DEFAULT && m_format->blockWidth * m_format->blockHeight > 1 &&
            !(inBounds && isBlockAligned(*m_format, *box, m_desc.Width, m_desc.Height))) {
            zeroLockedRect(locked_rect);
            return invalidCall("IDirect3DSurface8::LockRect: rect {%d,%d,%d,%d} is not aligned to the %ux%u blocks of %s",
                               int(rect->left), int(rect->top), int(rect->right), int(rect->bottom),
                               m_format->blockWidth, m_format->blockHeight, m_format->name);
        }
        dirty = clipToSurface(*rect, m_desc.Width, m_desc.Height);
    }
    const SurfaceStorage where = storage();
    const ptrdiff_t offset =
        rect ? lockOffset(*m_format, rect->left, rect->top, 0, where.pitch, where.slicePitch) : 0;
    // Unvalidated level rects may point outside the level, as on Windows: no
    // pointer arithmetic on the C++ object, just the address.
    locked_rect->pBits = reinterpret_cast<void*>(reinterpret_cast<uintptr_t>(where.bits()) + uintptr_t(offset));
    locked_rect->Pitch = INT(where.pitch);
    m_locked = true;
    m_lockFlags = flags;
    if (m_texture) m_texture->lockedForWrite(m_face, m_level, dirty, flags);
    return D3D_OK;
}

HRESULT Surface::UnlockRect() {
    auto guard = device().lock();
    if (!m_locked) {
        // An unmatched unlock of a 2-D texture level succeeds (reference §2.2).
        if (m_kind == SurfaceKind::TextureLevel) return D3D_OK;
        return invalidCall("IDirect3DSurface8::UnlockRect: the %s is not locked", kindName(m_kind));
    }
    m_locked = false;
    if ((m_lockFlags & D3DLOCK_READONLY) == 0) storage().memory->markChanged();
    return D3D_OK;
}

}  // namespace d3d8cpu::api
