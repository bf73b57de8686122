// Float helpers shared by the generic and the fast samplers, so that both
// compute the same bits: texel-coordinate flooring that survives NaN and
// infinities, filter weights clamped to [0, 1], and the linear blend.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace d3d8cpu::pipeline::sampler {

// log2(1 + t) ~ t * (c0 + t * (c1 + ... + t * c5)) for t in [0, 1): the
// least-squares polynomial of the level of detail's mantissa. One list for
// the scalar, SSE2 and AVX2 levels of detail, evaluated innermost first
// (c4 + t * c5 first), so that all three give the same bits.
inline constexpr float kLog2Mantissa[6] = {1.44251696f,  -0.717897279f, 0.456888664f,
                                           -0.277352926f, 0.121902015f,  -0.0260617977f};

// NaN reads as the low clamp; huge values are clamped before the
// conversion (the order of SSE's max/min, so SIMD code matches). Written
// without std::floor (a library call without SSE4.1); exact for every float
// in the clamped range.
inline int floorToInt(float f) {
    f = f > -1.0e9f ? f : -1.0e9f;
    f = f < 1.0e9f ? f : 1.0e9f;
    const int i = int(f);
    return float(i) > f ? i - 1 : i;
}

#if defined(__SSE2__)
// floorToInt on four lanes (max before min: NaN reads the low clamp).
inline __m128i floor4(__m128 x) {
    x = _mm_max_ps(x, _mm_set1_ps(-1.0e9f));
    x = _mm_min_ps(x, _mm_set1_ps(1.0e9f));
    const __m128i i = _mm_cvttps_epi32(x);
    return _mm_add_epi32(i, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(i), x)));
}
#endif

// A filter weight in [0, 1] even for infinite or NaN coordinates.
inline float weight(float t) { return t >= 0.0f ? (t <= 1.0f ? t : 1.0f) : 0.0f; }

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

}  // namespace d3d8cpu::pipeline::sampler
