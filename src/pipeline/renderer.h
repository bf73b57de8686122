// The software GPU's entry point: renders one frozen draw call, stage after
// stage, into the render target and depth-stencil buffer it holds, its tiles
// spread over the renderer's worker threads.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/worker_pool.h"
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

struct RendererOptions {
    // The generic kernels only (D3DDEVTYPE_REF, and the oracle the fast paths
    // are tested against); renders on one thread whatever `threads` says.
    bool reference = false;
    // Threads rendering tiles, the calling thread included (>= 1). The
    // picture is the same for any count: each tile is rendered by one thread,
    // its primitives in submission order.
    unsigned threads = 1;
};

class Renderer {
public:
    explicit Renderer(const RendererOptions& options = {});

    unsigned threads() const { return m_pool ? m_pool->participants() : 1; }

    DrawOutcome draw(const DrawCall& draw);

    // Calls rows(context, first, end) over bands that partition [0, count),
    // one band per participant, on the pool when there is one and the work
    // is big enough (Clear's rows). Must not run while a draw renders.
    void forEachBand(uint32_t count, void (*rows)(void* context, uint32_t first, uint32_t end), void* context);

private:
    // A big draw's primitives are assembled, set up and binned in up to
    // kMaxParts parts, each by one thread.
    static constexpr unsigned kMaxParts = 8;
    struct Part {
        ScreenPrimitives primitives;  // the part's assembled primitives (parted draws)
        raster::SetupBuffer setup;
        raster::Bins bins;
    };
    struct TileWork;

    // The draw's interpolation layout, rebuilt only when what it depends on
    // (the vertex layout, flat shading, point sprites) changed since the
    // last draw: runs of small draws share it.
    const raster::DrawInterpolation& interpolationFor(const VertexLayout& layout, const RasterState& state);

    const bool m_reference;
    std::unique_ptr<core::WorkerPool> m_pool;  // null with one thread
    // Per-draw working memory, kept from draw to draw.
    GeometryScratch m_geometry;
    ScreenPrimitives m_primitives;
    std::vector<Part> m_parts;           // min(threads, kMaxParts)
    std::vector<uint8_t> m_tileMarks;    // parted draws: which tiles have primitives
    std::vector<uint32_t> m_tiles;       // parted draws: those tiles in row order
    struct {
        bool valid = false;
        VertexLayout layout;
        bool flatShading = false;
        bool pointSprite = false;
        raster::DrawInterpolation value;
    } m_interpolation;
};

}  // namespace d3d8cpu::pipeline
