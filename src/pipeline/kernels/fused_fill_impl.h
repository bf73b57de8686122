// The fused colour-fill kernel, included once per instruction set (by
// fused_fill_sse2.cpp, fused_fill_avx2.cpp and fused_fill_avx512.cpp): rows
// of a triangle as spans found exactly from the edge functions, the diffuse
// planes evaluated as a column term plus a row term (the generic
// interpolator's additions in its order), saturated, blended and packed to
// 8:8:8:8 in registers. Eight lanes per vector (sixteen with AVX-512), as
// compiler vectors; everything has internal linkage, so the builds never
// share a definition.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pipeline/kernels/fused_fill_kernel.h"

// The SSE2 build defines functions over 32-byte vectors; they are always
// inlined, so GCC's note that such calls have another ABI does not apply.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#define D3D8CPU_FUSED_INLINE inline __attribute__((always_inline))

namespace d3d8cpu::pipeline::kernels {
namespace {

#if defined(__AVX512F__)
constexpr unsigned kLanes = 16;
#else
constexpr unsigned kLanes = 8;
#endif

typedef float Floats __attribute__((vector_size(4 * kLanes)));
typedef int32_t Ints __attribute__((vector_size(4 * kLanes)));
typedef double Doubles __attribute__((vector_size(8 * kLanes)));  // depth quantisation

constexpr int32_t kColumns = kFusedMaxColumns + int32_t(kLanes);  // room for the last vector's overhang

// Broadcasts through the set1 intrinsics: GCC turned a lane loop into
// sixteen masked inserts under AVX-512.
template <class V, class Part, class T>
D3D8CPU_FUSED_INLINE V repeat(Part (*set1)(T), T v) {
    const Part part = set1(v);
    V r;
    for (unsigned k = 0; k < sizeof(V) / sizeof(Part); ++k) {
        std::memcpy(reinterpret_cast<char*>(&r) + k * sizeof(Part), &part, sizeof(Part));
    }
    return r;
}
#if defined(__AVX512F__)
D3D8CPU_FUSED_INLINE Floats splat(float v) { return repeat<Floats>(_mm512_set1_ps, v); }
D3D8CPU_FUSED_INLINE Ints splatI(int32_t v) { return repeat<Ints>(_mm512_set1_epi32, v); }
D3D8CPU_FUSED_INLINE Doubles splatD(double v) { return repeat<Doubles>(_mm512_set1_pd, v); }
#elif defined(__AVX__)
D3D8CPU_FUSED_INLINE Floats splat(float v) { return repeat<Floats>(_mm256_set1_ps, v); }
D3D8CPU_FUSED_INLINE Ints splatI(int32_t v) { return repeat<Ints>(_mm256_set1_epi32, v); }
D3D8CPU_FUSED_INLINE Doubles splatD(double v) { return repeat<Doubles>(_mm256_set1_pd, v); }
#else
D3D8CPU_FUSED_INLINE Floats splat(float v) { return repeat<Floats>(_mm_set1_ps, v); }
D3D8CPU_FUSED_INLINE Ints splatI(int32_t v) { return repeat<Ints>(_mm_set1_epi32, v); }
D3D8CPU_FUSED_INLINE Doubles splatD(double v) { return repeat<Doubles>(_mm_set1_pd, v); }
#endif
D3D8CPU_FUSED_INLINE Floats load(const float* p) {
    Floats r;
    std::memcpy(&r, p, sizeof r);
    return r;
}
D3D8CPU_FUSED_INLINE void store(float* p, Floats v) { std::memcpy(p, &v, sizeof v); }
// mask lanes are all ones or all zeros
D3D8CPU_FUSED_INLINE Floats select(Ints mask, Floats a, Floats b) { return (Floats)((mask & (Ints)a) | (~mask & (Ints)b)); }

// Floor of a / b for b > 0.
D3D8CPU_FUSED_INLINE int64_t floorDivide(int64_t a, int64_t b) {
    const int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

// The first n pixels at p (the rest of the lanes 0), and back. A span's
// last vector takes masked loads and stores where the ISA has them (a
// variable-length copy through the stack stalled on store forwarding);
// masked-out lanes are neither read nor written.
D3D8CPU_FUSED_INLINE Ints loadPixels(const uint32_t* p, int32_t n) {
    Ints v = splatI(0);
    if (n == int32_t(kLanes)) {
        std::memcpy(&v, p, sizeof v);
        return v;
    }
#if defined(__AVX512F__)
    const __m512i m = _mm512_maskz_loadu_epi32(__mmask16((1u << n) - 1), p);
    std::memcpy(&v, &m, sizeof v);
#elif defined(__AVX2__)
    const __m256i mask = _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const __m256i m = _mm256_maskload_epi32(reinterpret_cast<const int*>(p), mask);
    std::memcpy(&v, &m, sizeof v);
#else
    std::memcpy(&v, p, size_t(n) * 4);
#endif
    return v;
}

D3D8CPU_FUSED_INLINE void storePixels(uint32_t* p, Ints v, int32_t n) {
    if (n == int32_t(kLanes)) {
        std::memcpy(p, &v, sizeof v);
        return;
    }
#if defined(__AVX512F__)
    __m512i m;
    std::memcpy(&m, &v, sizeof m);
    _mm512_mask_storeu_epi32(p, __mmask16((1u << n) - 1), m);
#elif defined(__AVX2__)
    __m256i m;
    std::memcpy(&m, &v, sizeof m);
    const __m256i mask = _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), mask, m);
#else
    std::memcpy(p, &v, size_t(n) * 4);
#endif
}

#if defined(__AVX2__) && !defined(__AVX512F__)
// Two rows of at most four pixels in one vector (the AVX2 build): lanes 0-3
// from a, 4-7 from b.
constexpr bool kRowPairs = true;
D3D8CPU_FUSED_INLINE Floats halves(const float* a, const float* b) {
    const __m256 v = _mm256_setr_m128(_mm_loadu_ps(a), _mm_loadu_ps(b));
    Floats r;
    std::memcpy(&r, &v, sizeof r);
    return r;
}
D3D8CPU_FUSED_INLINE Floats halves(float a, float b) {
    const __m256 v = _mm256_setr_m128(_mm_set1_ps(a), _mm_set1_ps(b));
    Floats r;
    std::memcpy(&r, &v, sizeof r);
    return r;
}
D3D8CPU_FUSED_INLINE __m128i firstLanes(int32_t n) { return _mm_cmpgt_epi32(_mm_set1_epi32(n), _mm_setr_epi32(0, 1, 2, 3)); }
D3D8CPU_FUSED_INLINE Ints loadHalves(const uint32_t* a, int32_t na, const uint32_t* b, int32_t nb) {
    const __m256i v = _mm256_setr_m128i(_mm_maskload_epi32(reinterpret_cast<const int*>(a), firstLanes(na)),
                                        _mm_maskload_epi32(reinterpret_cast<const int*>(b), firstLanes(nb)));
    Ints r;
    std::memcpy(&r, &v, sizeof r);
    return r;
}
D3D8CPU_FUSED_INLINE void storeHalves(uint32_t* a, int32_t na, uint32_t* b, int32_t nb, Ints v) {
    __m256i m;
    std::memcpy(&m, &v, sizeof m);
    _mm_maskstore_epi32(reinterpret_cast<int*>(a), firstLanes(na), _mm256_castsi256_si128(m));
    _mm_maskstore_epi32(reinterpret_cast<int*>(b), firstLanes(nb), _mm256_extracti128_si256(m, 1));
}
#else
// Elsewhere rows are not paired; these only keep the kernel compiling.
constexpr bool kRowPairs = false;
D3D8CPU_FUSED_INLINE Floats halves(const float* a, const float*) { return load(a); }
D3D8CPU_FUSED_INLINE Floats halves(float a, float) { return splat(a); }
D3D8CPU_FUSED_INLINE Ints loadHalves(const uint32_t* a, int32_t na, const uint32_t*, int32_t) { return loadPixels(a, na); }
D3D8CPU_FUSED_INLINE void storeHalves(uint32_t* a, int32_t na, uint32_t*, int32_t, Ints v) { storePixels(a, v, na); }
#endif

// v / 255 of an 8-bit channel, the correctly rounded quotient (the format
// layer's division), in float without a divide: s = v * 65793 / 2^24 is
// exact (v * 65793 < 2^24) and short of v / 255 by (v / 255) / 2^24; s plus
// s / 2^24 (exact too) is within 2^-47 of v / 255 relative, while v / 255
// (denominator 255) lies at least 2^-33 of its value from any midpoint
// between floats, so the one rounding of the sum gives the quotient's float
// (checked for all 256 values by kernels_fused_fill_test).
D3D8CPU_FUSED_INLINE Floats decode(Ints pixels, int shift) {
    const Floats s = __builtin_convertvector((pixels >> shift) & splatI(0xFF), Floats) * splat(65793.0f / 16777216.0f);
    return s + s * splat(1.0f / 16777216.0f);
}

// saturate() of output_ops.h as MAXPS then MINPS: MAXPS(f, 0) returns 0 for
// NaN, exactly the first select, and MINPS(t, 1) the second.
D3D8CPU_FUSED_INLINE Floats saturate(Floats f) {
#if defined(__AVX512F__)
    __m512 v;
    std::memcpy(&v, &f, sizeof v);
    // The zero-masking forms with every lane selected: the plain ones start
    // from an undefined vector, which GCC 12 warns about.
    v = _mm512_maskz_min_ps(0xFFFF, _mm512_maskz_max_ps(0xFFFF, v, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
    std::memcpy(&f, &v, sizeof v);
#elif defined(__AVX__)
    __m256 v;
    std::memcpy(&v, &f, sizeof v);
    v = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    std::memcpy(&f, &v, sizeof v);
#else
    __m128 h[2];
    std::memcpy(h, &f, sizeof h);
    for (__m128& v : h) v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    std::memcpy(&f, h, sizeof h);
#endif
    return f;
}

// unorm8 of a saturated value: the truncation of f * 255 + 0.5 (output_ops.h).
D3D8CPU_FUSED_INLINE Ints encode(Floats f) { return __builtin_convertvector(f * splat(255.0f) + splat(0.5f), Ints); }

template <FusedBlend B>
D3D8CPU_FUSED_INLINE Floats sourceFactor(Floats sa) {
    if constexpr (B == FusedBlend::OneOne) return splat(1.0f);
    else return sa;
}

template <FusedBlend B>
D3D8CPU_FUSED_INLINE Floats destFactor(Floats sa) {
    if constexpr (B == FusedBlend::SrcAlphaInvSrcAlpha) return splat(1.0f) - sa;
    else return splat(1.0f);
}

// The output stage's arithmetic (output_fast.cpp, output_ops.h): saturate,
// blend s * sf + d * df, saturate, encode; X8 targets store alpha 0xFF and
// read destination alpha 1.
template <bool kAlpha, FusedBlend B>
D3D8CPU_FUSED_INLINE Ints shade(const Floats (&c)[4], Ints old) {
    constexpr int kShift[4] = {16, 8, 0, 24};
    const Floats sa = saturate(c[3]);
    Ints pixel = kAlpha ? splatI(0) : splatI(int32_t(0xFF000000u));
    for (unsigned ch = 0; ch < (kAlpha ? 4u : 3u); ++ch) {
        Floats o = ch == 3 ? sa : saturate(c[ch]);
        if constexpr (B != FusedBlend::Off) {
            const Floats d = ch == 3 ? (kAlpha ? decode(old, 24) : splat(1.0f)) : decode(old, kShift[ch]);
            o = saturate(o * sourceFactor<B>(sa) + d * destFactor<B>(sa));
        }
        pixel = pixel | (encode(o) << kShift[ch]);
    }
    return pixel;
}

// The fast sampler's arithmetic (sampler_fast_argb8*.cpp, sampler_math.h)
// lane for lane: floor with the +-1e9 clamp (MAXPS, MINPS order, NaN reads
// the low clamp), weights clamped to [0, 1], raw 0..255 texels blended as
// a + (b - a) t, one scale by 1/255 at the end.
D3D8CPU_FUSED_INLINE Ints floorToInts(Floats x, bool bounded = false) {
    // bounded: every lane is known finite and within +-1e8, where the
    // clamps change nothing.
    if (!bounded) {
        x = select(x > splat(-1.0e9f), x, splat(-1.0e9f));
        x = select(x < splat(1.0e9f), x, splat(1.0e9f));
    }
    const Ints i = __builtin_convertvector(x, Ints);
    return i + (Ints)(__builtin_convertvector(i, Floats) > x);
}

template <bool kClamp>
D3D8CPU_FUSED_INLINE Ints address(Ints index, int32_t size, int32_t mask) {
    if constexpr (kClamp) {
        index = index & (Ints)(index > splatI(0));
        const Ints limit = splatI(size - 1);
        const Ints inside = (Ints)(index < limit);
        return (inside & index) | (~inside & limit);
    } else {
        return index & splatI(mask);
    }
}

// The 32-bit words at base + offset (bytes) per lane.
D3D8CPU_FUSED_INLINE Ints gather32(const uint8_t* base, Ints offset) {
#if defined(__AVX512F__)
    __m512i o;
    std::memcpy(&o, &offset, sizeof o);
    // The masked form with every lane selected: the plain one starts from an
    // undefined vector, which GCC 12 warns about.
    const __m512i g = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xFFFF, o, base, 1);
    Ints r;
    std::memcpy(&r, &g, sizeof r);
    return r;
#elif defined(__AVX2__)
    __m256i o;
    std::memcpy(&o, &offset, sizeof o);
    const __m256i g = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), o, 1);
    Ints r;
    std::memcpy(&r, &g, sizeof r);
    return r;
#else
    Ints r;
    for (unsigned k = 0; k < kLanes; ++k) {
        int32_t word;
        std::memcpy(&word, base + offset[k], 4);
        r[k] = word;
    }
    return r;
#endif
}

