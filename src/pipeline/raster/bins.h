// Binning: which primitives touch which screen tile. Tiles are rendered one
// at a time, each reading its primitives in submission order, so the result
// does not depend on the order (or the thread) in which tiles are rendered.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::raster {

constexpr int kTileShift = 6;
constexpr int32_t kTileSize = 1 << kTileShift;  // 64x64 pixels

class Bins {
public:
    // Sorts the primitives of `setup` into the tiles of a target of
    // width x height pixels. `samples` > 1 widens the tile test by the
    // samples' reach.
    void build(const SetupBuffer& setup, uint32_t width, uint32_t height, uint32_t samples);

    uint32_t tileCount() const { return m_tilesX * m_tilesY; }
    PixelRect tileRect(uint32_t tile) const;
    std::span<const uint32_t> primitives(uint32_t tile) const {
        return m_counts[tile] == 0 ? std::span<const uint32_t>{}
                                   : std::span<const uint32_t>{m_indices.data() + m_starts[tile], m_counts[tile]};
    }
    // The tiles with at least one primitive, in row order.
    std::span<const uint32_t> activeTiles() const { return m_active; }
    // The memory the bins keep between builds.
    size_t capacityBytes() const {
        return (m_counts.capacity() + m_starts.capacity() + m_active.capacity() + m_indices.capacity() +
                m_tileOf.capacity()) *
               sizeof(uint32_t);
    }

private:
    template <class Visit>
    void forEachTile(const PrimitiveSetup& p, int32_t reach, Visit&& visit) const;

    // The work of a build is proportional to the tiles its primitives'
    // bounds span, not to the target's tile count (small draws touch one or
    // two tiles): m_counts is zero outside the last build's span.
    uint32_t m_width = 0, m_height = 0, m_tilesX = 0, m_tilesY = 0;
    int32_t m_spanX0 = 0, m_spanY0 = 0, m_spanX1 = -1, m_spanY1 = -1;  // inclusive tile span
    std::vector<uint32_t> m_counts;   // primitives per tile (tileCount() entries)
    std::vector<uint32_t> m_starts;   // first index of each active tile in m_indices, then the placement cursor
    std::vector<uint32_t> m_active;
    std::vector<uint32_t> m_indices;
    // Per primitive of the last build: its one tile, or kSeveralTiles.
    static constexpr uint32_t kSeveralTiles = 0xFFFFFFFFu;
    std::vector<uint32_t> m_tileOf;
};

}  // namespace d3d8cpu::pipeline::raster
