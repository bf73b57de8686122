// IDirect3DDevice8: construction and destruction, IUnknown, the object
// registry, the device lock, and the queries about the device itself.
#include <cstdlib>

#include "api/api_error.h"
#include "api/base_texture.h"
#include "api/buffers.h"
#include "api/caps.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/device_threads.h"
#include "api/direct3d8.h"
#include "api/draw_merge.h"
#include "api/sampled_texture_cache.h"
#include "api/state_block.h"
#include "api/surface.h"
#include "api/swap_chain.h"

namespace d3d8cpu::api {

Device::Device(Direct3D8& direct3d, const D3DDEVICE_CREATION_PARAMETERS& creation)
    : m_direct3d(direct3d),
      m_creation(creation),
      m_threads(renderThreadOption(creation.DeviceType, std::getenv("D3D8CPU_THREADS"))),
      m_caps(deviceCaps(creation.AdapterOrdinal, creation.DeviceType)),
      m_sampledTextures(std::make_unique<SampledTextureCache>()) {
    if (m_creation.BehaviorFlags & D3DCREATE_MULTITHREADED) m_mutex = std::make_unique<std::recursive_mutex>();
    m_direct3d.AddRef();
}

Device::~Device() {
    // Unbinding may free objects the application has already released; they
    // unregister themselves while the device is still whole.
    if (m_merge && m_merge->pending()) commitMergedDraw();
    m_renderer.reset();  // renders what is queued and stops the render thread
    m_recording.reset();
    m_stateBlocks.clear();
    m_state = DeviceState{};
    m_renderTarget.reset(nullptr);
    m_depthStencil.reset(nullptr);
    m_swapChain.reset();
    m_autoDepthStencil.reset();
    m_orphans.clear();
    m_direct3d.Release();
}

HRESULT Device::QueryInterface(REFIID riid, void** ppvObj) {
    if (ppvObj == nullptr) return failWith(E_POINTER, "IDirect3DDevice8::QueryInterface: NULL output pointer");
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DDevice8)) {
        AddRef();
        *ppvObj = static_cast<IDirect3DDevice8*>(this);
        return S_OK;
    }
    *ppvObj = nullptr;
    return E_NOINTERFACE;
}

ULONG Device::AddRef() { return ++m_refs; }

ULONG Device::Release() {
    const ULONG refs = --m_refs;
    if (refs == 0) delete this;
    return refs;
}

void Device::adoptObject(DeviceObject& object) {
    auto guard = lock();
    object.m_registryKey = object.comPointer();
    m_objects[object.m_registryKey] = &object;
}

void Device::forgetObject(DeviceObject& object) {
    if (object.m_registryKey == nullptr) return;
    auto guard = lock();
    m_objects.erase(object.m_registryKey);
    m_sampledTextures->forget(&object);
}

DeviceObject* Device::findObject(const void* pointer) const {
    if (pointer == nullptr) return nullptr;
    auto guard = lock();
    const auto it = m_objects.find(pointer);
    return it == m_objects.end() ? nullptr : it->second;
}

std::unique_lock<std::recursive_mutex> Device::lock() const {
    if (!m_mutex) return {};
    return std::unique_lock<std::recursive_mutex>(*m_mutex);
}

HRESULT Device::GetDirect3D(IDirect3D8** ppD3D8) {
    if (ppD3D8 == nullptr) return invalidCall("GetDirect3D: NULL output pointer");
    m_direct3d.AddRef();
    *ppD3D8 = &m_direct3d;
    return D3D_OK;
}

HRESULT Device::GetDeviceCaps(D3DCAPS8* pCaps) {
    if (pCaps == nullptr) return invalidCall("GetDeviceCaps: NULL caps");
    *pCaps = m_caps;
    return D3D_OK;
}

// The adapter's mode as this device sees it: the desktop when windowed, the
// device's own mode when fullscreen (headless the desktop never changes).
HRESULT Device::GetDisplayMode(D3DDISPLAYMODE* pMode) {
    auto guard = lock();
    if (pMode == nullptr) return invalidCall("GetDisplayMode: NULL mode");
    *pMode = m_displayMode;
    return D3D_OK;
}

HRESULT Device::GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS* pParameters) {
    if (pParameters == nullptr) return invalidCall("GetCreationParameters: NULL parameters");
    *pParameters = m_creation;
    return D3D_OK;
}

// Reference §2.11: ids 0-3 are not device information (E_FAIL); the others a
// D3D8 runtime knows, 4 to 255 (RESOURCEMANAGER and VERTEXSTATS included, which
// only the debug runtime collects), are unavailable (S_FALSE). Nothing is
// written.
HRESULT Device::GetInfo(DWORD DevInfoID, void* pDevInfoStruct, DWORD DevInfoStructSize) {
    (void)pDevInfoStruct;
    (void)DevInfoStructSize;
    if (DevInfoID < 4 || DevInfoID > 255) {
        return failWith(E_FAIL, "GetInfo: %u is not a device information id", unsigned(DevInfoID));
    }
    return S_FALSE;
}
}  // namespace d3d8cpu::api
