// The AVX2 filtering of one A8R8G8B8 / X8R8G8B8 level on eight lanes (raw
// 0..255 results): shared by the fast sampler's wide kernel and the fused
// quad kernels, so both give the same bits. Include only from files built
// with -mavx2; internal linkage, so no definition is shared with other ISAs.
#pragma once

#if !defined(__AVX2__)
#error "sampler_fast_avx2_ops.h needs -mavx2"
#endif

#include <immintrin.h>

#include "pipeline/pixel/sampler_fast_kernels.h"

namespace d3d8cpu::pipeline::fast {
namespace {

// always_inline here and below: the quad kernels call them per 8 pixels,
// and g++ 12 left them out of line there once the callers grew.
__attribute__((always_inline)) inline __m256i floor8(__m256 x) {
    x = _mm256_max_ps(x, _mm256_set1_ps(-1.0e9f));
    x = _mm256_min_ps(x, _mm256_set1_ps(1.0e9f));
    const __m256i i = _mm256_cvttps_epi32(x);
    return _mm256_add_epi32(i, _mm256_castps_si256(_mm256_cmp_ps(_mm256_cvtepi32_ps(i), x, _CMP_GT_OQ)));
}

inline __m256 weight8(__m256 t) {
    return _mm256_min_ps(_mm256_max_ps(t, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
}

inline __m256 lerp8(__m256 a, __m256 b, __m256 t) { return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t)); }

template <bool Clamp>
inline __m256i address8(__m256i index, int32_t size, int32_t mask) {
    if constexpr (Clamp) {
        return _mm256_min_epi32(_mm256_max_epi32(index, _mm256_setzero_si256()), _mm256_set1_epi32(size - 1));
    } else {
        if (mask >= 0) return _mm256_and_si256(index, _mm256_set1_epi32(mask));
        alignas(32) int32_t lanes[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), index);
        for (int32_t& i : lanes) {
            const int32_t m = i % size;
            i = m < 0 ? m + size : m;
        }
        return _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes));
    }
}

template <bool Opaque>
__attribute__((always_inline)) inline void fetch8(const Level& l, __m256i x, __m256i y, __m256* c) {
    const __m256i offset = _mm256_add_epi32(_mm256_mullo_epi32(y, _mm256_set1_epi32(int32_t(l.pitch))),
                                            _mm256_slli_epi32(x, 2));
    const __m256i t = _mm256_i32gather_epi32(reinterpret_cast<const int*>(l.bits), offset, 1);
    const __m256i byte = _mm256_set1_epi32(0xff);
    c[0] = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(t, 16), byte));
    c[1] = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(t, 8), byte));
    c[2] = _mm256_cvtepi32_ps(_mm256_and_si256(t, byte));
    c[3] = Opaque ? _mm256_set1_ps(255.0f) : _mm256_cvtepi32_ps(_mm256_srli_epi32(t, 24));
}

template <bool ClampU, bool ClampV, bool Opaque>
// Always inlined: as a call its four results went through memory.
__attribute__((always_inline)) inline void filter8(const Level& l, bool linear, __m256 u, __m256 v, __m256* c) {
    const __m256 x = _mm256_mul_ps(u, _mm256_set1_ps(float(l.width)));
    const __m256 y = _mm256_mul_ps(v, _mm256_set1_ps(float(l.height)));
    if (!linear) {
        fetch8<Opaque>(l, address8<ClampU>(floor8(x), l.width, l.maskU), address8<ClampV>(floor8(y), l.height, l.maskV),
                       c);
        return;
    }
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 fx = _mm256_sub_ps(x, half), fy = _mm256_sub_ps(y, half);
    const __m256i ix = floor8(fx), iy = floor8(fy);
    const __m256 tx = weight8(_mm256_sub_ps(fx, _mm256_cvtepi32_ps(ix)));
    const __m256 ty = weight8(_mm256_sub_ps(fy, _mm256_cvtepi32_ps(iy)));
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i x0 = address8<ClampU>(ix, l.width, l.maskU);
    const __m256i x1 = address8<ClampU>(_mm256_add_epi32(ix, one), l.width, l.maskU);
    const __m256i y0 = address8<ClampV>(iy, l.height, l.maskV);
    const __m256i y1 = address8<ClampV>(_mm256_add_epi32(iy, one), l.height, l.maskV);
    // Row by row (the same lerps): with the four texels' channels live at
    // once, g++ (no pre-allocation scheduling on x86) spilled them.
    // Opaque: alpha is 255 at every texel, and so is its blend (the weights
    // are finite, in [0, 1]): not computed.
    constexpr unsigned kChannels = Opaque ? 3u : 4u;
    __m256 t0[4], t1[4], top[4];
    fetch8<Opaque>(l, x0, y0, t0);
    fetch8<Opaque>(l, x1, y0, t1);
    for (unsigned k = 0; k < kChannels; ++k) top[k] = lerp8(t0[k], t1[k], tx);
    if constexpr (Opaque) c[3] = t0[3];
    fetch8<Opaque>(l, x0, y1, t0);
    fetch8<Opaque>(l, x1, y1, t1);
    for (unsigned k = 0; k < kChannels; ++k) c[k] = lerp8(top[k], lerp8(t0[k], t1[k], tx), ty);
}

}  // namespace
}  // namespace d3d8cpu::pipeline::fast
