// The quads of a small single-sample triangle inside a tile, from the
// coverage bits set-up recorded (PrimitiveSetup::smallCoverage), without
// evaluating its edges again: most triangles of a dense mesh are 1-4 pixels.
#pragma once

#include <cstdint>

#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::raster {

// Calls emit(qx, qy, bits) for every 2x2 quad (qx, qy even) holding a covered
// pixel of p inside r (r within p.bounds): rows of quads top to bottom, each
// left to right (the order of the tile rasteriser's walk over groups), the
// bits of a quad in TL, TR, BL, BR order.
template <class Emit>
inline void forEachSmallTriangleQuad(const PrimitiveSetup& p, const PixelRect& r, Emit&& emit) {
    // The bits moved to rows of 8 pixels from the quad-aligned corner
    // (ax, ay): bounds of 4 starting at an odd pixel reach column or row 4.
    const int32_t ax = p.bounds.left & ~1, ay = p.bounds.top & ~1;
    const int32_t ox = p.bounds.left - ax, oy = p.bounds.top - ay;
    constexpr uint32_t kRow = (1u << kSmallSide) - 1;
    uint64_t pixels = 0;
    for (int32_t row = 0; row < kSmallSide; ++row) {
        pixels |= uint64_t((p.smallCoverage >> (kSmallSide * row)) & kRow) << (8 * (row + oy) + ox);
    }
    // Only the part inside r (a tile's share of bounds crossing its edge).
    const uint64_t columns = ((1u << (r.right - ax)) - 1) & ~((1u << (r.left - ax)) - 1);
    uint64_t inside = 0;
    for (int32_t row = r.top - ay; row < r.bottom - ay; ++row) inside |= columns << (8 * row);
    pixels &= inside;
    for (int32_t qy = 0; pixels != 0; qy += 2, pixels >>= 16) {
        const uint32_t top = uint32_t(pixels) & 0xFFu, bottom = uint32_t(pixels >> 8) & 0xFFu;
        for (int32_t qx = 0; qx < kSmallSide + 2; qx += 2) {
            const uint32_t bits = ((top >> qx) & 3u) | ((bottom >> qx) & 3u) << 2;
            if (bits != 0) emit(ax + qx, ay + qy, bits);
        }
    }
}

}  // namespace d3d8cpu::pipeline::raster
