// The fused quad kernels (AVX2, built with -mavx2): a triangle's 2x2 quads,
// two per register (lanes TL, TR, BL, BR of each), covered by the edge
// functions and depth-tested, the level of detail per quad, then the covered
// pixels packed eight to a register, filtered, shaded and written without a
// PixelBatch. Every step is the batch path's arithmetic in its order
// (batch_interpolator_impl.h, texture_lod.cpp, sampler_fast_avx2_ops.h,
// texture_combiner.cpp, fog_blend.cpp, output_fast.cpp): the same bits.
#include "pipeline/kernels/fused_fill_kernel.h"

#if defined(__AVX2__)
#include <immintrin.h>

#include <cstring>
#include <limits>

#include "pipeline/pixel/sampler_fast_avx2_ops.h"
#include "pipeline/pixel/sampler_math.h"

namespace d3d8cpu::pipeline::kernels {
namespace {

using fast::Level;

inline __m256 sat8(__m256 v) { return _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)); }

inline __m256 plane8(const FusedPlane& p, __m256 fx, __m256 fy) {
    return _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(p.a), _mm256_mul_ps(_mm256_set1_ps(p.dadx), fx)),
                         _mm256_mul_ps(_mm256_set1_ps(p.dady), fy));
}

// Masked loads and stores of two rows of four pixels at p (pitch bytes
// apart), lanes 0-3 the first row, 4-7 the second: lanes outside the mask
// are neither read nor written (other tiles, beyond the target).
inline __m256i load2(const uint8_t* p, uint32_t pitch, __m256i mask) {
    return _mm256_setr_m128i(
        _mm_maskload_epi32(reinterpret_cast<const int*>(p), _mm256_castsi256_si128(mask)),
        _mm_maskload_epi32(reinterpret_cast<const int*>(p + pitch), _mm256_extracti128_si256(mask, 1)));
}
inline void store2(uint8_t* p, uint32_t pitch, __m256i mask, __m256i v) {
    _mm_maskstore_epi32(reinterpret_cast<int*>(p), _mm256_castsi256_si128(mask), _mm256_castsi256_si128(v));
    _mm_maskstore_epi32(reinterpret_cast<int*>(p + pitch), _mm256_extracti128_si256(mask, 1),
                        _mm256_extracti128_si256(v, 1));
}

// A pair step's lane bits in rows (bit i: row 0, column i; bit 4 + i: row
// 1) to its two quads' bits TL, TR, BL, BR (columns 0-1 in bits 0-3,
// columns 2-3 in bits 4-7).
constexpr uint8_t rowsToQuads(unsigned rows) {
    auto bit = [&](unsigned i, unsigned to) { return unsigned((rows >> i) & 1u) << to; };
    return uint8_t(bit(0, 0) | bit(1, 1) | bit(4, 2) | bit(5, 3) | bit(2, 4) | bit(3, 5) | bit(6, 6) | bit(7, 7));
}
struct RowsToQuadsTable {
    uint8_t quads[256];
    constexpr RowsToQuadsTable() : quads{} {
        for (unsigned m = 0; m < 256; ++m) quads[m] = rowsToQuads(m);
    }
};
constexpr RowsToQuadsTable kRowsToQuads;

// quantizeDepth (output_ops.h) for 24 bits: saturate, d * (2^24 - 1) + 0.5
// in double, truncated.
inline __m256i quantizeDepth24(__m256 depth) {
    const __m256 s = sat8(depth);
    const __m256d scale = _mm256_set1_pd(16777215.0), half = _mm256_set1_pd(0.5);
    const __m128i lo = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(s)), scale), half));
    const __m128i hi =
        _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(s, 1)), scale), half));
    return _mm256_setr_m128i(lo, hi);
}

// v / 255 of an 8-bit channel, the correctly rounded quotient, as
// fused_fill_impl.h's decode: v * 65793 / 2^24 (exact) plus itself over
// 2^24, rounded once.
inline __m256 decode8(__m256i pixels, int shift) {
    const __m256i v = _mm256_and_si256(_mm256_srl_epi32(pixels, _mm_cvtsi32_si128(shift)), _mm256_set1_epi32(0xFF));
    const __m256 s = _mm256_mul_ps(_mm256_cvtepi32_ps(v), _mm256_set1_ps(65793.0f / 16777216.0f));
    return _mm256_add_ps(s, _mm256_mul_ps(s, _mm256_set1_ps(1.0f / 16777216.0f)));
}

inline __m256i encode8(__m256 f) {
    return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(f, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}

// How one quad is filtered (sampleWide's QuadPlan, by level index). The
// fields the filters depend on are packed into one integer, so that the
// two quads' plans compare in one instruction (comparing the separate
// bytes stalled on store forwarding).
struct Plan {
    uint32_t key;  // level0 | level1 << 8 | linear << 16 | blend << 17 (level1 = level0 without blend)
    float fraction;
    uint32_t level0() const { return key & 0xFF; }
    uint32_t level1() const { return (key >> 8) & 0xFF; }
    bool linear() const { return (key >> 16) & 1; }
    bool blend() const { return (key >> 17) & 1; }
};

inline Plan makePlan(uint32_t level0, uint32_t level1, float fraction, bool linear) {
    const bool blend = level1 != level0 && fraction > 0.0f;
    return {level0 | (blend ? level1 : level0) << 8 | uint32_t(linear) << 16 | uint32_t(blend) << 17, fraction};
}

// isotropicLods4 (texture_lod.cpp) on eight lanes: the polynomial log2,
// 0.5 log2(major) + bias, bounded to [-64, 64].
inline __m256 isotropicLod8(__m256 x, float bias) {
    const __m256i bits = _mm256_castps_si256(x);
    const __m256 exponent = _mm256_cvtepi32_ps(_mm256_sub_epi32(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(127)));
    const __m256 m = _mm256_castsi256_ps(
        _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
    const __m256 t = _mm256_sub_ps(m, _mm256_set1_ps(1.0f));
    const float* c = sampler::kLog2Mantissa;
    __m256 p = _mm256_add_ps(_mm256_set1_ps(c[4]), _mm256_mul_ps(t, _mm256_set1_ps(c[5])));
    for (int i = 3; i >= 0; --i) p = _mm256_add_ps(_mm256_set1_ps(c[i]), _mm256_mul_ps(t, p));
    __m256 r = _mm256_add_ps(exponent, _mm256_mul_ps(t, p));
    const __m256 finite = _mm256_cmp_ps(x, _mm256_set1_ps(std::numeric_limits<float>::infinity()), _CMP_LT_OQ);
    r = _mm256_blendv_ps(_mm256_set1_ps(64.0f), r, finite);
    const __m256 positive = _mm256_cmp_ps(x, _mm256_setzero_ps(), _CMP_GT_OQ);
    r = _mm256_blendv_ps(_mm256_set1_ps(-64.0f), r, positive);
    r = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), r), _mm256_set1_ps(bias));
    return _mm256_min_ps(_mm256_max_ps(r, _mm256_set1_ps(-64.0f)), _mm256_set1_ps(64.0f));
}

