// The D3DTEXTUREOP kernels. Formulas from the DirectX 8 documentation
// (D3DTEXTUREOP); Arg1 / Arg2 / Arg0 are the stage's arguments.
#include "pipeline/pixel/texture_combiner.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace d3d8cpu::pipeline {

namespace {

inline float sat(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// One kernel per operation: `Formula` maps (a0, a1, a2, factor) to the
// result, then the stage clamps it (a separate pass: the clamp's selects kept
// the compiler from vectorising the formula).
// One kernel per operation: `Formula` maps (a0, a1, a2, factor) to the
// result four lanes at a time (GCC vector arithmetic: the same IEEE
// operations in the same order as on scalars, so the same bits), then the
// stage clamps it.
template <class Formula>
void kernel(const LaneArray* a0, const LaneArray* a1, const LaneArray* a2, const float* factor, LaneArray* out,
            unsigned channels) {
    static const float kNoFactor[kBatchPixels] = {};
    const float* f = factor ? factor : kNoFactor;
    for (unsigned c = 0; c < channels; ++c) {
#if defined(__SSE2__)
        // The clamp as MAXPS then MINPS: NaN reads 0, as in sat.
        for (unsigned i = 0; i < kBatchPixels; i += 4) {
            const __m128 r = Formula::apply(_mm_loadu_ps(a0[c] + i), _mm_loadu_ps(a1[c] + i), _mm_loadu_ps(a2[c] + i),
                                            _mm_loadu_ps(f + i));
            _mm_storeu_ps(out[c] + i, _mm_min_ps(_mm_max_ps(r, _mm_setzero_ps()), _mm_set1_ps(1.0f)));
        }
#else
        for (unsigned i = 0; i < kBatchPixels; ++i) out[c][i] = sat(Formula::apply(a0[c][i], a1[c][i], a2[c][i], f[i]));
#endif
    }
}

#define D3D8CPU_OP(Name, expression)                                   \
    struct Name {                                                      \
        template <class T>                                             \
        static T apply(T a0, T a1, T a2, T f) {                        \
            (void)a0, (void)a1, (void)a2, (void)f;                     \
            return expression;                                         \
        }                                                              \
    }

D3D8CPU_OP(SelectArg1, a1);
D3D8CPU_OP(SelectArg2, a2);
D3D8CPU_OP(Modulate, a1 * a2);
D3D8CPU_OP(Modulate2x, a1 * a2 * 2.0f);
D3D8CPU_OP(Modulate4x, a1 * a2 * 4.0f);
D3D8CPU_OP(Add, a1 + a2);
D3D8CPU_OP(AddSigned, a1 + a2 - 0.5f);
D3D8CPU_OP(AddSigned2x, (a1 + a2 - 0.5f) * 2.0f);
D3D8CPU_OP(Subtract, a1 - a2);
D3D8CPU_OP(AddSmooth, a1 + a2 - a1 * a2);                  // Arg1 + Arg2 (1 - Arg1)
D3D8CPU_OP(BlendAlpha, a1 * f + a2 * (1.0f - f));          // the BLEND*ALPHA family
D3D8CPU_OP(BlendAlphaPm, a1 + a2 * (1.0f - f));            // BLENDTEXTUREALPHAPM
D3D8CPU_OP(ModulateAlphaAddColor, a1 + f * a2);            // Arg1.rgb + Arg1.a Arg2.rgb
D3D8CPU_OP(ModulateColorAddAlpha, a1 * a2 + f);            // Arg1.rgb Arg2.rgb + Arg1.a
D3D8CPU_OP(ModulateInvAlphaAddColor, (1.0f - f) * a2 + a1);  // (1 - Arg1.a) Arg2.rgb + Arg1.rgb
D3D8CPU_OP(ModulateInvColorAddAlpha, (1.0f - a1) * a2 + f);  // (1 - Arg1.rgb) Arg2.rgb + Arg1.a
D3D8CPU_OP(MultiplyAdd, a0 + a1 * a2);
D3D8CPU_OP(Lerp, a0 * a1 + (1.0f - a0) * a2);

#undef D3D8CPU_OP

}  // namespace

OpFn opKernel(TextureOp op) {
    switch (op) {
    case TextureOp::SelectArg1: return kernel<SelectArg1>;
    case TextureOp::SelectArg2: return kernel<SelectArg2>;
    case TextureOp::Modulate: return kernel<Modulate>;
    case TextureOp::Modulate2x: return kernel<Modulate2x>;
    case TextureOp::Modulate4x: return kernel<Modulate4x>;
    case TextureOp::Add: return kernel<Add>;
    case TextureOp::AddSigned: return kernel<AddSigned>;
    case TextureOp::AddSigned2x: return kernel<AddSigned2x>;
    case TextureOp::Subtract: return kernel<Subtract>;
    case TextureOp::AddSmooth: return kernel<AddSmooth>;
    case TextureOp::BlendDiffuseAlpha:
    case TextureOp::BlendTextureAlpha:
    case TextureOp::BlendFactorAlpha:
    case TextureOp::BlendCurrentAlpha: return kernel<BlendAlpha>;
    case TextureOp::BlendTextureAlphaPm: return kernel<BlendAlphaPm>;
    // PREMODULATE: this stage passes Arg1 on; the next stage's texture is
    // modulated by this stage's texture (pixel_shading.cpp).
    case TextureOp::PreModulate: return kernel<SelectArg1>;
    case TextureOp::ModulateAlphaAddColor: return kernel<ModulateAlphaAddColor>;
    case TextureOp::ModulateColorAddAlpha: return kernel<ModulateColorAddAlpha>;
    case TextureOp::ModulateInvAlphaAddColor: return kernel<ModulateInvAlphaAddColor>;
    case TextureOp::ModulateInvColorAddAlpha: return kernel<ModulateInvColorAddAlpha>;
    case TextureOp::MultiplyAdd: return kernel<MultiplyAdd>;
    case TextureOp::Lerp: return kernel<Lerp>;
    default: return nullptr;
    }
}

OpFactor opFactor(TextureOp op) {
    switch (op) {
    case TextureOp::BlendDiffuseAlpha: return OpFactor::DiffuseAlpha;
    case TextureOp::BlendTextureAlpha:
    case TextureOp::BlendTextureAlphaPm: return OpFactor::TextureAlpha;
    case TextureOp::BlendFactorAlpha: return OpFactor::FactorAlpha;
    case TextureOp::BlendCurrentAlpha: return OpFactor::CurrentAlpha;
    case TextureOp::ModulateAlphaAddColor:
    case TextureOp::ModulateColorAddAlpha:
    case TextureOp::ModulateInvAlphaAddColor:
    case TextureOp::ModulateInvColorAddAlpha: return OpFactor::Arg1Alpha;
    default: return OpFactor::None;
    }
}

unsigned opArguments(TextureOp op) {
    switch (op) {
    case TextureOp::Disable:
    case TextureOp::BumpEnvMap:
    case TextureOp::BumpEnvMapLuminance: return 0;
    case TextureOp::SelectArg1:
    case TextureOp::PreModulate: return 2;
    case TextureOp::SelectArg2: return 4;
    case TextureOp::MultiplyAdd:
    case TextureOp::Lerp: return 7;
    default: return 6;
    }
}

void dotProduct3(const LaneArray* a1, const LaneArray* a2, float* out) {
    for (unsigned i = 0; i < kBatchPixels; ++i) {
        const float dot = (a1[0][i] - 0.5f) * (a2[0][i] - 0.5f) + (a1[1][i] - 0.5f) * (a2[1][i] - 0.5f) +
                          (a1[2][i] - 0.5f) * (a2[2][i] - 0.5f);
        out[i] = sat(4.0f * dot);
    }
}

void applyArgModifiers(const LaneArray* in, bool alphaReplicate, bool complement, LaneArray* out) {
    for (unsigned c = 0; c < 4; ++c) {
        const float* src = alphaReplicate ? in[3] : in[c];
        for (unsigned i = 0; i < kBatchPixels; ++i) out[c][i] = complement ? 1.0f - src[i] : src[i];
    }
}

}  // namespace d3d8cpu::pipeline
