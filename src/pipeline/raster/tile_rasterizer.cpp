// Coverage of triangles (edge functions over 8x2-pixel groups of four quads),
// point squares and line walks inside one tile, and the packing of covered
// quads into batches.
#include "pipeline/raster/tile_rasterizer.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "pipeline/kernels/fused_fill.h"
#include "pipeline/raster/batch_interpolator.h"
#include "pipeline/raster/coverage_small_triangle.h"

namespace d3d8cpu::pipeline::raster {
namespace {

constexpr int32_t kGroupWidth = 8;  // pixels per group of four quads (two rows)

// Lane i of a group at (qx, qy): quad i / 4, pixel i % 4 in TL, TR, BL, BR order.
constexpr int32_t laneX(unsigned i) { return int32_t(2 * (i / 4) + (i & 1)); }
constexpr int32_t laneY(unsigned i) { return int32_t((i >> 1) & 1); }

// Lanes of columns [0, k) of a group (k = 0..8) and of its two rows.
constexpr uint32_t columnsBelow(int32_t k) {
    uint32_t mask = 0;
    for (unsigned i = 0; i < kBatchPixels; ++i) mask |= uint32_t(laneX(i) < k) << i;
    return mask;
}
constexpr uint32_t kColumnsBelow[kGroupWidth + 1] = {columnsBelow(0), columnsBelow(1), columnsBelow(2),
                                                     columnsBelow(3), columnsBelow(4), columnsBelow(5),
                                                     columnsBelow(6), columnsBelow(7), columnsBelow(8)};
constexpr uint32_t kRowLanes[2] = {0x3333u, 0xCCCCu};
static_assert(kRowLanes[0] == (columnsBelow(8) & ~0xCCCCu));

inline int32_t clampColumn(int32_t v, int32_t high) { return v < 0 ? 0 : (v > high ? high : v); }

// Lanes of the group at (qx, qy) inside [left, right) x [top, bottom).
uint32_t rectLanes(int32_t qx, int32_t qy, int32_t left, int32_t top, int32_t right, int32_t bottom) {
    const uint32_t columns = kColumnsBelow[clampColumn(right - qx, kGroupWidth)] &
                             ~kColumnsBelow[clampColumn(left - qx, kGroupWidth)];
    const uint32_t rows = (qy >= top && qy < bottom ? kRowLanes[0] : 0u) |
                          (qy + 1 >= top && qy + 1 < bottom ? kRowLanes[1] : 0u);
    return columns & rows;
}

// An edge value of a group origin, clamped so that adding a lane offset
// (|offset| < 2^27 for edges inside the guard band) neither overflows nor
// changes the sign of a value that is far from zero.
inline int32_t clampEdge(int64_t f) {
    constexpr int64_t kLimit = int64_t(1) << 30;
    return static_cast<int32_t>(std::clamp(f, -kLimit, kLimit));
}

// Lanes whose three edge values (group origin value f[e] plus the lane's
// offset) are all >= 0.
inline uint32_t lanesInside(const int32_t f[3], const int32_t (&offsets)[3][kBatchPixels]) {
#if defined(__SSE2__)
    const __m128i f0 = _mm_set1_epi32(f[0]), f1 = _mm_set1_epi32(f[1]), f2 = _mm_set1_epi32(f[2]);
    uint32_t negative = 0;
    for (unsigned k = 0; k < kBatchPixels / 4; ++k) {
        const __m128i a = _mm_add_epi32(f0, _mm_load_si128(reinterpret_cast<const __m128i*>(offsets[0]) + k));
        const __m128i b = _mm_add_epi32(f1, _mm_load_si128(reinterpret_cast<const __m128i*>(offsets[1]) + k));
        const __m128i c = _mm_add_epi32(f2, _mm_load_si128(reinterpret_cast<const __m128i*>(offsets[2]) + k));
        const __m128i any = _mm_or_si128(_mm_or_si128(a, b), c);
        negative |= uint32_t(_mm_movemask_ps(_mm_castsi128_ps(any))) << (4 * k);
    }
    return ~negative & 0xFFFFu;
#else
    uint32_t mask = 0;
    for (unsigned i = 0; i < kBatchPixels; ++i) {
        const int32_t any = (f[0] + offsets[0][i]) | (f[1] + offsets[1][i]) | (f[2] + offsets[2][i]);
        mask |= uint32_t(any >= 0) << i;
    }
    return mask;
#endif
}

struct TriangleCoverage {
    const EdgeFunction* edges;
    uint32_t samples;
    int64_t constants[3][kMaxSamples];
    alignas(16) int32_t offsets[3][kBatchPixels];