// The level-of-detail input of the two quads of (u, v) (chooseBatchLods'
// derivatives: top right and bottom left minus top left, in level-0
// texels): max(lengthY, lengthX), quad 0's in lanes 0-3, quad 1's in 4-7.
inline __m256 majorLengths(const FusedStageTexture& s, __m256 u, __m256 v) {
    const __m256i tl = _mm256_setr_epi32(0, 0, 0, 0, 4, 4, 4, 4);
    const __m256i tr = _mm256_setr_epi32(1, 1, 1, 1, 5, 5, 5, 5);
    const __m256i bl = _mm256_setr_epi32(2, 2, 2, 2, 6, 6, 6, 6);
    const __m256 su = _mm256_set1_ps(s.width0), sv = _mm256_set1_ps(s.height0);
    const __m256 u0 = _mm256_permutevar8x32_ps(u, tl), v0 = _mm256_permutevar8x32_ps(v, tl);
    const __m256 dxu = _mm256_mul_ps(_mm256_sub_ps(_mm256_permutevar8x32_ps(u, tr), u0), su);
    const __m256 dyu = _mm256_mul_ps(_mm256_sub_ps(_mm256_permutevar8x32_ps(u, bl), u0), su);
    const __m256 dxv = _mm256_mul_ps(_mm256_sub_ps(_mm256_permutevar8x32_ps(v, tr), v0), sv);
    const __m256 dyv = _mm256_mul_ps(_mm256_sub_ps(_mm256_permutevar8x32_ps(v, bl), v0), sv);
    const __m256 zero = _mm256_setzero_ps();
    const __m256 lengthX = _mm256_add_ps(_mm256_add_ps(zero, _mm256_mul_ps(dxu, dxu)), _mm256_mul_ps(dxv, dxv));
    const __m256 lengthY = _mm256_add_ps(_mm256_add_ps(zero, _mm256_mul_ps(dyu, dyu)), _mm256_mul_ps(dyv, dyv));
    return _mm256_max_ps(lengthY, lengthX);
}

// floorToInt (sampler_math.h) per lane: the +-1e9 clamps (NaN reads the
// low one), truncation, one less where that rounded up.
inline __m256i floor8(__m256 f) {
    f = _mm256_blendv_ps(_mm256_set1_ps(-1.0e9f), f, _mm256_cmp_ps(f, _mm256_set1_ps(-1.0e9f), _CMP_GT_OQ));
    f = _mm256_blendv_ps(_mm256_set1_ps(1.0e9f), f, _mm256_cmp_ps(f, _mm256_set1_ps(1.0e9f), _CMP_LT_OQ));
    const __m256i i = _mm256_cvttps_epi32(f);
    return _mm256_add_epi32(i, _mm256_castps_si256(_mm256_cmp_ps(_mm256_cvtepi32_ps(i), f, _CMP_GT_OQ)));
}

// selectLevels4 and sampleWide's plan (makePlan's key and fraction) for
// eight quads at once, lane by lane: levels clamped to [first, last]
// (first <= last), MIPFILTER POINT's level the floor of lod + 0.5,
// LINEAR's the floor and the next with the fraction lod - floor (0 where
// both clamp to one level); a plan blends where its levels differ and the
// fraction is above 0; lod not above 0 magnifies from the first level.
inline void plans8(const FusedStageTexture& s, __m256 lod, uint32_t (&keys)[8], float (&fractions)[8]) {
    const __m256i first = _mm256_set1_epi32(int32_t(s.firstLevel)), last = _mm256_set1_epi32(int32_t(s.lastLevel));
    auto clampLevel = [&](__m256i level) { return _mm256_min_epi32(_mm256_max_epi32(level, first), last); };
    __m256i level0 = first, level1 = first;
    __m256 fraction = _mm256_setzero_ps();
    if (s.mipFilter == 1) {
        level0 = level1 = clampLevel(floor8(_mm256_add_ps(lod, _mm256_set1_ps(0.5f))));
    } else if (s.mipFilter == 2) {
        const __m256i base = floor8(lod);
        level0 = clampLevel(base);
        level1 = clampLevel(_mm256_add_epi32(base, _mm256_set1_epi32(1)));
        fraction = _mm256_andnot_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(level0, level1)),
                                    _mm256_sub_ps(lod, _mm256_cvtepi32_ps(base)));
    }
    const __m256 minify = _mm256_cmp_ps(lod, _mm256_setzero_ps(), _CMP_GT_OQ);
    const __m256i minifyI = _mm256_castps_si256(minify);
    level0 = _mm256_blendv_epi8(first, level0, minifyI);
    level1 = _mm256_blendv_epi8(first, level1, minifyI);
    fraction = _mm256_and_ps(fraction, minify);
    const __m256i linear = _mm256_blendv_epi8(_mm256_set1_epi32(s.magLinear ? 1 << 16 : 0),
                                              _mm256_set1_epi32(s.minLinear ? 1 << 16 : 0), minifyI);
    const __m256i blend = _mm256_andnot_si256(
        _mm256_cmpeq_epi32(level0, level1), _mm256_castps_si256(_mm256_cmp_ps(fraction, _mm256_setzero_ps(), _CMP_GT_OQ)));
    const __m256i second = _mm256_blendv_epi8(level0, level1, blend);
    const __m256i key = _mm256_or_si256(_mm256_or_si256(level0, _mm256_slli_epi32(second, 8)),
                                        _mm256_or_si256(linear, _mm256_and_si256(blend, _mm256_set1_epi32(1 << 17))));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(keys), key);
    _mm256_storeu_ps(fractions, fraction);
}

