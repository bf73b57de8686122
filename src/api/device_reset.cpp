// IDirect3DDevice8: Reset and TestCooperativeLevel (reference §2.3). A
// headless device is never lost by focus changes; it is "not reset" only
// after a Reset failed, until a Reset succeeds.
#include "api/api_error.h"
#include "api/device.h"
#include "api/present_parameters.h"
#include "api/resource.h"
#include "api/surface.h"
#include "api/swap_chain.h"

namespace d3d8cpu::api {

HRESULT Device::TestCooperativeLevel() {
    auto guard = lock();
    return m_notReset ? D3DERR_DEVICENOTRESET : D3D_OK;
}

// Objects that are only bound (application count 0) do not block Reset; a
// contained level answers through its texture; implicit surfaces of the
// device's own chain count like DEFAULT-pool objects.
bool Device::defaultPoolObjectsHeld() const {
    for (const auto& [key, object] : m_objects) {
        if (object->policy() == RefPolicy::Contained || object->refCount() == 0) continue;
        if (const auto* resource = dynamic_cast<const Resource*>(object)) {
            if (resource->pool() == D3DPOOL_DEFAULT) return true;
        } else if (const auto* surface = dynamic_cast<const Surface*>(object)) {
            if (surface->desc().Pool == D3DPOOL_DEFAULT && object->policy() == RefPolicy::Standalone) return true;
        }
    }
    if (m_autoDepthStencil && m_autoDepthStencil->refCount() > 0) return true;
    return m_swapChain->backBufferReferenced();
}

HRESULT Device::Reset(D3DPRESENT_PARAMETERS* pPresentationParameters) {
    auto guard = lock();
    flushRendering();
    if (pPresentationParameters == nullptr) {
        m_notReset = true;
        return invalidCall("Reset: NULL presentation parameters");
    }
    PresentSetup setup;
    HRESULT hr = validatePresentParameters("Reset", *pPresentationParameters, m_creation.hFocusWindow,
                                           SwapChainKind::Implicit, setup);
    if (FAILED(hr)) {
        m_notReset = true;
        return hr;
    }
    if (defaultPoolObjectsHeld()) {
        m_notReset = true;
        return failWith(D3DERR_DEVICELOST,
                        "Reset: the application still holds a DEFAULT-pool resource or an implicit surface");
    }
    const D3DDISPLAYMODE previousMode = displayMode();
    setDisplayMode(setup.displayMode);
    // The managed device copies are rebuilt from the application's copies on
    // their next use, as after a real device loss.
    evictManagedResources();
    hr = buildPresentation("Reset", setup.parameters);
    if (FAILED(hr)) {
        setDisplayMode(previousMode);
        m_notReset = true;
        return hr;
    }
    endSceneForReset();
    writeBackPresentParameters(*pPresentationParameters, setup);
    return D3D_OK;
}

}  // namespace d3d8cpu::api
