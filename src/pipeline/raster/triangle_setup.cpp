// Triangle set-up: edge functions in fixed point with the top-left rule, and
// the gradients of the attribute planes. Triangles reaching beyond the guard
// band are clipped to it in screen space first; the pieces keep the original
// triangle's planes, so interpolation does not see the clip.
#include <algorithm>
#include <cmath>
#include <utility>

#include <emmintrin.h>

#include "pipeline/raster/setup.h"

namespace d3d8cpu::pipeline::raster {
namespace {

// toFixed without libm's lrint call: cvtsd2si rounds by the current mode
// as lrint does (to nearest, ties to even), the same value for every
// coordinate inside the guard band (|v| * 256 far below 2^31).
inline int32_t toFixedInBand(float v) { return _mm_cvtsd_si32(_mm_set_sd(static_cast<double>(v) * kSubPixelScale)); }

bool isFinite(const float* v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }
bool insideGuardBand(const float* v) { return std::fabs(v[0]) <= kGuardBand && std::fabs(v[1]) <= kGuardBand; }

// Edges and pixel bounds of the triangle (X[i], Y[i]) in fixed point; false
// if it has no area or no pixel inside the scissor.
bool triangleCoverage(const int32_t X[3], const int32_t Y[3], const RasterState& state, PrimitiveSetup& p) {
    // Bounds first: an eighth of the geometry scene's triangles lie between
    // pixel centres and need no edges.
    p.bounds = coveredPixels(std::min({X[0], X[1], X[2]}), std::min({Y[0], Y[1], Y[2]}), std::max({X[0], X[1], X[2]}),
                             std::max({Y[0], Y[1], Y[2]}), sampleMargin(state), state.scissor);
    if (p.bounds.empty()) return false;
    const int64_t area = int64_t(X[1] - X[0]) * (Y[2] - Y[0]) - int64_t(X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) return false;
    // With positive area the inside is where every edge function is positive.
    int order[3] = {0, 1, 2};
    if (area < 0) std::swap(order[1], order[2]);
    for (int e = 0; e < 3; ++e) {
        const int a = order[e], b = order[(e + 1) % 3];
        EdgeFunction& edge = p.edges[e];
        edge.dx = X[b] - X[a];
        edge.dy = Y[b] - Y[a];
        edge.c = int64_t(edge.dy) * X[a] - int64_t(edge.dx) * Y[a];
        // Top-left rule: a sample exactly on an edge belongs to the triangle
        // only if the edge is a left edge (going up, y down the screen) or a
        // top edge (horizontal, the inside below it).
        const bool topLeft = edge.dy < 0 || (edge.dy == 0 && edge.dx > 0);
        if (!topLeft) edge.c -= 1;
    }
    return true;
}

// Tiny triangles often contain no sample at all (a third of those the
// geometry scene sets up): they are dropped here, before their planes are
// built, binned and rasterised, by the rasteriser's own inside test (every
// edge function >= 0 at a sample of a pixel of the bounds; a primitive that
// covers nothing changes no pixel). Bigger bounds are left to the tiles.
// Single-sample triangles up to kSmallSide use smallTriangleCoverage instead.
bool coversNoSample(const PrimitiveSetup& p, const RasterState& state) {
    constexpr int32_t kMaxSide = 2;
    if (p.bounds.right - p.bounds.left > kMaxSide || p.bounds.bottom - p.bounds.top > kMaxSide) return false;
    const uint32_t samples = std::clamp<uint32_t>(state.samples, 1, kMaxSamples);
    for (uint32_t s = 0; s < samples; ++s) {
        int64_t c[3];
        for (int e = 0; e < 3; ++e) c[e] = p.edges[e].pixelConstant(state.sampleOffsets[s]);
        for (int32_t y = p.bounds.top; y < p.bounds.bottom; ++y) {
            for (int32_t x = p.bounds.left; x < p.bounds.right; ++x) {
                bool inside = true;
                for (int e = 0; e < 3; ++e)
                    inside &= int64_t(p.edges[e].dx) * y - int64_t(p.edges[e].dy) * x + c[e] >= 0;
                if (inside) return false;
            }
        }
    }
    return true;
}

// The pixels a single-sample triangle covers within bounds of at most
// kSmallSide x kSmallSide (bit kSmallSide * row + column), by the
// rasteriser's inside test: every edge function >= 0 at the sample. Four
// columns in the lanes of an SSE2 vector, a row per step of dx. The value at
// the bounds' corner is clamped as the tiles clamp a group origin's (the
// offsets within the bounds are below 2^27 inside the guard band), so the
// signs, and hence the bits, are the exact ones.
uint16_t smallTriangleCoverage(const PrimitiveSetup& p, SampleOffset o) {
    static_assert(kSmallSide == 4, "four columns to a vector");
    constexpr int64_t kLimit = int64_t(1) << 30;
    __m128i rows[kSmallSide] = {};
    for (const EdgeFunction& e : p.edges) {
        const int64_t corner = int64_t(e.dx) * p.bounds.top - int64_t(e.dy) * p.bounds.left + e.pixelConstant(o);
        const int32_t f = int32_t(std::clamp(corner, -kLimit, kLimit));
        __m128i row = _mm_set_epi32(f - 3 * e.dy, f - 2 * e.dy, f - e.dy, f);
        const __m128i step = _mm_set1_epi32(e.dx);
        for (__m128i& any : rows) {
            any = _mm_or_si128(any, row);
            row = _mm_add_epi32(row, step);
        }
    }
    const uint32_t width = uint32_t(p.bounds.right - p.bounds.left);
    const uint32_t height = uint32_t(p.bounds.bottom - p.bounds.top);
    const uint32_t columns = (1u << width) - 1;
    uint32_t mask = 0;
    for (uint32_t r = 0; r < height; ++r) {
        const uint32_t negative = uint32_t(_mm_movemask_ps(_mm_castsi128_ps(rows[r])));
        mask |= (~negative & columns) << (kSmallSide * r);
    }
    return uint16_t(mask);
}

Gradient triangleGradient(double x[3], double y[3]) {
    const double d1x = x[1] - x[0], d1y = y[1] - y[0], d2x = x[2] - x[0], d2y = y[2] - y[0];
    const double det = d1x * d2y - d2x * d1y;
    return Gradient{d2y / det, -d1y / det, -d2x / det, d1x / det};
}

// Sutherland-Hodgman against one side of the guard band: keeps the points
// with sign * coordinate <= kGuardBand.
int clipAgainst(const double (*in)[2], int count, int axis, double sign, double (*out)[2]) {
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const double* a = in[i];
        const double* b = in[(i + 1) % count];
        const double da = kGuardBand - sign * a[axis], db = kGuardBand - sign * b[axis];
        if (da >= 0) {
            out[n][0] = a[0];
            out[n][1] = a[1];
            ++n;
        }
        if ((da >= 0) != (db >= 0)) {
            const double t = da / (da - db);
            out[n][0] = a[0] + t * (b[0] - a[0]);
            out[n][1] = a[1] + t * (b[1] - a[1]);
            ++n;
        }
    }
    return n;
}

void setupClippedTriangle(const float* const v[3], const RasterState& state, const InterpolationLayout& layout,
                          SetupBuffer& out) {
    double x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = v[i][0];
        y[i] = v[i][1];
    }
    const double det = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (det == 0.0) return;

