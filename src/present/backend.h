// The presentation back end a swap chain hands its frames to: headless (an
// off-screen window on an off-screen desktop) today, a real window later.
// Plain C++: no COM, no HRESULT; formats come from the format layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "format/format_info.h"

namespace d3d8cpu::present {

struct Size {
    uint32_t width = 0;
    uint32_t height = 0;
};

// Half-open pixel rectangle [left, right) x [top, bottom).
struct Rect {
    int32_t left = 0, top = 0, right = 0, bottom = 0;
    int32_t width() const { return right - left; }
    int32_t height() const { return bottom - top; }
};

// 8-bit lookup tables Present applies to each colour channel (the device's
// gamma ramp, high bytes).
struct GammaTables {
    uint8_t red[256], green[256], blue[256];
    bool identity;
};

// A presented image: the swap chain's front buffer in its own format.
struct Frame {
    const format::FormatInfo* format;
    const uint8_t* bits;
    uint32_t pitch;
    uint32_t width, height;
};

// Splits rows [0, count) into bands, perhaps run at once on several threads.
// The swap chain passes the renderer's (each band on the thread that renders
// the target's tiles in it), so that converting a frame neither runs on one
// thread alone nor moves the rendered lines to another core.
struct RowBands {
    using Rows = void (*)(void* context, uint32_t first, uint32_t end);
    void (*split)(void* owner, uint32_t count, Rows rows, void* context) = nullptr;  // null: one band
    void* owner = nullptr;

    void forEach(uint32_t count, Rows rows, void* context) const {
        if (split)
            split(owner, count, rows, context);
        else
            rows(context, 0, count);
    }
};

class Backend {
public:
    virtual ~Backend() = default;

    // The window's client area: where a presented frame lands (frames are
    // stretched from their source rectangle to the destination rectangle).
    virtual Size clientSize() const = 0;
    // Shows `source` of `frame` in `destination` (client coordinates, clipped
    // to the client area), through `gamma`. `windowOverride` is Present's
    // hDestWindowOverride (null: the chain's own window). Rows may be
    // converted in `bands`.
    virtual void present(const Frame& frame, const Rect& source, const Rect& destination, const GammaTables& gamma,
                         void* windowOverride, const RowBands& bands) = 0;
    // The front buffer as the user sees it: the desktop of `width` x `height`
    // pixels as 0xFFRRGGBB rows `stride` pixels apart, the client area at the
    // window's position.
    virtual void readFrontBuffer(uint32_t* pixels, uint32_t width, uint32_t height, size_t stride) const = 0;
};

struct BackendRequest {
    void* window = nullptr;  // the device window (HWND); null: headless
    Size clientSize;         // the back-buffer size, for a headless window
    Size desktopSize;        // the display mode's size
};

// A window back end when `request.window` names a window one can drive,
// otherwise the headless back end. The only place that chooses: adding a
// window back end touches this layer, never the device.
std::unique_ptr<Backend> createBackend(const BackendRequest& request);

}  // namespace d3d8cpu::present
