// IDirect3DDevice8: the cursor calls, GetRasterStatus and the gamma ramp
// (reference §2.2, §2.11; DirectX 8.1 documentation of SetCursorProperties).
#include <bit>
#include <chrono>
#include <cstring>
#include <utility>

#include "api/api_error.h"
#include "api/device.h"
#include "api/surface.h"

namespace d3d8cpu::api {

D3DGAMMARAMP identityGammaRamp() {
    D3DGAMMARAMP ramp;
    for (unsigned i = 0; i < 256; ++i) ramp.red[i] = ramp.green[i] = ramp.blue[i] = WORD(i * 0x101);
    return ramp;
}

// "pCursorBitmap must point to an 8888 ARGB surface (D3DFMT_A8R8G8B8) ... The
// dimensions of this surface must be less than the dimensions of the display
// mode, and must be a power of two in each direction." The contents are
// copied.
HRESULT Device::SetCursorProperties(UINT XHotSpot, UINT YHotSpot, IDirect3DSurface8* pCursorBitmap) {
    auto guard = lock();
    if (pCursorBitmap == nullptr) return invalidCall("SetCursorProperties: NULL cursor surface");
    flushRendering();  // the bitmap may be a target of queued draws
    // Surface is the one class behind IDirect3DSurface8 (reached without
    // Surface's own type information, which lives with its destructor).
    auto* cursorInterface = find<IDirect3DSurface8>(pCursorBitmap);
    Surface* surface = cursorInterface ? static_cast<Surface*>(cursorInterface) : nullptr;
    if (surface == nullptr) return invalidCall("SetCursorProperties: the surface is not one of this device's");
    const D3DSURFACE_DESC& desc = surface->desc();
    if (desc.Format != D3DFMT_A8R8G8B8) return invalidCall("SetCursorProperties: the surface is not A8R8G8B8");
    if (!std::has_single_bit(desc.Width) || !std::has_single_bit(desc.Height)) {
        return invalidCall("SetCursorProperties: %ux%u is not a power of two in each direction", desc.Width,
                           desc.Height);
    }
    if (desc.Width > m_displayMode.Width || desc.Height > m_displayMode.Height) {
        return invalidCall("SetCursorProperties: %ux%u is larger than the %ux%u display mode", desc.Width,
                           desc.Height, m_displayMode.Width, m_displayMode.Height);
    }

    std::vector<uint32_t> image(size_t(desc.Width) * desc.Height);
    const SurfaceStorage storage = surface->storage();
    const uint8_t* row = storage.memory->data() + storage.offset;
    for (UINT y = 0; y < desc.Height; ++y, row += storage.pitch) {
        std::memcpy(&image[size_t(y) * desc.Width], row, size_t(desc.Width) * sizeof(uint32_t));
    }
    m_cursor.image = std::move(image);
    m_cursor.width = desc.Width;
    m_cursor.height = desc.Height;
    m_cursor.hotSpotX = XHotSpot;
    m_cursor.hotSpotY = YHotSpot;
    return D3D_OK;
}

void Device::SetCursorPosition(UINT XScreenSpace, UINT YScreenSpace, DWORD Flags) {
    auto guard = lock();
    (void)Flags;  // D3DCURSOR_IMMEDIATE_UPDATE: nothing is drawn headless
    m_cursor.x = XScreenSpace;
    m_cursor.y = YScreenSpace;
}

// Returns the previous visibility. The cursor stays hidden until it has an
// image (reference §2.11).
BOOL Device::ShowCursor(BOOL bShow) {
    auto guard = lock();
    const BOOL previous = m_cursor.visible ? TRUE : FALSE;
    if (m_cursor.hasImage()) m_cursor.visible = bShow != FALSE;
    return previous;
}

// Headless there is no scan-out: the raster is simulated from the clock, at
// the display mode's refresh rate, with the vertical blank taking 1/21 of the
// frame (806 lines for 768 visible, as in the VESA 1024x768 timing).
HRESULT Device::GetRasterStatus(D3DRASTER_STATUS* pRasterStatus) {
    auto guard = lock();
    if (pRasterStatus == nullptr) return invalidCall("GetRasterStatus: NULL raster status");
    using namespace std::chrono;
    const UINT visibleLines = m_displayMode.Height;
    const uint64_t totalLines = uint64_t(visibleLines) * 21 / 20;
    const uint64_t rate = m_displayMode.RefreshRate != 0 ? m_displayMode.RefreshRate : 60;
    const uint64_t frameNanoseconds = 1'000'000'000 / rate;
    const uint64_t now = uint64_t(duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count());
    const uint64_t line = now % frameNanoseconds * totalLines / frameNanoseconds;
    pRasterStatus->InVBlank = line >= visibleLines ? TRUE : FALSE;
    pRasterStatus->ScanLine = pRasterStatus->InVBlank ? 0 : UINT(line);
    return D3D_OK;
}

// D3DSGR_CALIBRATE asks for a calibrated ramp; the device has no calibrator
// (no D3DCAPS2_CANCALIBRATEGAMMA), so the ramp is stored as given.
void Device::SetGammaRamp(DWORD flags, const D3DGAMMARAMP* ramp) {
    auto guard = lock();
    (void)flags;
    if (ramp == nullptr) {
        invalidCall("SetGammaRamp: NULL ramp");
        return;
    }
    m_gammaRamp = *ramp;
}

void Device::GetGammaRamp(D3DGAMMARAMP* pRamp) {
    auto guard = lock();
    if (pRamp == nullptr) {
        invalidCall("GetGammaRamp: NULL ramp");
        return;
    }
    *pRamp = m_gammaRamp;
}

}  // namespace d3d8cpu::api
