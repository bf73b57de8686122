// Level-of-detail selection for a quad (see texture_lod.h).
#include "pipeline/pixel/texture_lod.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "pipeline/pixel/sampler_math.h"

namespace d3d8cpu::pipeline {

namespace {

float dot3(const float* v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

// log2 of a positive finite float within 5e-6: the exponent bits plus a
// least-squares polynomial of the mantissa (plain float operations, so the
// same bits everywhere; the library's log2f is a call per quad).
float fastLog2(float x) {
    uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int exponent = int(bits >> 23) - 127;
    bits = (bits & 0x007fffffu) | 0x3f800000u;
    float m;
    std::memcpy(&m, &bits, sizeof m);
    const float t = m - 1.0f;
    const float* c = sampler::kLog2Mantissa;
    const float p = t * (c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5])))));
    return float(exponent) + p;
}

// log2, with 0 and NaN far below and infinity far above any level.
float log2OrLow(float x) {
    if (!(x > 0.0f)) return -64.0f;
    if (!(x < std::numeric_limits<float>::infinity())) return 64.0f;
    return fastLog2(x);
}

// Keeps hostile biases (huge, NaN) within the level range's reach.
float boundLod(float lod) { return lod > -64.0f ? (lod < 64.0f ? lod : 64.0f) : -64.0f; }

uint32_t clampLevel(int level, const SamplerBinding& b) {
    if (level <= int(b.firstLevel)) return b.firstLevel;
    if (level >= int(b.lastLevel)) return b.lastLevel;
    return uint32_t(level);
}

float isotropicLod(const SamplerBinding& b, float majorSquared) {
    return boundLod(0.5f * log2OrLow(majorSquared) + b.state.lodBias);
}

#if defined(__SSE2__)
// isotropicLod on four quads, the same operations in the same order.
void isotropicLods4(const SamplerBinding& b, const float* majorSquared, float* lod) {
    const __m128 x = _mm_loadu_ps(majorSquared);
    const __m128i bits = _mm_castps_si128(x);
    const __m128 exponent = _mm_cvtepi32_ps(_mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127)));
    const __m128 m = _mm_castsi128_ps(
        _mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007fffff)), _mm_set1_epi32(0x3f800000)));
    const __m128 t = _mm_sub_ps(m, _mm_set1_ps(1.0f));
    const float* c = sampler::kLog2Mantissa;
    __m128 p = _mm_add_ps(_mm_set1_ps(c[4]), _mm_mul_ps(t, _mm_set1_ps(c[5])));
    for (int i = 3; i >= 0; --i) p = _mm_add_ps(_mm_set1_ps(c[i]), _mm_mul_ps(t, p));
    __m128 r = _mm_add_ps(exponent, _mm_mul_ps(t, p));
    const __m128 finite = _mm_cmplt_ps(x, _mm_set1_ps(std::numeric_limits<float>::infinity()));
    r = _mm_or_ps(_mm_and_ps(finite, r), _mm_andnot_ps(finite, _mm_set1_ps(64.0f)));
    const __m128 positive = _mm_cmpgt_ps(x, _mm_setzero_ps());
    r = _mm_or_ps(_mm_and_ps(positive, r), _mm_andnot_ps(positive, _mm_set1_ps(-64.0f)));
    r = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(0.5f), r), _mm_set1_ps(b.state.lodBias));
    r = _mm_min_ps(_mm_max_ps(r, _mm_set1_ps(-64.0f)), _mm_set1_ps(64.0f));
    _mm_storeu_ps(lod, r);
}
#else
void isotropicLods4(const SamplerBinding& b, const float* majorSquared, float* lod) {
    for (unsigned q = 0; q < 4; ++q) lod[q] = isotropicLod(b, majorSquared[q]);
}
#endif

