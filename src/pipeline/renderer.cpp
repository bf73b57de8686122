// One draw, as in the pipeline diagram: geometry, set-up, binning, then each
// tile's primitives in submission order through rasterisation, pixel shading
// and the output stage, the tiles shared out among the worker threads. Big
// draws are also assembled, set up and binned in parts, one per thread: a
// tile then renders part 0's primitives in it, then part 1's, ..., which is
// submission order again.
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

// A tile rasteriser built on first use. std::optional would value-initialise,
// that is zero, every part's batch memory (about 28 KB for kMaxParts parts)
// once per draw and thread: a tenth of small_draws' time.
class LazyRasterizer {
public:
    LazyRasterizer() {}
    ~LazyRasterizer() {
        if (m_built) m_value.~TileRasterizer();
    }
    LazyRasterizer(const LazyRasterizer&) = delete;
    LazyRasterizer& operator=(const LazyRasterizer&) = delete;

    explicit operator bool() const { return m_built; }
    raster::TileRasterizer* operator->() { return &m_value; }
    template <class... Args>
    void emplace(Args&&... args) {
        new (&m_value) raster::TileRasterizer(std::forward<Args>(args)...);
        m_built = true;
    }

private:
    union {
        raster::TileRasterizer m_value;
    };
    bool m_built = false;
};

}  // namespace

// What every thread rendering the draw's tiles reads; nothing in it changes
// while the tiles render but the cursors.
struct Renderer::TileWork {
    const Part* parts;
    unsigned partCount;
    std::span<const uint32_t> tiles;
    const raster::DrawInterpolation& interpolation;
    const DrawCall& draw;
    const VertexLayout& layout;
    PixelStages stages;
    const kernels::FusedFill* fused;  // null: every primitive through the batch path
    const std::vector<uint32_t>* own = nullptr;  // pool draws: each owner's tiles
    core::OwnerCursor* cursors = nullptr;
    unsigned owners = 0;

    // Renders the participant's own tiles, then the others' that are left.
    // Each thread has its own rasterisers (all the mutable state of a tile,
    // one per part), so a tile is one thread's at a time.
    void operator()(unsigned participant) {
        LazyRasterizer rasterizers[kMaxParts];
        core::takeOwnedFirst(cursors, owners, participant, [&](unsigned owner, uint32_t i) {
            if (i >= own[owner].size()) return false;
            renderTile(rasterizers, own[owner][i]);
            return true;
        });
    }
    // Every tile on the calling thread (a draw rendered inline): no atomic
    // per tile, which after the kernels' stores was most of this loop's time.
    void renderInline() {
        LazyRasterizer rasterizers[kMaxParts];
        for (uint32_t tile : tiles) renderTile(rasterizers, tile);
    }

    void renderTile(LazyRasterizer (&rasterizers)[kMaxParts], uint32_t tile) {
        const PixelRect rect = parts[0].bins.tileRect(tile);
        for (unsigned p = 0; p < partCount; ++p) {
            const auto primitives = parts[p].bins.primitives(tile);
            if (primitives.empty()) continue;
            if (!rasterizers[p]) {
                rasterizers[p].emplace(parts[p].setup, interpolation, draw.raster, pixelStagesSink(stages));
                rasterizers[p]->deferBatchDefaults(layout, draw.raster.pointSprite);
                if (fused) rasterizers[p]->setFusedFill(fused);
            }
            rasterizers[p]->renderTile(rect, primitives);
        }
    }
};

Renderer::Renderer(const RendererOptions& options) : m_reference(options.reference) {
    const unsigned threads = options.reference ? 1 : options.threads;
    if (threads > 1) {
        m_pool = std::make_unique<core::WorkerPool>(threads);
        m_ownTiles.resize(m_pool->participants());
        m_cursors = std::make_unique<core::OwnerCursor[]>(m_pool->participants());
    }
    m_parts.resize(threads > 1 ? kMaxParts : 1);
}

const raster::DrawInterpolation& Renderer::interpolationFor(const VertexLayout& layout, const RasterState& state) {
    auto& cache = m_interpolation;
    // VertexLayout is bytes only (no padding), so memcmp compares its values.
    static_assert(std::has_unique_object_representations_v<VertexLayout>);
    if (!cache.valid || std::memcmp(&cache.layout, &layout, sizeof layout) != 0 ||
        cache.flatShading != state.flatShading || cache.pointSprite != state.pointSprite) {
        cache.value = raster::makeInterpolation(layout, state);
        cache.layout = layout;
        cache.flatShading = state.flatShading;
        cache.pointSprite = state.pointSprite;
        cache.valid = true;
        ++cache.generation;
    }
    return cache.value;
}

