// Set-up shared by every primitive kind: the attribute planes, the pixel
// bounds, and the loop over a draw's primitives.
#include "pipeline/raster/setup.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "pipeline/pixel/coordinate_wrap.h"

namespace d3d8cpu::pipeline::raster {

void appendPlanes(const float* const v[3], const Gradient& g, float x0, float y0, const InterpolationLayout& layout,
                  const RasterState& state, const SpriteFrame* sprite, PrimitiveSetup& p, SetupBuffer& out) {
    const size_t first = out.planes.size();
    p.planes = static_cast<uint32_t>(first);
    p.x0 = x0;
    p.y0 = y0;
    p.perspective = !(v[0][3] == v[1][3] && v[1][3] == v[2][3]);
    // One resize per primitive, then plain stores (set-up is per primitive:
    // a capacity check per plane showed in the geometry scene's profile).
    out.planes.resize(first + kFirstAttributePlane + layout.count);
    Plane* planes = out.planes.data() + first;

    auto plane = [&](double q0, double q1, double q2) {
        const double d1 = q1 - q0, d2 = q2 - q0;
        *planes++ = Plane{static_cast<float>(q0), static_cast<float>(g.x1 * d1 + g.x2 * d2),
                          static_cast<float>(g.y1 * d1 + g.y2 * d2)};
    };
    const double bias = state.depthBias;
    plane(v[0][2] - bias, v[1][2] - bias, v[2][2] - bias);
    plane(v[0][3], v[1][3], v[2][3]);

    for (unsigned k = 0; k < layout.smoothCount; ++k) {
        const uint8_t src = layout.components[k].source;
        if (src == kSpriteU) {
            *planes++ = Plane{(x0 - sprite->left) / sprite->size, 1.0f / sprite->size, 0.0f};
        } else if (src == kSpriteV) {
            *planes++ = Plane{(y0 - sprite->top) / sprite->size, 0.0f, 1.0f / sprite->size};
        } else if (p.perspective) {
            plane(double(v[0][src]) * v[0][3], double(v[1][src]) * v[1][3], double(v[2][src]) * v[2][3]);
        } else {
            plane(v[0][src], v[1][src], v[2][src]);
        }
    }
    for (unsigned k = layout.smoothCount; k < layout.count; ++k) {
        *planes++ = Plane{v[0][layout.components[k].source], 0.0f, 0.0f};
    }
}

int32_t sampleMargin(const RasterState& state) {
    int32_t margin = 0;
    for (uint32_t s = 0; s < state.samples && s < kMaxSamples; ++s) {
        margin = std::max({margin, int32_t(std::abs(state.sampleOffsets[s].x)),
                           int32_t(std::abs(state.sampleOffsets[s].y))});
    }
    return margin;
}

PixelRect coveredPixels(int32_t minX, int32_t minY, int32_t maxX, int32_t maxY, int32_t margin,
                        const PixelRect& scissor) {
    PixelRect r;
    r.left = std::max(scissor.left, ceilPixel(minX - margin));
    r.top = std::max(scissor.top, ceilPixel(minY - margin));
    r.right = std::min(scissor.right, static_cast<int32_t>(floorDiv(int64_t(maxX) + margin, kSubPixelScale)) + 1);
    r.bottom = std::min(scissor.bottom, static_cast<int32_t>(floorDiv(int64_t(maxY) + margin, kSubPixelScale)) + 1);
    return r;
}

void WrappedRows::apply(const PixelState* wrap, const VertexLayout& layout, const float** rows, unsigned count) {
    static_assert(kMaxFloats >= std::numeric_limits<decltype(layout.floatsPerVertex)>::max(), "any row fits");
    if (wrap == nullptr || count > 3) return;
    float* copies[3];
    for (unsigned i = 0; i < count; ++i) {
        std::memcpy(m_rows[i], rows[i], layout.floatsPerVertex * sizeof(float));
        copies[i] = m_rows[i];
        rows[i] = m_rows[i];
    }
    wrapCoordinates(*wrap, layout, copies, count);
}

size_t primitiveCount(const ScreenPrimitives& primitives) {
    return primitives.triangles.size() / 3 + primitives.lines.size() / 2 + primitives.points.size();
}

void setupPrimitiveRange(const ScreenPrimitives& primitives, size_t first, size_t last, const RasterState& state,
                         const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap) {
    const size_t triangles = primitives.triangles.size() / 3, lines = primitives.lines.size() / 2;
    out.primitives.reserve(out.primitives.size() + (last - first));
    size_t i = first;
    for (; i < last && i < triangles; ++i) {
        setupTriangle(primitives, &primitives.triangles[3 * i], state, interpolation.polygons, out, coordinateWrap);
    }
    for (; i < last && i < triangles + lines; ++i) {
        setupLine(primitives, &primitives.lines[2 * (i - triangles)], state, interpolation.polygons, out,
                  coordinateWrap);
    }
    for (; i < last; ++i) {
        setupPoint(primitives, primitives.points[i - triangles - lines], state, interpolation.points, out);
    }
}

void setupPrimitives(const ScreenPrimitives& primitives, const RasterState& state,
                     const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap) {
    setupPrimitiveRange(primitives, 0, primitiveCount(primitives), state, interpolation, out, coordinateWrap);
}

}  // namespace d3d8cpu::pipeline::raster
