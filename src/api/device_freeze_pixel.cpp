// Device::freezePixel: the texture stage states, render states and bound
// textures a draw's pixel shading reads, translated into pipeline::PixelState.
#include <algorithm>
#include <cstring>

#include "api/base_texture.h"
#include "api/device.h"
#include "api/frozen_state.h"
#include "api/sampled_texture_cache.h"
#include "format/argb8.h"
#include "pipeline/draw_call.h"

namespace d3d8cpu::api {

namespace {

using pipeline::AddressMode;
using pipeline::ArgSource;
using pipeline::FogBlendMode;
using pipeline::MipFilter;
using pipeline::StageArg;
using pipeline::TextureFilter;
using pipeline::TextureOp;

float floatOf(DWORD bits) {
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

TextureOp textureOpOf(DWORD op) {
    if (op < D3DTOP_DISABLE || op > D3DTOP_LERP) return TextureOp::Disable;
    return static_cast<TextureOp>(op - D3DTOP_DISABLE);
}

StageArg stageArgOf(DWORD arg) {
    StageArg result;
    const DWORD selector = arg & D3DTA_SELECTMASK;
    result.source = selector <= D3DTA_TEMP ? static_cast<ArgSource>(selector) : ArgSource::Current;
    result.complement = (arg & D3DTA_COMPLEMENT) != 0;
    result.alphaReplicate = (arg & D3DTA_ALPHAREPLICATE) != 0;
    return result;
}

TextureFilter filterOf(DWORD filter) {
    switch (filter) {
    case D3DTEXF_LINEAR:
    case D3DTEXF_FLATCUBIC:
    case D3DTEXF_GAUSSIANCUBIC:
        return TextureFilter::Linear;
    case D3DTEXF_ANISOTROPIC:
        return TextureFilter::Anisotropic;
    default:  // NONE and POINT
        return TextureFilter::Point;
    }
}

MipFilter mipFilterOf(DWORD filter) {
    if (filter == D3DTEXF_NONE) return MipFilter::None;
    if (filter == D3DTEXF_POINT) return MipFilter::Point;
    return MipFilter::Linear;
}

AddressMode addressOf(DWORD mode) {
    switch (mode) {
    case D3DTADDRESS_MIRROR: return AddressMode::Mirror;
    case D3DTADDRESS_CLAMP: return AddressMode::Clamp;
    case D3DTADDRESS_BORDER: return AddressMode::Border;
    case D3DTADDRESS_MIRRORONCE: return AddressMode::MirrorOnce;
    default: return AddressMode::Wrap;
    }
}

FogBlendMode tableFogOf(DWORD mode) {
    switch (mode) {
    case D3DFOG_EXP: return FogBlendMode::TableExp;
    case D3DFOG_EXP2: return FogBlendMode::TableExp2;
    case D3DFOG_LINEAR: return FogBlendMode::TableLinear;
    default: return FogBlendMode::None;
    }
}

bool isPaletteFormat(const format::FormatInfo& info) { return info.kind == format::FormatKind::Palette; }

// Whether an operation reads its stage's texture: through one of the
// arguments it uses, or implicitly (the BLENDTEXTUREALPHA family).
bool readsTexture(pipeline::TextureOp op, const pipeline::StageArg (&args)[3]) {
    using pipeline::TextureOp;
    auto isTexture = [&](int i) { return args[i].source == pipeline::ArgSource::Texture; };
    switch (op) {
    case TextureOp::Disable:
    case TextureOp::BumpEnvMap:
    case TextureOp::BumpEnvMapLuminance: return false;
    case TextureOp::SelectArg1: return isTexture(1);
    case TextureOp::SelectArg2: return isTexture(2);
    case TextureOp::BlendTextureAlpha:
    case TextureOp::BlendTextureAlphaPm: return true;
    case TextureOp::MultiplyAdd:
    case TextureOp::Lerp: return isTexture(0) || isTexture(1) || isTexture(2);
    default: return isTexture(1) || isTexture(2);
    }
}

// A stage whose operation needs a texture while none is bound passes the
// previous result through: untextured geometry drawn with the default stage
// states (MODULATE(TEXTURE, CURRENT), alpha SELECTARG1(TEXTURE)) shows its
// vertex colour and alpha (reference visual test_blend: a 0x40 diffuse alpha
// blends as 0x40; test_shademode, lighting_test: the diffuse colour).
void passThroughWithoutTexture(pipeline::TextureOp& op, pipeline::StageArg (&args)[3]) {
    if (!readsTexture(op, args)) return;
    op = pipeline::TextureOp::SelectArg1;
    args[1] = pipeline::StageArg{};  // D3DTA_CURRENT, no modifiers
}

}  // namespace

const FrozenPixel& Device::currentPixel() const {
    FrozenState& frozen = frozenState();
    if (frozen.changed & kFrozenPixel) {
        ++frozen.pixelGeneration;
        frozen.changed &= ~unsigned(kFrozenPixel);
    }
    // An entry of the current generation, if any, says how many stages come
    // before the cascade's end (the states decide that, not the textures).
    auto usable = [&](const FrozenPixel& e) {
        // A palette texture's palette is copied per draw: SetPaletteEntries changes no state group.
        return e.version != 0 && e.generation == frozen.pixelGeneration && !e.palette;
    };
    const FrozenPixel* known = usable(frozen.pixels[frozen.pixel]) ? &frozen.pixels[frozen.pixel] : nullptr;
    for (unsigned i = 0; i < FrozenState::kPixelEntries && !known; ++i)
        if (usable(frozen.pixels[i])) known = &frozen.pixels[i];

    // The entry whose textures are this draw's: bound, sampled view (a
    // re-created device copy is a new view) and LOD, stage by stage.
    int found = -1;
    if (known) {
        const unsigned stages = known->activeStages;
        std::array<const BaseTexture*, pipeline::kMaxTextureStages> bound{};
        std::array<const pipeline::SampledTexture*, pipeline::kMaxTextureStages> views{};
        std::array<DWORD, pipeline::kMaxTextureStages> lods{};
        for (unsigned s = 0; s < stages; ++s) {
            BaseTexture* texture = m_state.textures[s].get();
            bound[s] = texture;
            if (!texture) continue;
            texture->prepareForDraw();  // a MANAGED texture brings its device copy up to date first
            views[s] = m_sampledTextures->view(*texture).get();
            lods[s] = texture->lod();
        }
        auto matches = [&](const FrozenPixel& e) {
            for (unsigned s = 0; s < stages; ++s)
                if (e.bound[s] != bound[s] || e.views[s] != views[s] || e.lods[s] != lods[s]) return false;
            return true;
        };
        for (unsigned k = 0; k < FrozenState::kPixelEntries && found < 0; ++k) {
            const unsigned i = (frozen.pixel + k) % FrozenState::kPixelEntries;  // the last draw's first
            if (usable(frozen.pixels[i]) && matches(frozen.pixels[i])) found = int(i);
        }
    }
    if (found < 0) {
        found = int(frozen.nextPixel);
        frozen.nextPixel = (frozen.nextPixel + 1) % FrozenState::kPixelEntries;
        FrozenPixel& e = frozen.pixels[unsigned(found)];
        freezePixelState(e);
        e.generation = frozen.pixelGeneration;
        e.version = frozen.nextVersion();
    }
    frozen.pixel = unsigned(found);
    return frozen.pixels[frozen.pixel];
}

void Device::freezePixel(pipeline::DrawCall& draw) const {
    const FrozenPixel& f = currentPixel();

    if (draw.versions.pixel != f.version) {
        draw.pixel = f.pixel;
        draw.versions.pixel = f.version;
    } else {
        // The slot holds this version, but may have let go of its textures
        // (DrawQueue::finish); assigned only when not the same, so that no
        // reference count changes per draw.
        for (unsigned s = 0; s < f.activeStages; ++s) {
            std::shared_ptr<const pipeline::SampledTexture>& texture = draw.pixel.stages[s].texture;
            if (texture != f.pixel.stages[s].texture) texture = f.pixel.stages[s].texture;
        }
    }
}

// The texture stage states, render states and bound textures pixel shading
// reads, into f.pixel; f's record of the textures alongside.
void Device::freezePixelState(FrozenPixel& f) const {
    f.pixel = pipeline::PixelState{};
    f.bound.fill(nullptr);
    f.views.fill(nullptr);
    f.lods.fill(0);
    f.palette = false;
    f.activeStages = pipeline::kMaxTextureStages;
    pipeline::PixelState& pixel = f.pixel;
    const auto& rs = m_state.renderStates;

    pixel.textureFactor = format::rgbaFromArgb8(rs[D3DRS_TEXTUREFACTOR]);
    pixel.specularEnable = rs[D3DRS_SPECULARENABLE] != FALSE;
    pixel.genericKernels = m_creation.DeviceType == D3DDEVTYPE_REF;

    pixel.fog = {};
    if (rs[D3DRS_FOGENABLE] != FALSE) {
        // Table (pixel) fog wins over vertex fog; without it the vertex stage's
        // factor (computed, from specular alpha, or a shader's oFog) is blended.
        const FogBlendMode table = tableFogOf(rs[D3DRS_FOGTABLEMODE]);
        pixel.fog.mode = table != FogBlendMode::None ? table : FogBlendMode::Vertex;
        pixel.fog.start = floatOf(rs[D3DRS_FOGSTART]);
        pixel.fog.end = floatOf(rs[D3DRS_FOGEND]);
        pixel.fog.density = floatOf(rs[D3DRS_FOGDENSITY]);
        pixel.fog.color = format::rgbaFromArgb8(rs[D3DRS_FOGCOLOR]);
    }

    bool cascadeEnded = false;  // a COLOROP DISABLE ends the cascade: later stages sample nothing
    for (unsigned s = 0; s < pipeline::kMaxTextureStages; ++s) {
        const auto& tss = m_state.textureStageStates[s];
        pipeline::TextureStage& stage = pixel.stages[s];
        stage.colorOp = textureOpOf(tss[D3DTSS_COLOROP]);
        stage.alphaOp = textureOpOf(tss[D3DTSS_ALPHAOP]);
        stage.colorArg[0] = stageArgOf(tss[D3DTSS_COLORARG0]);
        stage.colorArg[1] = stageArgOf(tss[D3DTSS_COLORARG1]);
        stage.colorArg[2] = stageArgOf(tss[D3DTSS_COLORARG2]);
        stage.alphaArg[0] = stageArgOf(tss[D3DTSS_ALPHAARG0]);
        stage.alphaArg[1] = stageArgOf(tss[D3DTSS_ALPHAARG1]);
        stage.alphaArg[2] = stageArgOf(tss[D3DTSS_ALPHAARG2]);
        stage.resultToTemp = (tss[D3DTSS_RESULTARG] & D3DTA_SELECTMASK) == D3DTA_TEMP;

        stage.bumpMatrix[0] = floatOf(tss[D3DTSS_BUMPENVMAT00]);
        stage.bumpMatrix[1] = floatOf(tss[D3DTSS_BUMPENVMAT01]);
        stage.bumpMatrix[2] = floatOf(tss[D3DTSS_BUMPENVMAT10]);
        stage.bumpMatrix[3] = floatOf(tss[D3DTSS_BUMPENVMAT11]);
        stage.luminanceScale = floatOf(tss[D3DTSS_BUMPENVLSCALE]);
        stage.luminanceOffset = floatOf(tss[D3DTSS_BUMPENVLOFFSET]);

        const DWORD transformFlags = tss[D3DTSS_TEXTURETRANSFORMFLAGS];
        const DWORD count = transformFlags & 0xff;
        stage.projectComponent =
            (transformFlags & D3DTTFF_PROJECTED) && count >= 2 && count <= 4 ? int8_t(count - 1) : int8_t(-1);
        const DWORD set = tss[D3DTSS_TEXCOORDINDEX] & 0xffff;
        stage.coordinateWrap = set < 8 ? uint8_t(rs[D3DRS_WRAP0 + set] & 0xf) : uint8_t(0);

        pipeline::SamplerState& sampler = stage.sampler;
        sampler.magFilter = filterOf(tss[D3DTSS_MAGFILTER]);
        sampler.minFilter = filterOf(tss[D3DTSS_MINFILTER]);
        sampler.mipFilter = mipFilterOf(tss[D3DTSS_MIPFILTER]);
        sampler.addressU = addressOf(tss[D3DTSS_ADDRESSU]);
        sampler.addressV = addressOf(tss[D3DTSS_ADDRESSV]);
        sampler.addressW = addressOf(tss[D3DTSS_ADDRESSW]);
        sampler.borderColor = format::rgbaFromArgb8(tss[D3DTSS_BORDERCOLOR]);
        sampler.lodBias = floatOf(tss[D3DTSS_MIPMAPLODBIAS]);
        sampler.maxMipLevel = tss[D3DTSS_MAXMIPLEVEL];
        const DWORD anisotropy = tss[D3DTSS_MAXANISOTROPY];
        sampler.maxAnisotropy = anisotropy < 1 ? 1 : (anisotropy > 16 ? 16 : anisotropy);

        stage.texture.reset();
        stage.palette.reset();
        if (!cascadeEnded && stage.colorOp == pipeline::TextureOp::Disable) f.activeStages = s;
        cascadeEnded = cascadeEnded || stage.colorOp == pipeline::TextureOp::Disable;
        BaseTexture* bound = m_state.textures[s].get();
        if (!cascadeEnded) f.bound[s] = bound;
        if (!bound && !cascadeEnded) {
            passThroughWithoutTexture(stage.colorOp, stage.colorArg);
            passThroughWithoutTexture(stage.alphaOp, stage.alphaArg);
        }
        if (!bound || cascadeEnded) continue;
        // A MANAGED texture brings its device copy up to date first.
        bound->prepareForDraw();
        stage.texture = m_sampledTextures->view(*bound);
        f.views[s] = stage.texture.get();
        f.lods[s] = bound->lod();
        // SetLOD of a MANAGED texture and MAXMIPLEVEL both limit the most detailed level.
        sampler.maxMipLevel = std::max<DWORD>(sampler.maxMipLevel, bound->lod());
        if (stage.texture && isPaletteFormat(*stage.texture->format)) {
            // The palette is device state read at draw time (reference p8_texture_test):
            // the draw keeps its own copy.
            auto palette = std::make_shared<pipeline::Palette>();
            if (const PALETTEENTRY* entries = paletteEntries(m_state.texturePalette)) {
                for (unsigned i = 0; i < format::kPaletteSize; ++i)
                    (*palette)[i] = {entries[i].peRed, entries[i].peGreen, entries[i].peBlue, entries[i].peFlags};
            }
            stage.palette = std::move(palette);
            f.palette = true;
        }
    }
}

}  // namespace d3d8cpu::api
