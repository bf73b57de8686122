// A draw as in the pipeline diagram: geometry, set-up and binning into parts
// of the batch (prepare), then each tile of the batch once, its parts' primitives in
// submission order, through rasterisation, pixel shading and the output
// stage, the tiles shared out among the worker threads (flush). Big draws are
// assembled, set up and binned in parts, one per thread, which a tile renders
// in order: submission order again.
#include "pipeline/renderer.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <new>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>

#include "pipeline/geometry.h"
#include "pipeline/kernels/fused_fill.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/pixel/coordinate_wrap.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/pixel_stages.h"
#include "pipeline/raster/setup.h"
#include "pipeline/raster/tile_rasterizer.h"

namespace d3d8cpu::pipeline {
namespace {

// Draws whose primitives' bounds cover at most this many pixels in all render
// on the calling thread: waking the workers (a few microseconds) costs more
// than such tiles take (the small_draws scene, whose 8x8 quads straddle tile
// corners now and then).
constexpr int64_t kInlinePixels = 2 * int64_t(raster::kTileSize) * raster::kTileSize;
// Draws with at least this many primitives are assembled, set up and binned
// in parts.
constexpr size_t kPartedSetupPrimitives = 1024;

int64_t boundsArea(const raster::SetupBuffer& setup, int64_t limit) {
    int64_t area = 0;
    for (const raster::PrimitiveSetup& p : setup.primitives) {
        area += int64_t(p.bounds.right - p.bounds.left) * (p.bounds.bottom - p.bounds.top);
        if (area > limit) break;
    }
    return area;
}

}  // namespace

// A tile rasteriser built on first use. std::optional would value-initialise,
// that is zero, every part's batch memory (about 3.5 KB a part) once per
// batch and thread: a tenth of small_draws' time when it was per draw.
class Renderer::LazyRasterizer {
public:
    LazyRasterizer() {}
    ~LazyRasterizer() { reset(); }
    LazyRasterizer(const LazyRasterizer&) = delete;
    LazyRasterizer& operator=(const LazyRasterizer&) = delete;

    explicit operator bool() const { return m_built; }
    raster::TileRasterizer* operator->() { return &m_value; }
    template <class... Args>
    void emplace(Args&&... args) {
        new (&m_value) raster::TileRasterizer(std::forward<Args>(args)...);
        m_built = true;
    }
    void reset() {
        if (m_built) m_value.~TileRasterizer();
        m_built = false;
    }

private:
    union {
        raster::TileRasterizer m_value;
    };
    bool m_built = false;
};

// What every thread rendering the batch's tiles reads; nothing in it changes
// while the tiles render but the cursors.
struct Renderer::TileWork {
    const std::unique_ptr<Part>* parts;
    const uint32_t* partDraw;
    BatchDraw* draws;
    unsigned partCount;
    const std::vector<uint32_t>* tileParts;  // per tile, with more than one part
    std::span<const uint32_t> tiles;
    const raster::DrawInterpolation& interpolation;
    const std::unique_ptr<LazyRasterizer[]>* rasterizers;  // per participant, one per part
    const std::vector<uint32_t>* own = nullptr;  // pool batches: each owner's tiles
    core::OwnerCursor* cursors = nullptr;
    unsigned owners = 0;

    // Renders the participant's own tiles, then the others' that are left.
    // Each thread has its own rasterisers (all the mutable state of a tile,
    // one per part), so a tile is one thread's at a time.
    void operator()(unsigned participant) {
        LazyRasterizer* mine = rasterizers[participant].get();
        core::takeOwnedFirst(cursors, owners, participant, [&](unsigned owner, uint32_t i) {
            if (i >= own[owner].size()) return false;
            renderTile(mine, own[owner][i]);
            return true;
        });
        release(mine);
    }
    // Every tile on the calling thread (a batch rendered inline): no atomic
    // per tile, which after the kernels' stores was most of this loop's time.
    void renderInline() {
        LazyRasterizer* mine = rasterizers[0].get();
        for (uint32_t tile : tiles) renderTile(mine, tile);
        release(mine);
    }