    TriangleCoverage(const PrimitiveSetup& p, const RasterState& state) : edges(p.edges), samples(state.samples) {
        for (int e = 0; e < 3; ++e) {
            for (uint32_t s = 0; s < samples; ++s) constants[e][s] = edges[e].pixelConstant(state.sampleOffsets[s]);
            for (unsigned i = 0; i < kBatchPixels; ++i) {
                offsets[e][i] = edges[e].dx * laneY(i) - edges[e].dy * laneX(i);
            }
        }
    }

    uint32_t inside(const int32_t f[3]) const { return lanesInside(f, offsets); }

    void operator()(int32_t qx, int32_t qy, uint32_t* masks) const {
        for (uint32_t s = 0; s < samples; ++s) {
            int32_t f[3];
            for (int e = 0; e < 3; ++e) {
                f[e] = clampEdge(int64_t(edges[e].dx) * qy - int64_t(edges[e].dy) * qx + constants[e][s]);
            }
            masks[s] = inside(f);
        }
    }
};

struct RectangleCoverage {
    uint32_t samples;
    int32_t left[kMaxSamples], top[kMaxSamples], right[kMaxSamples], bottom[kMaxSamples];

    RectangleCoverage(const PrimitiveSetup& p, const RasterState& state) : samples(state.samples) {
        // Sample (px*256 + ox) is inside when left <= it < right.
        for (uint32_t s = 0; s < samples; ++s) {
            const SampleOffset o = state.sampleOffsets[s];
            left[s] = ceilPixel(p.rect.left - o.x);
            right[s] = ceilPixel(p.rect.right - o.x);
            top[s] = ceilPixel(p.rect.top - o.y);
            bottom[s] = ceilPixel(p.rect.bottom - o.y);
        }
    }

