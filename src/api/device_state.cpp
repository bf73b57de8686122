// IDirect3DDevice8: render states, transforms, viewport, material, clip planes
// and clip status; resetState, and where Set* calls write while a state block
// records.
#include <cstdint>

#include "api/api_error.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/raw_value.h"
#include "api/render_state_table.h"
#include "api/state_block.h"
#include "api/surface.h"
#include "api/texture_stage_state_table.h"

namespace d3d8cpu::api {

namespace {

constexpr D3DMATRIX identityMatrix() {
    D3DMATRIX m{};
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    return m;
}

// Row-vector convention: a * b applies a first, then b.
D3DMATRIX multiply(const D3DMATRIX& a, const D3DMATRIX& b) {
    D3DMATRIX r{};
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) sum += a.m[i][k] * b.m[k][j];
            r.m[i][j] = sum;
        }
    }
    return r;
}

}  // namespace

DeviceState& Device::targetState() { return m_recording ? m_recording->values() : m_state; }

StateMask* Device::recordingMask() { return m_recording ? &m_recording->mask() : nullptr; }

void Device::resetState(const D3DPRESENT_PARAMETERS& parameters) {
    auto guard = lock();
    m_state = DeviceState{};

    RenderStateDefaults defaults;
    defaults.autoDepthStencil = parameters.EnableAutoDepthStencil != FALSE;
    defaults.maxPointSize = m_caps.MaxPointSize;
    defaults.softwareVertexProcessing = (m_creation.BehaviorFlags & D3DCREATE_SOFTWARE_VERTEXPROCESSING) != 0;
    for (const RenderStateInfo& info : renderStateTable()) {
        m_state.renderStates[info.state] = renderStateDefault(info, defaults);
    }
    for (unsigned stage = 0; stage < kTextureStageCount; ++stage) {
        for (const TextureStageStateInfo& info : textureStageStateTable()) {
            m_state.textureStageStates[stage][info.type] = textureStageStateDefault(info, stage);
        }
    }
    for (unsigned slot = 0; slot < kTransformSlotCount; ++slot) m_state.transform(slot) = identityMatrix();

    // The intersection is the AND of the clip codes of every vertex drawn:
    // before any draw every bit is still set.
    m_state.clipStatus = D3DCLIPSTATUS8{0, 0xffffffff};

    m_state.viewport = D3DVIEWPORT8{0, 0, parameters.BackBufferWidth, parameters.BackBufferHeight, 0.0f, 1.0f};
    if (m_renderTarget) resetViewport();
    stateChanged(kFrozenAll);
}

void Device::resetViewport() {
    auto guard = lock();
    if (!m_renderTarget) return;
    const D3DSURFACE_DESC& desc = m_renderTarget->desc();
    m_state.viewport = D3DVIEWPORT8{0, 0, desc.Width, desc.Height, 0.0f, 1.0f};
    stateChanged(kFrozenGeometry | kFrozenOutput);
}

HRESULT Device::SetTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX* matrix) {
    auto guard = lock();
    const int slot = transformSlot(rawValue(state));
    if (slot < 0) return invalidCall("SetTransform: %u is not a D3DTRANSFORMSTATETYPE", rawValue(state));
    if (matrix == nullptr) return invalidCall("SetTransform: NULL matrix");
    targetState().transform(slot) = *matrix;
    if (StateMask* mask = recordingMask()) mask->transforms.set(slot);
    stateChanged(slot == int(kProjectionSlot) ? kFrozenGeometry | kFrozenOutput : kFrozenGeometry);
    return D3D_OK;
}

HRESULT Device::GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX* pMatrix) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetTransform: not available on a pure device");
    const int slot = transformSlot(rawValue(State));
    if (slot < 0) return invalidCall("GetTransform: %u is not a D3DTRANSFORMSTATETYPE", rawValue(State));
    if (pMatrix == nullptr) return invalidCall("GetTransform: NULL matrix");
    *pMatrix = m_state.transform(slot);
    return D3D_OK;
}

// "The multiplication order is pMatrix times State" (DirectX 8 documentation).
// Neither recorded nor captured by state blocks: it changes the device's own
// matrix even while recording (reference §2.5).
HRESULT Device::MultiplyTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX* matrix) {
    auto guard = lock();
    const int slot = transformSlot(rawValue(state));
    if (slot < 0) return invalidCall("MultiplyTransform: %u is not a D3DTRANSFORMSTATETYPE", rawValue(state));
    if (matrix == nullptr) return invalidCall("MultiplyTransform: NULL matrix");
    D3DMATRIX& current = m_state.transform(slot);
    current = multiply(*matrix, current);
    stateChanged(slot == int(kProjectionSlot) ? kFrozenGeometry | kFrozenOutput : kFrozenGeometry);
    return D3D_OK;
}

