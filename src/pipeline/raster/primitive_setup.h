// A primitive after set-up: how to find its pixels (edge functions, a line
// walk or a rectangle, all in fixed point) and the plane equations of the
// values interpolated across it. Set-up runs once per primitive, in the front
// end; the tiles then only read these records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "pipeline/raster/fixed_point.h"
#include "pipeline/raster/plane.h"
#include "pipeline/raster/raster_state.h"

namespace d3d8cpu::pipeline::raster {

// F(px, py) = dx * py - dy * px + pixelConstant, for pixel centres at integer
// (px, py): a pixel or sample is inside a triangle when F >= 0 for its three
// edges. `c` keeps the full resolution (1/65536 pixel squared) with the
// top-left bias folded in, so the constant of any sample position is exact.
struct EdgeFunction {
    int32_t dx, dy;  // edge vector, 1/256 pixel
    int64_t c;

    // floorDiv by kSubPixelScale as an arithmetic shift (C++20 defines >> of
    // a negative value as the floor): g++ 12 emitted an idiv for floorDiv
    // here, three per triangle in set-up and more per tile.
    int64_t pixelConstant(SampleOffset o) const {
        return (c + int64_t(dx) * o.y - int64_t(dy) * o.x) >> kSubPixelBits;
    }
};

// The pixels of a line, one per step along its major axis: major coordinates
// first..last (inclusive); the minor coordinate of major m is
// floorDiv(minor0 + minorStep * m, minorDenominator).
struct LineWalk {
    bool xMajor;
    int32_t first, last;
    int64_t minor0, minorStep, minorDenominator;
};

// A point's square in fixed point; a sample (x, y) is inside when
// left <= x < right and top <= y < bottom (the top-left rule of two triangles).
struct FixedRect {
    int32_t left, top, right, bottom;
};

// The largest bounds side of a triangle whose coverage set-up records.
constexpr int32_t kSmallSide = 4;

enum class PrimitiveKind : uint8_t { Triangle, Line, Rectangle };

struct PrimitiveSetup {
    PrimitiveKind kind;
    // Attribute planes hold a/w, divided per pixel by the 1/w plane. False when
    // w is the same at every vertex (then the planes hold the values).
    bool perspective;
    // Single-sample triangles whose bounds are at most kSmallSide pixels
    // wide and high: the pixels of the bounds they cover, bit
    // kSmallSide * row + column from the bounds' top-left (set-up has
    // evaluated the edges there already). 0 for every other primitive.
    uint16_t smallCoverage;
    uint32_t planes;  // index of the depth plane; 1/w and the attributes follow
    float x0, y0;     // the planes' reference point, pixels
    PixelRect bounds; // pixels that may be covered, already inside the scissor
    union {
        EdgeFunction edges[3];
        LineWalk line;
        FixedRect rect;
    };
};

// Plane indices relative to PrimitiveSetup::planes.
constexpr uint32_t kDepthPlane = 0;
constexpr uint32_t kRhwPlane = 1;
constexpr uint32_t kFirstAttributePlane = 2;

// A draw's planes: a growable array whose appends leave the new planes
// uninitialised, since set-up writes every one (std::vector's resize zeroed
// them first, once per primitive).
class PlaneBuffer {
public:
    size_t size() const { return m_size; }
    size_t capacity() const { return m_capacity; }
    bool empty() const { return m_size == 0; }
    const Plane* data() const { return m_data.get(); }
    const Plane& operator[](size_t i) const { return m_data[i]; }
    Plane& operator[](size_t i) { return m_data[i]; }
    void clear() { m_size = 0; }
    // The size becomes n; planes beyond the old size are uninitialised.
    void resize(size_t n) {
        if (n > m_capacity) grow(n);
        m_size = n;
    }
    // n more planes at the end, uninitialised, for the caller to write.
    Plane* append(size_t n) {
        const size_t at = m_size;
        resize(at + n);
        return m_data.get() + at;
    }
    void push_back(const Plane& plane) { *append(1) = plane; }

private:
    void grow(size_t needed);

    std::unique_ptr<Plane[]> m_data;
    size_t m_size = 0, m_capacity = 0;
};

// The set-up output of one draw, reused from draw to draw.
struct SetupBuffer {
    std::vector<PrimitiveSetup> primitives;
    PlaneBuffer planes;

    void clear() {
        primitives.clear();
        planes.clear();
    }
    size_t capacityBytes() const {
        return primitives.capacity() * sizeof(PrimitiveSetup) + planes.capacity() * sizeof(Plane);
    }
};

}  // namespace d3d8cpu::pipeline::raster