const Renderer::PixelEntry& Renderer::pixelFor(const DrawCall& draw) {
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
    m_fusedLast = m_fusedNext;
    m_fusedNext = (m_fusedNext + 1) % kPixelEntries;
    e.fill = kernels::FusedFill::choose(draw, interpolation, m_reference);
    e.pixel = draw.versions.pixel;
    e.output = draw.versions.output;
    e.interpolation = m_interpolation.generation;
    e.valid = true;
    return e.fill ? &*e.fill : nullptr;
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
    for (unsigned o = 0; o < owners; ++o) m_cursors[o].next.store(0, std::memory_order_relaxed);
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
    const OutputState& target = draw.output;
    if (!target.color || draw.raster.scissor.empty()) return {};

    // Big draws run their primitive stage, set-up and binning in parts (each
    // a range of the draw's primitives, taken by one participant), from
    // assembly to bins without waiting for the other parts.
    const bool parted = m_pool && draw.input.primitiveCount >= kPartedSetupPrimitives;
    DeferredAssembly deferred;
    processGeometry(draw, m_primitives, m_geometry, m_pool.get(), parted ? &deferred : nullptr);
    const DrawOutcome outcome{m_primitives.clipCodes, m_primitives.clipUnion, m_primitives.clipIntersection};
    const raster::DrawInterpolation& interpolation = interpolationFor(m_primitives.layout, draw.raster);
    // The pixel shading (kept while the pixel version is known: the draw's
    // pixel state is then not read at all) and D3DRS_WRAPn.
    const PixelEntry& pixel = pixelFor(draw);
    const PixelState* wrap = pixel.wrap ? &pixel.state : nullptr;

    const size_t count = parted ? deferred.input.primitiveCount : raster::primitiveCount(m_primitives);
    const unsigned parts = parted ? unsigned(m_parts.size()) : 1;
    auto setUpPart = [&](unsigned p) {
        Part& part = m_parts[p];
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
        for (unsigned o = 0; o < owners; ++o) m_cursors[o].next.store(0, std::memory_order_relaxed);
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

    // The tiles any part has primitives in, in row order.
    std::span<const uint32_t> tiles = m_parts[0].bins.activeTiles();
    if (parts > 1) {
        m_tileMarks.assign(m_parts[0].bins.tileCount(), 0);
        for (unsigned p = 0; p < parts; ++p)
            for (uint32_t tile : m_parts[p].bins.activeTiles()) m_tileMarks[tile] = 1;
        m_tiles.clear();
        for (uint32_t tile = 0; tile < m_tileMarks.size(); ++tile)
            if (m_tileMarks[tile]) m_tiles.push_back(tile);
        tiles = m_tiles;
    }
    if (tiles.empty()) return outcome;

    // Kernels chosen once per draw (or kept from the draw before), shared read-only.
    const PixelShading& shading = *pixel.shading;
    const output::OutputStage& output = outputStageFor(draw);
    const kernels::FusedFill* fused = fusedFillFor(draw, interpolation);  // null: the batch path
    TileWork work{m_parts.data(), parts, tiles, interpolation, draw, m_primitives.layout, {&shading, &output}, fused};
    const bool small = parts == 1 && (tiles.size() == 1 || boundsArea(m_parts[0].setup, kInlinePixels) <= kInlinePixels);
    if (m_pool && !small) {
        const unsigned owners = m_pool->participants();
        for (unsigned o = 0; o < owners; ++o) {
            m_ownTiles[o].clear();
            m_cursors[o].next.store(0, std::memory_order_relaxed);
        }
        const raster::Bins& bins = m_parts[0].bins;
        for (uint32_t tile : tiles)
            m_ownTiles[tileRowOwner(uint32_t(bins.tileRect(tile).top) >> raster::kTileShift, owners)].push_back(tile);
        work.own = m_ownTiles.data();
        work.cursors = m_cursors.get();
        work.owners = owners;
        m_pool->run(work);
    } else {
        work.renderInline();
    }

    target.color.memory->markChanged();
    if (target.depthStencil) target.depthStencil.memory->markChanged();
    return outcome;
}

}  // namespace d3d8cpu::pipeline
