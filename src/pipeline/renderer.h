// The software GPU's entry point: renders frozen draw calls, stage after
// stage, into the render target and depth-stencil buffer they hold, a run of
// draws at a time (a batch), its tiles spread over the renderer's threads.
#pragma once

#include <array>
#include <climits>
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
#include "pipeline/pixel_stages.h"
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
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    unsigned threads() const { return m_pool ? m_pool->participants() : 1; }

    // One draw, rendered before it returns: prepare(draw), then flush().
    DrawOutcome draw(const DrawCall& draw);

    // A batch: prepare() runs a draw's front end (geometry, set-up, binning)
    // into the batch's own buffers; flush() renders each tile of the batch
    // once, through every prepared draw in submission order, so a draw's
    // tiles do not wait for each other's ends, and a tile's lines stay in
    // its owner's cache through the batch. prepare() flushes first when the
    // draw cannot join the batch (another target, a per-draw object the
    // batch uses would be evicted, the batch's bounds); every prepared
    // DrawCall must stay alive and unchanged until the next flush().
    DrawOutcome prepare(const DrawCall& draw);
    void flush();
    // Prepared draws not yet flushed.
    size_t batched() const { return m_batch.size() + m_owned.size(); }
    // Whether the batch holds small pre-transformed draws that every
    // participant walks (renderer_owned.cpp), and whether their work is
    // spread evenly enough over the tile rows' owners to render now: such a
    // batch wants more draws than the 64 that suit the others.
    bool owning() const { return !m_owned.empty(); }
    bool ownedBalanced() const;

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
    class LazyRasterizer;
    // Bounds of a batch: parts (a small draw takes one, a parted draw
    // kMaxParts), and the bytes of set-up and bins its parts hold (binning
    // memory stays bounded whatever the frame holds).
    static constexpr unsigned kBatchParts = 128;
    static constexpr size_t kBatchBytes = size_t(16) << 20;
    // Parts beyond the first kMaxParts are let go after a batch once they
    // keep more than this together (a frame of big draws, then small ones).
    static constexpr size_t kKeptBytes = size_t(48) << 20;
    // A prepared draw: what its tiles read.
    struct BatchDraw {
        const DrawCall* draw;
        unsigned firstPart, parts;
        VertexLayout layout;  // the draw's processed layout (batch defaults)
        PixelStages stages;
        const kernels::FusedFill* fused;  // null: every primitive through the batch path
    };
    // Called by a per-draw cache before it replaces an entry: an entry the
    // batch's draws use (`batch` is the batch that last used it) is kept
    // until the batch is rendered.
    void keepForBatch(uint64_t batch) {
        if (batch == m_batchSerial && (!m_batch.empty() || !m_owned.empty())) flush();
    }
    bool joins(const DrawCall& draw, unsigned parts) const;
    void renderBatch();

    // Runs of small pre-transformed draws, sorted first (renderer_owned.cpp):
    // the render thread only finds their per-draw objects; then every
    // participant walks the run in submission order and runs the front end
    // of the draws touching its tile rows into its own buffers, sets up only
    // their primitives in those rows and renders its tiles. Nothing one core
    // writes for these draws is read by the other.
    struct OwnedDraw {
        const DrawCall* draw;
        PixelStages stages;
        const kernels::FusedFill* fused;
        const PixelState* wrap;      // D3DRS_WRAPn set: the pixel state, else null
        int32_t rowFirst, rowLast;  // tile rows its vertices' bounds may touch (first > last: none)
    };
    // A participant's working memory for those draws, one draw at a time.
    struct Owner {
        GeometryScratch geometry;
        ScreenPrimitives primitives;
        raster::SetupBuffer setup;
        raster::Bins bins;
    };
    // Joins the draw to the owned batch (true), or leaves it to prepare()'s
    // path (false: not small, not pre-transformed, ...).
    bool prepareOwned(const DrawCall& draw);
    void renderOwned();
    void renderOwnedRow(Owner& owner, int32_t row);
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
        uint64_t batch = 0;
        PixelState state;
        std::optional<PixelShading> shading;
        bool wrap = false;  // a stage has D3DRS_WRAPn coordinate wrapping
    };
    PixelEntry& pixelFor(const DrawCall& draw);
    // The four above for one draw, each marked as the current batch's (kept
    // until it is rendered): what both batch paths look up per draw.
    struct DrawObjects {
        const raster::DrawInterpolation& interpolation;
        PixelEntry& pixel;
        const output::OutputStage& output;
        const kernels::FusedFill* fused;  // null: every primitive through the batch path
    };
    DrawObjects drawObjectsFor(const DrawCall& draw, const VertexLayout& layout);
    // The same render target and depth buffer (a batch's tiles are theirs).
    static bool sameTargets(const OutputState& a, const OutputState& b) {
        return a.color.memory == b.color.memory && a.color.offset == b.color.offset &&
               a.depthStencil.memory == b.depthStencil.memory && a.depthStencil.offset == b.depthStencil.offset;
    }
    const output::OutputStage& outputStageFor(const DrawCall& draw);
    const kernels::FusedFill* fusedFillFor(const DrawCall& draw, const raster::DrawInterpolation& interpolation);

    const bool m_reference;
    std::unique_ptr<core::WorkerPool> m_pool;  // null with one thread
    // Per-draw working memory, kept from draw to draw.
    GeometryScratch m_geometry;
    ScreenPrimitives m_primitives;
    // The batch: its draws, their parts (m_parts[0, m_partsUsed), in
    // submission order; addresses kept, the rasterisers point into them),
    // and which draw each part is of.
    std::vector<BatchDraw> m_batch;
    std::vector<std::unique_ptr<Part>> m_parts;
    std::vector<uint32_t> m_partDraw;
    unsigned m_partsUsed = 0;
    size_t m_batchBytes = 0;
    bool m_batchWide = false;    // a draw the pool would render alone (renderBatch)
    uint64_t m_batchSerial = 1;  // counts batches (the caches' `batch` fields)
    std::vector<std::vector<uint32_t>> m_tileParts;  // per tile: the batch's parts with primitives in it
    std::vector<uint32_t> m_tiles;       // the batch's tiles in row order (several parts)
    std::vector<std::vector<uint32_t>> m_ownTiles;  // with a pool: each participant's tiles of the batch, row order
    std::unique_ptr<core::OwnerCursor[]> m_cursors;  // with a pool: one per participant, reset per job
    std::vector<std::unique_ptr<LazyRasterizer[]>> m_rasterizers;  // per participant, kBatchParts
    // The owned batch: its draws in submission order, the tile rows they
    // span, per owner the draw-rows it holds (ownedBalanced), and each
    // participant's memory (a heap block each: no line shared).
    std::vector<OwnedDraw> m_owned;
    int32_t m_ownedRowFirst = INT32_MAX, m_ownedRowLast = -1;  // first > last: no row
    std::vector<uint32_t> m_ownerRows;
    std::vector<std::unique_ptr<Owner>> m_owners;
    struct {
        bool valid = false;
        VertexLayout layout;
        bool flatShading = false;
        bool pointSprite = false;
        raster::DrawInterpolation value;
        uint64_t generation = 0;  // counts the rebuilds (the fused fill's key)
        uint64_t batch = 0;
    } m_interpolation;
    // A few entries: applications switch between a few textures, each set
    // a pixel version of its own (api/frozen_state.h).
    static constexpr unsigned kPixelEntries = 4;
    std::array<PixelEntry, kPixelEntries> m_pixel;
    unsigned m_pixelLast = 0, m_pixelNext = 0;  // the last draw's entry; the next one replaced
    struct {
        uint64_t version = 0;
        uint64_t batch = 0;
        OutputState state;
        std::optional<output::OutputStage> stage;
    } m_output;
    struct FusedEntry {
        bool valid = false;
        uint64_t pixel = 0, output = 0, interpolation = 0;
        uint64_t batch = 0;
        std::optional<kernels::FusedFill> fill;
    };
    std::array<FusedEntry, kPixelEntries> m_fused;
    unsigned m_fusedLast = 0, m_fusedNext = 0;
};

}  // namespace d3d8cpu::pipeline
