// The fast A8R8G8B8 / X8R8G8B8 filtering kernel for AVX2 (built with
// -mavx2): two quads per register with hardware gathers. The same operations
// in the same order as the SSE2 kernel in sampler_fast_argb8.cpp, so the
// same bits; a test compares them.
#include "pipeline/pixel/sampler_fast_kernels.h"

#if defined(__AVX2__)
#include <immintrin.h>

#include "pipeline/pixel/sampler_fast_avx2_ops.h"

namespace d3d8cpu::pipeline::fast {

namespace {

// Lanes 0-3 from plan a's quad, 4-7 from plan b's (the same quad twice when
// the two plans differ in level or filter).
template <bool ClampU, bool ClampV, bool Opaque>
inline void pair(const QuadPlan& a, const QuadPlan& b, __m256 u, __m256 v, __m256* c) {
    filter8<ClampU, ClampV, Opaque>(a.level0, a.linear, u, v, c);
    if (a.blend) {
        __m256 d[4];
        filter8<ClampU, ClampV, Opaque>(a.level1, a.linear, u, v, d);
        const __m256 f = _mm256_setr_m128(_mm_set1_ps(a.fraction), _mm_set1_ps(b.fraction));
        for (unsigned k = 0; k < 4; ++k) c[k] = lerp8(c[k], d[k], f);
    }
}

bool samePlan(const QuadPlan& a, const QuadPlan& b) {
    return a.level0.bits == b.level0.bits && a.linear == b.linear && a.blend == b.blend &&
           (!a.blend || a.level1.bits == b.level1.bits);
}

template <bool ClampU, bool ClampV, bool Opaque>
void kernel(const QuadPlan* plans, const float* u, const float* v, float (*out)[16]) {
    const __m256 scale = _mm256_set1_ps(1.0f / 255.0f);
    for (unsigned q = 0; q < 4; q += 2) {
        __m256 c[4];
        if (samePlan(plans[q], plans[q + 1])) {
            pair<ClampU, ClampV, Opaque>(plans[q], plans[q + 1], _mm256_loadu_ps(u + q * 4), _mm256_loadu_ps(v + q * 4),
                                         c);
            for (unsigned k = 0; k < 4; ++k) _mm256_storeu_ps(out[k] + q * 4, _mm256_mul_ps(c[k], scale));
            continue;
        }
        for (unsigned h = 0; h < 2; ++h) {
            const __m128 u4 = _mm_loadu_ps(u + (q + h) * 4), v4 = _mm_loadu_ps(v + (q + h) * 4);
            pair<ClampU, ClampV, Opaque>(plans[q + h], plans[q + h], _mm256_setr_m128(u4, u4), _mm256_setr_m128(v4, v4),
                                         c);
            for (unsigned k = 0; k < 4; ++k)
                _mm_storeu_ps(out[k] + (q + h) * 4, _mm256_castps256_ps128(_mm256_mul_ps(c[k], scale)));
        }
    }
}

template <bool ClampU, bool ClampV>
BatchKernel withAlpha(bool opaque) {
    return opaque ? kernel<ClampU, ClampV, true> : kernel<ClampU, ClampV, false>;
}

}  // namespace

BatchKernel avx2BatchKernel(bool clampU, bool clampV, bool opaque) {
    if (clampU) return clampV ? withAlpha<true, true>(opaque) : withAlpha<true, false>(opaque);
    return clampV ? withAlpha<false, true>(opaque) : withAlpha<false, false>(opaque);
}

}  // namespace d3d8cpu::pipeline::fast

#else

namespace d3d8cpu::pipeline::fast {
BatchKernel avx2BatchKernel(bool, bool, bool) { return nullptr; }
}  // namespace d3d8cpu::pipeline::fast

#endif