D3D8CPU_FUSED_INLINE Ints gatherTexels(const FusedTexture& t, Ints x, Ints y) {
    return gather32(t.bits, y * splatI(int32_t(t.pitch)) + (x << 2));
}

D3D8CPU_FUSED_INLINE void texels(const FusedTexture& t, Ints x, Ints y, Floats (&c)[4]) {
    const Ints v = gatherTexels(t, x, y);
    c[0] = __builtin_convertvector((v >> 16) & splatI(0xFF), Floats);
    c[1] = __builtin_convertvector((v >> 8) & splatI(0xFF), Floats);
    c[2] = __builtin_convertvector(v & splatI(0xFF), Floats);
    c[3] = __builtin_convertvector(((v >> 24) & splatI(0xFF)) | splatI(t.alphaOr), Floats);
}

D3D8CPU_FUSED_INLINE Floats lerp(Floats a, Floats b, Floats t) { return a + (b - a) * t; }

template <FusedFilter F, bool kClamp>
D3D8CPU_FUSED_INLINE void sampleTexture(const FusedTexture& t, Floats u, Floats v, Floats (&c)[4],
                                        bool bounded = false) {
    const Floats x = u * splat(float(t.width)), y = v * splat(float(t.height));
    if constexpr (F == FusedFilter::Point) {
        texels(t, address<kClamp>(floorToInts(x, bounded), t.width, t.maskU),
               address<kClamp>(floorToInts(y, bounded), t.height, t.maskV), c);
    } else if constexpr (F == FusedFilter::LinearAlpha) {
        // Linear's arithmetic on the alpha channel; the colour channels'
        // four texels are equal, so their blend a + (a - a) t is a exactly.
        const Floats fx = x - splat(0.5f), fy = y - splat(0.5f);
        const Ints ix = floorToInts(fx, bounded), iy = floorToInts(fy, bounded);
        const Floats tx = saturate(fx - __builtin_convertvector(ix, Floats));
        const Floats ty = saturate(fy - __builtin_convertvector(iy, Floats));
        // Clamped tables start at -1 and end at the size (FusedTexture::alphaQuads).
        const Ints qx = kClamp ? address<true>(ix + splatI(1), t.width + 1, 0) : ix & splatI(t.maskU);
        const Ints qy = kClamp ? address<true>(iy + splatI(1), t.height + 1, 0) : iy & splatI(t.maskV);
        const Ints q = gather32(reinterpret_cast<const uint8_t*>(t.alphaQuads), ((qy << t.alphaShift) | qx) << 2);
        auto alpha = [&](int shift) { return __builtin_convertvector((q >> shift) & splatI(0xFF), Floats); };
        for (unsigned k = 0; k < 3; ++k) c[k] = splat(t.colour[k]);
        c[3] = lerp(lerp(alpha(0), alpha(8), tx), lerp(alpha(16), alpha(24), tx), ty) * splat(1.0f / 255.0f);
        return;
    } else {
        const Floats fx = x - splat(0.5f), fy = y - splat(0.5f);
        const Ints ix = floorToInts(fx, bounded), iy = floorToInts(fy, bounded);
        const Floats tx = saturate(fx - __builtin_convertvector(ix, Floats));
        const Floats ty = saturate(fy - __builtin_convertvector(iy, Floats));
        const Ints x0 = address<kClamp>(ix, t.width, t.maskU), x1 = address<kClamp>(ix + splatI(1), t.width, t.maskU);
        const Ints y0 = address<kClamp>(iy, t.height, t.maskV), y1 = address<kClamp>(iy + splatI(1), t.height, t.maskV);
        Floats t00[4], t10[4], t01[4], t11[4];
        texels(t, x0, y0, t00);
        texels(t, x1, y0, t10);
        texels(t, x0, y1, t01);
        texels(t, x1, y1, t11);
        for (unsigned k = 0; k < 4; ++k) c[k] = lerp(lerp(t00[k], t10[k], tx), lerp(t01[k], t11[k], tx), ty);
    }
    for (unsigned k = 0; k < 4; ++k) c[k] = c[k] * splat(1.0f / 255.0f);
}

