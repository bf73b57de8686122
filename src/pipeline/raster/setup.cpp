// Set-up shared by every primitive kind: the attribute planes, the pixel
// bounds, and the loop over a draw's primitives.
#include "pipeline/raster/setup.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

#include <emmintrin.h>

#include "pipeline/pixel/coordinate_wrap.h"

namespace d3d8cpu::pipeline::raster {

void appendPlanes(const float* const v[3], const Gradient& g, float x0, float y0, const InterpolationLayout& layout,
                  const RasterState& state, const SpriteFrame* sprite, PrimitiveSetup& p, SetupBuffer& out) {
    const size_t first = out.planes.size();
    p.planes = static_cast<uint32_t>(first);
    p.x0 = x0;
    p.y0 = y0;
    p.perspective = !(v[0][3] == v[1][3] && v[1][3] == v[2][3]);
    // One append per primitive, then plain stores (set-up is per primitive:
    // a capacity check per plane showed in the geometry scene's profile).
    Plane* planes = out.planes.append(kFirstAttributePlane + layout.count);

    auto plane = [&](double q0, double q1, double q2) {
        const double d1 = q1 - q0, d2 = q2 - q0;
        *planes++ = Plane{static_cast<float>(q0), static_cast<float>(g.x1 * d1 + g.x2 * d2),
                          static_cast<float>(g.y1 * d1 + g.y2 * d2)};
    };
    const double bias = state.depthBias;
    plane(v[0][2] - bias, v[1][2] - bias, v[2][2] - bias);
    plane(v[0][3], v[1][3], v[2][3]);

    // Two components at a time in SSE2 doubles: the lambda's operations lane
    // by lane, in its order, so the same bits (the geometry scene's diffuse
    // colours: four planes per tiny triangle).
    unsigned k = 0;
    const __m128d gx1 = _mm_set1_pd(g.x1), gx2 = _mm_set1_pd(g.x2), gy1 = _mm_set1_pd(g.y1), gy2 = _mm_set1_pd(g.y2);
    const __m128d w0 = _mm_set1_pd(v[0][3]), w1 = _mm_set1_pd(v[1][3]), w2 = _mm_set1_pd(v[2][3]);
    for (; k + 2 <= layout.smoothCount; k += 2) {
        const uint8_t s0 = layout.components[k].source, s1 = layout.components[k + 1].source;
        if (s0 >= kSpriteU || s1 >= kSpriteU) break;
        __m128d q0 = _mm_set_pd(v[0][s1], v[0][s0]), q1 = _mm_set_pd(v[1][s1], v[1][s0]),
                q2 = _mm_set_pd(v[2][s1], v[2][s0]);
        if (p.perspective) {
            q0 = _mm_mul_pd(q0, w0);
            q1 = _mm_mul_pd(q1, w1);
            q2 = _mm_mul_pd(q2, w2);
        }
        const __m128d d1 = _mm_sub_pd(q1, q0), d2 = _mm_sub_pd(q2, q0);
        const __m128d dx = _mm_add_pd(_mm_mul_pd(gx1, d1), _mm_mul_pd(gx2, d2));
        const __m128d dy = _mm_add_pd(_mm_mul_pd(gy1, d1), _mm_mul_pd(gy2, d2));
        alignas(16) float a[4], ax[4], ay[4];
        _mm_store_ps(a, _mm_cvtpd_ps(q0));
        _mm_store_ps(ax, _mm_cvtpd_ps(dx));
        _mm_store_ps(ay, _mm_cvtpd_ps(dy));
        *planes++ = Plane{a[0], ax[0], ay[0]};
        *planes++ = Plane{a[1], ax[1], ay[1]};
    }
    for (; k < layout.smoothCount; ++k) {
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

void PlaneBuffer::grow(size_t needed) {
    const size_t capacity = std::max(needed, 2 * m_capacity);
    std::unique_ptr<Plane[]> data(new Plane[capacity]);
    if (m_size != 0) std::memcpy(data.get(), m_data.get(), m_size * sizeof(Plane));
    m_data = std::move(data);
    m_capacity = capacity;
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

namespace {

// The primitives [first, last) of the triangles-lines-points order, each
// kept only if keep(its set-up) says so (its planes then go as well). A
// primitive set up as several (a triangle's edges or corners in wireframe
// or point fill) is kept whole: its tiles are filtered again when rendered.
template <class Keep>
void setupRange(const ScreenPrimitives& primitives, size_t first, size_t last, const RasterState& state,
                const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap, Keep keep) {
    const size_t triangles = primitives.triangles.size() / 3, lines = primitives.lines.size() / 2;
    out.primitives.reserve(out.primitives.size() + (last - first));
    auto filter = [&](size_t before) {
        if (out.primitives.size() != before + 1 || keep(out.primitives.back())) return;
        out.planes.resize(out.primitives.back().planes);
        out.primitives.pop_back();
    };
    size_t i = first;
    for (; i < last && i < triangles; ++i) {
        const size_t before = out.primitives.size();
        setupTriangle(primitives, &primitives.triangles[3 * i], state, interpolation.polygons, out, coordinateWrap);
        filter(before);
    }
    for (; i < last && i < triangles + lines; ++i) {
        const size_t before = out.primitives.size();
        setupLine(primitives, &primitives.lines[2 * (i - triangles)], state, interpolation.polygons, out,
                  coordinateWrap);
        filter(before);
    }
    for (; i < last; ++i) {
        const size_t before = out.primitives.size();
        setupPoint(primitives, primitives.points[i - triangles - lines], state, interpolation.points, out);
        filter(before);
    }
}

}  // namespace

void setupPrimitiveRange(const ScreenPrimitives& primitives, size_t first, size_t last, const RasterState& state,
                         const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap) {
    setupRange(primitives, first, last, state, interpolation, out, coordinateWrap, [](const PrimitiveSetup&) { return true; });
}

void setupPrimitivesInRows(const ScreenPrimitives& primitives, int32_t top, int32_t bottom, const RasterState& state,
                           const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap) {
    setupRange(primitives, 0, primitiveCount(primitives), state, interpolation, out, coordinateWrap,
               [&](const PrimitiveSetup& p) { return p.bounds.top < bottom && p.bounds.bottom > top; });
}

void setupPrimitives(const ScreenPrimitives& primitives, const RasterState& state,
                     const DrawInterpolation& interpolation, SetupBuffer& out, const PixelState* coordinateWrap) {
    setupPrimitiveRange(primitives, 0, primitiveCount(primitives), state, interpolation, out, coordinateWrap);
}

}  // namespace d3d8cpu::pipeline::raster
