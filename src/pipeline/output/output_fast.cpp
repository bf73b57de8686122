// Fast paths of the output stage for the common keys: one sample, 32-bit
// 8:8:8:8 colour (A8R8G8B8 or X8R8G8B8), no depth or a 24-bit depth in the top
// bits of a 32-bit pixel (D24S8, D24X8, D24X4S4) with LESS or LESSEQUAL, no
// stencil, no alpha test, full colour write, blending off, SRCALPHA /
// INVSRCALPHA, SRCALPHA / ONE or ONE / ONE with ADD. Each is a template
// instance; the arithmetic is output_ops.h's, so the results are the generic
// kernel's bit for bit.
#include <emmintrin.h>

#include <cstddef>
#include <cstring>

#include "pipeline/output/output_ops.h"
#include "pipeline/output/output_stage.h"
#include "pipeline/raster/bins.h"

namespace d3d8cpu::pipeline::output {
namespace {

constexpr unsigned N = kBatchPixels;

enum class FastBlend : uint8_t { Off, SrcAlphaInvSrcAlpha, SrcAlphaOne, OneOne };
enum class FastDepth : uint8_t { None, Less, LessEqual, LessNoWrite, LessEqualNoWrite };

template <FastBlend B>
struct BlendKey;
template <>
struct BlendKey<FastBlend::SrcAlphaInvSrcAlpha> {
    static constexpr BlendFactor src = BlendFactor::SrcAlpha, dst = BlendFactor::InvSrcAlpha;
};
template <>
struct BlendKey<FastBlend::SrcAlphaOne> {
    static constexpr BlendFactor src = BlendFactor::SrcAlpha, dst = BlendFactor::One;
};
template <>
struct BlendKey<FastBlend::OneOne> {
    static constexpr BlendFactor src = BlendFactor::One, dst = BlendFactor::One;
};

template <FastDepth D>
constexpr CompareFunc depthFunc() {
    return D == FastDepth::Less || D == FastDepth::LessNoWrite ? CompareFunc::Less : CompareFunc::LessEqual;
}
template <FastDepth D>
constexpr bool depthWrites() {
    return D == FastDepth::Less || D == FastDepth::LessEqual;
}

// Four lanes at a time in SSE2, the operations of output_ops.h one for one:
// MAXPS(x, 0) and MINPS(x, 1) are exactly saturate()'s two selects (they
// return the second operand for NaN), and the products and sums are the
// blend equation's in the same order, so the results are the generic
// kernel's bits.
inline __m128 saturate4(__m128 f) { return _mm_min_ps(_mm_max_ps(f, _mm_setzero_ps()), _mm_set1_ps(1.0f)); }

template <BlendFactor F>
inline __m128 factor4(__m128 s, __m128 sa) {
    static_assert(F == BlendFactor::One || F == BlendFactor::SrcAlpha || F == BlendFactor::InvSrcAlpha);
    if constexpr (F == BlendFactor::One) return _mm_set1_ps(1.0f);
    else if constexpr (F == BlendFactor::SrcAlpha) return sa;
    else return _mm_sub_ps(_mm_set1_ps(1.0f), sa);
    (void)s;
}

// fromUnorm8's v / 255 without a divide: v * 65793 / 2^24 (exact) plus
// itself over 2^24, rounded once, is the correctly rounded quotient for
// every v (fused_fill_impl.h's decode says why).
inline __m128 decode4(__m128i pixels, int shift) {
    const __m128i channel = _mm_and_si128(_mm_srli_epi32(pixels, shift), _mm_set1_epi32(0xFF));
    const __m128 s = _mm_mul_ps(_mm_cvtepi32_ps(channel), _mm_set1_ps(65793.0f / 16777216.0f));
    return _mm_add_ps(s, _mm_mul_ps(s, _mm_set1_ps(1.0f / 16777216.0f)));
}

// unorm8() of saturated values: the signed truncation of f * 255 + 0.5.
inline __m128i encode4(__m128 f) {
    return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(f, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
}

// The 16 lanes as A8R8G8B8 pixels (X8: alpha 0xFF), blended with `old` where B
// blends. PixelBatch arrays are 4-byte aligned only: unaligned loads.
template <bool kAlpha, FastBlend B>
void shadeLanes(const PixelBatch& b, const uint32_t* old, uint32_t* out) {
    const int shifts[4] = {16, 8, 0, 24};
    for (unsigned i = 0; i < N; i += 4) {
        const __m128 sa = saturate4(_mm_loadu_ps(b.color[3] + i));
        __m128i pixel = kAlpha ? _mm_setzero_si128() : _mm_set1_epi32(int32_t(0xFF000000u));
        const __m128i dst = _mm_load_si128(reinterpret_cast<const __m128i*>(old + i));
        for (unsigned ch = 0; ch < (kAlpha ? 4u : 3u); ++ch) {
            __m128 o = ch == 3 ? sa : saturate4(_mm_loadu_ps(b.color[ch] + i));
            if constexpr (B != FastBlend::Off) {
                const __m128 d = ch == 3 ? (kAlpha ? decode4(dst, 24) : _mm_set1_ps(1.0f)) : decode4(dst, shifts[ch]);
                o = _mm_add_ps(_mm_mul_ps(o, factor4<BlendKey<B>::src>(o, sa)),
                               _mm_mul_ps(d, factor4<BlendKey<B>::dst>(o, sa)));
                o = saturate4(o);
            }
            pixel = _mm_or_si128(pixel, _mm_sll_epi32(encode4(o), _mm_cvtsi32_si128(shifts[ch])));
        }
        _mm_store_si128(reinterpret_cast<__m128i*>(out + i), pixel);
    }
}

// quantizeDepth(depth, 2^24 - 1) of four lanes: MAXPS/MINPS are its two
// selects (NaN reads 0), then d * (2^24 - 1) + 0.5 in double, truncated.
inline __m128i quantizeDepth24x4(__m128 depth) {
    const __m128 d = saturate4(depth);
    const __m128d scale = _mm_set1_pd(16777215.0), half = _mm_set1_pd(0.5);
    const __m128i low = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(d), scale), half));
    const __m128i high = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps(d, d)), scale), half));
    return _mm_unpacklo_epi64(low, high);
}

