// The software GPU's entry point: renders one frozen draw call, stage after
// stage, into the render target and depth-stencil buffer it holds, its tiles
// spread over the renderer's worker threads.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/worker_pool.h"
#include "pipeline/draw_call.h"
#include "pipeline/geometry.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/pixel_shading.h"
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

    // Calls rows(context, first, end) over bands that partition target rows
    // [0, count), on the pool when there is one and the work is big enough
    // (Clear's rows). A band is a tile row (kTileSize target rows), given
    // first to the participant that owns the draws' tiles in it: a clear
    // then writes the lines the next draw's tiles will, on the same core.
    // Must not run while a draw renders.
    void forEachBand(uint32_t count, void (*rows)(void* context, uint32_t first, uint32_t end), void* context);

private:
    // A big draw's primitives are assembled, set up and binned in kMaxParts
    // parts (with a pool), each by one thread, the threads taking parts in
    // turn.
    static constexpr unsigned kMaxParts = 8;
    struct Part {
        ScreenPrimitives primitives;  // the part's assembled primitives (parted draws)
        raster::SetupBuffer setup;
        raster::Bins bins;
    };
    struct TileWork;
    // The participant owning a tile row: its tiles in every draw and its
    // rows in every clear, so that the target's colour and depth lines stay
    // in one core's cache from draw to draw and frame to frame (a line moved
    // between the cores costs a round trip: 150-570 ns on this VM). Rows
    // alternate: a draw over part of the screen still has tiles of each
    // owner. A participant out of tiles takes its neighbours' (a worker
    // waking late, or a draw over one owner's rows).
    static unsigned tileRowOwner(uint32_t tileRow, unsigned owners) { return tileRow % owners; }

    // The draw's interpolation layout, rebuilt only when what it depends on
    // (the vertex layout, flat shading, point sprites) changed since the
    // last draw: runs of small draws share it.
    const raster::DrawInterpolation& interpolationFor(const VertexLayout& layout, const RasterState& state);

    // The draw's pixel shading, output stage and fused fill, kept while the
    // state versions they are built from (DrawCall::versions) stay the same;
    // version 0 builds them for the draw alone. Each is built over the
    // renderer's own copy of its state, which keeps its textures and targets
    // alive as long as it is kept.
    struct PixelEntry {
        uint64_t version = 0;
        PixelState state;
        std::optional<PixelShading> shading;
        bool wrap = false;  // a stage has D3DRS_WRAPn coordinate wrapping
    };
    const PixelEntry& pixelFor(const DrawCall& draw);
    const output::OutputStage& outputStageFor(const DrawCall& draw);
    const kernels::FusedFill* fusedFillFor(const DrawCall& draw, const raster::DrawInterpolation& interpolation);

    const bool m_reference;
    std::unique_ptr<core::WorkerPool> m_pool;  // null with one thread
    // Per-draw working memory, kept from draw to draw.
    GeometryScratch m_geometry;
    ScreenPrimitives m_primitives;
    std::vector<Part> m_parts;           // kMaxParts with a pool, else 1
    std::vector<uint8_t> m_tileMarks;    // parted draws: which tiles have primitives
    std::vector<uint32_t> m_tiles;       // parted draws: those tiles in row order
    std::vector<std::vector<uint32_t>> m_ownTiles;  // with a pool: each participant's tiles of the draw, row order
    std::unique_ptr<core::OwnerCursor[]> m_cursors;  // with a pool: one per participant, reset per job
    struct {
        bool valid = false;
        VertexLayout layout;
        bool flatShading = false;
        bool pointSprite = false;
        raster::DrawInterpolation value;
        uint64_t generation = 0;  // counts the rebuilds (the fused fill's key)
    } m_interpolation;
    // A few entries: applications switch between a few textures, each set
    // a pixel version of its own (api/frozen_state.h).
    static constexpr unsigned kPixelEntries = 4;
    std::array<PixelEntry, kPixelEntries> m_pixel;
    unsigned m_pixelLast = 0, m_pixelNext = 0;  // the last draw's entry; the next one replaced
    struct {
        uint64_t version = 0;
        OutputState state;
        std::optional<output::OutputStage> stage;
    } m_output;
    struct FusedEntry {
        bool valid = false;
        uint64_t pixel = 0, output = 0, interpolation = 0;
        std::optional<kernels::FusedFill> fill;
    };
    std::array<FusedEntry, kPixelEntries> m_fused;
    unsigned m_fusedLast = 0, m_fusedNext = 0;
};

}  // namespace d3d8cpu::pipeline