    void renderTile(LazyRasterizer* rasterizers, uint32_t tile) {
        const PixelRect rect = parts[0]->bins.tileRect(tile);
        if (partCount == 1) {
            renderPart(rasterizers, 0, rect, tile);
            return;
        }
        for (uint32_t p : tileParts[tile]) renderPart(rasterizers, p, rect, tile);
    }
    void renderPart(LazyRasterizer* rasterizers, uint32_t p, const PixelRect& rect, uint32_t tile) {
        const Part& part = *parts[p];
        const auto primitives = part.bins.primitives(tile);
        if (primitives.empty()) return;
        LazyRasterizer& r = rasterizers[p];
        if (!r) {
            BatchDraw& d = draws[partDraw[p]];
            r.emplace(part.setup, interpolation, d.draw->raster, pixelStagesSink(d.stages));
            r->deferBatchDefaults(d.layout, d.draw->raster.pointSprite);
            if (d.fused) r->setFusedFill(d.fused);
        }
        r->renderTile(rect, primitives);
    }
    void release(LazyRasterizer* rasterizers) const {
        for (unsigned p = 0; p < partCount; ++p) rasterizers[p].reset();
    }
};

Renderer::Renderer(const RendererOptions& options) : m_reference(options.reference) {
    const unsigned threads = options.reference ? 1 : options.threads;
    if (threads > 1) {
        m_pool = std::make_unique<core::WorkerPool>(threads);
        m_ownTiles.resize(m_pool->participants());
        m_cursors = std::make_unique<core::OwnerCursor[]>(m_pool->participants());
    }
    for (unsigned p = 0; p < this->threads(); ++p) m_rasterizers.push_back(std::make_unique<LazyRasterizer[]>(kBatchParts));
    m_batch.reserve(kBatchParts);
    m_partDraw.reserve(kBatchParts);
}

Renderer::~Renderer() = default;

const raster::DrawInterpolation& Renderer::interpolationFor(const VertexLayout& layout, const RasterState& state) {
    auto& cache = m_interpolation;
    // VertexLayout is bytes only (no padding), so memcmp compares its values.
    static_assert(std::has_unique_object_representations_v<VertexLayout>);
    if (!cache.valid || std::memcmp(&cache.layout, &layout, sizeof layout) != 0 ||
        cache.flatShading != state.flatShading || cache.pointSprite != state.pointSprite) {
        keepForBatch(cache.batch);
        cache.value = raster::makeInterpolation(layout, state);
        cache.layout = layout;
        cache.flatShading = state.flatShading;
        cache.pointSprite = state.pointSprite;
        cache.valid = true;
        ++cache.generation;
    }
    return cache.value;
}

Renderer::PixelEntry& Renderer::pixelFor(const DrawCall& draw) {
    const uint64_t version = draw.versions.pixel;
    if (version != 0) {
        for (unsigned k = 0; k < kPixelEntries; ++k) {
            const unsigned i = (m_pixelLast + k) % kPixelEntries;  // the last draw's first
            if (m_pixel[i].version == version && m_pixel[i].shading) {
                m_pixelLast = i;
                return m_pixel[i];
            }
        }
    }
    PixelEntry& e = m_pixel[m_pixelNext];
    keepForBatch(e.batch);
    m_pixelLast = m_pixelNext;
    m_pixelNext = (m_pixelNext + 1) % kPixelEntries;
    e.shading.reset();
    e.state = draw.pixel;
    e.shading.emplace(e.state);
    e.wrap = hasCoordinateWrap(e.state);
    e.version = version;
    return e;
}

const output::OutputStage& Renderer::outputStageFor(const DrawCall& draw) {
    const uint64_t version = draw.versions.output;
    if (version == 0 || version != m_output.version || !m_output.stage) {
        keepForBatch(m_output.batch);
        m_output.stage.reset();
        m_output.state = draw.output;
        m_output.stage.emplace(m_output.state, m_reference);
        m_output.version = version;
    }
    return *m_output.stage;
}

const kernels::FusedFill* Renderer::fusedFillFor(const DrawCall& draw, const raster::DrawInterpolation& interpolation) {
    auto same = [&](const FusedEntry& e) {
        return e.valid && e.pixel == draw.versions.pixel && e.output == draw.versions.output &&
               e.interpolation == m_interpolation.generation;
    };
    if (draw.versions.pixel != 0 && draw.versions.output != 0) {
        for (unsigned k = 0; k < kPixelEntries; ++k) {
            const unsigned i = (m_fusedLast + k) % kPixelEntries;
            if (same(m_fused[i])) {
                m_fusedLast = i;
                return m_fused[i].fill ? &*m_fused[i].fill : nullptr;
            }
        }
    }
    FusedEntry& e = m_fused[m_fusedNext];
    keepForBatch(e.batch);
    m_fusedLast = m_fusedNext;
    m_fusedNext = (m_fusedNext + 1) % kPixelEntries;
    e.fill = kernels::FusedFill::choose(draw, interpolation, m_reference);
    e.pixel = draw.versions.pixel;
    e.output = draw.versions.output;
    e.interpolation = m_interpolation.generation;
    e.valid = true;
    return e.fill ? &*e.fill : nullptr;
}

Renderer::DrawObjects Renderer::drawObjectsFor(const DrawCall& draw, const VertexLayout& layout) {
    const raster::DrawInterpolation& interpolation = interpolationFor(layout, draw.raster);
    // The pixel shading (kept while the pixel version is known: the draw's
    // pixel state is then not read at all) and D3DRS_WRAPn.
    PixelEntry& pixel = pixelFor(draw);
    const output::OutputStage& output = outputStageFor(draw);
    const kernels::FusedFill* fused = fusedFillFor(draw, interpolation);
    m_interpolation.batch = m_batchSerial;
    pixel.batch = m_batchSerial;
    m_output.batch = m_batchSerial;
    m_fused[m_fusedLast].batch = m_batchSerial;
    return {interpolation, pixel, output, fused};
}

void Renderer::forEachBand(uint32_t count, void (*rows)(void*, uint32_t, uint32_t), void* context) {
    // Below this many rows one thread does it: a wake-up costs more.
    constexpr uint32_t kMinParallelRows = 64;
    if (!m_pool || count < kMinParallelRows) {
        rows(context, 0, count);
        return;
    }
    // Participant o's bands are tile rows o, o + n, o + 2n, ... (the rows
    // of its tiles, tileRowOwner), the others' left taken when it is done.
    const unsigned owners = m_pool->participants();
    const uint32_t bands = (count + raster::kTileSize - 1) >> raster::kTileShift;
    core::resetOwnerCursors(m_cursors.get(), owners);
    auto band = [&](unsigned participant) {
        core::takeOwnedFirst(m_cursors.get(), owners, participant, [&](unsigned owner, uint32_t i) {
            const uint32_t b = owner + owners * i;
            if (b >= bands) return false;
            const uint32_t first = b << raster::kTileShift;
            rows(context, first, std::min<uint32_t>(count, first + raster::kTileSize));
            return true;
        });
    };
    m_pool->run(band);
}

DrawOutcome Renderer::draw(const DrawCall& draw) {
    const DrawOutcome outcome = prepare(draw);
    flush();
    return outcome;
}

// Whether a draw taking `parts` parts may join the batch: the same target
// and depth buffer (the batch's tiles are theirs) and room in the batch.
bool Renderer::joins(const DrawCall& draw, unsigned parts) const {
    if (m_batch.empty()) return true;
    const OutputState& batch = m_batch.front().draw->output;
    return m_partsUsed + parts <= kBatchParts && sameTargets(draw.output, batch);
}

namespace {

// A draw sampling the memory it renders into (a texture level that is also
// its render target or depth buffer).
bool samplesTarget(const DrawCall& draw) {
    for (const TextureStage& stage : draw.pixel.stages) {
        if (!stage.texture) continue;
        for (const TextureLevel& level : stage.texture->levels)
            if (level.memory == draw.output.color.memory ||
                (draw.output.depthStencil && level.memory == draw.output.depthStencil.memory))
                return true;
    }
    return false;
}

size_t setupBytes(const raster::SetupBuffer& setup) {
    return setup.primitives.size() * sizeof(raster::PrimitiveSetup) + setup.planes.size() * sizeof(raster::Plane);
}

}  // namespace

DrawOutcome Renderer::prepare(const DrawCall& draw) {
    const OutputState& target = draw.output;
    if (!target.color || draw.raster.scissor.empty()) return {};

    // Big draws run their primitive stage, set-up and binning in parts (each
    // a range of the draw's primitives, taken by one participant), from
    // assembly to bins without waiting for the other parts.
    const bool parted = m_pool && draw.input.primitiveCount >= kPartedSetupPrimitives;
    const unsigned parts = parted ? kMaxParts : 1;
    // A draw sampling its own target reads other tiles' pixels: it renders
    // in a batch of its own, as every draw did before batches.
    const bool selfSampling = samplesTarget(draw);
    // Small pre-transformed draws join the owned batch (renderer_owned.cpp);
    // their clip codes are none, as geometry would have reported.
    if (!selfSampling && !parted && prepareOwned(draw)) return {};
    if (selfSampling || !m_owned.empty() || !joins(draw, parts)) flush();
    DeferredAssembly deferred;
    processGeometry(draw, m_primitives, m_geometry, m_pool.get(), parted ? &deferred : nullptr);
    const DrawOutcome outcome{m_primitives.clipCodes, m_primitives.clipUnion, m_primitives.clipIntersection};
    // The per-draw objects, found in (or added to) the renderer's caches; an
    // entry replaced that the batch uses renders the batch first (the
    // geometry above is not the batch's), so these come before set-up.
    const DrawObjects objects = drawObjectsFor(draw, m_primitives.layout);
    const raster::DrawInterpolation& interpolation = objects.interpolation;
    const PixelEntry& pixel = objects.pixel;
    const PixelState* wrap = pixel.wrap ? &pixel.state : nullptr;

    while (m_parts.size() < m_partsUsed + parts) m_parts.push_back(std::make_unique<Part>());
    const std::unique_ptr<Part>* mine = m_parts.data() + m_partsUsed;
    const size_t count = parted ? deferred.input.primitiveCount : raster::primitiveCount(m_primitives);
    auto setUpPart = [&](unsigned p) {
        Part& part = *mine[p];
        part.setup.clear();
        const uint32_t first = uint32_t(count * p / parts), last = uint32_t(count * (p + 1) / parts);
        if (parted) {
            assemblePart(deferred, m_primitives, first, last, part.primitives);
            raster::setupPrimitives(part.primitives, draw.raster, interpolation, part.setup, wrap);
        } else {
            raster::setupPrimitiveRange(m_primitives, first, last, draw.raster, interpolation, part.setup, wrap);
        }
        part.bins.build(part.setup, target.color.width, target.color.height, draw.raster.samples);
    };
    if (parts > 1) {
        // Participant q owns parts [parts q / n, parts (q + 1) / n), those
        // whose vertices geometry's part q transformed (and whose buffers it
        // wrote the draw before). How many primitives of a range survive
        // culling varies (a sphere's upper half against its lower half seen
        // from above: 70 % against 30 %): the owner done first takes the
        // other's parts that are left.
        const unsigned owners = m_pool->participants();
        core::resetOwnerCursors(m_cursors.get(), owners);
        auto setUp = [&](unsigned participant) {
            core::takeOwnedFirst(m_cursors.get(), owners, participant, [&](unsigned owner, uint32_t i) {
                const unsigned p = parts * owner / owners + i;
                if (p >= parts * (owner + 1) / owners) return false;
                setUpPart(p);
                return true;
            });
        };
        m_pool->run(setUp);
    } else {
        setUpPart(0);
    }

    bool empty = true;
    size_t bytes = 0;
    for (unsigned p = 0; p < parts; ++p) {
        empty = empty && mine[p]->bins.activeTiles().empty();
        bytes += setupBytes(mine[p]->setup);
    }
    if (empty) return outcome;  // nothing to render: the draw does not join

    // Kernels chosen once per draw (or kept from the draw before), shared read-only.
    m_batch.push_back(
        BatchDraw{&draw, m_partsUsed, parts, m_primitives.layout, {&*pixel.shading, &objects.output}, objects.fused});
    for (unsigned p = 0; p < parts; ++p) m_partDraw.push_back(uint32_t(m_batch.size() - 1));
    m_partsUsed += parts;
    m_batchBytes += bytes;
    // The draw alone would have gone to the pool (more than one tile, bounds
    // over two tiles' worth of pixels): runs of small draws stay inline, as
    // they were draw by draw (with the worker far from the render thread,
    // batches of them on the pool made small_draws 19 % slower).
    m_batchWide = m_batchWide || parted ||
                  (mine[0]->bins.activeTiles().size() > 1 && boundsArea(mine[0]->setup, kInlinePixels) > kInlinePixels);
    // A batch of small draws alone renders at once, as draw by draw: batched
    // inline they gained nothing and spread over 64 parts' buffers instead
    // of one kept in the cache (small_draws 10.6 ms against 9.6).
    if (selfSampling || m_batchBytes > kBatchBytes || !m_batchWide) flush();
    return outcome;
}

void Renderer::flush() {
    if (!m_batch.empty()) renderBatch();
    if (!m_owned.empty()) renderOwned();
    m_batch.clear();
    m_owned.clear();
    m_partDraw.clear();
    m_partsUsed = 0;
    m_batchBytes = 0;
    m_batchWide = false;
    ++m_batchSerial;
}

void Renderer::renderBatch() {
    // The batch's tiles in row order, each with the parts that have
    // primitives in it in submission order (one part: its own list).
    std::span<const uint32_t> tiles = m_parts[0]->bins.activeTiles();
    if (m_partsUsed > 1) {
        m_tileParts.resize(m_parts[0]->bins.tileCount());
        for (uint32_t p = 0; p < m_partsUsed; ++p)
            for (uint32_t tile : m_parts[p]->bins.activeTiles()) m_tileParts[tile].push_back(p);
        m_tiles.clear();
        for (uint32_t tile = 0; tile < m_tileParts.size(); ++tile)
            if (!m_tileParts[tile].empty()) m_tiles.push_back(tile);
        tiles = m_tiles;
    }

    TileWork work{m_parts.data(), m_partDraw.data(), m_batch.data(), m_partsUsed, m_tileParts.data(), tiles,
                  m_interpolation.value, m_rasterizers.data()};
    if (m_pool && m_batchWide) {
        const unsigned owners = m_pool->participants();
        for (unsigned o = 0; o < owners; ++o) m_ownTiles[o].clear();
        core::resetOwnerCursors(m_cursors.get(), owners);
        const raster::Bins& bins = m_parts[0]->bins;
        for (uint32_t tile : tiles)
            m_ownTiles[tileRowOwner(uint32_t(bins.tileRect(tile).top) >> raster::kTileShift, owners)].push_back(tile);
        work.own = m_ownTiles.data();
        work.cursors = m_cursors.get();
        work.owners = owners;
        m_pool->run(work);
    } else {
        work.renderInline();
    }
    if (m_partsUsed > 1)
        for (uint32_t tile : tiles) m_tileParts[tile].clear();

    for (const BatchDraw& d : m_batch) {
        d.draw->output.color.memory->markChanged();
        if (d.draw->output.depthStencil) d.draw->output.depthStencil.memory->markChanged();
    }
    // Parts past a parted draw's that keep much memory are let go (a frame
    // of big draws followed by small ones would keep it all).
    size_t kept = 0;
    for (size_t p = kMaxParts; p < m_parts.size(); ++p) kept += m_parts[p]->setup.capacityBytes() + m_parts[p]->bins.capacityBytes();
    if (kept > kKeptBytes) m_parts.resize(std::min<size_t>(m_parts.size(), kMaxParts));
}

}  // namespace d3d8cpu::pipeline