// MIPFILTER: which level(s) a minified quad reads at `lod`.
void selectLevels(const SamplerBinding& b, float lod, LodChoice& choice) {
    const SamplerState& s = b.state;
    switch (s.mipFilter) {
    case MipFilter::None:
        break;
    case MipFilter::Point:
        choice.level0 = choice.level1 = clampLevel(sampler::floorToInt(lod + 0.5f), b);
        break;
    case MipFilter::Linear: {
        const int base = sampler::floorToInt(lod);
        choice.level0 = clampLevel(base, b);
        choice.level1 = clampLevel(base + 1, b);
        choice.fraction = choice.level0 == choice.level1 ? 0.0f : lod - float(base);
        break;
    }
    }
}

#if defined(__SSE2__)
// The rest of chooseLod without anisotropy, for four quads: the same
// clamps and rounding as finishLod and selectLevels, four at a time.
void selectLevels4(const SamplerBinding& b, const float* lod, LodChoice* out) {
    const __m128 l = _mm_loadu_ps(lod);
    const __m128i first = _mm_set1_epi32(int(b.firstLevel)), last = _mm_set1_epi32(int(b.lastLevel));
    auto clamp = [&](__m128i level) {
        const __m128i low = _mm_cmpgt_epi32(first, level);
        level = _mm_or_si128(_mm_and_si128(low, first), _mm_andnot_si128(low, level));
        const __m128i high = _mm_cmpgt_epi32(level, last);
        return _mm_or_si128(_mm_and_si128(high, last), _mm_andnot_si128(high, level));
    };
    alignas(16) int32_t level0[4], level1[4];
    alignas(16) float fraction[4] = {0, 0, 0, 0};
    switch (b.state.mipFilter) {
    case MipFilter::None:
        _mm_store_si128(reinterpret_cast<__m128i*>(level0), first);
        _mm_store_si128(reinterpret_cast<__m128i*>(level1), first);
        break;
    case MipFilter::Point: {
        const __m128i level = clamp(sampler::floor4(_mm_add_ps(l, _mm_set1_ps(0.5f))));
        _mm_store_si128(reinterpret_cast<__m128i*>(level0), level);
        _mm_store_si128(reinterpret_cast<__m128i*>(level1), level);
        break;
    }
    case MipFilter::Linear: {
        const __m128i base = sampler::floor4(l);
        const __m128i l0 = clamp(base), l1 = clamp(_mm_add_epi32(base, _mm_set1_epi32(1)));
        const __m128 f = _mm_sub_ps(l, _mm_cvtepi32_ps(base));
        _mm_store_ps(fraction, _mm_andnot_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(l0, l1)), f));
        _mm_store_si128(reinterpret_cast<__m128i*>(level0), l0);
        _mm_store_si128(reinterpret_cast<__m128i*>(level1), l1);
        break;
    }
    }
    const TextureFilter magnified =
        b.state.magFilter == TextureFilter::Point ? TextureFilter::Point : TextureFilter::Linear;
    for (unsigned q = 0; q < 4; ++q) {
        LodChoice& c = out[q];
        c = LodChoice{};
        if (!(lod[q] > 0.0f)) {
            c.filter = magnified;
            c.level0 = c.level1 = b.firstLevel;
            continue;
        }
        c.filter = b.state.minFilter;
        c.level0 = uint32_t(level0[q]);
        c.level1 = uint32_t(level1[q]);
        c.fraction = fraction[q];
    }
}
#endif

LodChoice finishLod(const SamplerBinding& b, const QuadDerivatives& d, float isotropic) {
    const SamplerState& s = b.state;
    const float lengthX = dot3(d.dx), lengthY = dot3(d.dy);
    const float major = std::max(lengthX, lengthY), minor = std::min(lengthX, lengthY);
    LodChoice choice;
    choice.level0 = choice.level1 = b.firstLevel;
    if (!(isotropic > 0.0f)) {
        choice.filter = s.magFilter == TextureFilter::Point ? TextureFilter::Point : TextureFilter::Linear;
        return choice;
    }
    float lod = isotropic;
    if (s.minFilter == TextureFilter::Anisotropic) {
        choice.filter = TextureFilter::Linear;
        const float ratio = minor > 0.0f ? std::ceil(std::sqrt(major / minor)) : float(s.maxAnisotropy);
        const uint32_t taps = uint32_t(std::clamp(ratio, 1.0f, float(std::max(s.maxAnisotropy, 1u))));
        if (taps > 1) {
            choice.taps = taps;
            lod = boundLod(0.5f * log2OrLow(major / float(taps * taps)) + s.lodBias);
            const float* axis = lengthX >= lengthY ? d.dx : d.dy;
            const TextureLevel& base = b.texture->level(0, 0);
            const float size[3] = {float(base.width), float(base.height), float(base.depth)};
            for (unsigned c = 0; c < 3; ++c) choice.axis[c] = axis[c] / size[c];
        }
    } else {
        choice.filter = s.minFilter;
    }
    selectLevels(b, lod, choice);
    return choice;
}

}  // namespace

