// IDirect3DDevice8: textures per stage, texture stage states, ValidateDevice
// and palettes. Palettes are device state read at draw time: changing the
// current palette changes how the next draw reads a P8 texture (reference §5
// item 22); their entries are not held by state blocks, the current palette
// number is (D3DSBT_ALL).
#include "api/api_error.h"
#include "api/base_texture.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/raw_value.h"
#include "api/state_block.h"
#include "api/texture_stage_state_table.h"

namespace d3d8cpu::api {

HRESULT Device::GetTexture(DWORD Stage, IDirect3DBaseTexture8** ppTexture) {
    auto guard = lock();
    if (ppTexture == nullptr) return invalidCall("GetTexture: NULL output pointer");
    if (Stage >= kTextureStageCount) return invalidCall("GetTexture: stage %u, there are %u", Stage, kTextureStageCount);
    BaseTexture* texture = m_state.textures[Stage].get();
    if (texture == nullptr) {
        *ppTexture = nullptr;
        return D3D_OK;
    }
    texture->addRef();
    // Every interface of a texture lives at the address of its IUnknown.
    *ppTexture = reinterpret_cast<IDirect3DBaseTexture8*>(texture->comPointer());
    return D3D_OK;
}

// Binding changes no public reference count; the binding keeps the texture
// alive (reference §2.1).
HRESULT Device::SetTexture(DWORD Stage, IDirect3DBaseTexture8* pTexture) {
    auto guard = lock();
    if (Stage >= kTextureStageCount) return invalidCall("SetTexture: stage %u, there are %u", Stage, kTextureStageCount);
    BaseTexture* texture = nullptr;
    if (pTexture != nullptr) {
        texture = find<BaseTexture>(pTexture);
        if (texture == nullptr) return invalidCall("SetTexture: %p is not a texture of this device", (void*)pTexture);
    }
    targetState().textures[Stage].reset(texture);
    if (StateMask* mask = recordingMask()) mask->textures |= 1u << Stage;
    return D3D_OK;
}

HRESULT Device::GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD* pValue) {
    auto guard = lock();
    if (isPure()) return invalidCall("GetTextureStageState: not available on a pure device");
    if (Stage >= kTextureStageCount) {
        return invalidCall("GetTextureStageState: stage %u, there are %u", Stage, kTextureStageCount);
    }
    const DWORD type = rawValue(Type);
    if (findTextureStageState(type) == nullptr) {
        return invalidCall("GetTextureStageState: %u is not a D3DTEXTURESTAGESTATETYPE", type);
    }
    if (pValue == nullptr) return invalidCall("GetTextureStageState: NULL value pointer");
    *pValue = m_state.textureStageStates[Stage][type];
    return D3D_OK;
}

// As with render states, only the stage and the state are validated; every
// value is stored verbatim (invalid filters included, reference §2.2).
HRESULT Device::SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value) {
    auto guard = lock();
    if (Stage >= kTextureStageCount) {
        return invalidCall("SetTextureStageState: stage %u, there are %u", Stage, kTextureStageCount);
    }
    const DWORD type = rawValue(Type);
    if (findTextureStageState(type) == nullptr) {
        return invalidCall("SetTextureStageState: %u is not a D3DTEXTURESTAGESTATETYPE", type);
    }
    targetState().textureStageStates[Stage][type] = Value;
    if (StateMask* mask = recordingMask()) mask->textureStageStates[Stage] |= 1u << type;
    stateChanged(kFrozenGeometry | kFrozenPixel);
    return D3D_OK;
}

// Every combination of stage states renders in one pass, invalid filter
// values included (reference §2.2).
HRESULT Device::ValidateDevice(DWORD* pNumPasses) {
    auto guard = lock();
    if (pNumPasses == nullptr) return invalidCall("ValidateDevice: NULL pass count pointer");
    *pNumPasses = 1;
    return D3D_OK;
}

HRESULT Device::SetPaletteEntries(UINT palette_idx, const PALETTEENTRY* entries) {
    auto guard = lock();
    if (palette_idx >= kPaletteCount) return invalidCall("SetPaletteEntries: palette %u, the last is 65535", palette_idx);
    if (entries == nullptr) return invalidCall("SetPaletteEntries: NULL entries");
    // Without D3DPTEXTURECAPS_ALPHAPALETTE every peFlags must be 0xff (reference §2.11).
    if (!(m_caps.TextureCaps & D3DPTEXTURECAPS_ALPHAPALETTE)) {
        for (unsigned i = 0; i < 256; ++i) {
            if (entries[i].peFlags != 0xff) {
                return invalidCall("SetPaletteEntries: entry %u has peFlags 0x%02x; alpha palettes are not supported",
                                   i, entries[i].peFlags);
            }
        }
    }
    auto& palette = m_palettes[palette_idx];
    for (unsigned i = 0; i < 256; ++i) palette[i] = entries[i];
    return D3D_OK;
}

HRESULT Device::GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY* pEntries) {
    auto guard = lock();
    if (pEntries == nullptr) return invalidCall("GetPaletteEntries: NULL entries");
    const PALETTEENTRY* palette = paletteEntries(PaletteNumber);
    if (palette == nullptr) return invalidCall("GetPaletteEntries: palette %u was never set", PaletteNumber);
    for (unsigned i = 0; i < 256; ++i) pEntries[i] = palette[i];
    return D3D_OK;
}

HRESULT Device::SetCurrentTexturePalette(UINT PaletteNumber) {
    auto guard = lock();
    if (paletteEntries(PaletteNumber) == nullptr) {
        return invalidCall("SetCurrentTexturePalette: palette %u was never set", PaletteNumber);
    }
    targetState().texturePalette = PaletteNumber;
    if (StateMask* mask = recordingMask()) mask->texturePalette = true;
    stateChanged(kFrozenPixel);
    return D3D_OK;
}

HRESULT Device::GetCurrentTexturePalette(UINT* PaletteNumber) {
    auto guard = lock();
    if (PaletteNumber == nullptr) return invalidCall("GetCurrentTexturePalette: NULL output pointer");
    *PaletteNumber = m_state.texturePalette;
    return D3D_OK;
}

const PALETTEENTRY* Device::paletteEntries(UINT palette) const {
    auto guard = lock();
    const auto it = m_palettes.find(palette);
    return it == m_palettes.end() ? nullptr : it->second.data();
}

}  // namespace d3d8cpu::api
