// IDirect3DSurface8: a 2-D array of pixels -- a texture level, a cube face, a
// back buffer, a render target, a depth-stencil surface or an image surface.
// The pixels live in a ResourceMemory shared with the draws that use them;
// levels and faces use their texture's memory.
#pragma once

#include <d3d8.h>

#include "api/device_object.h"
#include "api/dirty_region.h"
#include "api/resource_storage.h"
#include "format/format_info.h"

namespace d3d8cpu::api {

class BaseTexture;

// What a surface is decides its lock rules (reference §2.4): only 2-D
// texture levels skip the rectangle checks and allow an unmatched unlock.
enum class SurfaceKind { TextureLevel, CubeFace, Image, RenderTarget, DepthStencil, BackBuffer };

class Surface final : public IDirect3DSurface8, public DeviceObject {
public:
    // A surface with memory of its own: standalone (image surface, render
    // target, depth-stencil) or implicit (back buffer, auto depth-stencil).
    // `desc.Size` is filled in here. DEFAULT-pool surfaces count against the
    // device's video memory. Returns D3D_OK, E_OUTOFMEMORY or
    // D3DERR_OUTOFVIDEOMEMORY; *out is set only on success.
    // `method` names the API call in diagnostics.
    static HRESULT create(const char* method, Device& device, RefPolicy policy, SurfaceKind kind,
                          D3DSURFACE_DESC desc, bool lockable, Surface** out);
    // A level or cube face of `container`, in the container's memory.
    Surface(Device& device, BaseTexture& container, SurfaceKind kind, const D3DSURFACE_DESC& desc, UINT face,
            UINT level, bool lockable);
    ~Surface() override;

    const D3DSURFACE_DESC& desc() const { return m_desc; }
    const format::FormatInfo& formatInfo() const { return *m_format; }
    SurfaceKind kind() const { return m_kind; }
    bool isLockable() const { return m_lockable; }
    bool isLocked() const { return m_locked; }
    bool isDepthStencil() const { return (m_desc.Usage & D3DUSAGE_DEPTHSTENCIL) != 0 || format::isDepthFormat(*m_format); }
    bool isMultisampled() const { return m_desc.MultiSampleType != D3DMULTISAMPLE_NONE; }
    BaseTexture* texture() const { return m_texture; }
    UINT face() const { return m_face; }
    UINT level() const { return m_level; }
    TexelBox wholeBox() const { return TexelBox{0, 0, 0, m_desc.Width, m_desc.Height, 1}; }

    // The memory the application locks (for a managed texture level, the
    // system copy). Render targets and depth buffers are drawn into here.
    SurfaceStorage storage() const;
    // storage()'s memory, offset and pitch, without a copy of the reference
    // (a draw's freeze asks every time).
    SurfaceAddress storageAddress() const;
    // After the device itself changed texels of `box` (CopyRects, Clear,
    // GetFrontBuffer, drawing): a SYSTEMMEM texture level becomes dirty there,
    // a managed level's device copy gets the same texels, caches see a new version.
    void contentsChanged(const TexelBox& box);
    // Present's rotation: back buffers trade their pixels, not their
    // identities (surfaces with memory of their own only).
    void setStorage(SurfaceStorage storage) { m_storage = std::move(storage); }

    // IUnknown
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** ppvObj) override;
    ULONG STDMETHODCALLTYPE AddRef() override { return addRef(); }
    ULONG STDMETHODCALLTYPE Release() override { return release(); }
    // IDirect3DSurface8
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8** ppDevice) override;
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID refguid, const void* data, DWORD data_size, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID refguid, void* pData, DWORD* pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID refguid) override;
    HRESULT STDMETHODCALLTYPE GetContainer(REFIID riid, void** ppContainer) override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DSURFACE_DESC* pDesc) override;
    HRESULT STDMETHODCALLTYPE LockRect(D3DLOCKED_RECT* locked_rect, const RECT* rect, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect() override;

    IUnknown* comPointer() override { return static_cast<IDirect3DSurface8*>(this); }

private:
    Surface(Device& device, RefPolicy policy, SurfaceKind kind, const D3DSURFACE_DESC& desc, SurfaceStorage storage,
            bool lockable, size_t videoMemory);

    D3DSURFACE_DESC m_desc;
    const format::FormatInfo* m_format;
    const SurfaceKind m_kind;
    SurfaceStorage m_storage;  // own memory; empty for levels (the texture has it)
    BaseTexture* const m_texture = nullptr;
    const UINT m_face = 0;
    const UINT m_level = 0;
    const bool m_lockable;
    bool m_locked = false;
    DWORD m_lockFlags = 0;
    size_t m_videoMemory = 0;  // bytes reserved from the device's video memory
};

}  // namespace d3d8cpu::api
