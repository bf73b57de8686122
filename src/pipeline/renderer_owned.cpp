// The owned batch (renderer.h): small pre-transformed draws whose per-draw
// objects the render thread finds, then walked by every participant for the
// tile rows it owns, with its own geometry, set-up and bins.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

#include "pipeline/primitive/primitive_assembly.h"
#include "pipeline/raster/fixed_point.h"
#include "pipeline/raster/setup.h"
#include "pipeline/raster/tile_rasterizer.h"
#include "pipeline/renderer.h"

namespace d3d8cpu::pipeline {
namespace {

// Draws whose vertices' bounds cover at most this many pixels, with fewer
// primitives than this, over at most two tile rows, join the owned batch.
constexpr int64_t kOwnedPixels = 4 * int64_t(raster::kTileSize) * raster::kTileSize;
constexpr uint32_t kOwnedPrimitives = 1024;
// An owned batch renders once it holds this many draws and its owners'
// draw-rows differ by at most an eighth of them (ownedBalanced); the queue
// renders it at DrawQueue::kOwnedBatchDraws in any case.
constexpr size_t kOwnedBalancedDraws = 128;

bool isTriangleType(PrimitiveType type) {
    return type == PrimitiveType::TriangleList || type == PrimitiveType::TriangleStrip ||
           type == PrimitiveType::TriangleFan;
}

// The screen bounds of the positions of the vertices a pre-transformed draw
// reads (as geometry.cpp finds them: the index sequence, or the vertex run,
// within the position's stream). False when they cannot be found cheaply or
// are not finite: the draw then takes the other path.
struct RawBounds {
    float left = INFINITY, top = INFINITY, right = -INFINITY, bottom = -INFINITY;
};
bool rawBounds(const DrawCall& draw, RawBounds& b) {
    const GeometryInput& input = draw.input;
    const VertexElement& el = input.layout[Semantic::Position];
    if (!el.present || el.type == ElementType::Float1 || el.type > ElementType::Float4) return false;
    const StreamInput& stream = input.streams[el.stream];
    const uint64_t need = uint64_t(el.offset) + 2 * sizeof(float);
    if (stream.data == nullptr || stream.size < need) return false;
    const uint64_t readable = stream.stride == 0 ? UINT64_MAX : (stream.size - need) / stream.stride + 1;
    const uint64_t needed = verticesForPrimitives(input.primitiveType, input.primitiveCount);
    // NaN and huge values (which min and max would pass over) send the
    // draw the other way.
    constexpr float kFar = 1e7f;
    bool finite = true;
    auto add = [&](uint64_t v) {
        if (v >= readable) return;  // geometry drops the primitives of such a vertex
        float xy[2];
        std::memcpy(xy, stream.data + v * stream.stride + el.offset, sizeof xy);
        finite = finite && std::fabs(xy[0]) <= kFar && std::fabs(xy[1]) <= kFar;
        b.left = std::min(b.left, xy[0]);
        b.right = std::max(b.right, xy[0]);
        b.top = std::min(b.top, xy[1]);
        b.bottom = std::max(b.bottom, xy[1]);
    };
    if (input.indices.indexSize != 0) {
        const IndexInput& ii = input.indices;
        if (ii.data == nullptr || ii.count < needed) return false;
        auto index = [&](uint64_t i) {
            if (ii.indexSize == 2) {
                uint16_t r16;
                std::memcpy(&r16, ii.data + 2 * i, 2);
                return uint32_t(r16);
            }
            uint32_t r32;
            std::memcpy(&r32, ii.data + 4 * i, 4);
            return r32;
        };
        // The index range, then its vertices in turn (a merged draw's
        // indices reference every vertex of theirs); the indices one by one
        // where the range is much larger than what they reference.
        uint32_t lo = UINT32_MAX, hi = 0;
        for (uint64_t i = 0; i < needed; ++i) {
            const uint32_t raw = index(i);
            lo = std::min(lo, raw);
            hi = std::max(hi, raw);
        }
        if (needed != 0 && uint64_t(hi - lo) < 2 * needed) {
            const int64_t first = std::max<int64_t>(input.baseVertexIndex + lo, 0), last = input.baseVertexIndex + hi;
            for (int64_t v = first; v <= last; ++v) add(uint64_t(v));
        } else {
            for (uint64_t i = 0; i < needed; ++i) {
                const int64_t v = input.baseVertexIndex + int64_t(index(i));
                if (v >= 0) add(uint64_t(v));
            }
        }
    } else {
        for (uint64_t i = 0; i < needed; ++i) add(uint64_t(input.firstVertex) + i);
    }
    return finite && b.left <= b.right;  // and some vertex readable
}

}  // namespace

bool Renderer::prepareOwned(const DrawCall& draw) {
    if (!m_pool || !draw.input.layout.preTransformed || draw.input.primitiveCount >= kOwnedPrimitives ||
        !isTriangleType(draw.input.primitiveType) || draw.primitive.fill != FillMode::Solid)
        return false;
    RawBounds b;
    if (!rawBounds(draw, b) || double(b.right - b.left) * double(b.bottom - b.top) > double(kOwnedPixels)) return false;
    // The pixel rows the draw's triangles may cover. Set-up rounds y to the
    // nearest 1/256 pixel, so a vertex's fixed-point y lies in
    // [ceil(256 y - 1/2), floor(256 y + 1/2)]; a sample (pixel centre p plus
    // an offset of at most `margin`) is covered only at or below the
    // topmost vertex and strictly above the bottommost one: there the
    // boundary is a bottom edge or a vertex on a right edge, which the
    // top-left rule leaves out. So quads on tile-row boundaries (small_draws)
    // lie in one row, and a draw is never skipped for a row it covers.
    const double margin = raster::sampleMargin(draw.raster), scale = raster::kSubPixelScale;
    const double lowest = std::ceil(double(b.top) * scale - 0.5) - margin;      // p * 256 >= lowest
    const double highest = std::floor(double(b.bottom) * scale + 0.5) + margin;  // p * 256 < highest
    const double firstPixel = std::ceil(lowest / scale), lastPixel = std::ceil(highest / scale) - 1;
    const int32_t tileRows = int32_t((draw.output.color.height + raster::kTileSize - 1) >> raster::kTileShift);
    int32_t rowFirst = std::max(int32_t(std::floor(firstPixel / raster::kTileSize)), 0);
    int32_t rowLast = std::min(int32_t(std::floor(lastPixel / raster::kTileSize)), tileRows - 1);
    if (rowLast - rowFirst > 1) return false;
    if (rowFirst > rowLast) rowFirst = 0, rowLast = -1;  // off the target: nothing to walk

    // Another path's draws, or another target, render first.
    if (!m_batch.empty()) flush();
    if (!m_owned.empty() && !sameTargets(draw.output, m_owned.front().draw->output)) flush();
    // The per-draw objects (an entry replaced that the batch uses renders
    // the batch first); the layout is the vertex stage's, kept from draw to
    // draw by the render thread's own TnlSetupCache.
    const VertexLayout& layout =
        m_geometry.tnl.setup(draw.input, draw.vertex, draw.primitive, draw.versions.geometry).layout;
    const DrawObjects objects = drawObjectsFor(draw, layout);
    const PixelEntry& pixel = objects.pixel;

    if (m_owned.empty()) {
        m_ownedRowFirst = INT32_MAX;
        m_ownedRowLast = -1;
        m_ownerRows.assign(m_pool->participants(), 0);
    }
    if (rowFirst <= rowLast) {
        m_ownedRowFirst = std::min(m_ownedRowFirst, rowFirst);
        m_ownedRowLast = std::max(m_ownedRowLast, rowLast);
    }
    for (int32_t r = rowFirst; r <= rowLast; ++r) ++m_ownerRows[tileRowOwner(uint32_t(r), m_pool->participants())];
    m_owned.push_back(OwnedDraw{&draw, {&*pixel.shading, &objects.output}, objects.fused,
                                pixel.wrap ? &pixel.state : nullptr, rowFirst, rowLast});
    return true;
}

bool Renderer::ownedBalanced() const {
    if (m_owned.size() < kOwnedBalancedDraws) return false;
    const auto [least, most] = std::minmax_element(m_ownerRows.begin(), m_ownerRows.end());
    uint32_t total = 0;
    for (uint32_t n : m_ownerRows) total += n;
    return *most - *least <= total / 8;
}

// Participant o's items are the batch's tile rows it owns (tileRowOwner), in
// order; one done first takes the other owners' rows that are left (a worker
// waking late: the caller alone may walk them all). A row is one thread's,
// its draws walked in submission order: each tile's primitives reach it in
// that order, on one thread, set up by the same arithmetic as draw by draw.
void Renderer::renderOwned() {
    const unsigned owners = m_pool->participants();
    while (m_owners.size() < owners) m_owners.push_back(std::make_unique<Owner>());
    const int32_t first = m_ownedRowFirst, last = m_ownedRowLast;
    if (first <= last) {
        core::resetOwnerCursors(m_cursors.get(), owners);
        auto walk = [&](unsigned participant) {
            Owner& mine = *m_owners[participant];
            core::takeOwnedFirst(m_cursors.get(), owners, participant, [&](unsigned owner, uint32_t i) {
                const int32_t row = first + int32_t((owner + owners - unsigned(first) % owners) % owners) + int32_t(owners * i);
                if (row > last) return false;
                renderOwnedRow(mine, row);
                return true;
            });
        };
        m_pool->run(walk);
    }
    for (const OwnedDraw& d : m_owned) {
        d.draw->output.color.memory->markChanged();
        if (d.draw->output.depthStencil) d.draw->output.depthStencil.memory->markChanged();
    }
}

// The batch's draws touching tile row `row`: the vertex stage (a small
// draw's, cheap enough to run on each thread that needs it), assembly, set-up
// of the primitives in the row, binning, and the row's tiles.
void Renderer::renderOwnedRow(Owner& mine, int32_t row) {
    const int32_t top = row << raster::kTileShift, bottom = top + raster::kTileSize;
    const raster::DrawInterpolation& interpolation = m_interpolation.value;
    for (OwnedDraw& d : m_owned) {
        if (row < d.rowFirst || row > d.rowLast) continue;
        const DrawCall& draw = *d.draw;
        processGeometry(draw, mine.primitives, mine.geometry);
        mine.setup.clear();
        raster::setupPrimitivesInRows(mine.primitives, top, bottom, draw.raster, interpolation, mine.setup, d.wrap);
        if (mine.setup.primitives.empty()) continue;
        mine.bins.build(mine.setup, draw.output.color.width, draw.output.color.height, draw.raster.samples);
        raster::TileRasterizer rasterizer(mine.setup, interpolation, draw.raster, pixelStagesSink(d.stages));
        rasterizer.deferBatchDefaults(mine.primitives.layout, draw.raster.pointSprite);
        if (d.fused) rasterizer.setFusedFill(d.fused);
        for (uint32_t tile : mine.bins.activeTiles()) {
            const PixelRect rect = mine.bins.tileRect(tile);
            if (rect.top == top) rasterizer.renderTile(rect, mine.bins.primitives(tile));
        }
    }
}

}  // namespace d3d8cpu::pipeline
