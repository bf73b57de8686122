// Set-up of a draw's primitives: fixed-point coverage (edge functions, line
// walks, point squares) and attribute planes, in submission order.
#pragma once

#include <algorithm>
#include <cstdlib>

#include "pipeline/pixel/pixel_state.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"
#include "pipeline/screen_primitives.h"

namespace d3d8cpu::pipeline::raster {

// Appends the set-up of every primitive of `primitives` to `out` (triangles,
// then lines, then points; a draw has one kind). Degenerate primitives and
// primitives outside the scissor are dropped. `coordinateWrap`, when not
// null, is the draw's pixel state with D3DRS_WRAPn coordinates, applied to
// each triangle's and line's vertices before their planes
// (pixel/coordinate_wrap.h).
void setupPrimitives(const ScreenPrimitives& primitives, const RasterState& state,
                     const DrawInterpolation& interpolation, SetupBuffer& out,
                     const PixelState* coordinateWrap = nullptr);

// The same for primitives [first, last) of that order (of primitiveCount()),
// so that threads can set up parts of a draw into buffers of their own.
size_t primitiveCount(const ScreenPrimitives& primitives);
void setupPrimitiveRange(const ScreenPrimitives& primitives, size_t first, size_t last, const RasterState& state,
                         const DrawInterpolation& interpolation, SetupBuffer& out,
                         const PixelState* coordinateWrap = nullptr);
// Every primitive, keeping only those whose pixel bounds touch rows
// [top, bottom): the same set-up of each, fewer of them (a thread setting up
// what its own tiles will render).
void setupPrimitivesInRows(const ScreenPrimitives& primitives, int32_t top, int32_t bottom, const RasterState& state,
                           const DrawInterpolation& interpolation, SetupBuffer& out,
                           const PixelState* coordinateWrap = nullptr);

// The parts, for the tests and for the set-up functions of each kind.
void setupTriangle(const ScreenPrimitives& primitives, const uint32_t* indices, const RasterState& state,
                   const InterpolationLayout& layout, SetupBuffer& out, const PixelState* coordinateWrap = nullptr);
void setupLine(const ScreenPrimitives& primitives, const uint32_t* indices, const RasterState& state,
               const InterpolationLayout& layout, SetupBuffer& out, const PixelState* coordinateWrap = nullptr);

// Vertex rows copied for D3DRS_WRAPn, so that the primitive's coordinates
// can be moved the shorter way round without touching the shared rows.
class WrappedRows {
public:
    static constexpr unsigned kMaxFloats = 256;
    // Points `rows` at copies with wrapped coordinates (if `wrap` is set and
    // the rows fit); otherwise leaves them alone.
    void apply(const PixelState* wrap, const VertexLayout& layout, const float** rows, unsigned count);

private:
    float m_rows[3][kMaxFloats];
};
void setupPoint(const ScreenPrimitives& primitives, uint32_t index, const RasterState& state,
                const InterpolationLayout& layout, SetupBuffer& out);

// dq/dx = x1 * (q1 - q0) + x2 * (q2 - q0), dq/dy likewise: the gradient of a
// value given at a primitive's vertices (a line's third "vertex" is its first).
struct Gradient {
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
};

// A point sprite's square, for its generated texture coordinates.
struct SpriteFrame {
    float left, top, size;
};

// Appends the planes of one primitive (depth, 1/w, then the layout's
// components) around the reference point (x0, y0), the position of
// vertices[0], and records in `p` where they start and whether they are
// perspective-correct. Flat components take vertices[0]'s values.
void appendPlanes(const float* const vertices[3], const Gradient& gradient, float x0, float y0,
                  const InterpolationLayout& layout, const RasterState& state, const SpriteFrame* sprite,
                  PrimitiveSetup& p, SetupBuffer& out);

// The largest distance of a sample from its pixel centre, fixed point.
inline int32_t sampleMargin(const RasterState& state) {
    int32_t margin = 0;
    for (uint32_t s = 0; s < state.samples && s < kMaxSamples; ++s) {
        const SampleOffset o = state.sampleOffsets[s];
        margin = std::max({margin, int32_t(std::abs(o.x)), int32_t(std::abs(o.y))});
    }
    return margin;
}

// Pixels whose samples may lie in [minX, maxX] x [minY, maxY] (fixed point),
// clipped to the scissor. Inline, with floor division by the sub-pixel scale
// as an arithmetic shift (the same values): set-up calls it per primitive.
inline PixelRect coveredPixels(int32_t minX, int32_t minY, int32_t maxX, int32_t maxY, int32_t margin,
                               const PixelRect& scissor) {
    auto floorPixel = [](int64_t v) { return static_cast<int32_t>(v >> kSubPixelBits); };
    PixelRect r;
    r.left = std::max(scissor.left, floorPixel(int64_t(minX) - margin + kSubPixelScale - 1));
    r.top = std::max(scissor.top, floorPixel(int64_t(minY) - margin + kSubPixelScale - 1));
    r.right = std::min(scissor.right, floorPixel(int64_t(maxX) + margin) + 1);
    r.bottom = std::min(scissor.bottom, floorPixel(int64_t(maxY) + margin) + 1);
    return r;
}

}  // namespace d3d8cpu::pipeline::raster
