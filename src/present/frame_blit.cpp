// Frame conversion for presentation. The common case -- an 8-bit RGB back
// buffer shown at its own size with the identity ramp -- is a straight row
// copy that forces alpha opaque.
#include "present/frame_blit.h"

#include <algorithm>

#include "format/texel_access.h"

namespace d3d8cpu::present {

namespace {

constexpr uint32_t kOpaque = 0xff000000u;

void applyGamma(uint32_t* pixels, uint32_t count, const GammaTables& gamma) {
    for (uint32_t i = 0; i < count; ++i) {
        const uint32_t c = pixels[i];
        pixels[i] = kOpaque | uint32_t(gamma.red[(c >> 16) & 0xff]) << 16 | uint32_t(gamma.green[(c >> 8) & 0xff]) << 8 |
                    gamma.blue[c & 0xff];
    }
}

bool isXrgb32(const format::FormatInfo& info) {
    return info.format == format::Format::X8R8G8B8 || info.format == format::Format::A8R8G8B8;
}

// Texels x .. x+count-1 of frame row y as opaque 0xFFRRGGBB.
void decodeOpaque(const Frame& frame, uint32_t x, uint32_t y, uint32_t count, uint32_t* out) {
    if (isXrgb32(*frame.format)) {
        const auto* src = reinterpret_cast<const uint32_t*>(frame.bits + size_t(y) * frame.pitch) + x;
        for (uint32_t i = 0; i < count; ++i) out[i] = src[i] | kOpaque;
        return;
    }
    format::decodeRowArgb8(*frame.format, frame.bits, frame.pitch, x, y, count, out);
    for (uint32_t i = 0; i < count; ++i) out[i] |= kOpaque;
}

Rect intersect(const Rect& a, const Rect& b) {
    return Rect{std::max(a.left, b.left), std::max(a.top, b.top), std::min(a.right, b.right),
                std::min(a.bottom, b.bottom)};
}

}  // namespace

void blitFrame(const Frame& frame, const Rect& source, uint32_t* dst, size_t dstStride, const Rect& destination,
               const Rect& clip, const GammaTables& gamma, const RowBands& bands, std::vector<uint32_t>& row) {
    const Rect src = intersect(source, Rect{0, 0, int32_t(frame.width), int32_t(frame.height)});
    const Rect out = intersect(destination, clip);
    if (src.width() <= 0 || src.height() <= 0 || out.width() <= 0 || out.height() <= 0) return;
    if (destination.width() <= 0 || destination.height() <= 0) return;

    const bool unscaled = src.width() == destination.width() && src.height() == destination.height();
    if (unscaled) {
        // Bands of rows [0, out.bottom), those above out.top skipped: with the
        // frame shown where it was rendered (the usual case) band b is the
        // target's tile row b, converted by the thread that rendered it.
        auto rows = [&](uint32_t first, uint32_t end) {
            for (int32_t y = std::max(int32_t(first), out.top); y < int32_t(end); ++y) {
                uint32_t* line = dst + size_t(y) * dstStride + out.left;
                const uint32_t sy = uint32_t(src.top + (y - destination.top));
                const uint32_t sx = uint32_t(src.left + (out.left - destination.left));
                decodeOpaque(frame, sx, sy, uint32_t(out.width()), line);
                if (!gamma.identity) applyGamma(line, uint32_t(out.width()), gamma);
            }
        };
        using BandRows = decltype(rows);
        bands.forEach(
            uint32_t(out.bottom), [](void* context, uint32_t first, uint32_t end) { (*static_cast<BandRows*>(context))(first, end); },
            &rows);
        return;
    }
    row.resize(size_t(src.width()));
    int64_t decodedRow = -1;
    for (int32_t y = out.top; y < out.bottom; ++y) {
        const int64_t sy = src.top + int64_t(y - destination.top) * src.height() / destination.height();
        if (sy != decodedRow) {
            decodeOpaque(frame, uint32_t(src.left), uint32_t(sy), uint32_t(src.width()), row.data());
            if (!gamma.identity) applyGamma(row.data(), uint32_t(src.width()), gamma);
            decodedRow = sy;
        }
        uint32_t* line = dst + size_t(y) * dstStride;
        for (int32_t x = out.left; x < out.right; ++x)
            line[x] = row[size_t(int64_t(x - destination.left) * src.width() / destination.width())];
    }
}

}  // namespace d3d8cpu::present
