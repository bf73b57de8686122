// The headless desktop (see headless_backend.h).
#include "present/headless_backend.h"

#include <algorithm>
#include <cstring>

#include "present/frame_blit.h"

namespace d3d8cpu::present {

namespace {
constexpr uint32_t kBlack = 0xff000000u;
}

HeadlessBackend::HeadlessBackend(Size client, Size desktop)
    : m_client(client), m_desktop(desktop), m_screen(size_t(desktop.width) * desktop.height, kBlack) {}

void HeadlessBackend::present(const Frame& frame, const Rect& source, const Rect& destination,
                              const GammaTables& gamma, void* windowOverride, const RowBands& bands) {
    // Without windows there is nowhere else to show a frame.
    (void)windowOverride;
    const Rect client{0, 0, int32_t(std::min(m_client.width, m_desktop.width)),
                      int32_t(std::min(m_client.height, m_desktop.height))};
    blitFrame(frame, source, m_screen.data(), m_desktop.width, destination, client, gamma, bands, m_row);
}

void HeadlessBackend::readFrontBuffer(uint32_t* pixels, uint32_t width, uint32_t height, size_t stride) const {
    for (uint32_t y = 0; y < height; ++y) {
        uint32_t* line = pixels + size_t(y) * stride;
        const uint32_t copied = y < m_desktop.height ? std::min(width, m_desktop.width) : 0;
        if (copied) std::memcpy(line, m_screen.data() + size_t(y) * m_desktop.width, copied * sizeof(uint32_t));
        std::fill(line + copied, line + width, kBlack);
    }
}

}  // namespace d3d8cpu::present
