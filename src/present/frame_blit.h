// Converting (and stretching) a rectangle of a presented frame into 32-bit
// 0xFFRRGGBB pixels through the gamma tables: the work every back end does
// to put a frame on its screen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "present/backend.h"

namespace d3d8cpu::present {

// Writes `destination` (clipped to `clip`) of a `dstStride`-pixel image at
// `dst` from `source` of `frame` (clipped to the frame; nearest-neighbour
// when the sizes differ). Unstretched frames are converted in `bands` of
// destination rows (every row written once, so the bits do not depend on
// the bands). `row` is scratch memory, reused between calls.
void blitFrame(const Frame& frame, const Rect& source, uint32_t* dst, size_t dstStride, const Rect& destination,
               const Rect& clip, const GammaTables& gamma, const RowBands& bands, std::vector<uint32_t>& row);

}  // namespace d3d8cpu::present
