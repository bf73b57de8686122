// A small draw's geometry, set-up and binning apart from its tiles
// (draw_front_end.h), and the interpolation layout kept across draws.
#include "pipeline/draw_front_end.h"

#include <cstring>
#include <type_traits>

#include "pipeline/pixel/coordinate_wrap.h"
#include "pipeline/raster/setup.h"

namespace d3d8cpu::pipeline {

const raster::DrawInterpolation& InterpolationCache::get(const VertexLayout& layout, const RasterState& state) {
    // VertexLayout is bytes only (no padding), so memcmp compares its values.
    static_assert(std::has_unique_object_representations_v<VertexLayout>);
    if (!m_valid || std::memcmp(&m_layout, &layout, sizeof layout) != 0 || m_flatShading != state.flatShading ||
        m_pointSprite != state.pointSprite) {
        m_value = raster::makeInterpolation(layout, state);
        m_layout = layout;
        m_flatShading = state.flatShading;
        m_pointSprite = state.pointSprite;
        m_valid = true;
        ++m_generation;
    }
    return m_value;
}

void DrawFrontEnd::prepare(const DrawCall& draw, PreparedDraw& out) {
    out.setup.clear();
    if (!draw.output.color || draw.raster.scissor.empty()) return;
    processGeometry(draw, m_primitives, m_geometry);
    out.outcome = {m_primitives.clipCodes, m_primitives.clipUnion, m_primitives.clipIntersection};
    out.layout = m_primitives.layout;
    const raster::DrawInterpolation& interpolation = m_interpolation.get(m_primitives.layout, draw.raster);
    // D3DRS_WRAPn, found again only when the pixel group changed.
    if (draw.versions.pixel == 0 || draw.versions.pixel != m_wrapVersion) {
        m_wrap = hasCoordinateWrap(draw.pixel);
        m_wrapVersion = draw.versions.pixel;
    }
    raster::setupPrimitiveRange(m_primitives, 0, raster::primitiveCount(m_primitives), draw.raster, interpolation,
                                out.setup, m_wrap ? &draw.pixel : nullptr);
    out.bins.build(out.setup, draw.output.color.width, draw.output.color.height, draw.raster.samples);
}

}  // namespace d3d8cpu::pipeline
