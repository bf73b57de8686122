// The headless back end: an off-screen desktop of the display mode's size
// with the window's client area at its top-left corner. Present draws the
// frame into that area; GetFrontBuffer reads the desktop back.
#pragma once

#include <cstdint>
#include <vector>

#include "present/backend.h"

namespace d3d8cpu::present {

class HeadlessBackend final : public Backend {
public:
    // The client area is `client` clipped to the desktop; the desktop starts black.
    HeadlessBackend(Size client, Size desktop);

    Size clientSize() const override { return m_client; }
    void present(const Frame& frame, const Rect& source, const Rect& destination, const GammaTables& gamma,
                 void* windowOverride, const RowBands& bands) override;
    void readFrontBuffer(uint32_t* pixels, uint32_t width, uint32_t height, size_t stride) const override;

private:
    Size m_client;
    Size m_desktop;
    std::vector<uint32_t> m_screen;  // m_desktop.width x m_desktop.height, 0xFFRRGGBB
    std::vector<uint32_t> m_row;     // scratch row for stretched presents
};

}  // namespace d3d8cpu::present
