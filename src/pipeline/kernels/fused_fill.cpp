// Choosing the fused colour fill for a draw (the state key), and preparing
// each triangle's plain kernel data: edges that cross the tile, the diffuse
// planes, the kernel for its interpolation mode.
#include "pipeline/kernels/fused_fill.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "pipeline/output/output_stage.h"
#include "pipeline/raster/coverage_small_triangle.h"
#include "pipeline/pixel/texture_sampler.h"

namespace d3d8cpu::pipeline::kernels {
namespace {

bool isDiffuseOrCurrent(const StageArg& arg) {
    return (arg.source == ArgSource::Diffuse || arg.source == ArgSource::Current) && !arg.complement &&
           !arg.alphaReplicate;
}

// SELECTARG1 / SELECTARG2 of DIFFUSE or CURRENT: the stage passes on the
// (saturated) diffuse value, since CURRENT starts as diffuse.
bool selectsDiffuse(TextureOp op, const StageArg (&args)[3]) {
    if (op == TextureOp::SelectArg1) return isDiffuseOrCurrent(args[1]);
    if (op == TextureOp::SelectArg2) return isDiffuseOrCurrent(args[2]);
    return false;
}

// Whether the cascade's result is the saturated diffuse colour and alpha
// (saturation is what the output stage applies anyway), with no specular
// add and no fog.
bool shadesDiffuse(const PixelState& pixel) {
    if (pixel.specularEnable || pixel.fog.mode != FogBlendMode::None) return false;
    for (const TextureStage& stage : pixel.stages) {
        if (stage.colorOp == TextureOp::Disable) break;
        if (stage.resultToTemp || !selectsDiffuse(stage.colorOp, stage.colorArg)) return false;
        // ALPHAOP DISABLE keeps the current alpha, which is the diffuse alpha.
        if (stage.alphaOp != TextureOp::Disable && !selectsDiffuse(stage.alphaOp, stage.alphaArg)) return false;
    }
    return true;
}

bool blendKey(const OutputState& st, FusedBlend& blend) {
    blend = FusedBlend::Off;
    if (!st.blend) return true;
    if (st.blendOp != BlendOp::Add) return false;
    if (st.srcBlend == BlendFactor::SrcAlpha && st.destBlend == BlendFactor::InvSrcAlpha) {
        blend = FusedBlend::SrcAlphaInvSrcAlpha;
    } else if (st.srcBlend == BlendFactor::SrcAlpha && st.destBlend == BlendFactor::One) {
        blend = FusedBlend::SrcAlphaOne;
    } else if (st.srcBlend == BlendFactor::One && st.destBlend == BlendFactor::One) {
        blend = FusedBlend::OneOne;
    } else {
        return false;
    }
    return true;
}

// No test, or LESS / LESSEQUAL on a 24-bit depth in bits 31:8 (the output
// fast path's depth keys); the w-buffer's per-pixel divide is not fused.
bool depthKey(const output::OutputContext& c, const RasterState& raster, FusedDepth& depth) {
    depth = FusedDepth::None;
    if (!c.depthTest) return true;
    if (raster.wDepth || c.fields.bytes != 4 || c.fields.depthShift != 8 || c.fields.depthBits != 24) return false;
    const CompareFunc func = c.state->depthFunc;
    if (func == CompareFunc::Less) {
        depth = c.depthWrite ? FusedDepth::Less : FusedDepth::LessNoWrite;
    } else if (func == CompareFunc::LessEqual) {
        depth = c.depthWrite ? FusedDepth::LessEqual : FusedDepth::LessEqualNoWrite;
    } else {
        return false;
    }
    return true;
}

uint16_t diffuseTarget(unsigned channel) {
    return static_cast<uint16_t>((offsetof(PixelBatch, diffuse) + channel * sizeof(float) * kBatchPixels) /
                                 sizeof(float));
}

FusedKernelPair kernelsFor(FusedIsa isa, const FusedKey& key) {
    switch (isa) {
        case FusedIsa::Avx512: return fusedKernelsAvx512(key);
        case FusedIsa::Avx2: return fusedKernelsAvx2(key);
        case FusedIsa::Sse2: break;
    }
    return fusedKernelsSse2(key);
}

bool isDiffuseArg(const StageArg& arg) { return isDiffuseOrCurrent(arg); }

bool isTextureArg(const StageArg& arg) {
    return arg.source == ArgSource::Texture && !arg.complement && !arg.alphaReplicate;
}

// MODULATE of TEXTURE and DIFFUSE (CURRENT is diffuse at stage 0), in
// either order.
bool modulatesTextureByDiffuse(TextureOp op, const StageArg (&args)[3]) {
    return op == TextureOp::Modulate && ((isTextureArg(args[1]) && isDiffuseArg(args[2])) ||
                                         (isDiffuseArg(args[1]) && isTextureArg(args[2])));
}

// Stage 0 MODULATE(TEXTURE, DIFFUSE) with alpha MODULATE(TEXTURE, DIFFUSE),
// SELECTARG of TEXTURE or of DIFFUSE, or DISABLE. Sets which alphas the
// alpha is the product of.
bool modulatesStage0(const TextureStage& s, FusedTexture& texture) {
    if (s.resultToTemp || !modulatesTextureByDiffuse(s.colorOp, s.colorArg)) return false;
    const StageArg* selected = s.alphaOp == TextureOp::SelectArg1   ? &s.alphaArg[1]
                               : s.alphaOp == TextureOp::SelectArg2 ? &s.alphaArg[2]
                                                                    : nullptr;
    if (modulatesTextureByDiffuse(s.alphaOp, s.alphaArg)) {
        texture.textureAlpha = texture.diffuseAlpha = true;
    } else if (s.alphaOp == TextureOp::Disable || (selected && isDiffuseArg(*selected))) {
        texture.textureAlpha = false;
        texture.diffuseAlpha = true;
    } else if (selected && isTextureArg(*selected)) {
        texture.textureAlpha = true;
        texture.diffuseAlpha = false;
    } else {
        return false;
    }
    return true;
}

// modulatesStage0, stage 1 DISABLE, no specular add, no fog.
bool modulatesTexture(const PixelState& pixel, FusedTexture& texture) {
    return !pixel.specularEnable && pixel.fog.mode == FogBlendMode::None &&
           pixel.stages[1].colorOp == TextureOp::Disable && modulatesStage0(pixel.stages[0], texture);
}

// The most and least detailed levels a stage samples, as makeSamplerBinding
// sets them (without building a whole binding: its level table is zeroed).
struct LevelRange {
    uint32_t first, last;
};
LevelRange levelRange(const TextureStage& stage) {
    const uint32_t last = stage.texture->levelCount - 1;
    return {std::min(stage.sampler.maxMipLevel, last), last};
}

bool isPowerOfTwo(uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }

// The sampler states whose fast-sampler path is one level without a level
// of detail (MAG and MIN both point or both not, no mipmapping), both axes
// wrapped or both clamped; the level of a bound 2-D A8R8G8B8 / X8R8G8B8
// texture as the fast sampler reads it.
bool fusedSampler(const TextureStage& stage, FusedTexture& texture, FusedKey& key) {
    const SampledTexture* t = stage.texture.get();
    if (!t || t->type != TextureType::Texture2D || !t->format || !t->format->decodeFloat || t->levelCount == 0 ||
        stage.projectComponent >= 0) {
        return false;
    }
    const format::Format f = t->format->format;
    if (f != format::Format::A8R8G8B8 && f != format::Format::X8R8G8B8) return false;
    const SamplerState& st = stage.sampler;
    if (st.mipFilter != MipFilter::None || st.minFilter == TextureFilter::Anisotropic ||
        (st.magFilter == TextureFilter::Point) != (st.minFilter == TextureFilter::Point) ||
        st.addressU != st.addressV ||
        (st.addressU != AddressMode::Wrap && st.addressU != AddressMode::Clamp)) {
        return false;
    }
    const TextureLevel& level = t->level(0, levelRange(stage).first);
    key.clamp = st.addressU == AddressMode::Clamp;
    if (!key.clamp && (!isPowerOfTwo(level.width) || !isPowerOfTwo(level.height))) return false;
    key.filter = st.magFilter == TextureFilter::Point ? FusedFilter::Point : FusedFilter::Linear;
    texture.bits = level.bits();
    texture.pitch = level.pitch;
    texture.width = int32_t(level.width);
    texture.height = int32_t(level.height);
    texture.maskU = int32_t(level.width) - 1;
    texture.maskV = int32_t(level.height) - 1;
    texture.alphaOr = f == format::Format::X8R8G8B8 ? 0xFF : 0;
    return true;
}

uint16_t texCoordTarget(unsigned component, unsigned set = 0) {
    return static_cast<uint16_t>(
        (offsetof(PixelBatch, texCoord) + (set * 4 + component) * sizeof(float) * kBatchPixels) / sizeof(float));
}

uint16_t laneTarget(size_t offset, unsigned channel) {
    return static_cast<uint16_t>((offset + channel * sizeof(float) * kBatchPixels) / sizeof(float));
}

int32_t maskOf(uint32_t size) { return (size & (size - 1)) == 0 ? int32_t(size - 1) : -1; }

// A stage's texture as the quad kernels sample it, where the batch path
// takes the fast A8R8G8B8 / X8R8G8B8 sampler (chooseFastArgb8Sampler's
// conditions) and no projection.
bool quadSampler(const TextureStage& stage, FusedStageTexture& out) {
    const SampledTexture* t = stage.texture.get();
    if (!t || t->type != TextureType::Texture2D || !t->format || !t->format->decodeFloat || t->levelCount == 0 ||
        t->levelCount > FusedStageTexture::kMaxLevels || stage.projectComponent >= 0) {
        return false;
    }
    const format::Format f = t->format->format;
    if (f != format::Format::A8R8G8B8 && f != format::Format::X8R8G8B8) return false;
    const SamplerState& st = stage.sampler;
    if (st.minFilter == TextureFilter::Anisotropic || st.addressU != st.addressV ||
        (st.addressU != AddressMode::Wrap && st.addressU != AddressMode::Clamp)) {
        return false;
    }
    for (uint32_t i = 0; i < t->levelCount; ++i) {
        const TextureLevel& l = t->level(0, i);
        out.levels[i] = {l.bits(), l.pitch, int32_t(l.width), int32_t(l.height), maskOf(l.width), maskOf(l.height)};
    }
    const LevelRange range = levelRange(stage);
    out.firstLevel = range.first;
    out.lastLevel = range.last;
    out.width0 = float(t->level(0, 0).width);
    out.height0 = float(t->level(0, 0).height);
    out.lodBias = st.lodBias;
    out.magLinear = st.magFilter != TextureFilter::Point;
    out.minLinear = st.minFilter != TextureFilter::Point;
    out.needsLod = st.mipFilter != MipFilter::None || out.magLinear != out.minLinear;
    out.mipFilter = st.mipFilter == MipFilter::Linear ? 2 : st.mipFilter == MipFilter::Point ? 1 : 0;
    out.clamp = st.addressU == AddressMode::Clamp;
    out.opaque = f == format::Format::X8R8G8B8;
    return true;
}

bool isCurrentArg(const StageArg& arg) {
    return arg.source == ArgSource::Current && !arg.complement && !arg.alphaReplicate;
}

// What the quad kernels shade (FusedQuadShading): stage 0 as
// modulatesTexture without its limits on stage 1, specular and fog; stage 1
// MODULATE / MODULATE2X of TEXTURE and CURRENT with ALPHAOP DISABLE; fog
// from the vertices or none.
bool quadShading(const PixelState& pixel, FusedQuadShading& q, FusedTexture& alpha) {
    if (!modulatesStage0(pixel.stages[0], alpha) || !quadSampler(pixel.stages[0], q.stage[0])) return false;
    const TextureStage& s1 = pixel.stages[1];
    q.secondStage = s1.colorOp != TextureOp::Disable;
    if (q.secondStage) {
        const bool ops = s1.colorOp == TextureOp::Modulate || s1.colorOp == TextureOp::Modulate2x;
        const bool args = (isTextureArg(s1.colorArg[1]) && isCurrentArg(s1.colorArg[2])) ||
                          (isCurrentArg(s1.colorArg[1]) && isTextureArg(s1.colorArg[2]));
        if (!ops || !args || s1.alphaOp != TextureOp::Disable || s1.resultToTemp ||
            pixel.stages[2].colorOp != TextureOp::Disable || !quadSampler(s1, q.stage[1])) {
            return false;
        }
        q.modulate2x = s1.colorOp == TextureOp::Modulate2x;
    }
    if (pixel.fog.mode != FogBlendMode::None && pixel.fog.mode != FogBlendMode::Vertex) return false;
    q.specular = pixel.specularEnable;
    q.fog = pixel.fog.mode == FogBlendMode::Vertex;
    q.fogColor[0] = pixel.fog.color.r;
    q.fogColor[1] = pixel.fog.color.g;
    q.fogColor[2] = pixel.fog.color.b;
    return true;
}

// Set-up's coverage bits of p (PrimitiveSetup::smallCoverage) inside r, as
// FusedTriangle::coverage: rows of 8 bits from r's even corner.
uint64_t smallPixels(const raster::PrimitiveSetup& p, const PixelRect& r) {
    const raster::SmallCoverageRows c = raster::smallCoverageRows(p, r);
    return c.pixels >> (8 * ((r.top & ~1) - c.ay) + ((r.left & ~1) - c.ax));
}

}  // namespace

bool cpuSupports(FusedIsa isa) {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
    switch (isa) {
        case FusedIsa::Avx512: return avx512;
        case FusedIsa::Avx2: return avx2;
        case FusedIsa::Sse2: break;
    }
    return true;
}

std::optional<FusedFill> FusedFill::choose(const DrawCall& draw, const raster::DrawInterpolation& interpolation,
                                           bool reference) {
    if (reference || draw.pixel.genericKernels || draw.raster.samples != 1) return std::nullopt;
    // Built in place: the object holds the quad kernels' level tables (about
    // 1 KB), which a copy per draw would move again.
    std::optional<FusedFill> chosen;
    chosen.emplace();
    FusedFill& f = *chosen;
    const bool untextured = shadesDiffuse(draw.pixel);
    // Textured: the row kernels for one level without mipmapping, the quad
    // kernels (AVX2) for what they shade; both where both fit.
    bool rows = untextured ||
                (modulatesTexture(draw.pixel, f.m_target.texture) && fusedSampler(draw.pixel.stages[0], f.m_target.texture, f.m_key));
    bool quads = !untextured && cpuSupports(FusedIsa::Avx2) &&
                 quadShading(draw.pixel, f.m_quadShading, f.m_target.texture);
    if (!rows && !quads) return std::nullopt;
    const OutputState& st = draw.output;
    if (!st.color || st.color.samples != 1) return std::nullopt;
    const output::OutputContext c = output::makeOutputContext(st);
    bool hasAlpha = false;
    if (st.alphaTest || c.stencil || c.colorWriteBits != c.colorPixelBits || !format::isArgb8888(*c.colorFormat, hasAlpha)) {
        return std::nullopt;
    }
    for (const float scale : c.ditherScale) {
        if (scale != 0.0f) return std::nullopt;
    }
    if (!blendKey(st, f.m_key.blend) || !depthKey(c, draw.raster, f.m_key.depth)) return std::nullopt;
    // The textured row kernels have no depth test.
    if (!untextured && f.m_key.depth != FusedDepth::None) rows = false;

    const raster::InterpolationLayout& layout = interpolation.polygons;
    for (unsigned k = 0; k < layout.count; ++k) {
        const bool smooth = k < layout.smoothCount;
        const uint16_t target = layout.components[k].target;
        for (unsigned ch = 0; ch < 4; ++ch) {
            if (target == diffuseTarget(ch)) (smooth ? f.m_smoothPlane : f.m_flatPlane)[ch] = int16_t(k);
            if (ch < 3 && target == laneTarget(offsetof(PixelBatch, specular), ch)) {
                (smooth ? f.m_specularPlane : f.m_specularFlat)[ch] = int16_t(k);
            }
        }
        if (target == laneTarget(offsetof(PixelBatch, fog), 0)) (smooth ? f.m_fogPlane : f.m_fogFlat) = int16_t(k);
        for (unsigned uv = 0; uv < 2; ++uv) {
            if (smooth && target == texCoordTarget(uv)) f.m_uvPlane[uv] = int16_t(k);
            if (smooth && target == texCoordTarget(uv, 1)) f.m_uv1Plane[uv] = int16_t(k);
        }
    }
    if (!untextured) {
        // Texture coordinates always interpolate; a draw without them reads (0, 0).
        if (f.m_uvPlane[0] < 0 || f.m_uvPlane[1] < 0) return std::nullopt;
        if (quads && f.m_quadShading.secondStage && (f.m_uv1Plane[0] < 0 || f.m_uv1Plane[1] < 0)) quads = false;
        if (!rows && !quads) return std::nullopt;
        f.m_texture = draw.pixel.stages[0].texture;
        if (quads && f.m_quadShading.secondStage) f.m_texture1 = draw.pixel.stages[1].texture;
    }
    f.m_key.alpha = hasAlpha;
    f.m_target.color = c.color;
    f.m_target.pitch = c.colorPitch;
    f.m_target.depth = c.depth;
    f.m_target.depthPitch = c.depthPitch;
    f.m_offset = draw.raster.sampleOffsets[0];
    f.m_quadShading.alphaTarget = hasAlpha;
    f.m_quadShading.blend = f.m_key.blend;
    if (quads) {
        f.m_quadKernels = fusedQuadKernelsAvx2(f.m_key.depth);
        // A texture alpha nothing reads is sampled as opaque (alpha 255, not
        // filtered): stage 1's (ALPHAOP DISABLE), and stage 0's unless the
        // alpha is the texture's and the blend or an alpha target reads it.
        const bool alphaRead = f.m_target.texture.textureAlpha && (f.m_key.blend != FusedBlend::Off || hasAlpha);
        if (!alphaRead) f.m_quadShading.stage[0].opaque = true;
        f.m_quadShading.stage[1].opaque = true;
    }
    // Textured: the AVX2 build or nothing (see fused_fill_impl.h).
    f.m_isa = !untextured                       ? FusedIsa::Avx2
              : cpuSupports(FusedIsa::Avx512) ? FusedIsa::Avx512
              : cpuSupports(FusedIsa::Avx2)   ? FusedIsa::Avx2
                                              : FusedIsa::Sse2;
    if (rows && cpuSupports(f.m_isa)) f.m_kernels = kernelsFor(f.m_isa, f.m_key);
    if (!f.m_kernels.affine && !f.m_quadKernels.affine) return std::nullopt;
    if (f.m_kernels.affine && f.m_key.filter == FusedFilter::Linear) {
        const TextureStage& stage = draw.pixel.stages[0];
        f.prepareAlphaQuads(stage.texture->level(0, levelRange(stage).first));
    }
    f.assignSlots();
    f.m_carry = f.m_quadKernels.affine != nullptr && f.m_direct && f.m_quadShading.blend == FusedBlend::Off;
    return chosen;
}

void FusedFill::assignSlots() {
    const bool quads = m_quadKernels.affine != nullptr;
    auto attribute = [](int16_t k) { return uint16_t(raster::kFirstAttributePlane + k); };
    // Unread planes take the depth plane (always there).
    std::fill(std::begin(m_slots), std::end(m_slots), uint16_t(raster::kDepthPlane));
    m_direct = true;
    // A smooth plane, or a flat one (set-up writes {value, 0, 0}, what the
    // kernels read for it); neither: a constant, so the copy.
    auto assign = [&](unsigned slot, int16_t smooth, int16_t flat, bool& isSmooth) {
        isSmooth = smooth >= 0;
        if (smooth >= 0 || flat >= 0) {
            m_slots[slot] = attribute(smooth >= 0 ? smooth : flat);
        } else {
            m_direct = false;
        }
    };
    for (unsigned ch = 0; ch < 4; ++ch) assign(kSlotDiffuse + ch, m_smoothPlane[ch], m_flatPlane[ch], m_smooth[ch]);
    m_slots[kSlotRhw] = raster::kRhwPlane;
    m_slots[kSlotDepth] = raster::kDepthPlane;
    for (unsigned uv = 0; uv < 2; ++uv) {
        if (m_uvPlane[uv] >= 0) m_slots[kSlotU + uv] = attribute(m_uvPlane[uv]);
        if (quads && m_quadShading.secondStage) m_slots[kSlotU1 + uv] = attribute(m_uv1Plane[uv]);
    }
    for (unsigned ch = 0; quads && m_quadShading.specular && ch < 3; ++ch) {
        assign(kSlotSpecular + ch, m_specularPlane[ch], m_specularFlat[ch], m_specularSmooth[ch]);
    }
    if (quads && m_quadShading.fog) assign(kSlotFog, m_fogPlane, m_fogFlat, m_fogSmooth);
    if (!m_direct) {
        for (unsigned k = 0; k < kSlotCount; ++k) m_slots[k] = uint16_t(k);
    }
}

// The planes of an m_direct == false draw, slot by slot.
void FusedFill::copyPlanes(const raster::Plane* planes, bool quads, FusedPlane* out) const {
    const raster::Plane* attributes = planes + raster::kFirstAttributePlane;
    // Absent diffuse reads white, absent specular 0, absent fog 1
    // (fillBatchDefaults).
    auto plane = [&](int16_t smooth, int16_t flat, float absent) {
        if (smooth >= 0) return attributes[smooth];
        return FusedPlane{flat >= 0 ? attributes[flat].a : absent, 0.0f, 0.0f};
    };
    for (unsigned ch = 0; ch < 4; ++ch) out[kSlotDiffuse + ch] = plane(m_smoothPlane[ch], m_flatPlane[ch], 1.0f);
    out[kSlotRhw] = planes[raster::kRhwPlane];
    out[kSlotDepth] = planes[raster::kDepthPlane];
    for (unsigned uv = 0; uv < 2; ++uv) out[kSlotU + uv] = attributes[m_uvPlane[uv] >= 0 ? m_uvPlane[uv] : 0];
    if (!quads) return;
    // Only what the shading reads.
    for (unsigned uv = 0; m_quadShading.secondStage && uv < 2; ++uv) out[kSlotU1 + uv] = attributes[m_uv1Plane[uv]];
    for (unsigned ch = 0; m_quadShading.specular && ch < 3; ++ch) {
        out[kSlotSpecular + ch] = plane(m_specularPlane[ch], m_specularFlat[ch], 0.0f);
    }
    if (m_quadShading.fog) out[kSlotFog] = plane(m_fogPlane, m_fogFlat, 1.0f);
}

// A bilinear texture whose texels all have one colour (an alpha mask, say
// particles' white radial alpha): the colour channels' blend is that colour
// exactly, and a table gives each texel's four alphas at once, so one
// gather per eight pixels reads what four did. Up to 64x64 texels (a table
// of at most 65 rows of 128 entries); built once per frozen state.
void FusedFill::prepareAlphaQuads(const TextureLevel& level) {
    const FusedTexture& t = m_target.texture;
    if (t.width > 64 || t.height > 64) return;
    auto texel = [&](int32_t x, int32_t y) {
        uint32_t v;
        std::memcpy(&v, t.bits + size_t(y) * t.pitch + size_t(x) * 4, 4);
        return v;
    };
    const uint64_t version = level.memory->version();
    const uint32_t colour = texel(0, 0) & 0xFFFFFFu;
    for (int32_t y = 0; y < t.height; ++y) {
        for (int32_t x = 0; x < t.width; ++x) {
            if ((texel(x, y) & 0xFFFFFFu) != colour) return;
        }
    }
    auto alpha = [&](int32_t x, int32_t y) { return (texel(x, y) >> 24 | uint32_t(t.alphaOr)) & 0xFFu; };
    // Wrapped: entry (x, y) for texel (x, y). Clamped: entry (j, k) for
    // texel (j - 1, k - 1), j and k in [0, size]: clamp(i) and clamp(i + 1)
    // are the clamped neighbours for every i, below 0 and beyond the size too.
    const bool clamp = m_key.clamp;
    const int32_t columns = t.width + (clamp ? 1 : 0), rows = t.height + (clamp ? 1 : 0);
    int32_t shift = 0;
    while ((1 << shift) < columns) ++shift;
    std::shared_ptr<uint32_t[]> table(new uint32_t[size_t(rows) << shift]());
    for (int32_t k = 0; k < rows; ++k) {
        for (int32_t j = 0; j < columns; ++j) {
            int32_t x0 = j, x1 = (j + 1) & t.maskU, y0 = k, y1 = (k + 1) & t.maskV;
            if (clamp) {
                x0 = std::max(j - 1, 0);
                x1 = std::min(j, t.width - 1);
                y0 = std::max(k - 1, 0);
                y1 = std::min(k, t.height - 1);
            }
            table[(size_t(k) << shift) + size_t(j)] =
                alpha(x0, y0) | alpha(x1, y0) << 8 | alpha(x0, y1) << 16 | alpha(x1, y1) << 24;
        }
    }
    FusedKey key = m_key;
    key.filter = FusedFilter::LinearAlpha;
    const FusedKernelPair kernels = kernelsFor(m_isa, key);
    if (!kernels.affine) return;
    m_alphaKernels = kernels;
    m_alphaQuads = std::move(table);
    m_alphaMemory = level.memory.get();
    m_alphaVersion = version;
    m_target.texture.alphaQuads = m_alphaQuads.get();
    m_target.texture.alphaShift = shift;
    for (unsigned ch = 0; ch < 3; ++ch) {
        m_target.texture.colour[ch] = float((colour >> (16 - 8 * ch)) & 0xFFu) * (1.0f / 255.0f);
    }
}

bool FusedFill::useIsa(FusedIsa isa) {
    if (!cpuSupports(isa)) return false;
    if (!m_kernels.affine) return isa == FusedIsa::Avx2 && quads();
    const FusedKernelPair kernels = kernelsFor(isa, m_key);
    if (!kernels.affine) return false;
    m_isa = isa;
    m_kernels = kernels;
    if (m_alphaKernels.affine) {
        FusedKey key = m_key;
        key.filter = FusedFilter::LinearAlpha;
        m_alphaKernels = kernelsFor(isa, key);
    }
    return true;
}

bool FusedFill::triangle(const raster::PrimitiveSetup& p, const raster::Plane* planes, const PixelRect& r,
                         FusedQuadCarry* carry) const {
    const bool small = (r.right - r.left) * (r.bottom - r.top) < kMinPixels;
    const bool byRows = m_kernels.affine && !small;
    if (!byRows && !m_quadKernels.affine) return false;
    FusedTriangle t;
    t.edgeCount = 0;
    t.coverage = 0;
    // Entries past edgeCount read as inside everywhere (the quad kernels
    // step three edges without a branch on the count; the row kernels read
    // edgeCount).
    if (!byRows) {
        for (unsigned k = 0; k < 3; ++k) {
            t.edgeC[k] = 0;
            t.edgeDx[k] = t.edgeDy[k] = 0;
        }
    }
    if (!byRows && p.smallCoverage != 0) {
        // Set-up's coverage bits (rectangles of such bounds never take the
        // row kernels): the edges are not evaluated again.
        t.coverage = smallPixels(p, r);
        if (t.coverage == 0) return true;
    }
    const int64_t width1 = r.right - 1 - r.left, height1 = r.bottom - 1 - r.top;
    for (const raster::EdgeFunction& e : p.edges) {
        if (t.coverage != 0) break;
        // pixelConstant: the floor of the division by kSubPixelScale (256) is
        // the arithmetic shift.
        static_assert(raster::kSubPixelScale == 256);
        const int64_t c = (e.c + int64_t(e.dx) * m_offset.y - int64_t(e.dy) * m_offset.x) >> 8;
        // A linear function is extreme at the rectangle's corners: the value
        // at the top left plus the negative (lo) or positive (hi) parts of
        // the steps across the rectangle.
        const int64_t corner = c + int64_t(e.dx) * r.top - int64_t(e.dy) * r.left;
        const int64_t across = -int64_t(e.dy) * width1, down = int64_t(e.dx) * height1;
        const int64_t lo = corner + std::min<int64_t>(across, 0) + std::min<int64_t>(down, 0);
        const int64_t hi = corner + std::max<int64_t>(across, 0) + std::max<int64_t>(down, 0);
        if (lo >= 0) continue;
        if (hi < 0) return true;
        if (!byRows) {
            // The quad kernels step edge values in 32 bits over their box,
            // which reaches at most 1 column left of the rectangle, 3 right,
            // 1 row up and 1 down (an edge that crosses a tile inside the
            // guard band always fits). A bound, not the exact box: a piece
            // refused here goes to the batch path, which gives the same bits.
            const int64_t margin = 3 * int64_t(std::abs(e.dy)) + int64_t(std::abs(e.dx));
            if (lo - margin < std::numeric_limits<int32_t>::min() || hi + margin > std::numeric_limits<int32_t>::max()) {
                // The batch path draws it: the carried pixels first.
                if (carry != nullptr) finish(*carry);
                return false;
            }
        }
        t.edgeC[t.edgeCount] = c;
        t.edgeDx[t.edgeCount] = e.dx;
        t.edgeDy[t.edgeCount] = e.dy;
        ++t.edgeCount;
    }
    t.top = r.top;
    t.bottom = r.bottom;
    t.x0 = p.x0;
    t.y0 = p.y0;
    FusedPlane copy[kSlotCount];
    if (m_direct) {
        t.planes = planes;
    } else {
        copyPlanes(planes, !byRows, copy);
        t.planes = copy;
    }
    t.slots = m_slots;
    std::memcpy(t.smooth, m_smooth, sizeof t.smooth);
    if (!byRows) {
        std::memcpy(t.specularSmooth, m_specularSmooth, sizeof t.specularSmooth);
        t.fogSmooth = m_fogSmooth;
        t.quads = &m_quadShading;
        t.left = r.left;
        t.right = r.right;
        // Pixels carried from another draw's pieces are written first.
        if (carry != nullptr && carry->queue.count != 0 && (!m_carry || carry->target != &m_target)) finish(*carry);
        (p.perspective ? m_quadKernels.perspective : m_quadKernels.affine)(m_target, t, m_carry ? carry : nullptr);
        return true;
    }
    if (carry != nullptr) finish(*carry);
    const FusedKernelPair& kernels =
        m_alphaKernels.affine && m_alphaMemory->version() == m_alphaVersion ? m_alphaKernels : m_kernels;
    const FusedTriangleFn kernel = p.perspective ? kernels.perspective : kernels.affine;
    for (int32_t left = r.left; left < r.right; left += kFusedMaxColumns) {
        t.left = left;
        t.right = std::min(r.right, left + kFusedMaxColumns);
        kernel(m_target, t);
    }
    return true;
}

}  // namespace d3d8cpu::pipeline::kernels
