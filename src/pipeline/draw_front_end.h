// A small draw's front end (geometry, set-up, binning) run apart from its
// tiles: the frame scene's API thread runs it for queued draws while the
// render thread is behind, so the two threads share a run of small draws.
#pragma once

#include <cstdint>

#include "pipeline/draw_call.h"
#include "pipeline/geometry.h"
#include "pipeline/raster/bins.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"
#include "pipeline/screen_primitives.h"

namespace d3d8cpu::pipeline {

// What a draw reports back to the device: its vertices' clip codes.
struct DrawOutcome {
    ScreenPrimitives::ClipCodes clipCodes = ScreenPrimitives::ClipCodes::None;
    uint32_t clipUnion = 0;
    uint32_t clipIntersection = 0;
};

// A draw's interpolation layout, rebuilt only when what it depends on (the
// vertex layout, flat shading, point sprites) changed since the last draw:
// runs of small draws share it.
class InterpolationCache {
public:
    const raster::DrawInterpolation& get(const VertexLayout& layout, const RasterState& state);
    // Counts the rebuilds: equal generations, the same layout (a cache key).
    uint64_t generation() const { return m_generation; }

private:
    bool m_valid = false;
    VertexLayout m_layout;
    bool m_flatShading = false;
    bool m_pointSprite = false;
    raster::DrawInterpolation m_value;
    uint64_t m_generation = 0;
};

// The front end's result for the tiles: the same set-up and bins, in the same
// order, as Renderer::draw builds itself for an unparted draw.
struct PreparedDraw {
    DrawOutcome outcome;
    VertexLayout layout;
    raster::SetupBuffer setup;
    raster::Bins bins;
};

class DrawFrontEnd {
public:
    // Draws with fewer primitives are prepared ahead (never a parted draw:
    // Renderer sets those up on every thread).
    static constexpr uint32_t kMaxPrimitives = 64;
    static bool suits(const DrawCall& draw) { return draw.input.primitiveCount < kMaxPrimitives; }

    // Runs the draw's geometry, set-up and binning into `out`; nothing for a
    // draw Renderer::draw skips (no render target, an empty scissor).
    void prepare(const DrawCall& draw, PreparedDraw& out);

private:
    GeometryScratch m_geometry;
    ScreenPrimitives m_primitives;
    InterpolationCache m_interpolation;
    uint64_t m_wrapVersion = 0;  // the pixel version m_wrap was found for (0: none)
    bool m_wrap = false;
};

}  // namespace d3d8cpu::pipeline
