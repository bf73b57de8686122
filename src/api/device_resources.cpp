// IDirect3DDevice8: resource creation (rules in resource_rules.h), the video
// memory budget and the managed resources' device copies.
#include "api/api_error.h"
#include "api/buffers.h"
#include "api/cube_texture.h"
#include "api/device.h"
#include "api/direct3d8.h"
#include "api/resource_rules.h"
#include "api/surface.h"
#include "api/swap_chain.h"
#include "api/texture.h"
#include "api/volume_texture.h"

namespace d3d8cpu::api {

namespace {

// Creates a texture of class T after the rules accepted the request; the out
// pointer follows the runtime: untouched for D3DFMT_UNKNOWN, NULL otherwise.
template <class T, class Interface>
HRESULT createTexture(const char* method, Device& device, const TextureRequest& request, Interface** out) {
    if (out == nullptr) return invalidCall("%s: NULL output pointer", method);
    TextureCreation creation{};
    const RuleResult rules = checkTexture(method, device.caps(), request, creation);
    if (FAILED(rules.hr)) {
        if (rules.clearOutput) *out = nullptr;
        return rules.hr;
    }
    T* texture = nullptr;
    const HRESULT hr = T::create(device, creation, &texture);
    *out = texture;
    return hr;
}

}  // namespace

bool Device::reserveVideoMemory(size_t bytes) {
    auto fits = [&] {
        size_t used = m_videoMemoryUsed.load();
        do {
            if (bytes > kVideoMemoryBytes - used) return false;
        } while (!m_videoMemoryUsed.compare_exchange_weak(used, used + bytes));
        return true;
    };
    if (fits()) return true;
    // As the runtime does when video memory runs out: evict the managed copies.
    auto guard = lock();
    evictManagedResources();
    return fits();
}

void Device::releaseVideoMemory(size_t bytes) { m_videoMemoryUsed -= bytes; }

void Device::evictManagedResources() {
    auto guard = lock();
    for (const auto& entry : m_objects)
        if (auto* texture = dynamic_cast<BaseTexture*>(entry.second)) texture->evictDeviceCopy();
}

// What is left of kVideoMemoryBytes, rounded down to whole megabytes.
UINT Device::GetAvailableTextureMem() {
    constexpr size_t kMegabyte = size_t(1) << 20;
    const size_t free = kVideoMemoryBytes - m_videoMemoryUsed.load();
    return UINT(free / kMegabyte * kMegabyte);
}

// Any byte count evicts every managed device copy (the runtime treats the
// argument as a hint; 0 means "all").
HRESULT Device::ResourceManagerDiscardBytes(DWORD Bytes) {
    (void)Bytes;
    evictManagedResources();
    return D3D_OK;
}

HRESULT Device::CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DTexture8** ppTexture) {
    auto guard = lock();
    const TextureRequest request{D3DRTYPE_TEXTURE, Width, Height, 1, Levels, Usage, Format, Pool};
    return createTexture<Texture>("CreateTexture", *this, request, ppTexture);
}

HRESULT Device::CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DVolumeTexture8** ppVolumeTexture) {
    auto guard = lock();
    const TextureRequest request{D3DRTYPE_VOLUMETEXTURE, Width, Height, Depth, Levels, Usage, Format, Pool};
    return createTexture<VolumeTexture>("CreateVolumeTexture", *this, request, ppVolumeTexture);
}

HRESULT Device::CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DCubeTexture8** ppCubeTexture) {
    auto guard = lock();
    const TextureRequest request{D3DRTYPE_CUBETEXTURE, EdgeLength, EdgeLength, 1, Levels, Usage, Format, Pool};
    return createTexture<CubeTexture>("CreateCubeTexture", *this, request, ppCubeTexture);
}

HRESULT Device::CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool, IDirect3DVertexBuffer8** ppVertexBuffer) {
    auto guard = lock();
    if (ppVertexBuffer == nullptr) return invalidCall("CreateVertexBuffer: NULL output pointer");
    const RuleResult rules = checkBuffer("CreateVertexBuffer", false, Length, Usage, D3DFMT_UNKNOWN, Pool);
    if (FAILED(rules.hr)) {
        *ppVertexBuffer = nullptr;
        return rules.hr;
    }
    VertexBuffer* buffer = nullptr;
    const HRESULT hr = VertexBuffer::create(*this, Length, Usage, FVF, Pool, &buffer);
    *ppVertexBuffer = buffer;
    return hr;
}

HRESULT Device::CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DIndexBuffer8** ppIndexBuffer) {
    auto guard = lock();
    if (ppIndexBuffer == nullptr) return invalidCall("CreateIndexBuffer: NULL output pointer");
    const RuleResult rules = checkBuffer("CreateIndexBuffer", true, Length, Usage, Format, Pool);
    if (FAILED(rules.hr)) {
        *ppIndexBuffer = nullptr;
        return rules.hr;
    }
    IndexBuffer* buffer = nullptr;
    const HRESULT hr = IndexBuffer::create(*this, Length, Usage, Format, Pool, &buffer);
    *ppIndexBuffer = buffer;
    return hr;
}