template <FusedDepth D>
constexpr bool kDepthWrites = D == FusedDepth::Less || D == FusedDepth::LessEqual;

// quantizeDepth (output_ops.h) for 24 bits: saturate, then in double
// d * (2^24 - 1) + 0.5, truncated.
D3D8CPU_FUSED_INLINE Ints quantizeDepth24(Floats depth) {
    const Doubles d = __builtin_convertvector(saturate(depth), Doubles);
    return __builtin_convertvector(d * splatD(16777215.0) + splatD(0.5), Ints);
}

constexpr unsigned kRhwColumn = 4, kDepthColumn = 5, kUColumn = 6, kVColumn = 7, kPlaneCount = 8;

template <bool kAlpha, FusedBlend B, FusedDepth D, bool kPerspective, FusedFilter F, bool kClamp>
void fillTriangle(const FusedTarget& target, const FusedTriangle& t) {
    const int32_t width = t.right - t.left;
    alignas(64) float column[kPlaneCount][kColumns];
    // The columns' planes are kernel slots 0 to 7 (kSlotDiffuse to kSlotV).
    static_assert(kSlotRhw == kRhwColumn && kSlotDepth == kDepthColumn && kSlotU == kUColumn && kSlotV == kVColumn);
    const FusedPlane* planes[kPlaneCount];
    for (unsigned p = 0; p < kPlaneCount; ++p) planes[p] = t.planes + t.slots[p];
    // The row terms' steps in a local array: read through the planes every
    // row, they cost a pointer and a float load more each (the pixel stores
    // may alias set-up's planes).
    float dady[kPlaneCount];
    for (unsigned p = 0; p < kPlaneCount; ++p) dady[p] = planes[p]->dady;
    constexpr bool kTextured = F != FusedFilter::None;
    const bool used[kPlaneCount] = {true, true, true, true, kPerspective, D != FusedDepth::None, kTextured, kTextured};
    // Paired rows (below) read four columns from a row's first, so up to
    // width + 2: those are filled too (beyond the piece's right edge, never
    // stored; the bound below covers them).
    constexpr bool kPairRows = kRowPairs && D == FusedDepth::None;
    const int32_t filled = kPairRows ? width + 3 : width;
    for (int32_t i = 0; i < filled; i += int32_t(kLanes)) {
        Ints x = splatI(t.left + i);
        for (unsigned k = 0; k < kLanes; ++k) x[k] += int32_t(k);
        const Floats fx = __builtin_convertvector(x, Floats) - splat(t.x0);
        for (unsigned p = 0; p < kPlaneCount; ++p) {
            if (used[p]) store(column[p] + i, splat(planes[p]->a) + splat(planes[p]->dadx) * fx);
        }
    }
    // Textured, affine: whether u * width and v * height stay within +-1e8
    // over the piece and the last vector's overhang (the planes' terms
    // bounded in double, with room for the float roundings), so the floor
    // may skip its +-1e9 clamps.
    bool bounded = false;
    if constexpr (kTextured && !kPerspective) {
        const double fx =
            std::max(std::fabs(double(t.left) - t.x0), std::fabs(double(t.right) + kLanes - t.x0)) + 1.0;
        const double fy = std::max(std::fabs(double(t.top) - t.y0), std::fabs(double(t.bottom) - t.y0)) + 1.0;
        auto within = [&](const FusedPlane& p, int32_t size) {
            const double b = (std::fabs(double(p.a)) + std::fabs(double(p.dadx)) * fx + std::fabs(double(p.dady)) * fy) *
                             double(size);
            return b < 1.0e8;  // false for NaN
        };
        bounded = within(*planes[kUColumn], target.texture.width) && within(*planes[kVColumn], target.texture.height);
    }
    Ints smooth[4];
    for (unsigned c = 0; c < 4; ++c) smooth[c] = splatI(t.smooth[c] ? -1 : 0);
    const Ints textureAlpha = splatI(target.texture.textureAlpha ? -1 : 0);
    const Ints diffuseAlpha = splatI(target.texture.diffuseAlpha ? -1 : 0);
    // Copies: the pixel stores (uint32_t) may alias the integer fields of
    // the references, which would be read again after every store.
    const FusedTexture texture = target.texture;
    uint8_t* const color = target.color;
    uint8_t* const depthBits = target.depth;
    const size_t pitch = target.pitch, depthPitch = target.depthPitch;
    const int32_t spanLeft = t.left, spanRight = t.right, top = t.top, bottom = t.bottom;

    // Per edge, a(y) = c + dx * y and the row's bound floor(a(y) / |dy|),
    // stepped exactly from row to row (quotient and remainder), so only the
    // first row divides. Edges with dy > 0 bound the span on the right
    // (a - dy * x >= 0 up to x = q), dy < 0 on the left (a + |dy| x >= 0 from
    // x = -q on), dy = 0 keep or drop the whole row by the sign of a.
    struct RowBound {
        int64_t quotient, remainder, quotientStep, remainderStep, divisor;
        void step() {
            quotient += quotientStep;
            remainder += remainderStep;
            if (remainder >= divisor) {
                remainder -= divisor;
                ++quotient;
            }
        }
    };
    RowBound rights[3], lefts[3];
    int64_t level[3], levelStep[3];
    unsigned rightCount = 0, leftCount = 0, levelCount = 0;
    for (uint32_t e = 0; e < t.edgeCount; ++e) {
        const int64_t a = t.edgeC[e] + int64_t(t.edgeDx[e]) * top;
        const int64_t divisor = t.edgeDy[e] > 0 ? t.edgeDy[e] : -int64_t(t.edgeDy[e]);
        if (divisor == 0) {
            level[levelCount] = a;
            levelStep[levelCount++] = t.edgeDx[e];
            continue;
        }
        RowBound& b = t.edgeDy[e] > 0 ? rights[rightCount++] : lefts[leftCount++];
        b.divisor = divisor;
        b.quotient = floorDivide(a, divisor);
        b.remainder = a - b.quotient * divisor;
        b.quotientStep = floorDivide(t.edgeDx[e], divisor);
        b.remainderStep = t.edgeDx[e] - b.quotientStep * divisor;
    }
    // The pixels of one vector from `value(p)`, plane p's values at its
    // lanes, and `old`, the target's pixels there (blending).
    auto colours = [&](auto value, Ints old) __attribute__((always_inline)) {
        Floats c[4];
        for (unsigned ch = 0; ch < 4; ++ch) c[ch] = value(ch);
        Floats w = splat(1.0f);
        if constexpr (kPerspective) {
            w = splat(1.0f) / value(kRhwColumn);
            for (unsigned ch = 0; ch < 4; ++ch) c[ch] = c[ch] * select(smooth[ch], w, splat(1.0f));
        }
        if constexpr (kTextured) {
            // MODULATE(TEXTURE, DIFFUSE): the product of the two (in either
            // order, the same float); alpha the product of the ones the
            // alpha operation reads.
            Floats u = value(kUColumn), v = value(kVColumn);
            if constexpr (kPerspective) {
                u = u * w;
                v = v * w;
            }
            Floats tex[4];
            sampleTexture<F, kClamp>(texture, u, v, tex, bounded);
            for (unsigned ch = 0; ch < 3; ++ch) c[ch] = tex[ch] * c[ch];
            c[3] = select(textureAlpha, tex[3], splat(1.0f)) * select(diffuseAlpha, c[3], splat(1.0f));
        }
        return shade<kAlpha, B>(c, old);
    };
    // Without a depth test (AVX2 build), two rows of at most half a vector
    // each share one: their lanes hold the same values as in a vector of
    // their own (column term plus row term, lane by lane), and the two rows'
    // pixels are distinct. A narrow row waits for the next one.
    int32_t pendingY = 0, pendingLeft = 0, pendingRight = 0;
    [[maybe_unused]] auto rowPair = [&](int32_t ya, int32_t la, int32_t ra, int32_t yb, int32_t lb, int32_t rb)
                                           __attribute__((always_inline)) {
        if constexpr (kPairRows) {
            const float fa = static_cast<float>(ya) - t.y0, fb = static_cast<float>(yb) - t.y0;
            const int32_t ia = la - spanLeft, ib = lb - spanLeft;
            uint32_t* outA = reinterpret_cast<uint32_t*>(color + size_t(ya) * pitch) + la;
            uint32_t* outB = reinterpret_cast<uint32_t*>(color + size_t(yb) * pitch) + lb;
            Ints old = splatI(0);
            if constexpr (B != FusedBlend::Off) old = loadHalves(outA, ra - la, outB, rb - lb);
            const Ints pixel = colours(
                [&](unsigned p) __attribute__((always_inline)) {
                    return halves(column[p] + ia, column[p] + ib) + halves(dady[p] * fa, dady[p] * fb);
                },
                old);
            storeHalves(outA, ra - la, outB, rb - lb, pixel);
        }
    };
    for (int32_t y = top; y < bottom; ++y) {
        // The span is the intersection of the rectangle's columns and each
        // edge's; empty when it is.
        int64_t first = spanLeft, end = spanRight;
        for (unsigned k = 0; k < rightCount; ++k) {
            end = std::min(end, rights[k].quotient + 1);
            rights[k].step();
        }
        for (unsigned k = 0; k < leftCount; ++k) {
            first = std::max(first, -lefts[k].quotient);
            lefts[k].step();
        }
        for (unsigned k = 0; k < levelCount; ++k) {
            if (level[k] < 0) end = first;
            level[k] += levelStep[k];
        }
        if (first >= end) continue;
        const int32_t left = int32_t(first), right = int32_t(end);

        const float fy = static_cast<float>(y) - t.y0;
        if constexpr (kPairRows) {
            if (right - left <= int32_t(kLanes / 2)) {
                if (pendingRight > pendingLeft) {
                    rowPair(pendingY, pendingLeft, pendingRight, y, left, right);
                    pendingRight = pendingLeft;
                } else {
                    pendingY = y;
                    pendingLeft = left;
                    pendingRight = right;
                }
                continue;
            }
        }
        Floats row[kPlaneCount];
        for (unsigned p = 0; p < kPlaneCount; ++p) row[p] = used[p] ? splat(dady[p] * fy) : splat(0.0f);
        uint32_t* out = reinterpret_cast<uint32_t*>(color + size_t(y) * pitch) + left;
        uint32_t* depthOut = nullptr;
        if constexpr (D != FusedDepth::None) {
            depthOut = reinterpret_cast<uint32_t*>(depthBits + size_t(y) * depthPitch) + left;
        }
        for (int32_t x = left; x < right; x += int32_t(kLanes), out += kLanes) {
            const int32_t n = right - x < int32_t(kLanes) ? right - x : int32_t(kLanes);
            const int32_t i = x - spanLeft;
            Ints pass = splatI(-1);
            if constexpr (D != FusedDepth::None) {
                const Ints stored = loadPixels(depthOut, n);
                const Ints z = quantizeDepth24(load(column[kDepthColumn] + i) + row[kDepthColumn]);
                const Ints s = (stored >> 8) & splatI(0xFFFFFF);
                pass = D == FusedDepth::Less || D == FusedDepth::LessNoWrite ? z < s : z <= s;
                if constexpr (kDepthWrites<D>) {
                    const Ints written = (stored & splatI(0xFF)) | (z << 8);
                    storePixels(depthOut, (pass & written) | (~pass & stored), n);
                }
                depthOut += kLanes;
                bool any = false;
                for (unsigned k = 0; k < kLanes; ++k) any = any || pass[k] != 0;
                if (!any) continue;
            }
            Ints old = splatI(0);
            if constexpr (B != FusedBlend::Off || D != FusedDepth::None) old = loadPixels(out, n);
            Ints pixel = colours([&](unsigned p) __attribute__((always_inline)) { return load(column[p] + i) + row[p]; }, old);
            if constexpr (D != FusedDepth::None) pixel = (pass & pixel) | (~pass & old);
            storePixels(out, pixel, n);
        }
    }
    if constexpr (kPairRows) {
        if (pendingRight > pendingLeft) rowPair(pendingY, pendingLeft, pendingRight, pendingY, pendingLeft, pendingLeft);
    }
}

