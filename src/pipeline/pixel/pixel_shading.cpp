// The texture-stage cascade of one batch. Rules from the DirectX 8
// documentation (D3DTEXTUREOP, D3DTA) and reference §1.4.13: CURRENT starts as
// the diffuse colour and TEMP as 0; COLOROP DISABLE ends the cascade (stage 0
// DISABLE passes diffuse); ALPHAOP DISABLE keeps the current alpha; a bump
// stage writes no colour and perturbs the next stage's coordinates; each
// stage writes CURRENT or (RESULTARG TEMP) TEMP; specular is added after the
// last stage when enabled; then fog.
#include "pipeline/pixel/pixel_shading.h"

#include <emmintrin.h>

#include <cstring>
#include <new>

namespace d3d8cpu::pipeline {

namespace {

bool readsTexture(const StageArg* args, unsigned mask) {
    for (unsigned i = 0; i < 3; ++i)
        if ((mask >> i & 1) && args[i].source == ArgSource::Texture) return true;
    return false;
}

// What D3DTA_TEXTURE reads on a stage without a texture: opaque black.
struct NoTexture {
    alignas(64) LaneArray value[4];
    NoTexture() {
        for (unsigned c = 0; c < 4; ++c)
            for (unsigned i = 0; i < kBatchPixels; ++i) value[c][i] = c == 3 ? 1.0f : 0.0f;
    }
};
const NoTexture kNoTexture;

void copyRegister(const LaneArray* from, LaneArray* to) { std::memcpy(to, from, sizeof(LaneArray) * 4); }

}  // namespace

PixelShading::PixelShading(const PixelState& state) : m_state(state) {
    const format::Rgba& tf = state.textureFactor;
    const float factor[4] = {tf.r, tf.g, tf.b, tf.a};
    for (unsigned c = 0; c < 4; ++c)
        for (unsigned i = 0; i < kBatchPixels; ++i) m_textureFactor[c][i] = factor[c];
    m_fog = chooseFog(state.fog.mode);

    for (unsigned s = 0; s < kMaxTextureStages; ++s) {
        const TextureStage& stage = state.stages[s];
        if (stage.colorOp == TextureOp::Disable) break;
        StagePlan& p = *new (&m_plans[s].plan) StagePlan;
        p.colorOp = stage.colorOp;
        p.alphaOp = stage.alphaOp;
        p.bump = stage.colorOp == TextureOp::BumpEnvMap || stage.colorOp == TextureOp::BumpEnvMapLuminance;
        p.bumpLuminance = stage.colorOp == TextureOp::BumpEnvMapLuminance;
        std::memcpy(p.bumpMatrix, stage.bumpMatrix, sizeof p.bumpMatrix);
        p.luminanceScale = stage.luminanceScale;
        p.luminanceOffset = stage.luminanceOffset;
        for (unsigned a = 0; a < 3; ++a) {
            p.colorArg[a] = stage.colorArg[a];
            p.alphaArg[a] = stage.alphaArg[a];
        }
        if (!p.bump) {
            p.colorFn = opKernel(stage.colorOp);
            p.alphaFn = opKernel(stage.alphaOp);
            p.colorFactor = opFactor(stage.colorOp);
            p.alphaFactor = opFactor(stage.alphaOp);
            p.colorArgs = opArguments(stage.colorOp);
            p.alphaArgs = opArguments(stage.alphaOp);
        }
        p.toTemp = stage.resultToTemp;
        const bool textureRead = p.bump || stage.colorOp == TextureOp::PreModulate ||
                                 readsTexture(p.colorArg, p.colorArgs) || readsTexture(p.alphaArg, p.alphaArgs) ||
                                 p.colorFactor == OpFactor::TextureAlpha || p.alphaFactor == OpFactor::TextureAlpha;
        const bool bound = stage.texture && stage.texture->type != TextureType::None &&
                           stage.texture->format && stage.texture->format->decodeFloat &&
                           stage.texture->levelCount > 0;
        // The next stage of a PREMODULATE or bump stage samples too.
        const bool sampledForPrevious =
            s > 0 && (m_plans[s - 1].plan.bump || m_plans[s - 1].plan.colorOp == TextureOp::PreModulate);
        p.samples = bound && (textureRead || sampledForPrevious);
        if (p.samples) {
            p.binding = makeSamplerBinding(stage);
            p.sampler = state.genericKernels ? sampleGeneric : chooseSampler(p.binding);
            p.projectComponent = stage.projectComponent;
        }
        m_stageCount = s + 1;
        auto readsTemp = [](const StageArg* args, unsigned mask) {
            for (unsigned i = 0; i < 3; ++i)
                if ((mask >> i & 1) && args[i].source == ArgSource::Temp) return true;
            return false;
        };
        m_usesTemp = m_usesTemp || p.toTemp || readsTemp(p.colorArg, p.colorArgs) || readsTemp(p.alphaArg, p.alphaArgs);
        m_usesPreModulate = m_usesPreModulate || p.colorOp == TextureOp::PreModulate;
    }
}

void PixelShading::shade(PixelBatch& batch) const {
    // CURRENT is a pointer: diffuse at first, then the last stage's result
    // (two result registers in turn), so no stage copies it.
    alignas(64) LaneArray results[2][4];
    const LaneArray* current = batch.diffuse;
    unsigned nextResult = 0;
    alignas(64) LaneArray temp[4];
    alignas(64) LaneArray texture[4];
    alignas(64) LaneArray previousTexture[4];
    alignas(64) LaneArray scratch[6][4];
    alignas(64) LaneArray coords[3];
    alignas(64) float du[kBatchPixels], dv[kBatchPixels], luminance[kBatchPixels];
    // TEMP starts at 0 (reference §1.4.13); cleared only for draws that use it.
    if (m_usesTemp) std::memset(temp, 0, sizeof temp);
    if (m_usesPreModulate) std::memset(previousTexture, 0, sizeof previousTexture);

    bool perturbPending = false, luminancePending = false, preModulatePending = false;
    for (unsigned s = 0; s < m_stageCount; ++s) {
        const StagePlan& p = m_plans[s].plan;
        const LaneArray* tex = kNoTexture.value;
        if (p.samples) {
            const LaneArray* stageCoords = batch.texCoord[s];
            if (p.projectComponent >= 0 || perturbPending) {
                std::memcpy(coords, batch.texCoord[s], sizeof coords);
                stageCoords = coords;
            }
            if (p.projectComponent >= 0) {
                const float* q = batch.texCoord[s][p.projectComponent];
                for (unsigned c = 0; c < 3; ++c)
                    for (unsigned i = 0; i < kBatchPixels; ++i) coords[c][i] = q[i] != 0.0f ? coords[c][i] / q[i] : 0.0f;
            }
            if (perturbPending) {
                for (unsigned i = 0; i < kBatchPixels; ++i) {
                    coords[0][i] += du[i];
                    coords[1][i] += dv[i];
                }
            }
            p.sampler(p.binding, stageCoords, texture);
            if (luminancePending)
                for (unsigned c = 0; c < 3; ++c)
                    for (unsigned i = 0; i < kBatchPixels; ++i) texture[c][i] *= luminance[i];
            if (preModulatePending)
                for (unsigned c = 0; c < 4; ++c)
                    for (unsigned i = 0; i < kBatchPixels; ++i) texture[c][i] *= previousTexture[c][i];
            tex = texture;
        }
        perturbPending = luminancePending = preModulatePending = false;

        if (p.bump) {
            // (du, dv) from the bump texture's first two channels through the
            // stage's 2x2 matrix; luminance from the third channel.
            const float* m = p.bumpMatrix;
            for (unsigned i = 0; i < kBatchPixels; ++i) {
                const float u = tex[0][i], v = tex[1][i];
                du[i] = m[0] * u + m[2] * v;
                dv[i] = m[1] * u + m[3] * v;
                const float l = tex[2][i] * p.luminanceScale + p.luminanceOffset;
                luminance[i] = l > 0.0f ? (l < 1.0f ? l : 1.0f) : 0.0f;
            }
            perturbPending = true;
            luminancePending = p.bumpLuminance;
            continue;
        }

        const LaneArray* regs[6] = {batch.diffuse, current, tex, m_textureFactor, batch.specular, temp};
        auto resolve = [&](const StageArg& arg, LaneArray* space) -> const LaneArray* {
            const LaneArray* base = regs[unsigned(arg.source)];
            if (!arg.complement && !arg.alphaReplicate) return base;
            applyArgModifiers(base, arg.alphaReplicate, arg.complement, space);
            return space;
        };
        auto factorOf = [&](OpFactor f, const LaneArray* arg1) -> const float* {
            switch (f) {
            case OpFactor::DiffuseAlpha: return batch.diffuse[3];
            case OpFactor::TextureAlpha: return tex[3];
            case OpFactor::FactorAlpha: return m_textureFactor[3];
            case OpFactor::CurrentAlpha: return current[3];
            case OpFactor::Arg1Alpha: return arg1[3];
            case OpFactor::None: break;
            }
            return nullptr;
        };

        LaneArray* result = results[nextResult];
        const LaneArray* c[3] = {current, current, current};
        for (unsigned a = 0; a < 3; ++a)
            if (p.colorArgs >> a & 1) c[a] = resolve(p.colorArg[a], scratch[a]);
        if (p.colorOp == TextureOp::DotProduct3) {
            // The dot product goes to every channel, alpha included.
            dotProduct3(c[1], c[2], result[0]);
            for (unsigned k = 1; k < 4; ++k) std::memcpy(result[k], result[0], sizeof(LaneArray));
        } else {
            p.colorFn(c[0], c[1], c[2], factorOf(p.colorFactor, c[1]), result, 3);
            if (p.alphaOp != TextureOp::DotProduct3 && !p.alphaFn) {
                // ALPHAOP DISABLE (or a bump operation, which has no alpha
                // meaning): the current alpha goes on.
                std::memcpy(result[3], current[3], sizeof(LaneArray));
            } else {
                const LaneArray* a[3] = {current, current, current};
                for (unsigned k = 0; k < 3; ++k)
                    if (p.alphaArgs >> k & 1) a[k] = resolve(p.alphaArg[k], scratch[3 + k]);
                if (p.alphaOp == TextureOp::DotProduct3)
                    dotProduct3(a[1], a[2], result[3]);
                else
                    p.alphaFn(a[0] + 3, a[1] + 3, a[2] + 3, factorOf(p.alphaFactor, a[1]), result + 3, 1);
            }
        }
        if (p.toTemp) {
            copyRegister(result, temp);
        } else {
            current = result;
            nextResult ^= 1;
        }
        if (p.colorOp == TextureOp::PreModulate) {
            copyRegister(tex, previousTexture);
            preModulatePending = true;
        }
    }

    copyRegister(current, batch.color);
    if (m_state.specularEnable) {
        // sum < 1 ? (sum > 0 ? sum : 0) : 1 as MINPS then MAXPS (NaN reads 1
        // in both); the compiler made slow blends of the selects.
        const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
        for (unsigned k = 0; k < 3; ++k)
            for (unsigned i = 0; i < kBatchPixels; i += 4) {
                const __m128 sum = _mm_add_ps(_mm_loadu_ps(batch.color[k] + i), _mm_loadu_ps(batch.specular[k] + i));
                _mm_storeu_ps(batch.color[k] + i, _mm_max_ps(_mm_min_ps(sum, one), zero));
            }
    }
    if (m_fog) m_fog(m_state.fog, batch.fog, batch.color);
}

}  // namespace d3d8cpu::pipeline
