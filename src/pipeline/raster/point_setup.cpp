// Point set-up: a point of size S is the screen-aligned square of side S
// centred on its vertex, rasterised with the rules of two triangles (the D3D9
// documentation's "Point and Line Rules"), its values constant; sprites get
// texture coordinates from (0, 0) at the top-left to (1, 1) at the
// bottom-right of the square.
#include <algorithm>
#include <cmath>

#include "pipeline/raster/setup.h"

namespace d3d8cpu::pipeline::raster {
namespace {

int32_t clampToGuardBand(double v) {
    const double g = kGuardBand;
    return toFixed(float(std::clamp(v, -g, g)));
}

}  // namespace

void setupPoint(const ScreenPrimitives& primitives, uint32_t index, const RasterState& state,
                const InterpolationLayout& layout, SetupBuffer& out) {
    const float* v = primitives.vertex(index);
    const VertexLayout& vertex = primitives.layout;
    const float size = vertex.pointSize != VertexLayout::kAbsent ? v[vertex.pointSize] : state.pointSize;
    if (!(size > 0.0f) || !std::isfinite(size) || !std::isfinite(v[0]) || !std::isfinite(v[1])) return;

    PrimitiveSetup p{};
    p.kind = PrimitiveKind::Rectangle;
    const double half = 0.5 * double(size);
    p.rect.left = clampToGuardBand(v[0] - half);
    p.rect.right = clampToGuardBand(v[0] + half);
    p.rect.top = clampToGuardBand(v[1] - half);
    p.rect.bottom = clampToGuardBand(v[1] + half);
    if (p.rect.left >= p.rect.right || p.rect.top >= p.rect.bottom) return;
    p.bounds = coveredPixels(p.rect.left, p.rect.top, p.rect.right - 1, p.rect.bottom - 1, sampleMargin(state),
                             state.scissor);
    if (p.bounds.empty()) return;

    const SpriteFrame sprite{fromFixed(p.rect.left), fromFixed(p.rect.top), size};
    const float* const vertices[3] = {v, v, v};
    appendPlanes(vertices, Gradient{}, v[0], v[1], layout, state, &sprite, p, out);
    out.primitives.push_back(p);
}

}  // namespace d3d8cpu::pipeline::raster