template <bool kAlpha, FusedBlend B, FusedDepth D, FusedFilter F = FusedFilter::None, bool kClamp = false>
FusedKernelPair pairFor() {
    return {&fillTriangle<kAlpha, B, D, false, F, kClamp>, &fillTriangle<kAlpha, B, D, true, F, kClamp>};
}

// The textured kernels exist in the AVX2 build only: measured on the
// project's machine (particles), the SSE2 build's per-lane texel loads and
// the AVX-512 build's 16-lane gathers are slower than the batch path, the
// AVX2 build's 8-lane gathers much faster.
template <bool kAlpha, FusedBlend B>
FusedKernelPair byTexture([[maybe_unused]] const FusedKey& key) {
#if defined(__AVX2__) && !defined(__AVX512F__)
    constexpr FusedDepth N = FusedDepth::None;
    if (key.filter == FusedFilter::Point) {
        return key.clamp ? pairFor<kAlpha, B, N, FusedFilter::Point, true>()
                         : pairFor<kAlpha, B, N, FusedFilter::Point, false>();
    }
    if (key.filter == FusedFilter::LinearAlpha) {
        return key.clamp ? pairFor<kAlpha, B, N, FusedFilter::LinearAlpha, true>()
                         : pairFor<kAlpha, B, N, FusedFilter::LinearAlpha, false>();
    }
    return key.clamp ? pairFor<kAlpha, B, N, FusedFilter::Linear, true>()
                     : pairFor<kAlpha, B, N, FusedFilter::Linear, false>();
#else
    return {nullptr, nullptr};
#endif
}