LodChoice chooseLod(const SamplerBinding& b, const QuadDerivatives& d) {
    return finishLod(b, d, isotropicLod(b, std::max(dot3(d.dx), dot3(d.dy))));
}

void chooseBatchLods(const SamplerBinding& b, const LaneArray* coords, LodChoice* out) {
    static_assert(kBatchQuads == 4, "isotropicLods4 covers one batch");
#if defined(__SSE2__)
    if (b.state.minFilter != TextureFilter::Anisotropic) {
        // The squared derivative lengths of the four quads at once: a 4x4
        // transpose gives each quad's top-left, top-right and bottom-left
        // lanes side by side. The sums run in dot3's order.
        const TextureLevel& base = b.texture->level(0, 0);
        const float size[3] = {float(base.width), float(base.height), float(base.depth)};
        const unsigned axes = b.texture->type == TextureType::Volume ? 3 : 2;
        __m128 lengthX = _mm_setzero_ps(), lengthY = _mm_setzero_ps();
        for (unsigned c = 0; c < axes; ++c) {
            __m128 r0 = _mm_loadu_ps(coords[c]), r1 = _mm_loadu_ps(coords[c] + 4);
            __m128 r2 = _mm_loadu_ps(coords[c] + 8), r3 = _mm_loadu_ps(coords[c] + 12);
            _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
            const __m128 scale = _mm_set1_ps(size[c]);
            const __m128 dx = _mm_mul_ps(_mm_sub_ps(r1, r0), scale), dy = _mm_mul_ps(_mm_sub_ps(r2, r0), scale);
            lengthX = _mm_add_ps(lengthX, _mm_mul_ps(dx, dx));
            lengthY = _mm_add_ps(lengthY, _mm_mul_ps(dy, dy));
        }
        alignas(16) float major[kBatchQuads], lod[kBatchQuads];
        _mm_store_ps(major, _mm_max_ps(lengthY, lengthX));  // std::max(x, y)'s choice, NaN included
        isotropicLods4(b, major, lod);
        selectLevels4(b, lod, out);
        return;
    }
#endif
    QuadDerivatives d[kBatchQuads];
    float major[kBatchQuads], lod[kBatchQuads];
    for (unsigned q = 0; q < kBatchQuads; ++q) {
        d[q] = planarDerivatives(*b.texture, coords, q);
        major[q] = std::max(dot3(d[q].dx), dot3(d[q].dy));
    }
    isotropicLods4(b, major, lod);
    for (unsigned q = 0; q < kBatchQuads; ++q) out[q] = finishLod(b, d[q], lod[q]);
}

QuadDerivatives planarDerivatives(const SampledTexture& t, const LaneArray* coords, unsigned quad) {
    const TextureLevel& base = t.level(0, 0);
    const unsigned l0 = quad * 4;
    const unsigned axes = t.type == TextureType::Volume ? 3 : 2;
    const float size[3] = {float(base.width), float(base.height), float(base.depth)};
    QuadDerivatives d;
    for (unsigned c = 0; c < axes; ++c) {
        d.dx[c] = (coords[c][l0 + 1] - coords[c][l0]) * size[c];
        d.dy[c] = (coords[c][l0 + 2] - coords[c][l0]) * size[c];
    }
    return d;
}

}  // namespace d3d8cpu::pipeline