// Only the rectangle is checked, against the current render target (reference
// §2.2); MinZ and MaxZ are stored as given (visual tests use MaxZ 7.5).
HRESULT Device::SetViewport(const D3DVIEWPORT8* viewport) {
    auto guard = lock();
    if (viewport == nullptr) return invalidCall("SetViewport: NULL viewport");
    if (m_renderTarget) {
        const D3DSURFACE_DESC& desc = m_renderTarget->desc();
        if (uint64_t{viewport->X} + viewport->Width > desc.Width ||
            uint64_t{viewport->Y} + viewport->Height > desc.Height) {
            return invalidCall("SetViewport: %u,%u %ux%u exceeds the %ux%u render target", viewport->X, viewport->Y,
                               viewport->Width, viewport->Height, desc.Width, desc.Height);
        }
    }
    targetState().viewport = *viewport;
    if (StateMask* mask = recordingMask()) mask->viewport = true;
    stateChanged(kFrozenGeometry | kFrozenOutput);
    return D3D_OK;
}

// Works on a pure device too (DirectX documentation of GetViewport).
HRESULT Device::GetViewport(D3DVIEWPORT8* pViewport) {
    auto guard = lock();
    if (pViewport == nullptr) return invalidCall("GetViewport: NULL viewport");
    *pViewport = m_state.viewport;
    return D3D_OK;
}

HRESULT Device::SetMaterial(const D3DMATERIAL8* material) {
    auto guard = lock();
    if (material == nullptr) return invalidCall("SetMaterial: NULL material");
    targetState().material = *material;
    if (StateMask* mask = recordingMask()) mask->material = true;
    stateChanged(kFrozenGeometry);
    return D3D_OK;
}

HRESULT Device::GetMaterial(D3DMATERIAL8* pMaterial) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetMaterial: not available on a pure device");
    if (pMaterial == nullptr) return invalidCall("GetMaterial: NULL material");
    *pMaterial = m_state.material;
    return D3D_OK;
}

HRESULT Device::SetClipPlane(DWORD index, const float* plane) {
    auto guard = lock();
    if (index >= kUserClipPlaneCount) {
        return invalidCall("SetClipPlane: plane %u, the device has %u (MaxUserClipPlanes)", index, kUserClipPlaneCount);
    }
    if (plane == nullptr) return invalidCall("SetClipPlane: NULL plane");
    auto& target = targetState().clipPlanes[index];
    for (int i = 0; i < 4; ++i) target[i] = plane[i];
    if (StateMask* mask = recordingMask()) mask->clipPlanes |= 1u << index;
    stateChanged(kFrozenGeometry);
    return D3D_OK;
}

HRESULT Device::GetClipPlane(DWORD Index, float* pPlane) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetClipPlane: not available on a pure device");
    if (Index >= kUserClipPlaneCount) {
        return invalidCall("GetClipPlane: plane %u, the device has %u (MaxUserClipPlanes)", Index, kUserClipPlaneCount);
    }
    if (pPlane == nullptr) return invalidCall("GetClipPlane: NULL plane");
    for (int i = 0; i < 4; ++i) pPlane[i] = m_state.clipPlanes[Index][i];
    return D3D_OK;
}

// Only the state itself is validated: values out of the documented range are
// stored and returned verbatim, and obsolete states (ZVISIBLE) are accepted
// (reference §2.2).
HRESULT Device::SetRenderState(D3DRENDERSTATETYPE State, DWORD Value) {
    auto guard = lock();
    const DWORD state = rawValue(State);
    const RenderStateInfo* info = findRenderState(state);
    if (info == nullptr) return invalidCall("SetRenderState: %u is not a D3DRENDERSTATETYPE", state);
    StateMask* mask = info->recorded ? recordingMask() : nullptr;
    (mask ? targetState() : m_state).renderStates[state] = Value;
    if (mask) mask->renderStates.set(state);
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::GetRenderState(D3DRENDERSTATETYPE State, DWORD* pValue) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetRenderState: not available on a pure device");
    const DWORD state = rawValue(State);
    if (findRenderState(state) == nullptr) return invalidCall("GetRenderState: %u is not a D3DRENDERSTATETYPE", state);
    if (pValue == nullptr) return invalidCall("GetRenderState: NULL value pointer");
    *pValue = m_state.renderStates[state];
    return D3D_OK;
}

// Clip status is not device state that state blocks hold, and a pure device
// has none (DirectX 8 DDK, "Pure Devices").
HRESULT Device::SetClipStatus(const D3DCLIPSTATUS8* clip_status) {
    auto guard = lock();
    if (isPure()) return invalidCall("SetClipStatus: not available on a pure device");
    if (clip_status == nullptr) return invalidCall("SetClipStatus: NULL clip status");
    flushRendering();  // the queued draws' codes go in before the new status
    m_state.clipStatus = *clip_status;
    return D3D_OK;
}

HRESULT Device::GetClipStatus(D3DCLIPSTATUS8* pClipStatus) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetClipStatus: not available on a pure device");
    if (pClipStatus == nullptr) return invalidCall("GetClipStatus: NULL clip status");
    flushRendering();  // the codes of the draws still queued
    *pClipStatus = m_state.clipStatus;
    return D3D_OK;
}

}  // namespace d3d8cpu::api