template <bool kAlpha, FusedBlend B>
FusedKernelPair byDepth(const FusedKey& key) {
    if (key.filter != FusedFilter::None) return key.depth == FusedDepth::None ? byTexture<kAlpha, B>(key) : FusedKernelPair{};
    switch (key.depth) {
        case FusedDepth::None: return pairFor<kAlpha, B, FusedDepth::None>();
        case FusedDepth::Less: return pairFor<kAlpha, B, FusedDepth::Less>();
        case FusedDepth::LessEqual: return pairFor<kAlpha, B, FusedDepth::LessEqual>();
        case FusedDepth::LessNoWrite: return pairFor<kAlpha, B, FusedDepth::LessNoWrite>();
        case FusedDepth::LessEqualNoWrite: return pairFor<kAlpha, B, FusedDepth::LessEqualNoWrite>();
    }
    return {nullptr, nullptr};
}

template <bool kAlpha>
FusedKernelPair byBlend(const FusedKey& key) {
    switch (key.blend) {
        case FusedBlend::Off: return byDepth<kAlpha, FusedBlend::Off>(key);
        case FusedBlend::SrcAlphaInvSrcAlpha: return byDepth<kAlpha, FusedBlend::SrcAlphaInvSrcAlpha>(key);
        case FusedBlend::SrcAlphaOne: return byDepth<kAlpha, FusedBlend::SrcAlphaOne>(key);
        case FusedBlend::OneOne: return byDepth<kAlpha, FusedBlend::OneOne>(key);
    }
    return {nullptr, nullptr};
}

D3D8CPU_FUSED_INLINE FusedKernelPair kernelsFor(const FusedKey& key) {
    return key.alpha ? byBlend<true>(key) : byBlend<false>(key);
}

}  // namespace
}  // namespace d3d8cpu::pipeline::kernels
