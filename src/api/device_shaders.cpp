// IDirect3DDevice8: vertex and pixel shader handles and constants. Shaders are
// stored as byte-identical copies of what was passed in; creation checks the
// declaration, the version token and the registers the code names
// (reference §2.2, §2.7). Executing them is the pipeline's business.
#include <bit>
#include <cstdint>
#include <cstring>

#include "api/api_error.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/shader_bytecode.h"
#include "api/state_block.h"

namespace d3d8cpu::api {

namespace {

// The size rules of GetVertexShaderDeclaration, GetVertexShaderFunction and
// GetPixelShaderFunction (reference §2.2): NULL data asks for the size; a
// buffer too small is refused with the size left as it was.
HRESULT copyTokens(const char* method, const std::vector<DWORD>& tokens, void* data, DWORD* size) {
    if (size == nullptr) return invalidCall("%s: NULL size pointer", method);
    const DWORD bytes = static_cast<DWORD>(tokens.size() * sizeof(DWORD));
    if (data == nullptr) {
        *size = bytes;
        return D3D_OK;
    }
    if (*size < bytes) return invalidCall("%s: %u bytes given, %u needed", method, *size, bytes);
    if (bytes != 0) std::memcpy(data, tokens.data(), bytes);
    *size = bytes;
    return D3D_OK;
}

// Checks `reg`..`reg + count` against `limit` registers and a NULL pointer.
HRESULT checkConstantRange(const char* method, DWORD reg, DWORD count, unsigned limit, const void* data) {
    if (uint64_t{reg} + count > limit) {
        return invalidCall("%s: registers %u..%llu, there are %u", method, reg,
                           static_cast<unsigned long long>(uint64_t{reg} + count) - 1, limit);
    }
    if (data == nullptr && count != 0) return invalidCall("%s: NULL data", method);
    return D3D_OK;
}

DWORD versionNumber(DWORD version) { return version & 0xFFFF; }

}  // namespace

HRESULT Device::CreateVertexShader(const DWORD* declaration, const DWORD* byte_code, DWORD* shader, DWORD usage) {
    auto guard = lock();
    if (shader == nullptr) return invalidCall("CreateVertexShader: NULL handle pointer");
    if (declaration == nullptr) return invalidCall("CreateVertexShader: NULL declaration");
    VertexDeclarationInfo declared;
    if (const char* error = readVertexDeclaration(declaration, kVertexShaderConstantCount, declared)) {
        return invalidCall("CreateVertexShader: the declaration has %s", error);
    }

    auto object = std::make_shared<VertexShader>();
    if (byte_code != nullptr) {
        ShaderBytecodeInfo code;
        if (const char* error = readShaderBytecode(byte_code, ShaderKind::Vertex, kVertexShaderConstantCount, code)) {
            return invalidCall("CreateVertexShader: %s", error);
        }
        // Software vertex processing runs vs 1.1 whatever the caps say.
        const bool software = (m_creation.BehaviorFlags &
                               (D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_MIXED_VERTEXPROCESSING)) != 0;
        const DWORD supported = software ? D3DVS_VERSION(1, 1) : m_caps.VertexShaderVersion;
        if (versionNumber(code.version) > versionNumber(supported)) {
            return invalidCall("CreateVertexShader: vs %u.%u, the device supports %u.%u",
                               D3DSHADER_VERSION_MAJOR(code.version), D3DSHADER_VERSION_MINOR(code.version),
                               D3DSHADER_VERSION_MAJOR(supported), D3DSHADER_VERSION_MINOR(supported));
        }
        if (const uint32_t missing = code.inputsRead & ~declared.inputRegisters) {
            return invalidCall("CreateVertexShader: the code reads v%d, which the declaration does not load",
                               std::countr_zero(missing));
        }
        object->function.assign(byte_code, byte_code + code.tokenCount);
    } else if (declared.normalNotFloat3) {
        // A declaration-only shader feeds the fixed-function pipeline, whose
        // normal is three floats (reference §2.7).
        return invalidCall("CreateVertexShader: a fixed-function declaration loads NORMAL as other than FLOAT3");
    }
    object->declaration.assign(declaration, declaration + declared.tokenCount);
    object->constants = std::move(declared.constants);
    object->streams = declared.streams;
    object->usage = usage;
    *shader = m_shaders.addVertexShader(std::move(object));
    return D3D_OK;
}

// An FVF code (bit 0 clear) is stored as given; a handle must name a shader.
// Setting a shader loads its declaration constants (reference §2.7).
HRESULT Device::SetVertexShader(DWORD Handle) {
    auto guard = lock();
    if (ShaderTable::isVertexShaderHandle(Handle) && !m_shaders.vertexShader(Handle)) {
        return invalidCall("SetVertexShader: 0x%x is neither an FVF code nor a vertex shader", Handle);
    }
    targetState().vertexShader = Handle;
    if (StateMask* mask = recordingMask()) {
        mask->vertexShader = true;
    } else {
        loadDeclarationConstants(m_state, m_shaders, Handle);
    }
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::GetVertexShader(DWORD* pHandle) {
    auto guard = lock();
    if (pHandle == nullptr) return invalidCall("GetVertexShader: NULL handle pointer");
    *pHandle = m_state.vertexShader;
    return D3D_OK;
}

// Deleting the bound shader unbinds it (reference §2.7).
HRESULT Device::DeleteVertexShader(DWORD Handle) {
    auto guard = lock();
    if (!ShaderTable::isVertexShaderHandle(Handle) || !m_shaders.removeVertexShader(Handle)) {
        return invalidCall("DeleteVertexShader: 0x%x is no vertex shader", Handle);
    }
    if (m_state.vertexShader == Handle) m_state.vertexShader = 0;
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::SetVertexShaderConstant(DWORD reg_idx, const void* data, DWORD count) {
    auto guard = lock();
    const HRESULT hr =
        checkConstantRange("SetVertexShaderConstant", reg_idx, count, kVertexShaderConstantCount, data);
    if (FAILED(hr)) return hr;
    DeviceState& target = targetState();
    if (count != 0) std::memcpy(&target.vertexShaderConstants[reg_idx], data, size_t{count} * 4 * sizeof(float));
    if (StateMask* mask = recordingMask()) {
        for (DWORD i = 0; i < count; ++i) mask->vertexShaderConstants.set(reg_idx + i);
    }
    return D3D_OK;
}

HRESULT Device::GetVertexShaderConstant(DWORD Register, void* pConstantData, DWORD ConstantCount) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetVertexShaderConstant: not available on a pure device");
    const HRESULT hr = checkConstantRange("GetVertexShaderConstant", Register, ConstantCount,
                                          kVertexShaderConstantCount, pConstantData);
    if (FAILED(hr)) return hr;
    if (ConstantCount != 0) {
        std::memcpy(pConstantData, &m_state.vertexShaderConstants[Register], size_t{ConstantCount} * 4 * sizeof(float));
    }
    return D3D_OK;
}

HRESULT Device::GetVertexShaderDeclaration(DWORD Handle, void* pData, DWORD* pSizeOfData) {
    auto guard = lock();
    const auto* shader = ShaderTable::isVertexShaderHandle(Handle) ? m_shaders.vertexShader(Handle) : nullptr;
    if (shader == nullptr) return invalidCall("GetVertexShaderDeclaration: 0x%x is no vertex shader", Handle);
    return copyTokens("GetVertexShaderDeclaration", (*shader)->declaration, pData, pSizeOfData);
}

// A declaration-only shader has no function: its size is 0.
HRESULT Device::GetVertexShaderFunction(DWORD Handle, void* pData, DWORD* pSizeOfData) {
    auto guard = lock();
    const auto* shader = ShaderTable::isVertexShaderHandle(Handle) ? m_shaders.vertexShader(Handle) : nullptr;
    if (shader == nullptr) return invalidCall("GetVertexShaderFunction: 0x%x is no vertex shader", Handle);
    return copyTokens("GetVertexShaderFunction", (*shader)->function, pData, pSizeOfData);
}

HRESULT Device::CreatePixelShader(const DWORD* byte_code, DWORD* shader) {
    auto guard = lock();
    if (shader == nullptr) return invalidCall("CreatePixelShader: NULL handle pointer");
    if (byte_code == nullptr) return invalidCall("CreatePixelShader: NULL function");
    ShaderBytecodeInfo code;
    if (const char* error = readShaderBytecode(byte_code, ShaderKind::Pixel, kPixelShaderConstantCount, code)) {
        return invalidCall("CreatePixelShader: %s", error);
    }
    if (versionNumber(code.version) > versionNumber(m_caps.PixelShaderVersion)) {
        return invalidCall("CreatePixelShader: ps %u.%u, the device supports %u.%u",
                           D3DSHADER_VERSION_MAJOR(code.version), D3DSHADER_VERSION_MINOR(code.version),
                           D3DSHADER_VERSION_MAJOR(m_caps.PixelShaderVersion),
                           D3DSHADER_VERSION_MINOR(m_caps.PixelShaderVersion));
    }
    auto object = std::make_shared<PixelShader>();
    object->function.assign(byte_code, byte_code + code.tokenCount);
    *shader = m_shaders.addPixelShader(std::move(object));
    return D3D_OK;
}

HRESULT Device::SetPixelShader(DWORD Handle) {
    auto guard = lock();
    if (Handle != 0 && !m_shaders.pixelShader(Handle)) {
        return invalidCall("SetPixelShader: 0x%x is no pixel shader", Handle);
    }
    targetState().pixelShader = Handle;
    if (StateMask* mask = recordingMask()) mask->pixelShader = true;
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::GetPixelShader(DWORD* pHandle) {
    auto guard = lock();
    if (pHandle == nullptr) return invalidCall("GetPixelShader: NULL handle pointer");
    *pHandle = m_state.pixelShader;
    return D3D_OK;
}

HRESULT Device::DeletePixelShader(DWORD Handle) {
    auto guard = lock();
    if (!m_shaders.removePixelShader(Handle)) return invalidCall("DeletePixelShader: 0x%x is no pixel shader", Handle);
    if (m_state.pixelShader == Handle) m_state.pixelShader = 0;
    stateChanged(kFrozenAll);
    return D3D_OK;
}

HRESULT Device::SetPixelShaderConstant(DWORD reg_idx, const void* data, DWORD count) {
    auto guard = lock();
    const HRESULT hr = checkConstantRange("SetPixelShaderConstant", reg_idx, count, kPixelShaderConstantCount, data);
    if (FAILED(hr)) return hr;
    DeviceState& target = targetState();
    if (count != 0) std::memcpy(&target.pixelShaderConstants[reg_idx], data, size_t{count} * 4 * sizeof(float));
    if (StateMask* mask = recordingMask()) mask->pixelShaderConstants |= ((1u << count) - 1) << reg_idx;
    return D3D_OK;
}

HRESULT Device::GetPixelShaderConstant(DWORD Register, void* pConstantData, DWORD ConstantCount) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetPixelShaderConstant: not available on a pure device");
    const HRESULT hr = checkConstantRange("GetPixelShaderConstant", Register, ConstantCount,
                                          kPixelShaderConstantCount, pConstantData);
    if (FAILED(hr)) return hr;
    if (ConstantCount != 0) {
        std::memcpy(pConstantData, &m_state.pixelShaderConstants[Register], size_t{ConstantCount} * 4 * sizeof(float));
    }
    return D3D_OK;
}

HRESULT Device::GetPixelShaderFunction(DWORD Handle, void* pData, DWORD* pSizeOfData) {
    auto guard = lock();
    const auto* shader = m_shaders.pixelShader(Handle);
    if (shader == nullptr) return invalidCall("GetPixelShaderFunction: 0x%x is no pixel shader", Handle);
    return copyTokens("GetPixelShaderFunction", (*shader)->function, pData, pSizeOfData);
}

}  // namespace d3d8cpu::api