    double a[9][2], b[9][2];
    for (int i = 0; i < 3; ++i) {
        a[i][0] = x[i];
        a[i][1] = y[i];
    }
    int n = clipAgainst(a, 3, 0, 1.0, b);
    n = clipAgainst(b, n, 0, -1.0, a);
    n = clipAgainst(a, n, 1, 1.0, b);
    n = clipAgainst(b, n, 1, -1.0, a);
    if (n < 3) return;

    PrimitiveSetup p{};
    p.kind = PrimitiveKind::Triangle;
    appendPlanes(v, triangleGradient(x, y), v[0][0], v[0][1], layout, state, nullptr, p, out);
    bool any = false;
    for (int i = 1; i + 1 < n; ++i) {
        const int32_t X[3] = {toFixed(float(a[0][0])), toFixed(float(a[i][0])), toFixed(float(a[i + 1][0]))};
        const int32_t Y[3] = {toFixed(float(a[0][1])), toFixed(float(a[i][1])), toFixed(float(a[i + 1][1]))};
        if (triangleCoverage(X, Y, state, p)) {
            out.primitives.push_back(p);
            any = true;
        }
    }
    if (!any) out.planes.resize(p.planes);
}

}  // namespace

void setupTriangle(const ScreenPrimitives& primitives, const uint32_t* indices, const RasterState& state,
                   const InterpolationLayout& layout, SetupBuffer& out, const PixelState* coordinateWrap) {
    const float* v[3] = {primitives.vertex(indices[0]), primitives.vertex(indices[1]), primitives.vertex(indices[2])};
    WrappedRows wrapped;
    wrapped.apply(coordinateWrap, primitives.layout, v, 3);
    // Inside the guard band implies finite (NaN fails the comparison).
    if (!insideGuardBand(v[0]) || !insideGuardBand(v[1]) || !insideGuardBand(v[2])) {
        if (isFinite(v[0]) && isFinite(v[1]) && isFinite(v[2])) setupClippedTriangle(v, state, layout, out);
        return;
    }
    int32_t X[3], Y[3];
    double x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = toFixedInBand(v[i][0]);
        Y[i] = toFixedInBand(v[i][1]);
        x[i] = fromFixed(X[i]);
        y[i] = fromFixed(Y[i]);
    }
    // Not zeroed (a rep stos per triangle showed in the profile): kind and
    // small coverage here, edges and bounds by triangleCoverage, the rest by
    // appendPlanes.
    PrimitiveSetup p;
    p.kind = PrimitiveKind::Triangle;
    if (!triangleCoverage(X, Y, state, p)) return;
    if (state.samples == 1 && p.bounds.right - p.bounds.left <= kSmallSide &&
        p.bounds.bottom - p.bounds.top <= kSmallSide) {
        // Most of a dense mesh's triangles: the tiles take these bits
        // instead of evaluating the edges again. No bits drop the triangle
        // within coversNoSample's 2x2 only, as before (the rasteriser tests
        // number primitives by their set-up record); a bigger empty one
        // takes the tiles' edge walk and finds nothing.
        p.smallCoverage = smallTriangleCoverage(p, state.sampleOffsets[0]);
        if (p.smallCoverage == 0 && p.bounds.right - p.bounds.left <= 2 && p.bounds.bottom - p.bounds.top <= 2) {
            return;
        }
    } else {
        p.smallCoverage = 0;
        if (coversNoSample(p, state)) return;
    }
    // Planes over the snapped positions, whose area is the edges' (non-zero).
    appendPlanes(v, triangleGradient(x, y), float(x[0]), float(y[0]), layout, state, nullptr, p, out);
    out.primitives.push_back(p);
}

}  // namespace d3d8cpu::pipeline::raster
