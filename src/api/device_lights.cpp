// IDirect3DDevice8: lights. Any index may be used; LightEnable on an index
// never set creates the default light first (reference §2.2, §2.9).
#include "api/api_error.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/raw_value.h"
#include "api/state_block.h"

namespace d3d8cpu::api {

namespace {

bool isLightType(DWORD type) {
    return type == D3DLIGHT_POINT || type == D3DLIGHT_SPOT || type == D3DLIGHT_DIRECTIONAL;
}

// GetLightEnable reports an enabled light as 128, not TRUE (reference §2.9).
constexpr BOOL kLightEnabled = 128;

}  // namespace

HRESULT Device::SetLight(DWORD index, const D3DLIGHT8* light) {
    auto guard = lock();
    if (light == nullptr) return invalidCall("SetLight: NULL light");
    if (!isLightType(rawValue(light->Type))) {
        return invalidCall("SetLight: light %u has type %u, not POINT, SPOT or DIRECTIONAL", index,
                           rawValue(light->Type));
    }
    if (m_recording) {
        m_recording->recordLight(index, *light);
    } else {
        m_state.lights[index].light = *light;
    }
    stateChanged(kFrozenGeometry);
    return D3D_OK;
}

HRESULT Device::GetLight(DWORD Index, D3DLIGHT8* pLight) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetLight: not available on a pure device");
    if (pLight == nullptr) return invalidCall("GetLight: NULL light");
    const auto it = m_state.lights.find(Index);
    if (it == m_state.lights.end()) return invalidCall("GetLight: light %u was never set", Index);
    *pLight = it->second.light;
    return D3D_OK;
}

// Enabling more lights than MaxActiveLights is accepted (reference §2.2).
HRESULT Device::LightEnable(DWORD Index, BOOL Enable) {
    auto guard = lock();
    if (m_recording) {
        m_recording->recordLightEnable(Index, Enable != FALSE);
        return D3D_OK;
    }
    auto [it, inserted] = m_state.lights.try_emplace(Index);
    if (inserted) it->second.light = defaultLight();
    it->second.enabled = Enable != FALSE;
    stateChanged(kFrozenGeometry);
    return D3D_OK;
}

HRESULT Device::GetLightEnable(DWORD Index, BOOL* pEnable) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetLightEnable: not available on a pure device");
    if (pEnable == nullptr) return invalidCall("GetLightEnable: NULL output pointer");
    const auto it = m_state.lights.find(Index);
    if (it == m_state.lights.end()) return invalidCall("GetLightEnable: light %u was never set", Index);
    *pEnable = it->second.enabled ? kLightEnabled : FALSE;
    return D3D_OK;
}

}  // namespace d3d8cpu::api