// The fast sampler's wide kernel on lanes that share one plan's levels and
// filter, each with its own quad's level fraction (the same operations per
// lane as sampleWide's, so the same bits).
template <bool kClamp, bool kOpaque>
__attribute__((always_inline)) inline void filterPacked(const FusedStageTexture& s, Plan p, __m256 fraction,
                                                        __m256 u, __m256 v, __m256* c) {
    fast::filter8<kClamp, kClamp, kOpaque>(s.levels[p.level0()], p.linear(), u, v, c);
    if (p.blend()) {
        __m256 d[4];
        fast::filter8<kClamp, kClamp, kOpaque>(s.levels[p.level1()], p.linear(), u, v, d);
        // Opaque: both levels' alphas are 255 (see filter8), and so is their blend.
        for (unsigned k = 0; k < (kOpaque ? 3u : 4u); ++k) c[k] = fast::lerp8(c[k], d[k], fraction);
    }
    const __m256 scale = _mm256_set1_ps(1.0f / 255.0f);
    for (unsigned k = 0; k < 4; ++k) c[k] = _mm256_mul_ps(c[k], scale);
}

// Always inlined: as a call its four results went through memory (textured
// -1.2 %, multitex_fog -2.3 % instructions inlined).
__attribute__((always_inline)) inline void sample(const FusedStageTexture& s, Plan p, __m256 fraction, __m256 u,
                                                  __m256 v, __m256* c) {
    if (s.clamp) {
        s.opaque ? filterPacked<true, true>(s, p, fraction, u, v, c) : filterPacked<true, false>(s, p, fraction, u, v, c);
    } else {
        s.opaque ? filterPacked<false, true>(s, p, fraction, u, v, c)
                 : filterPacked<false, false>(s, p, fraction, u, v, c);
    }
}

// The output stage's colour arithmetic (fused_fill_impl.h's shade):
// saturate, blend s * sf + d * df, saturate, encode.
inline __m256i shade(const FusedQuadShading& q, const __m256 (&c)[4], __m256i old) {
    static constexpr int kShift[4] = {16, 8, 0, 24};
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 sa = sat8(c[3]);
    __m256i pixel = q.alphaTarget ? _mm256_setzero_si256() : _mm256_set1_epi32(int32_t(0xFF000000u));
    for (unsigned ch = 0; ch < (q.alphaTarget ? 4u : 3u); ++ch) {
        __m256 o = ch == 3 ? sa : sat8(c[ch]);
        if (q.blend != FusedBlend::Off) {
            const __m256 d = ch == 3 ? (q.alphaTarget ? decode8(old, 24) : one) : decode8(old, kShift[ch]);
            const __m256 sf = q.blend == FusedBlend::OneOne ? one : sa;
            const __m256 df = q.blend == FusedBlend::SrcAlphaInvSrcAlpha ? _mm256_sub_ps(one, sa) : one;
            o = sat8(_mm256_add_ps(_mm256_mul_ps(o, sf), _mm256_mul_ps(d, df)));
        }
        pixel = _mm256_or_si256(pixel, _mm256_sll_epi32(encode8(o), _mm_cvtsi32_si128(kShift[ch])));
    }
    return pixel;
}

// shade without a blend into an X8R8G8B8 target: the colour saturated and
// encoded, alpha 255.
inline __m256i shadeOpaque(const __m256 (&c)[4]) {
    __m256i pixel = _mm256_set1_epi32(int32_t(0xFF000000u));
    pixel = _mm256_or_si256(pixel, _mm256_slli_epi32(encode8(sat8(c[0])), 16));
    pixel = _mm256_or_si256(pixel, _mm256_slli_epi32(encode8(sat8(c[1])), 8));
    return _mm256_or_si256(pixel, encode8(sat8(c[2])));
}

template <FusedDepth D>
constexpr bool kDepthWrites = D == FusedDepth::Less || D == FusedDepth::LessEqual;

// The covered pixels that passed the depth test, queued until eight are
// there: each with its quad's level fractions; all with the same plans (a
// pixel of another plan flushes the queue first). In memory (it is passed
// on by reference anyway), so that it can be carried to the next piece.
using PixelQueue = FusedPixelQueue;
inline __m256i load8(const int32_t (&v)[8]) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(v)); }
inline __m256 load8(const float (&v)[8]) { return _mm256_load_ps(v); }
inline void store8(int32_t (&v)[8], __m256i value) { _mm256_store_si256(reinterpret_cast<__m256i*>(v), value); }
inline void store8(float (&v)[8], __m256 value) { _mm256_store_ps(v, value); }

// Per 8-bit lane mask, the lanes that are set, first to last, as 3-bit
// indices in nibbles (lane k of the result takes nibble k).
constexpr uint32_t compressIndices(unsigned mask) {
    uint32_t indices = 0;
    unsigned n = 0;
    for (unsigned i = 0; i < 8; ++i) {
        if ((mask >> i) & 1) indices |= i << (4 * n++);
    }
    return indices;
}
struct CompressTable {
    uint32_t indices[256];
    constexpr CompressTable() : indices{} {
        for (unsigned m = 0; m < 256; ++m) indices[m] = compressIndices(m);
    }
};
constexpr CompressTable kCompress;