namespace {

D3DSURFACE_DESC surfaceDesc(D3DFORMAT format, DWORD usage, D3DPOOL pool, D3DMULTISAMPLE_TYPE multiSample, UINT width,
                            UINT height) {
    D3DSURFACE_DESC desc{};
    desc.Format = format;
    desc.Type = D3DRTYPE_SURFACE;
    desc.Usage = usage;
    desc.Pool = pool;
    desc.MultiSampleType = multiSample;
    desc.Width = width;
    desc.Height = height;
    return desc;
}

}  // namespace

HRESULT Device::checkSurfaceSamples(const char* method, D3DFORMAT format, D3DMULTISAMPLE_TYPE samples,
                                    IDirect3DSurface8** ppSurface) {
    if (samples == D3DMULTISAMPLE_NONE) return D3D_OK;
    if (SUCCEEDED(m_direct3d.CheckDeviceMultiSampleType(m_creation.AdapterOrdinal, m_creation.DeviceType, format,
                                                        m_swapChain->parameters().Windowed, samples)))
        return D3D_OK;
    *ppSurface = nullptr;
    return failWith(D3DERR_NOTAVAILABLE, "%s: %u samples of %s are not supported", method, unsigned(samples),
                    format::formatName(uint32_t(format)));
}

HRESULT Device::CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE MultiSample, BOOL Lockable, IDirect3DSurface8** ppSurface) {
    auto guard = lock();
    static constexpr const char* kMethod = "CreateRenderTarget";
    if (ppSurface == nullptr) return invalidCall("%s: NULL output pointer", kMethod);
    const RuleResult rules = checkSurface(kMethod, SurfaceRequestKind::RenderTarget, Width, Height, Format);
    if (FAILED(rules.hr)) {
        if (rules.clearOutput) *ppSurface = nullptr;
        return rules.hr;
    }
    if (const HRESULT hr = checkSurfaceSamples(kMethod, Format, MultiSample, ppSurface); FAILED(hr)) return hr;
    Surface* surface = nullptr;
    const HRESULT hr = Surface::create(kMethod, *this, RefPolicy::Standalone, SurfaceKind::RenderTarget,
                                       surfaceDesc(Format, D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT, MultiSample, Width,
                                                   Height),
                                       Lockable != FALSE, &surface);
    *ppSurface = surface;
    return hr;
}

HRESULT Device::CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE MultiSample, IDirect3DSurface8** ppSurface) {
    auto guard = lock();
    static constexpr const char* kMethod = "CreateDepthStencilSurface";
    if (ppSurface == nullptr) return invalidCall("%s: NULL output pointer", kMethod);
    const RuleResult rules = checkSurface(kMethod, SurfaceRequestKind::DepthStencil, Width, Height, Format);
    if (FAILED(rules.hr)) {
        if (rules.clearOutput) *ppSurface = nullptr;
        return rules.hr;
    }
    if (const HRESULT hr = checkSurfaceSamples(kMethod, Format, MultiSample, ppSurface); FAILED(hr)) return hr;
    const format::FormatInfo& info = *format::findFormat(uint32_t(Format));
    Surface* surface = nullptr;
    const HRESULT hr = Surface::create(kMethod, *this, RefPolicy::Standalone, SurfaceKind::DepthStencil,
                                       surfaceDesc(Format, D3DUSAGE_DEPTHSTENCIL, D3DPOOL_DEFAULT, MultiSample, Width,
                                                   Height),
                                       format::has(info.support, format::Support::LockableDepth), &surface);
    *ppSurface = surface;
    return hr;
}

// Image surfaces live in SYSTEMMEM (not SCRATCH) and take any format the
// runtime knows (reference §2.6).
HRESULT Device::CreateImageSurface(UINT Width, UINT Height, D3DFORMAT Format, IDirect3DSurface8** ppSurface) {
    auto guard = lock();
    static constexpr const char* kMethod = "CreateImageSurface";
    if (ppSurface == nullptr) return invalidCall("%s: NULL output pointer", kMethod);
    const RuleResult rules = checkSurface(kMethod, SurfaceRequestKind::Image, Width, Height, Format);
    if (FAILED(rules.hr)) {
        if (rules.clearOutput) *ppSurface = nullptr;
        return rules.hr;
    }
    Surface* surface = nullptr;
    const HRESULT hr = Surface::create(kMethod, *this, RefPolicy::Standalone, SurfaceKind::Image,
                                       surfaceDesc(Format, 0, D3DPOOL_SYSTEMMEM, D3DMULTISAMPLE_NONE, Width, Height),
                                       true, &surface);
    *ppSurface = surface;
    return hr;
}

}  // namespace d3d8cpu::api
