// IDirect3DDevice8: state blocks (reference §2.5). Tokens are non-zero and
// never reused; ApplyStateBlock(0) is a no-op. While a block is recorded the
// Set* calls write into it instead of the device.
#include "api/api_error.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/raw_value.h"
#include "api/state_block.h"

namespace d3d8cpu::api {

HRESULT Device::BeginStateBlock() {
    auto guard = lock();
    if (m_recording) return invalidCall("BeginStateBlock: a state block is already being recorded");
    m_recording = std::make_unique<StateBlock>();
    return D3D_OK;
}

HRESULT Device::EndStateBlock(DWORD* pToken) {
    auto guard = lock();
    if (!m_recording) return invalidCall("EndStateBlock: no BeginStateBlock before");
    if (pToken == nullptr) return invalidCall("EndStateBlock: NULL token pointer");
    const DWORD token = m_nextStateBlock++;
    m_stateBlocks.emplace(token, std::move(m_recording));
    *pToken = token;
    return D3D_OK;
}

HRESULT Device::ApplyStateBlock(DWORD Token) {
    auto guard = lock();
    if (m_recording) return invalidCall("ApplyStateBlock: not while a state block is being recorded");
    if (Token == 0) return D3D_OK;
    const auto it = m_stateBlocks.find(Token);
    if (it == m_stateBlocks.end()) return invalidCall("ApplyStateBlock: %u is no state block", Token);
    it->second->apply(m_state, m_shaders);
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::CaptureStateBlock(DWORD Token) {
    auto guard = lock();
    if (m_recording) return invalidCall("CaptureStateBlock: not while a state block is being recorded");
    const auto it = m_stateBlocks.find(Token);
    if (it == m_stateBlocks.end()) return invalidCall("CaptureStateBlock: %u is no state block", Token);
    it->second->capture(m_state);
    return D3D_OK;
}

HRESULT Device::DeleteStateBlock(DWORD Token) {
    auto guard = lock();
    if (m_stateBlocks.erase(Token) == 0) return invalidCall("DeleteStateBlock: %u is no state block", Token);
    return D3D_OK;
}

HRESULT Device::CreateStateBlock(D3DSTATEBLOCKTYPE Type, DWORD* pToken) {
    auto guard = lock();
    if (m_recording) return invalidCall("CreateStateBlock: not while a state block is being recorded");
    const DWORD type = rawValue(Type);
    if (!StateBlock::isPredefinedType(type)) return invalidCall("CreateStateBlock: %u is not a D3DSTATEBLOCKTYPE", type);
    if (pToken == nullptr) return invalidCall("CreateStateBlock: NULL token pointer");
    const DWORD token = m_nextStateBlock++;
    m_stateBlocks.emplace(token, std::make_unique<StateBlock>(D3DSTATEBLOCKTYPE(type), m_state));
    *pToken = token;
    return D3D_OK;
}

}  // namespace d3d8cpu::api