// Plane `slot` (kSlotDiffuse...) of the triangle, where set-up wrote it.
inline const FusedPlane& planeOf(const FusedTriangle& t, unsigned slot) { return t.planes[t.slots[slot]]; }

// The planes' values at x, y: plane8, divided by 1/w where they are
// smooth in perspective. kMixed: lanes [0, previousCount) are pixels of
// `previous` (another piece of the same draw), with its planes and
// reference point lane by lane -- the same operations per lane.
template <bool kPerspective, bool kMixed = false>
struct Interpolation {
    const FusedTriangle& t;
    const FusedTriangle* p;
    __m256 mask;
    __m256 fx, fy, w;
    Interpolation(const FusedTriangle& triangle, __m256i x, __m256i y, const FusedTriangle* previous = nullptr,
                  unsigned previousCount = 0)
        : t(triangle), p(previous) {
        __m256 x0 = _mm256_set1_ps(t.x0), y0 = _mm256_set1_ps(t.y0);
        if constexpr (kMixed) {
            mask = _mm256_castsi256_ps(
                _mm256_cmpgt_epi32(_mm256_set1_epi32(int32_t(previousCount)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
            x0 = _mm256_blendv_ps(x0, _mm256_set1_ps(p->x0), mask);
            y0 = _mm256_blendv_ps(y0, _mm256_set1_ps(p->y0), mask);
        }
        fx = _mm256_sub_ps(_mm256_cvtepi32_ps(x), x0);
        fy = _mm256_sub_ps(_mm256_cvtepi32_ps(y), y0);
        w = _mm256_set1_ps(1.0f);
        if constexpr (kPerspective) w = _mm256_div_ps(w, plane(kSlotRhw));
    }
    __m256 plane(unsigned slot) const {
        const FusedPlane& a = planeOf(t, slot);
        if constexpr (!kMixed) {
            return plane8(a, fx, fy);
        } else {
            const FusedPlane& b = p->planes[t.slots[slot]];  // the same draw: the same slots
            const __m256 pa = _mm256_blendv_ps(_mm256_set1_ps(a.a), _mm256_set1_ps(b.a), mask);
            const __m256 pdx = _mm256_blendv_ps(_mm256_set1_ps(a.dadx), _mm256_set1_ps(b.dadx), mask);
            const __m256 pdy = _mm256_blendv_ps(_mm256_set1_ps(a.dady), _mm256_set1_ps(b.dady), mask);
            return _mm256_add_ps(_mm256_add_ps(pa, _mm256_mul_ps(pdx, fx)), _mm256_mul_ps(pdy, fy));
        }
    }
    __m256 operator()(unsigned slot, bool smooth) const {
        const __m256 a = plane(slot);
        return kPerspective && smooth ? _mm256_mul_ps(a, w) : a;
    }
};

// Interpolation, sampling, shading and output of the first n (1..8)
// pixels of x, y (the other lanes hold earlier pixels of the triangle:
// computed, never written).
template <bool kPerspective, bool kMixed>
void shadeLanes(const FusedTarget& target, const FusedTriangle& t, const PixelQueue& queue, __m256i x, __m256i y,
                __m256 fraction0, __m256 fraction1, unsigned n) {
    const FusedQuadShading& q = *t.quads;
    const __m256 one = _mm256_set1_ps(1.0f);
    const Interpolation<kPerspective, kMixed> attribute(t, x, y, queue.previousTriangle, queue.previous);
    __m256 c[4];
    __m256 tex[4];
    sample(q.stage[0], Plan{queue.plan0, 0.0f}, fraction0, attribute(kSlotU, true), attribute(kSlotV, true), tex);
    // Stage 0 MODULATE(TEXTURE, DIFFUSE), clamped; alpha the product of the
    // alphas the alpha operation reads (saturated by the output).
    for (unsigned ch = 0; ch < 3; ++ch) c[ch] = sat8(_mm256_mul_ps(tex[ch], attribute(kSlotDiffuse + ch, t.smooth[ch])));
    // Alpha only where the output reads it (a blend, an alpha target).
    const bool alphaOut = q.blend != FusedBlend::Off || q.alphaTarget;
    c[3] = one;
    if (alphaOut) {
        const __m256 diffuseAlpha = attribute(kSlotDiffuse + 3, t.smooth[3]);
        c[3] = _mm256_mul_ps(target.texture.textureAlpha ? tex[3] : one, target.texture.diffuseAlpha ? diffuseAlpha : one);
    }
    if (q.secondStage) {
        sample(q.stage[1], Plan{queue.plan1, 0.0f}, fraction1, attribute(kSlotU1, true), attribute(kSlotV1, true), tex);
        for (unsigned ch = 0; ch < 3; ++ch) {
            const __m256 m = _mm256_mul_ps(tex[ch], c[ch]);
            c[ch] = sat8(q.modulate2x ? _mm256_mul_ps(m, _mm256_set1_ps(2.0f)) : m);
        }
    }
    if (q.specular) {
        // MINPS then MAXPS, as pixel_shading.cpp (NaN reads 1).
        for (unsigned ch = 0; ch < 3; ++ch) {
            const __m256 sum = _mm256_add_ps(c[ch], attribute(kSlotSpecular + ch, t.specularSmooth[ch]));
            c[ch] = _mm256_max_ps(_mm256_min_ps(sum, one), _mm256_setzero_ps());
        }
    }
    if (q.fog) {
        const __m256 k = sat8(attribute(kSlotFog, t.fogSmooth));
        const __m256 rest = _mm256_sub_ps(one, k);
        for (unsigned ch = 0; ch < 3; ++ch) {
            c[ch] = _mm256_add_ps(_mm256_mul_ps(k, c[ch]), _mm256_mul_ps(rest, _mm256_set1_ps(q.fogColor[ch])));
        }
    }
    const __m256i offsets =
        _mm256_add_epi32(_mm256_mullo_epi32(y, _mm256_set1_epi32(int32_t(target.pitch))), _mm256_slli_epi32(x, 2));
    __m256i old = _mm256_setzero_si256();
    if (q.blend != FusedBlend::Off) {
        const __m256i valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(int32_t(n)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
        old = _mm256_mask_i32gather_epi32(old, reinterpret_cast<const int*>(target.color), offsets, valid, 1);
    }
    alignas(32) uint32_t pixels[8];
    alignas(32) int32_t at[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(pixels), alphaOut ? shade(q, c, old) : shadeOpaque(c));
    _mm256_store_si256(reinterpret_cast<__m256i*>(at), offsets);
    // The target pointer in a local (each store may alias the target's
    // fields); a full register without a count test per pixel.
    uint8_t* const color = target.color;
    if (n == 8) {
        for (unsigned k = 0; k < 8; ++k) std::memcpy(color + uint32_t(at[k]), &pixels[k], 4);
    } else {
        for (unsigned k = 0; k < n; ++k) std::memcpy(color + uint32_t(at[k]), &pixels[k], 4);
    }
}

// Registers with carried lanes (FusedQuadCarry) take their planes lane by lane.
template <bool kPerspective>
inline void shadePixels(const FusedTarget& target, const FusedTriangle& t, const PixelQueue& queue, __m256i x,
                        __m256i y, __m256 fraction0, __m256 fraction1, unsigned n) {
    if (queue.previous != 0) {
        shadeLanes<kPerspective, true>(target, t, queue, x, y, fraction0, fraction1, n);
    } else {
        shadeLanes<kPerspective, false>(target, t, queue, x, y, fraction0, fraction1, n);
    }
}

template <bool kPerspective>
void flush(const FusedTarget& target, const FusedTriangle& t, PixelQueue& queue) {
    if (queue.count != 0) {
        shadePixels<kPerspective>(target, t, queue, load8(queue.x), load8(queue.y), load8(queue.fraction0),
                                  load8(queue.fraction1), queue.count);
    }
    queue.count = 0;
    queue.previous = 0;
}

// Appends the lanes `bits` of x, y and the fractions to the queue (whose
// plans they have): compressed to the front and rotated behind the queued
// lanes in one permutation, a full register shaded at once.
template <bool kPerspective>
void push(const FusedTarget& target, const FusedTriangle& t, PixelQueue& queue, __m256i x, __m256i y,
          __m256 fraction0, __m256 fraction1, int bits) {
    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i seven = _mm256_set1_epi32(7);
    const __m256i compress = _mm256_and_si256(
        _mm256_srlv_epi32(_mm256_set1_epi32(int32_t(kCompress.indices[bits])), _mm256_slli_epi32(lanes, 2)), seven);
    const __m256i count = _mm256_set1_epi32(int32_t(queue.count));
    const __m256i index =
        _mm256_permutevar8x32_epi32(compress, _mm256_and_si256(_mm256_sub_epi32(lanes, count), seven));
    const __m256i rx = _mm256_permutevar8x32_epi32(x, index), ry = _mm256_permutevar8x32_epi32(y, index);
    const __m256 rf0 = _mm256_permutevar8x32_ps(fraction0, index), rf1 = _mm256_permutevar8x32_ps(fraction1, index);
    const __m256i behind = _mm256_cmpgt_epi32(lanes, _mm256_sub_epi32(count, _mm256_set1_epi32(1)));
    const __m256 mask = _mm256_castsi256_ps(behind);
    const __m256i fx = _mm256_blendv_epi8(load8(queue.x), rx, behind), fy = _mm256_blendv_epi8(load8(queue.y), ry, behind);
    const __m256 ff0 = _mm256_blendv_ps(load8(queue.fraction0), rf0, mask),
                 ff1 = _mm256_blendv_ps(load8(queue.fraction1), rf1, mask);
    const unsigned total = queue.count + unsigned(__builtin_popcount(unsigned(bits)));
    if (total >= 8) {
        shadePixels<kPerspective>(target, t, queue, fx, fy, ff0, ff1, 8);
        // The lanes that did not fit are the rotated lanes in front (the
        // current piece's).
        queue.previous = 0;
        store8(queue.x, rx);
        store8(queue.y, ry);
        store8(queue.fraction0, rf0);
        store8(queue.fraction1, rf1);
        queue.count = total - 8;
    } else {
        store8(queue.x, fx);
        store8(queue.y, fy);
        store8(queue.fraction0, ff0);
        store8(queue.fraction1, ff1);
        queue.count = total;
    }
}

// Two quads (lanes TL, TR, BL, BR of each at x, y) and their pixels (4 bits
// per quad).
struct QuadPair {
    __m256i x, y;
    int bits;
};

// The level-of-detail plans (Plan's key and fraction) of up to four pairs
// of quads, per stage: pair i's quads in entries 2i and 2i + 1, where
// plans8 stores them (copying them into each pair cost a store and a load
// per plan).
struct PairPlans {
    alignas(32) uint32_t keys[2][8];
    alignas(32) float fractions[2][8];
};

// The plans of one stage for up to four pairs of quads: their lengths
// packed two lanes per pair (quad 0's, quad 1's), so that one level of
// detail and one plan choice serve eight quads.
// always_inline (and fixedPlans): g++ 12 otherwise calls them out of line
// since the planes are read through FusedTriangle::slots.
template <bool kPerspective>
__attribute__((always_inline)) inline void planStage(const FusedTriangle& t, const FusedStageTexture& s,
                                                     unsigned uSlot, const QuadPair* pairs, unsigned count,
                                                     uint32_t (&keys)[8], float (&fractions)[8]) {
    __m256 packed = _mm256_set1_ps(1.0f);  // lanes of absent pairs: computed, not read
    for (unsigned i = 0; i < count; ++i) {
        const Interpolation<kPerspective> attribute(t, pairs[i].x, pairs[i].y);
        const __m256 major = majorLengths(s, attribute(uSlot, true), attribute(uSlot + 1, true));
        // lane 0 to lane 2i, lane 4 to lane 2i + 1
        const __m256i to = _mm256_setr_epi32(0, 4, 0, 4, 0, 4, 0, 4);
        const __m256 moved = _mm256_permutevar8x32_ps(major, to);
        const __m256 lanes = _mm256_castsi256_ps(_mm256_cmpeq_epi32(
            _mm256_srli_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), 1), _mm256_set1_epi32(int32_t(i))));
        packed = _mm256_blendv_ps(packed, moved, lanes);
    }
    plans8(s, isotropicLod8(packed, s.lodBias), keys, fractions);
}

// The plans of the stages that take a level of detail; the others' plans
// were set once per triangle (fixedPlans).
template <bool kPerspective>
__attribute__((always_inline)) inline void planPairs(const FusedTriangle& t, const QuadPair* pairs, unsigned count,
                                                     PairPlans& plans) {
    const FusedQuadShading& q = *t.quads;
    if (q.stage[0].needsLod) {
        planStage<kPerspective>(t, q.stage[0], kSlotU, pairs, count, plans.keys[0], plans.fractions[0]);
    }
    if (q.secondStage && q.stage[1].needsLod) {
        planStage<kPerspective>(t, q.stage[1], kSlotU1, pairs, count, plans.keys[1], plans.fractions[1]);
    }
}

// The plans that do not depend on the quad (a stage without a level of
// detail), written for every pair once per triangle (written per group of
// pairs, they stalled on store forwarding). The others are written by
// planPairs before they are read; stage 1's are not read without a stage 1.
__attribute__((always_inline)) inline void fixedPlans(const FusedQuadShading& q, PairPlans& plans) {
    for (unsigned stage = 0; stage < 2; ++stage) {
        const FusedStageTexture& s = q.stage[stage];
        if ((stage == 1 && !q.secondStage) || s.needsLod) continue;
        const Plan p = makePlan(s.firstLevel, s.firstLevel, 0.0f, s.magLinear);
        for (unsigned k = 0; k < 8; ++k) {
            plans.keys[stage][k] = p.key;
            plans.fractions[stage][k] = p.fraction;
        }
    }
}

// The pair's pixels into the queue.
template <bool kPerspective>
__attribute__((always_inline)) inline void queuePair(const FusedTarget& target, const FusedTriangle& t,
                                                     PixelQueue& queue, const QuadPair& pair, const PairPlans& plans,
                                                     unsigned i) {
    // Pair i's plans, quad 0's and quad 1's.
    const uint32_t* p0 = plans.keys[0] + 2 * i;
    const uint32_t* p1 = plans.keys[1] + 2 * i;
    const float* f0 = plans.fractions[0] + 2 * i;
    const float* f1 = plans.fractions[1] + 2 * i;
    // Stage 1's plans exist only with a stage 1 (fixedPlans).
    const bool second = t.quads->secondStage;
    const __m256 fraction0 = _mm256_setr_m128(_mm_set1_ps(f0[0]), _mm_set1_ps(f0[1]));
    const __m256 fraction1 = second ? _mm256_setr_m128(_mm_set1_ps(f1[0]), _mm_set1_ps(f1[1])) : _mm256_setzero_ps();
    const bool same = p0[0] == p0[1] && (!second || p1[0] == p1[1]);
    for (unsigned h = 0; h < 2; ++h) {
        // Both quads at once where they share their plans.
        const int part = same ? pair.bits : pair.bits & (0x0F << (4 * h));
        if (part == 0) continue;
        const unsigned from = same ? ((pair.bits & 0x0F) ? 0u : 1u) : h;
        if (queue.count != 0 && (p0[from] != queue.plan0 || (second && p1[from] != queue.plan1))) {
            flush<kPerspective>(target, t, queue);
        }
        queue.plan0 = p0[from];
        if (second) queue.plan1 = p1[from];
        push<kPerspective>(target, t, queue, pair.x, pair.y, fraction0, fraction1, part);
        if (same) break;
    }
}

// The plans of pairs[0, count), then their pixels into the queue, in
// order: one call per group of pairs (a call per pair, and one more for
// the plans, cost about 25 instructions of entry and exit each; inlined
// into the walk, queuePair cost more in registers).
template <bool kPerspective>
void queuePairs(const FusedTarget& target, const FusedTriangle& t, PixelQueue& queue, const QuadPair* pairs,
                unsigned count, PairPlans& plans) {
    planPairs<kPerspective>(t, pairs, count, plans);
    for (unsigned i = 0; i < count; ++i) queuePair<kPerspective>(target, t, queue, pairs[i], plans, i);
}

template <bool kPerspective>
void flushCarry(FusedQuadCarry& carry) {
    flush<kPerspective>(*carry.target, carry.queued, carry.queue);
}

// At the end of piece t with pixels left in the carry's queue: whose they are.
template <bool kPerspective>
void carryOn(const FusedTarget& target, const FusedTriangle& t, FusedQuadCarry& carry) {
    // What the shading reads (the whole triangle copied cost more).
    FusedTriangle& q = carry.queued;
    q.planes = t.planes;
    q.slots = t.slots;
    q.x0 = t.x0;
    q.y0 = t.y0;
    std::memcpy(q.smooth, t.smooth, sizeof q.smooth);
    std::memcpy(q.specularSmooth, t.specularSmooth, sizeof q.specularSmooth);
    q.fogSmooth = t.fogSmooth;
    q.quads = t.quads;
    carry.target = &target;
    carry.flush = &flushCarry<kPerspective>;
}

// Covers and depth-tests the triangle's quads two at a time (as two rows of
// four pixels: the depth rows load and store without shuffles), writing
// depth at once; the quads with pixels left go on
// in pairs, whatever their position, and their covered pixels are shaded
// packed (see PixelQueue). The levels of detail of up to four pairs are
// taken back to back: each is a long dependent chain, and independent
// chains overlap.
template <FusedDepth D, bool kPerspective>
void quadTriangle(const FusedTarget& target, const FusedTriangle& t, FusedQuadCarry* carry) {
    const __m256i laneX = _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3);
    const __m256i laneY = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);
    const int32_t x0 = t.left & ~1, y0 = t.top & ~1;
    const __m256i left = _mm256_set1_epi32(t.left - 1), right = _mm256_set1_epi32(t.right);
    // Set-up's coverage bits instead of the edges (FusedTriangle::coverage).
    const bool small = t.coverage != 0;
    const __m256i laneBit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    const __m256i top = _mm256_set1_epi32(t.top - 1), bottom = _mm256_set1_epi32(t.bottom);
    PixelQueue local;
    if (carry == nullptr) {
        // Lanes past the count are computed, never written: zeros.
        store8(local.x, _mm256_setzero_si256());
        store8(local.y, _mm256_setzero_si256());
        store8(local.fraction0, _mm256_setzero_ps());
        store8(local.fraction1, _mm256_setzero_ps());
    }
    PixelQueue& queue = carry != nullptr ? carry->queue : local;
    if (carry != nullptr && queue.count != 0) {
        // Pixels of two pieces queued already, or of the other kernel: shaded first.
        if (queue.previous != 0 || carry->flush != &flushCarry<kPerspective>) carry->flush(*carry);
        if (queue.count != 0) {
            // What the mixed interpolation reads of the piece before.
            carry->previous.planes = carry->queued.planes;
            carry->previous.x0 = carry->queued.x0;
            carry->previous.y0 = carry->queued.y0;
            queue.previous = queue.count;
            queue.previousTriangle = &carry->previous;
        }
    }
    constexpr unsigned kPairs = 4;  // measured: 8 was slower (more state live)
    QuadPair pairs[kPairs];
    PairPlans plans;
    fixedPlans(*t.quads, plans);
    // The quads with pixels, packed in walk order without a branch on which
    // of a pair step's two quads have pixels (those branches were half of
    // the walk's mispredictions): each quad's top-left pixel and its lane
    // bits, paired two to a register when kPairs pairs are there and at the
    // end. (The order of a piece's quads is not the order of any writes:
    // each pixel is shaded alone, with its own quad's plans.)
    constexpr unsigned kQuads = 2 * kPairs;
    alignas(16) int32_t quadAt[kQuads + 2][2];
    uint8_t quadBits[kQuads + 2];
    unsigned quadCount = 0;
    auto drain = [&](unsigned n) {
        const __m256i quadX = _mm256_setr_epi32(0, 1, 0, 1, 0, 1, 0, 1), quadY = _mm256_setr_epi32(0, 0, 1, 1, 0, 0, 1, 1);
        const __m256i pickX = _mm256_setr_epi32(0, 0, 0, 0, 2, 2, 2, 2), pickY = _mm256_setr_epi32(1, 1, 1, 1, 3, 3, 3, 3);
        const unsigned count = (n + 1) / 2;
        for (unsigned i = 0; i < count; ++i) {
            const __m256i at = _mm256_castsi128_si256(_mm_load_si128(reinterpret_cast<const __m128i*>(quadAt[2 * i])));
            pairs[i].x = _mm256_add_epi32(_mm256_permutevar8x32_epi32(at, pickX), quadX);
            pairs[i].y = _mm256_add_epi32(_mm256_permutevar8x32_epi32(at, pickY), quadY);
            pairs[i].bits = quadBits[2 * i] | quadBits[2 * i + 1] << 4;
        }
        queuePairs<kPerspective>(target, t, queue, pairs, count, plans);
    };
    // Edge values stepped in registers: FusedFill::triangle checked that
    // every lane's value fits in 32 bits. Always three edges, the absent ones
    // 0 everywhere (inside), so the loops below have a fixed length and the
    // values stay in registers.
    __m256i rowEdge[3], rowStep[3], columnStep[3];
    for (uint32_t e = 0; e < 3; ++e) {
        const int32_t dx = t.edgeDx[e], dy = t.edgeDy[e];
        const int64_t v = t.edgeC[e] + int64_t(dx) * y0 - int64_t(dy) * x0;
        const __m256i offset =
            _mm256_sub_epi32(_mm256_mullo_epi32(_mm256_set1_epi32(dx), laneY), _mm256_mullo_epi32(_mm256_set1_epi32(dy), laneX));
        rowEdge[e] = _mm256_add_epi32(_mm256_set1_epi32(int32_t(v)), offset);
        rowStep[e] = _mm256_set1_epi32(int32_t(uint32_t(dx) * 2u));
        columnStep[e] = _mm256_set1_epi32(int32_t(uint32_t(dy) * 4u));
    }
    // What the loops read, in locals: the depth stores may alias the
    // triangle's and target's fields, which were read again after each.
    const int32_t rightEnd = t.right, bottomEnd = t.bottom;
    const uint64_t coverage = t.coverage;
    uint8_t* const depthBits = target.depth;
    const uint32_t depthPitch = target.depthPitch;
    const FusedPlane depthPlane = D != FusedDepth::None ? planeOf(t, kSlotDepth) : FusedPlane{};
    const __m256 depthA = _mm256_set1_ps(depthPlane.a), depthDx = _mm256_set1_ps(depthPlane.dadx),
                 depthDy = _mm256_set1_ps(depthPlane.dady), originX = _mm256_set1_ps(t.x0);
    for (int32_t qy = y0; qy < bottomEnd; qy += 2) {
        const __m256i y = _mm256_add_epi32(_mm256_set1_epi32(qy), laneY);
        const __m256i rows = _mm256_and_si256(_mm256_cmpgt_epi32(y, top), _mm256_cmpgt_epi32(bottom, y));
        // plane8's row term dady * fy, the same for the row's quads.
        [[maybe_unused]] __m256 depthRowTerm;
        if constexpr (D != FusedDepth::None) {
            depthRowTerm = _mm256_mul_ps(depthDy, _mm256_sub_ps(_mm256_cvtepi32_ps(y), _mm256_set1_ps(t.y0)));
        }
        __m256i edge[3];
        for (uint32_t e = 0; e < 3; ++e) {
            edge[e] = rowEdge[e];
            rowEdge[e] = _mm256_add_epi32(rowEdge[e], rowStep[e]);
        }
        uint8_t* depthRow = D != FusedDepth::None ? depthBits + size_t(qy) * depthPitch : nullptr;
        for (int32_t qx = x0; qx < rightEnd; qx += 4) {
            const __m256i x = _mm256_add_epi32(_mm256_set1_epi32(qx), laneX);
            const __m256i inRect =
                _mm256_and_si256(rows, _mm256_and_si256(_mm256_cmpgt_epi32(x, left), _mm256_cmpgt_epi32(right, x)));
            __m256i pass;
            if (small) {
                // Rows qy, qy + 1 and columns qx to qx + 3 of the bits
                // (inside the rectangle).
                const int32_t at = 8 * (qy - y0) + (qx - x0);
                const uint32_t lanes = (uint32_t(coverage >> at) & 0xFu) | (uint32_t(coverage >> (at + 8)) & 0xFu) << 4;
                if (lanes == 0) continue;
                pass = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int32_t(lanes)), laneBit), laneBit);
            } else {
                __m256i outside = _mm256_setzero_si256();
                for (uint32_t e = 0; e < 3; ++e) {
                    outside = _mm256_or_si256(outside, edge[e]);
                    edge[e] = _mm256_sub_epi32(edge[e], columnStep[e]);
                }
                pass = _mm256_andnot_si256(_mm256_srai_epi32(outside, 31), inRect);
                if (_mm256_testz_si256(pass, pass)) continue;
            }

            if constexpr (D != FusedDepth::None) {
                const __m256 fx = _mm256_sub_ps(_mm256_cvtepi32_ps(x), originX);
                uint8_t* depthAt = depthRow + size_t(qx) * 4;
                const __m256i stored = load2(depthAt, depthPitch, inRect);
                // plane8's operations in its order.
                const __m256 depth = _mm256_add_ps(_mm256_add_ps(depthA, _mm256_mul_ps(depthDx, fx)), depthRowTerm);
                const __m256i z = quantizeDepth24(depth);
                const __m256i s = _mm256_srli_epi32(stored, 8);
                // LESS: z < s; LESSEQUAL: not z > s (both below 2^24).
                if constexpr (D == FusedDepth::Less || D == FusedDepth::LessNoWrite) {
                    pass = _mm256_and_si256(pass, _mm256_cmpgt_epi32(s, z));
                } else {
                    pass = _mm256_andnot_si256(_mm256_cmpgt_epi32(z, s), pass);
                }
                if (_mm256_testz_si256(pass, pass)) continue;
                if constexpr (kDepthWrites<D>) {
                    const __m256i written =
                        _mm256_or_si256(_mm256_and_si256(stored, _mm256_set1_epi32(0xFF)), _mm256_slli_epi32(z, 8));
                    store2(depthAt, depthPitch, pass, written);
                }
            }
            const unsigned bits = kRowsToQuads.quads[_mm256_movemask_ps(_mm256_castsi256_ps(pass))];
            const unsigned first = bits & 0x0F, second = bits >> 4;
            quadAt[quadCount][0] = qx;
            quadAt[quadCount][1] = qy;
            quadBits[quadCount] = uint8_t(first);
            quadCount += first != 0;
            quadAt[quadCount][0] = qx + 2;
            quadAt[quadCount][1] = qy;
            quadBits[quadCount] = uint8_t(second);
            quadCount += second != 0;
            if (quadCount >= kQuads) {
                drain(kQuads);
                // The one quad past them, if any, to the front.
                quadCount -= kQuads;
                quadAt[0][0] = quadAt[kQuads][0];
                quadAt[0][1] = quadAt[kQuads][1];
                quadBits[0] = quadBits[kQuads];
            }
        }
    }
    if (quadCount != 0) {
        // An odd count's last pair: its second quad without pixels, at a
        // position inside (written past an even count too, unread there).
        quadAt[quadCount][0] = quadAt[quadCount - 1][0];
        quadAt[quadCount][1] = quadAt[quadCount - 1][1];
        quadBits[quadCount] = 0;
        drain(quadCount);
    }
    if (carry == nullptr) {
        flush<kPerspective>(target, t, queue);
    } else if (queue.count != 0) {
        carryOn<kPerspective>(target, t, *carry);
    }
}

template <FusedDepth D>
FusedQuadKernelPair pairFor() {
    return {&quadTriangle<D, false>, &quadTriangle<D, true>};
}

}  // namespace

FusedQuadKernelPair fusedQuadKernelsAvx2(FusedDepth depth) {
    switch (depth) {
        case FusedDepth::None: return pairFor<FusedDepth::None>();
        case FusedDepth::Less: return pairFor<FusedDepth::Less>();
        case FusedDepth::LessEqual: return pairFor<FusedDepth::LessEqual>();
        case FusedDepth::LessNoWrite: return pairFor<FusedDepth::LessNoWrite>();
        case FusedDepth::LessEqualNoWrite: return pairFor<FusedDepth::LessEqualNoWrite>();
    }
    return {nullptr, nullptr};
}

}  // namespace d3d8cpu::pipeline::kernels

#else

namespace d3d8cpu::pipeline::kernels {
FusedQuadKernelPair fusedQuadKernelsAvx2(FusedDepth) { return {nullptr, nullptr}; }
}  // namespace d3d8cpu::pipeline::kernels

#endif
