// Swap chains: back buffers, the rotation of DISCARD / FLIP chains, and
// handing the presented image to the back end (see swap_chain.h).
#include "api/swap_chain.h"

#include "api/api_error.h"
#include "api/device.h"
#include "api/multisample.h"
#include "api/surface.h"
#include "format/surface_layout.h"

namespace d3d8cpu::api {

namespace {

present::GammaTables gammaTables(const D3DGAMMARAMP& ramp) {
    present::GammaTables tables{};
    tables.identity = true;
    for (unsigned i = 0; i < 256; ++i) {
        tables.red[i] = uint8_t(ramp.red[i] >> 8);
        tables.green[i] = uint8_t(ramp.green[i] >> 8);
        tables.blue[i] = uint8_t(ramp.blue[i] >> 8);
        tables.identity = tables.identity && tables.red[i] == i && tables.green[i] == i && tables.blue[i] == i;
    }
    return tables;
}

present::Rect toRect(const RECT& r) { return present::Rect{r.left, r.top, r.right, r.bottom}; }

}  // namespace

SwapChain::SwapChain(Device& device, const D3DPRESENT_PARAMETERS& parameters, std::unique_ptr<present::Backend> backend)
    : m_device(device), m_parameters(parameters), m_backend(std::move(backend)) {}

HRESULT SwapChain::create(const char* method, Device& device, const D3DPRESENT_PARAMETERS& parameters,
                          present::Size desktop, std::unique_ptr<SwapChain>& out) {
    present::BackendRequest request;
    request.window = parameters.hDeviceWindow ? parameters.hDeviceWindow : device.creationParameters().hFocusWindow;
    request.clientSize = present::Size{parameters.BackBufferWidth, parameters.BackBufferHeight};
    request.desktopSize = desktop;
    std::unique_ptr<SwapChain> chain(new SwapChain(device, parameters, present::createBackend(request)));

    D3DSURFACE_DESC desc{};
    desc.Format = parameters.BackBufferFormat;
    desc.Type = D3DRTYPE_SURFACE;
    desc.Usage = D3DUSAGE_RENDERTARGET;
    desc.Pool = D3DPOOL_DEFAULT;
    desc.MultiSampleType = parameters.MultiSampleType;
    desc.Width = parameters.BackBufferWidth;
    desc.Height = parameters.BackBufferHeight;
    const bool lockable = (parameters.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER) != 0;
    for (UINT i = 0; i < parameters.BackBufferCount; ++i) {
        Surface* surface = nullptr;
        const HRESULT hr =
            Surface::create(method, device, RefPolicy::Implicit, SurfaceKind::BackBuffer, desc, lockable, &surface);
        if (FAILED(hr)) return hr;
        chain->m_backBuffers.emplace_back(surface);
    }
    if (chain->rotates()) {
        const format::FormatInfo& info = chain->m_backBuffers[0]->formatInfo();
        const std::optional<format::SurfaceLayout> layout = format::surfaceLayout(info, desc.Width, desc.Height);
        if (!layout || !device.reserveVideoMemory(layout->bytes))
            return failWith(D3DERR_OUTOFVIDEOMEMORY, "%s: no video memory for the front buffer", method);
        chain->m_frontVideoMemory = layout->bytes;
        // One plane per sample, like the back buffers it trades storage with.
        chain->m_front = SurfaceStorage{
            core::ResourceMemory::allocate(size_t(layout->bytes) * samplePlanes(desc.MultiSampleType)), 0,
            layout->rowPitch, layout->slicePitch};
        if (!chain->m_front.memory) return failWith(E_OUTOFMEMORY, "%s: cannot allocate the front buffer", method);
    }
    out = std::move(chain);
    return D3D_OK;
}

SwapChain::~SwapChain() {
    for (auto& surface : m_backBuffers)
        if (surface->refCount() > 0 || surface->bindingCount() > 0) m_device.keepOrphan(std::move(surface));
    m_backBuffers.clear();
    m_device.releaseVideoMemory(m_frontVideoMemory);
}

bool SwapChain::rotates() const {
    const D3DSWAPEFFECT effect = m_parameters.SwapEffect;
    return effect == D3DSWAPEFFECT_FLIP || (effect == D3DSWAPEFFECT_DISCARD && m_backBuffers.size() > 1);
}

bool SwapChain::backBufferReferenced() const {
    for (const auto& surface : m_backBuffers)
        if (surface->refCount() > 0) return true;
    return false;
}

HRESULT SwapChain::present(const char* method, const RECT* src_rect, const RECT* dst_rect, HWND dst_window_override,
                           const D3DGAMMARAMP& gamma) {
    m_device.flushRendering();  // the frame's queued draws
    for (const auto& surface : m_backBuffers)
        if (surface->isLocked()) return invalidCall("%s: a back buffer is locked", method);
    Surface& first = *m_backBuffers[0];
    const present::Size client = m_backend->clientSize();
    const present::Rect source =
        src_rect ? toRect(*src_rect) : present::Rect{0, 0, int32_t(first.desc().Width), int32_t(first.desc().Height)};
    const present::Rect destination =
        dst_rect ? toRect(*dst_rect) : present::Rect{0, 0, int32_t(client.width), int32_t(client.height)};

    if (rotates()) {
        SurfaceStorage presented = first.storage();
        for (size_t i = 0; i + 1 < m_backBuffers.size(); ++i) m_backBuffers[i]->setStorage(m_backBuffers[i + 1]->storage());
        m_backBuffers.back()->setStorage(std::move(m_front));
        m_front = std::move(presented);
    }
    SurfaceStorage shown = rotates() ? m_front : first.storage();
    if (first.isMultisampled()) {
        // The back end shows the resolved image (api/multisample.h).
        const D3DSURFACE_DESC& desc = first.desc();
        if (!m_resolved.memory) {
            const auto layout = format::surfaceLayout(first.formatInfo(), desc.Width, desc.Height);
            if (!layout) return failWith(E_OUTOFMEMORY, "%s: cannot resolve the back buffer", method);
            m_resolved = SurfaceStorage{core::ResourceMemory::allocate(layout->bytes), 0, layout->rowPitch,
                                        layout->slicePitch};
            if (!m_resolved.memory) return failWith(E_OUTOFMEMORY, "%s: cannot resolve the back buffer", method);
        }
        resolveStorage(shown, desc, m_resolved.bits(), m_resolved.pitch);
        shown = m_resolved;
    }
    const present::Frame frame{&first.formatInfo(), shown.bits(), shown.pitch, first.desc().Width,
                               first.desc().Height};
    // Converted on the renderer's threads, each row on the core that rendered it.
    present::RowBands bands;
    bands.owner = &m_device;
    bands.split = [](void* device, uint32_t count, present::RowBands::Rows rows, void* context) {
        static_cast<Device*>(device)->forEachRenderBand(count, rows, context);
    };
    m_backend->present(frame, source, destination, gammaTables(gamma), dst_window_override, bands);
    return D3D_OK;
}

void SwapChain::readFrontBuffer(Surface& destination, present::Size desktop) const {
    m_device.flushRendering();  // the destination may be used by queued draws
    const SurfaceStorage target = destination.storage();
    m_backend->readFrontBuffer(reinterpret_cast<uint32_t*>(target.bits()), desktop.width, desktop.height,
                               target.pitch / sizeof(uint32_t));
    destination.contentsChanged(TexelBox{0, 0, 0, desktop.width, desktop.height, 1});
}

}  // namespace d3d8cpu::api