    void operator()(int32_t qx, int32_t qy, uint32_t* masks) const {
        for (uint32_t s = 0; s < samples; ++s) masks[s] = rectLanes(qx, qy, left[s], top[s], right[s], bottom[s]);
    }
};

}  // namespace

TileRasterizer::TileRasterizer(const SetupBuffer& setup, const DrawInterpolation& interpolation,
                               const RasterState& state, BatchSink sink)
    : m_setup(setup), m_interpolation(interpolation), m_state(state), m_sink(sink) {}

void TileRasterizer::setFusedFill(const kernels::FusedFill* fused) {
    // The carried pixels are the fused fill's: written before another's
    // pieces (or the batch path of a draw without one) can follow.
    kernels::FusedFill::finish(m_carry);
    m_fused = fused;
}

void TileRasterizer::renderTile(const PixelRect& tile, std::span<const uint32_t> primitives) {
    for (const uint32_t index : primitives) {
        const PrimitiveSetup& p = m_setup.primitives[index];
        const PixelRect r{std::max(p.bounds.left, tile.left), std::max(p.bounds.top, tile.top),
                          std::min(p.bounds.right, tile.right), std::min(p.bounds.bottom, tile.bottom)};
        if (r.empty()) continue;
        if (m_fused != nullptr) {
            // The quad kernels' carried pixels are written before the batch
            // path writes any (a declined triangle: by FusedFill::triangle).
            if (p.kind != PrimitiveKind::Triangle) {
                kernels::FusedFill::finish(m_carry);
            } else if (m_fused->triangle(p, &m_setup.planes[p.planes], r, &m_carry)) {
                continue;
            }
        }
        if (m_defaultsLayout) {
            fillBatchDefaults(*m_defaultsLayout, m_defaultsPointSprites, m_batch);
            m_defaultsLayout = nullptr;
        }
        m_primitive = &p;
        m_layout = p.kind == PrimitiveKind::Rectangle ? &m_interpolation.points : &m_interpolation.polygons;
        switch (p.kind) {
            case PrimitiveKind::Triangle: triangle(p, r); break;
            case PrimitiveKind::Rectangle: rectangle(p, r); break;
            case PrimitiveKind::Line: line(p, r); break;
        }
        flush();
    }
    kernels::FusedFill::finish(m_carry);
}

inline void TileRasterizer::addQuad(int32_t qx, int32_t qy, const uint32_t* sampleBits) {
    const unsigned q = m_quads++;
    uint32_t pixel = 0;
    for (uint32_t s = 0; s < m_state.samples; ++s) {
        m_samples.coverage[s] = (q == 0 ? 0 : m_samples.coverage[s]) | sampleBits[s] << (4 * q);
        pixel |= sampleBits[s];
    }
    m_batch.coverage = (q == 0 ? 0 : m_batch.coverage) | pixel << (4 * q);
    for (unsigned i = 0; i < 4; ++i) {
        m_batch.x[4 * q + i] = qx + int32_t(i & 1);
        m_batch.y[4 * q + i] = qy + int32_t(i >> 1);
    }
    if (m_quads == kBatchQuads) flush();
}

template <class Coverage>
void TileRasterizer::quads(const PixelRect& r, const Coverage& coverage) {
    const int32_t x0 = r.left & ~1, y0 = r.top & ~1;
    uint32_t masks[kMaxSamples];
    for (int32_t qy = y0; qy < r.bottom; qy += 2) {
        const bool rowsInside = qy >= r.top && qy + 2 <= r.bottom;
        for (int32_t qx = x0; qx < r.right; qx += kGroupWidth) {
            coverage(qx, qy, masks);
            uint32_t any = 0;
            for (uint32_t s = 0; s < m_state.samples; ++s) any |= masks[s];
            if (any == 0) continue;
            if (!rowsInside || qx < r.left || qx + kGroupWidth > r.right) {
                const uint32_t valid = rectLanes(qx, qy, r.left, r.top, r.right, r.bottom);
                any = 0;
                for (uint32_t s = 0; s < m_state.samples; ++s) any |= (masks[s] &= valid);
            }
            for (unsigned q = 0; q < kBatchQuads; ++q) {
                if (((any >> (4 * q)) & 0xF) == 0) continue;
                uint32_t bits[kMaxSamples];
                for (uint32_t s = 0; s < m_state.samples; ++s) bits[s] = (masks[s] >> (4 * q)) & 0xF;
                addQuad(qx + 2 * int32_t(q), qy, bits);
            }
        }
    }
}

void TileRasterizer::triangle(const PrimitiveSetup& p, const PixelRect& r) {
    if (p.smallCoverage != 0) {
        forEachSmallTriangleQuad(p, r, [this](int32_t qx, int32_t qy, uint32_t bits) { addQuadSingleSample(qx, qy, bits); });
    } else if (m_state.samples == 1) {
        triangleSingleSample(p, r);
    } else {
        quads(r, TriangleCoverage(p, m_state));
    }
}

inline void TileRasterizer::addQuadSingleSample(int32_t qx, int32_t qy, uint32_t bits) {
    const unsigned q = m_quads++;
    m_batch.coverage = (q == 0 ? 0 : m_batch.coverage) | bits << (4 * q);
    m_samples.coverage[0] = m_batch.coverage;
    for (unsigned i = 0; i < 4; ++i) {
        m_batch.x[4 * q + i] = qx + int32_t(i & 1);
        m_batch.y[4 * q + i] = qy + int32_t(i >> 1);
    }
    if (m_quads == kBatchQuads) flush();
}

// The same groups, lanes and quad order as quads(TriangleCoverage): the edge
// value of a group origin is the exact int64 value stepped by -8 dy per
// group, clamped as clampEdge does.
void TileRasterizer::triangleSingleSample(const PrimitiveSetup& p, const PixelRect& r) {
    alignas(16) int32_t offsets[3][kBatchPixels];
    int64_t constants[3];
    for (int e = 0; e < 3; ++e) {
        constants[e] = p.edges[e].pixelConstant(m_state.sampleOffsets[0]);
        for (unsigned i = 0; i < kBatchPixels; ++i) {
            offsets[e][i] = p.edges[e].dx * laneY(i) - p.edges[e].dy * laneX(i);
        }
    }
    const int32_t x0 = r.left & ~1, y0 = r.top & ~1;
    for (int32_t qy = y0; qy < r.bottom; qy += 2) {
        const uint32_t rows = (qy >= r.top ? kRowLanes[0] : 0u) | (qy + 1 < r.bottom ? kRowLanes[1] : 0u);
        int64_t f[3];
        for (int e = 0; e < 3; ++e) {
            f[e] = int64_t(p.edges[e].dx) * qy - int64_t(p.edges[e].dy) * x0 + constants[e];
        }
        for (int32_t qx = x0; qx < r.right; qx += kGroupWidth) {
            const int32_t clamped[3] = {clampEdge(f[0]), clampEdge(f[1]), clampEdge(f[2])};
            for (int e = 0; e < 3; ++e) f[e] -= int64_t(p.edges[e].dy) * kGroupWidth;
            uint32_t mask = lanesInside(clamped, offsets);
            if (mask == 0) continue;
            if (qx < r.left || qx + kGroupWidth > r.right) {
                mask &= kColumnsBelow[clampColumn(r.right - qx, kGroupWidth)] &
                        ~kColumnsBelow[clampColumn(r.left - qx, kGroupWidth)];
            }
            mask &= rows;
            for (unsigned q = 0; q < kBatchQuads; ++q) {
                const uint32_t bits = (mask >> (4 * q)) & 0xF;
                if (bits != 0) addQuadSingleSample(qx + 2 * int32_t(q), qy, bits);
            }
        }
    }
}

void TileRasterizer::rectangle(const PrimitiveSetup& p, const PixelRect& r) {
    quads(r, RectangleCoverage(p, m_state));
}

void TileRasterizer::line(const PrimitiveSetup& p, const PixelRect& r) {
    // Aliased lines cover every sample of their pixels.
    const LineWalk& walk = p.line;
    const int32_t majorLow = walk.xMajor ? r.left : r.top, majorHigh = walk.xMajor ? r.right : r.bottom;
    const int32_t minorLow = walk.xMajor ? r.top : r.left, minorHigh = walk.xMajor ? r.bottom : r.right;
    const int32_t first = std::max(walk.first, majorLow), last = std::min(walk.last, majorHigh - 1);
    int32_t qx = 0, qy = 0;
    uint32_t lanes = 0;
    auto emit = [&] {
        uint32_t bits[kMaxSamples];
        for (uint32_t s = 0; s < m_state.samples; ++s) bits[s] = lanes;
        addQuad(qx, qy, bits);
    };
    for (int32_t m = first; m <= last; ++m) {
        const int32_t n = int32_t(floorDiv(walk.minor0 + walk.minorStep * m, walk.minorDenominator));
        if (n < minorLow || n >= minorHigh) continue;
        const int32_t x = walk.xMajor ? m : n, y = walk.xMajor ? n : m;
        if (lanes != 0 && ((x & ~1) != qx || (y & ~1) != qy)) {
            emit();
            lanes = 0;
        }
        qx = x & ~1;
        qy = y & ~1;
        lanes |= 1u << ((x & 1) + 2 * (y & 1));
    }
    if (lanes != 0) emit();
}

void TileRasterizer::flush() {
    if (m_quads == 0) return;
    // Unused quads repeat the last one's positions: helper lanes with no coverage.
    for (unsigned i = 4 * m_quads; i < kBatchPixels; ++i) {
        m_batch.x[i] = m_batch.x[i - 4];
        m_batch.y[i] = m_batch.y[i - 4];
    }
    interpolateBatch(*m_primitive, &m_setup.planes[m_primitive->planes], *m_layout, m_state, m_batch, m_samples);
    m_sink.consume(m_sink.context, m_batch, m_samples);
    m_quads = 0;
}

}  // namespace d3d8cpu::pipeline::raster
