// Line set-up. D3D8 draws aliased lines as GDI does: one pixel per step along
// the major axis, the minor coordinate rounded from the exact line; the last
// pixel is drawn when D3DRS_LASTPIXEL is TRUE (the default). Here the steps
// are the pixel centres m with start <= m < end (<= end with the last pixel)
// along the major axis, and the minor coordinate is floor(minor(m) + 1/2).
#include <algorithm>
#include <cmath>
#include <utility>

#include "pipeline/raster/setup.h"

namespace d3d8cpu::pipeline::raster {
namespace {

inline int32_t floorPixel(int32_t v) { return static_cast<int32_t>(floorDiv(v, kSubPixelScale)); }

// Liang-Barsky clip of the segment to the guard band; false if nothing is left.
bool clipToGuardBand(double& x0, double& y0, double& x1, double& y1) {
    double t0 = 0.0, t1 = 1.0;
    const double d[2] = {x1 - x0, y1 - y0};
    const double p0[2] = {x0, y0};
    for (int axis = 0; axis < 2; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            const double num = kGuardBand - sign * p0[axis];  // distance inside at t = 0
            const double den = sign * d[axis];
            if (den == 0.0) {
                if (num < 0.0) return false;
                continue;
            }
            const double t = num / den;
            if (den > 0.0) {
                t1 = std::min(t1, t);
            } else {
                t0 = std::max(t0, t);
            }
        }
    }
    if (t0 > t1) return false;
    const double ox = x0, oy = y0;
    x0 = ox + t0 * d[0];
    y0 = oy + t0 * d[1];
    x1 = ox + t1 * d[0];
    y1 = oy + t1 * d[1];
    return true;
}

}  // namespace

void setupLine(const ScreenPrimitives& primitives, const uint32_t* indices, const RasterState& state,
               const InterpolationLayout& layout, SetupBuffer& out, const PixelState* coordinateWrap) {
    const float* rows[2] = {primitives.vertex(indices[0]), primitives.vertex(indices[1])};
    WrappedRows wrapped;
    wrapped.apply(coordinateWrap, primitives.layout, rows, 2);
    const float* a = rows[0];
    const float* b = rows[1];
    double x0 = a[0], y0 = a[1], x1 = b[0], y1 = b[1];
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
    if (!clipToGuardBand(x0, y0, x1, y1)) return;
    const int32_t X0 = toFixed(float(x0)), Y0 = toFixed(float(y0)), X1 = toFixed(float(x1)), Y1 = toFixed(float(y1));
    if (X0 == X1 && Y0 == Y1) return;

    PrimitiveSetup p{};
    p.kind = PrimitiveKind::Line;
    LineWalk& walk = p.line;
    walk.xMajor = std::abs(X1 - X0) >= std::abs(Y1 - Y0);
    const int32_t start = walk.xMajor ? X0 : Y0, end = walk.xMajor ? X1 : Y1;
    if (start < end) {
        walk.first = ceilPixel(start);
        walk.last = state.lastPixel ? floorPixel(end) : ceilPixel(end) - 1;
    } else {
        walk.first = state.lastPixel ? ceilPixel(end) : floorPixel(end) + 1;
        walk.last = floorPixel(start);
    }
    if (walk.first > walk.last) return;

    // minor(m) of the line oriented along +major, in fixed point, plus 1/2
    // pixel so that the floor rounds to the nearest pixel centre.
    int64_t am = walk.xMajor ? X0 : Y0, an = walk.xMajor ? Y0 : X0;
    int64_t bm = walk.xMajor ? X1 : Y1, bn = walk.xMajor ? Y1 : X1;
    if (am > bm) {
        std::swap(am, bm);
        std::swap(an, bn);
    }
    const int64_t dm = bm - am, dn = bn - an;
    walk.minor0 = an * dm - am * dn + dm * (kSubPixelScale / 2);
    walk.minorStep = dn * kSubPixelScale;
    walk.minorDenominator = dm * kSubPixelScale;

    const int32_t minorFirst = int32_t(floorDiv(walk.minor0 + walk.minorStep * walk.first, walk.minorDenominator));
    const int32_t minorLast = int32_t(floorDiv(walk.minor0 + walk.minorStep * walk.last, walk.minorDenominator));
    PixelRect r;
    const int32_t minorLow = std::min(minorFirst, minorLast), minorHigh = std::max(minorFirst, minorLast) + 1;
    r.left = walk.xMajor ? walk.first : minorLow;
    r.right = walk.xMajor ? walk.last + 1 : minorHigh;
    r.top = walk.xMajor ? minorLow : walk.first;
    r.bottom = walk.xMajor ? minorHigh : walk.last + 1;
    p.bounds.left = std::max(r.left, state.scissor.left);
    p.bounds.top = std::max(r.top, state.scissor.top);
    p.bounds.right = std::min(r.right, state.scissor.right);
    p.bounds.bottom = std::min(r.bottom, state.scissor.bottom);
    if (p.bounds.empty()) return;

    // Values vary along the line only: the gradient is the line's direction
    // scaled so that it moves from one end's value to the other's (measured
    // on the unclipped line, whose first vertex is the planes' reference).
    const double dx = double(b[0]) - a[0], dy = double(b[1]) - a[1];
    const double length2 = dx * dx + dy * dy;
    if (!(length2 > 0.0)) return;
    const Gradient g{dx / length2, 0.0, dy / length2, 0.0};
    const float* const v[3] = {a, b, a};
    appendPlanes(v, g, a[0], a[1], layout, state, nullptr, p, out);
    out.primitives.push_back(p);
}

}  // namespace d3d8cpu::pipeline::raster