// The depth test and write of a quad's covered lanes (`covered`, bit k for
// lane TL, TR, BL, BR): the compare on bits 31:8, the low byte kept. Returns
// the lanes that pass. All four pixels are read and written back (the
// uncovered ones unchanged): the caller checks they lie in the surface, and
// a quad (2x2 at even coordinates) never straddles two tiles, so no other
// worker touches them.
static_assert(raster::kTileSize % 2 == 0, "depthQuad writes whole quads: a quad must not straddle two tiles");

template <FastDepth D>
uint32_t depthQuad(uint8_t* top, uint32_t pitch, const float* depth, uint32_t covered) {
    const __m128i stored = _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(top)),
                                              _mm_loadl_epi64(reinterpret_cast<const __m128i*>(top + pitch)));
    const __m128i z = quantizeDepth24x4(_mm_loadu_ps(depth));
    const __m128i s = _mm_srli_epi32(stored, 8);
    const __m128i lane = _mm_setr_epi32(1, 2, 4, 8);
    const __m128i mask = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int32_t(covered)), lane), lane);
    const __m128i pass =
        _mm_and_si128(mask, depthFunc<D>() == CompareFunc::Less
                                ? _mm_cmpgt_epi32(s, z)
                                : _mm_xor_si128(_mm_cmpgt_epi32(z, s), _mm_set1_epi32(-1)));
    if constexpr (depthWrites<D>()) {
        const __m128i written = _mm_or_si128(_mm_and_si128(stored, _mm_set1_epi32(0xFF)), _mm_slli_epi32(z, 8));
        const __m128i out = _mm_or_si128(_mm_and_si128(pass, written), _mm_andnot_si128(pass, stored));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(top), out);
        _mm_storel_epi64(reinterpret_cast<__m128i*>(top + pitch), _mm_unpackhi_epi64(out, out));
    }
    return uint32_t(_mm_movemask_ps(_mm_castsi128_ps(pass)));
}

template <bool kAlpha, FastDepth D, FastBlend B>
void fastOutput(const OutputContext& c, const PixelBatch& b, const SampleBatch& samples) {
    uint32_t lanes = b.coverage & samples.coverage[0];
    if constexpr (D != FastDepth::None) {
        for (unsigned q = 0; q < kBatchQuads; ++q) {
            const uint32_t quad = lanes >> (4 * q) & 0xF;
            if (quad == 0) continue;
            if (quad == 0xF || (uint32_t(b.x[4 * q]) + 1 < c.depthWidth && uint32_t(b.y[4 * q]) + 1 < c.depthHeight)) {
                // A quad inside the surface: its two rows of two pixels at once.
                uint8_t* top = c.depth + size_t(b.y[4 * q]) * c.depthPitch + size_t(b.x[4 * q]) * 4;
                const uint32_t pass = depthQuad<D>(top, c.depthPitch, samples.depth[0] + 4 * q, quad);
                lanes &= ~((~pass & 0xFu) << (4 * q));
                continue;
            }
            for (unsigned k = 0; k < 4; ++k) {
                const unsigned i = 4 * q + k;
                if (!(quad >> k & 1)) continue;
                uint8_t* p = c.depth + size_t(b.y[i]) * c.depthPitch + size_t(b.x[i]) * 4;
                const uint32_t stored = loadPixel(p, 4);
                const uint32_t z = quantizeDepth(samples.depth[0][i], 0xFFFFFFu);
                if (!compare<depthFunc<D>()>(z, stored >> 8)) {
                    lanes &= ~(1u << i);
                } else if constexpr (depthWrites<D>()) {
                    storePixel(p, 4, (stored & 0xFFu) | z << 8);
                }
            }
        }
    }
    if (lanes == 0) return;
    // Quads are 2x2 at even coordinates: a quad's two rows are 8 bytes each.
    alignas(64) uint32_t dst[N] = {}, out[N];
    if constexpr (B != FastBlend::Off) {
        for (unsigned q = 0; q < kBatchQuads; ++q) {
            const uint32_t quad = lanes >> (4 * q) & 0xF;
            const uint8_t* top = c.color + size_t(b.y[4 * q]) * c.colorPitch + size_t(b.x[4 * q]) * 4;
            if (quad == 0xF) {
                std::memcpy(&dst[4 * q], top, 8);
                std::memcpy(&dst[4 * q + 2], top + c.colorPitch, 8);
                continue;
            }
            for (unsigned k = 0; k < 4; ++k) {
                if (quad >> k & 1) dst[4 * q + k] = loadPixel(top + (k >> 1) * c.colorPitch + (k & 1) * 4, 4);
            }
        }
    }
    shadeLanes<kAlpha, B>(b, dst, out);
    for (unsigned q = 0; q < kBatchQuads; ++q) {
        const uint32_t quad = lanes >> (4 * q) & 0xF;
        if (quad == 0) continue;
        uint8_t* top = c.color + size_t(b.y[4 * q]) * c.colorPitch + size_t(b.x[4 * q]) * 4;
        if (quad == 0xF) {
            std::memcpy(top, &out[4 * q], 8);
            std::memcpy(top + c.colorPitch, &out[4 * q + 2], 8);
            continue;
        }
        for (unsigned k = 0; k < 4; ++k) {
            if (quad >> k & 1) storePixel(top + (k >> 1) * c.colorPitch + (k & 1) * 4, 4, out[4 * q + k]);
        }
    }
}

