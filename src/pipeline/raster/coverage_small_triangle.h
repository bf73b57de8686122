// The quads of a small single-sample triangle inside a tile, from the
// coverage bits set-up recorded (PrimitiveSetup::smallCoverage), without
// evaluating its edges again: most triangles of a dense mesh are 1-4 pixels.
#pragma once

#include <cstdint>

#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::raster {

// p's covered pixels inside r (r within p.bounds) as rows of 8 bits from
// the quad-aligned corner (ax, ay) of p's bounds: bounds of 4 starting at an
// odd pixel reach column or row 4, hence rows of 8.
struct SmallCoverageRows {
    uint64_t pixels;
    int32_t ax, ay;
};

inline SmallCoverageRows smallCoverageRows(const PrimitiveSetup& p, const PixelRect& r) {
    const int32_t ax = p.bounds.left & ~1, ay = p.bounds.top & ~1;
    const int32_t ox = p.bounds.left - ax, oy = p.bounds.top - ay;
    constexpr uint32_t kRow = (1u << kSmallSide) - 1;
    uint64_t pixels = 0;
    for (int32_t row = 0; row < kSmallSide; ++row) {
        pixels |= uint64_t((p.smallCoverage >> (kSmallSide * row)) & kRow) << (8 * (row + oy) + ox);
    }
    if (r.left != p.bounds.left || r.top != p.bounds.top || r.right != p.bounds.right || r.bottom != p.bounds.bottom) {
        // A tile's share of the bounds: columns [left, right) of rows [top, bottom).
        const uint64_t columns = ((1u << (r.right - ax)) - 1) & ~((1u << (r.left - ax)) - 1);
        const uint64_t rows = ((uint64_t(1) << (8 * (r.bottom - ay))) - 1) & ~((uint64_t(1) << (8 * (r.top - ay))) - 1);
        pixels &= columns * 0x0101010101010101u & rows;
    }
    return {pixels, ax, ay};
}

// Calls emit(qx, qy, bits) for every 2x2 quad (qx, qy even) holding a covered
// pixel of p inside r (r within p.bounds): rows of quads top to bottom, each
// left to right (the order of the tile rasteriser's walk over groups), the
// bits of a quad in TL, TR, BL, BR order.
template <class Emit>
inline void forEachSmallTriangleQuad(const PrimitiveSetup& p, const PixelRect& r, Emit&& emit) {
    const SmallCoverageRows c = smallCoverageRows(p, r);
    uint64_t pixels = c.pixels;
    for (int32_t qy = 0; pixels != 0; qy += 2, pixels >>= 16) {
        const uint32_t top = uint32_t(pixels) & 0xFFu, bottom = uint32_t(pixels >> 8) & 0xFFu;
        for (int32_t qx = 0; qx < kSmallSide + 2; qx += 2) {
            const uint32_t bits = ((top >> qx) & 3u) | ((bottom >> qx) & 3u) << 2;
            if (bits != 0) emit(c.ax + qx, c.ay + qy, bits);
        }
    }
}

}  // namespace d3d8cpu::pipeline::raster
