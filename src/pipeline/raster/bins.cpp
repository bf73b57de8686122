// Two-pass binning (count, then place) so that each tile's list is one
// contiguous, ordered run of primitive indices.
#include "pipeline/raster/bins.h"

#include <algorithm>
#include <climits>

namespace d3d8cpu::pipeline::raster {
namespace {

// False if some edge of the triangle is negative over the whole pixel
// rectangle r (right and bottom exclusive), i.e. the triangle misses it.
bool triangleMayTouch(const PrimitiveSetup& p, const PixelRect& r) {
    for (const EdgeFunction& e : p.edges) {
        const int32_t px = e.dy < 0 ? r.right - 1 : r.left;
        const int32_t py = e.dx > 0 ? r.bottom - 1 : r.top;
        if (int64_t(e.dx) * py - int64_t(e.dy) * px + e.pixelConstant(SampleOffset{}) < 0) return false;
    }
    return true;
}

}  // namespace

PixelRect Bins::tileRect(uint32_t tile) const {
    const int32_t tx = int32_t(tile % m_tilesX), ty = int32_t(tile / m_tilesX);
    return PixelRect{tx * kTileSize, ty * kTileSize, std::min<int32_t>((tx + 1) * kTileSize, int32_t(m_width)),
                     std::min<int32_t>((ty + 1) * kTileSize, int32_t(m_height))};
}

template <class Visit>
void Bins::forEachTile(const PrimitiveSetup& p, int32_t reach, Visit&& visit) const {
    const int32_t tx0 = p.bounds.left >> kTileShift, tx1 = (p.bounds.right - 1) >> kTileShift;
    const int32_t ty0 = p.bounds.top >> kTileShift, ty1 = (p.bounds.bottom - 1) >> kTileShift;
    const bool test = p.kind == PrimitiveKind::Triangle && (tx0 != tx1 || ty0 != ty1);
    for (int32_t ty = ty0; ty <= ty1; ++ty) {
        for (int32_t tx = tx0; tx <= tx1; ++tx) {
            const uint32_t tile = uint32_t(ty) * m_tilesX + uint32_t(tx);
            if (test) {
                PixelRect r = tileRect(tile);
                r = PixelRect{r.left - reach, r.top - reach, r.right + reach, r.bottom + reach};
                if (!triangleMayTouch(p, r)) continue;
            }
            visit(tile);
        }
    }
}

void Bins::build(const SetupBuffer& setup, uint32_t width, uint32_t height, uint32_t samples) {
    const uint32_t tilesX = (width + kTileSize - 1) >> kTileShift, tilesY = (height + kTileSize - 1) >> kTileShift;
    if (tilesX != m_tilesX || tilesY != m_tilesY) {
        m_tilesX = tilesX;
        m_tilesY = tilesY;
        m_counts.assign(tileCount(), 0);
        m_starts.assign(tileCount(), 0);
    } else {
        for (int32_t ty = m_spanY0; ty <= m_spanY1; ++ty)
            std::fill_n(m_counts.begin() + ty * m_tilesX + m_spanX0, m_spanX1 - m_spanX0 + 1, 0u);
    }
    m_width = width;
    m_height = height;
    m_active.clear();
    m_spanX0 = m_spanY0 = 0;
    m_spanX1 = m_spanY1 = -1;
    if (setup.primitives.empty()) {
        m_indices.clear();
        return;
    }
    // Pass 1 counts and finds the span; a primitive within one tile (most of
    // a dense mesh's) keeps its tile for pass 2, which then reads neither
    // its record nor its bounds again.
    const int32_t reach = samples > 1 ? 1 : 0;
    const size_t count = setup.primitives.size();
    m_tileOf.resize(count);
    int32_t spanX0 = INT32_MAX, spanY0 = INT32_MAX, spanX1 = INT32_MIN, spanY1 = INT32_MIN;
    for (size_t i = 0; i < count; ++i) {
        const PrimitiveSetup& p = setup.primitives[i];
        const int32_t tx0 = p.bounds.left >> kTileShift, tx1 = (p.bounds.right - 1) >> kTileShift;
        const int32_t ty0 = p.bounds.top >> kTileShift, ty1 = (p.bounds.bottom - 1) >> kTileShift;
        spanX0 = std::min(spanX0, tx0);
        spanY0 = std::min(spanY0, ty0);
        spanX1 = std::max(spanX1, tx1);
        spanY1 = std::max(spanY1, ty1);
        if (tx0 == tx1 && ty0 == ty1) {
            const uint32_t tile = uint32_t(ty0) * m_tilesX + uint32_t(tx0);
            ++m_counts[tile];
            m_tileOf[i] = tile;
        } else {
            forEachTile(p, reach, [&](uint32_t tile) { ++m_counts[tile]; });
            m_tileOf[i] = kSeveralTiles;
        }
    }
    m_spanX0 = spanX0;
    m_spanY0 = spanY0;
    m_spanX1 = spanX1;
    m_spanY1 = spanY1;

    uint32_t total = 0;
    for (int32_t ty = m_spanY0; ty <= m_spanY1; ++ty) {
        for (int32_t tx = m_spanX0; tx <= m_spanX1; ++tx) {
            const uint32_t tile = uint32_t(ty) * m_tilesX + uint32_t(tx);
            if (m_counts[tile] == 0) continue;
            m_active.push_back(tile);
            m_starts[tile] = total;
            total += m_counts[tile];
        }
    }
    m_indices.resize(total);
    for (uint32_t i = 0; i < count; ++i) {
        const uint32_t tile = m_tileOf[i];
        if (tile != kSeveralTiles) {
            m_indices[m_starts[tile]++] = i;
        } else {
            forEachTile(setup.primitives[i], reach, [&](uint32_t t) { m_indices[m_starts[t]++] = i; });
        }
    }
    // Back from the cursors to the starts.
    for (uint32_t tile : m_active) m_starts[tile] -= m_counts[tile];
}

}  // namespace d3d8cpu::pipeline::raster