template <bool kAlpha, FastDepth D>
OutputKernel byBlend(FastBlend blend) {
    switch (blend) {
        case FastBlend::Off: return &fastOutput<kAlpha, D, FastBlend::Off>;
        case FastBlend::SrcAlphaInvSrcAlpha: return &fastOutput<kAlpha, D, FastBlend::SrcAlphaInvSrcAlpha>;
        case FastBlend::SrcAlphaOne: return &fastOutput<kAlpha, D, FastBlend::SrcAlphaOne>;
        case FastBlend::OneOne: return &fastOutput<kAlpha, D, FastBlend::OneOne>;
    }
    return nullptr;
}

template <bool kAlpha>
OutputKernel byDepth(FastDepth depth, FastBlend blend) {
    switch (depth) {
        case FastDepth::None: return byBlend<kAlpha, FastDepth::None>(blend);
        case FastDepth::Less: return byBlend<kAlpha, FastDepth::Less>(blend);
        case FastDepth::LessEqual: return byBlend<kAlpha, FastDepth::LessEqual>(blend);
        case FastDepth::LessNoWrite: return byBlend<kAlpha, FastDepth::LessNoWrite>(blend);
        case FastDepth::LessEqualNoWrite: return byBlend<kAlpha, FastDepth::LessEqualNoWrite>(blend);
    }
    return nullptr;
}

}  // namespace

OutputKernel fastOutputKernel(const OutputContext& c) {
    const OutputState& st = *c.state;
    bool hasAlpha = false;
    if (c.samples != 1 || st.alphaTest || c.stencil || c.colorWriteBits != c.colorPixelBits ||
        !format::isArgb8888(*c.colorFormat, hasAlpha)) {
        return nullptr;
    }
    for (const float scale : c.ditherScale) {
        if (scale != 0.0f) return nullptr;
    }

    FastDepth depth = FastDepth::None;
    if (c.depthTest) {
        if (c.fields.bytes != 4 || c.fields.depthShift != 8 || c.fields.depthBits != 24) return nullptr;
        if (st.depthFunc == CompareFunc::Less) {
            depth = c.depthWrite ? FastDepth::Less : FastDepth::LessNoWrite;
        } else if (st.depthFunc == CompareFunc::LessEqual) {
            depth = c.depthWrite ? FastDepth::LessEqual : FastDepth::LessEqualNoWrite;
        } else {
            return nullptr;
        }
    }

    FastBlend blend = FastBlend::Off;
    if (st.blend) {
        if (st.blendOp != BlendOp::Add) return nullptr;
        if (st.srcBlend == BlendFactor::SrcAlpha && st.destBlend == BlendFactor::InvSrcAlpha) {
            blend = FastBlend::SrcAlphaInvSrcAlpha;
        } else if (st.srcBlend == BlendFactor::SrcAlpha && st.destBlend == BlendFactor::One) {
            blend = FastBlend::SrcAlphaOne;
        } else if (st.srcBlend == BlendFactor::One && st.destBlend == BlendFactor::One) {
            blend = FastBlend::OneOne;
        } else {
            return nullptr;
        }
    }
    return hasAlpha ? byDepth<true>(depth, blend) : byDepth<false>(depth, blend);
}

}  // namespace d3d8cpu::pipeline::output
