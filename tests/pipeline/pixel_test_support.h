// Helpers for the pixel-shading tests: hand-made batches, states and
// textures, and 8-bit comparisons.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/resource_memory.h"
#include "format/format_info.h"
#include "pipeline/pixel/pixel_batch.h"
#include "pipeline/pixel/pixel_shading.h"
#include "pipeline/pixel/pixel_state.h"
#include "pipeline/pixel/texture_sampler.h"

namespace d3d8cpu::pipeline::test {

// 0xAARRGGBB as floats.
inline format::Rgba rgba(uint32_t argb) {
    return {float((argb >> 16) & 0xff) / 255.0f, float((argb >> 8) & 0xff) / 255.0f, float(argb & 0xff) / 255.0f,
            float(argb >> 24) / 255.0f};
}

inline uint32_t to8(float v) {
    v = v < 0 ? 0 : (v > 1 ? 1 : v);
    return uint32_t(std::lround(v * 255.0f));
}

// Lane `i`'s output colour as 0xAARRGGBB (round to nearest, as the output stage writes 8 bits).
inline uint32_t colorOf(const PixelBatch& batch, unsigned i) {
    return to8(batch.color[3][i]) << 24 | to8(batch.color[0][i]) << 16 | to8(batch.color[1][i]) << 8 |
           to8(batch.color[2][i]);
}

// Every channel within `tolerance` of the expected 0xAARRGGBB.
inline bool near8(uint32_t actual, uint32_t expected, int tolerance = 1) {
    for (int shift = 0; shift < 32; shift += 8) {
        const int a = int((actual >> shift) & 0xff), e = int((expected >> shift) & 0xff);
        if (std::abs(a - e) > tolerance) return false;
    }
    return true;
}

// A batch of 16 covered lanes, every lane with the same diffuse, specular and fog.
inline PixelBatch uniformBatch(uint32_t diffuse, uint32_t specular = 0, float fog = 1.0f) {
    PixelBatch batch{};
    batch.coverage = 0xffff;
    const format::Rgba d = rgba(diffuse), s = rgba(specular);
    for (unsigned i = 0; i < kBatchPixels; ++i) {
        batch.x[i] = int32_t((i / 4) * 2 + (i & 1));
        batch.y[i] = int32_t((i >> 1) & 1);
        batch.diffuse[0][i] = d.r, batch.diffuse[1][i] = d.g, batch.diffuse[2][i] = d.b, batch.diffuse[3][i] = d.a;
        batch.specular[0][i] = s.r, batch.specular[1][i] = s.g, batch.specular[2][i] = s.b,
        batch.specular[3][i] = s.a;
        batch.fog[i] = fog;
    }
    return batch;
}

// The batch is taken by reference and copied here: passing a 64-byte-aligned
// type by value draws GCC's -Wpsabi note at every call.
inline uint32_t shadeUniform(const PixelState& state, const PixelBatch& input, unsigned lane = 0) {
    PixelBatch batch = input;
    PixelShading shading(state);
    shading.shade(batch);
    return colorOf(batch, lane);
}

// A texture level from raw bytes (`pitch` bytes per block row, `slicePitch` per slice).
struct LevelBytes {
    uint32_t width, height, depth;
    uint32_t pitch, slicePitch;
    std::vector<uint8_t> bytes;
};

inline std::shared_ptr<SampledTexture> makeTexture(TextureType type, format::Format f, std::vector<LevelBytes> levels,
                                                   uint32_t faces = 1) {
    auto t = std::make_shared<SampledTexture>();
    t->type = type;
    t->format = format::findFormat(f);
    t->faceCount = faces;
    t->levelCount = uint32_t(levels.size()) / faces;
    for (const LevelBytes& l : levels) {
        auto memory = core::ResourceMemory::allocate(l.bytes.size() + 64);
        std::memcpy(memory->data(), l.bytes.data(), l.bytes.size());
        TextureLevel level;
        level.memory = memory;
        level.pitch = l.pitch;
        level.slicePitch = l.slicePitch;
        level.width = l.width, level.height = l.height, level.depth = l.depth;
        t->levels.push_back(level);
    }
    return t;
}

// A 2-D texture of 32-bit texels, rows top to bottom.
inline LevelBytes level32(uint32_t width, uint32_t height, const std::vector<uint32_t>& texels) {
    LevelBytes l{width, height, 1, width * 4, width * height * 4, {}};
    l.bytes.resize(texels.size() * 4);
    std::memcpy(l.bytes.data(), texels.data(), l.bytes.size());
    return l;
}

inline std::shared_ptr<SampledTexture> argbTexture(uint32_t width, uint32_t height, const std::vector<uint32_t>& texels) {
    return makeTexture(TextureType::Texture2D, format::Format::A8R8G8B8, {level32(width, height, texels)});
}

// Every lane's texture coordinates of one stage.
inline void setCoords(PixelBatch& batch, unsigned stage, float u, float v, float w = 0.0f, float q = 1.0f) {
    for (unsigned i = 0; i < kBatchPixels; ++i) {
        batch.texCoord[stage][0][i] = u;
        batch.texCoord[stage][1][i] = v;
        batch.texCoord[stage][2][i] = w;
        batch.texCoord[stage][3][i] = q;
    }
}

inline StageArg arg(ArgSource source, bool complement = false, bool alphaReplicate = false) {
    return StageArg{source, complement, alphaReplicate};
}

// Samples `texture` with `sampler` at (u, v, w) in every lane of a quad whose
// neighbours step by (dudx, dvdx) to the right and (dudy, dvdy) down; returns lane 0.
inline format::Rgba sampleQuad(const std::shared_ptr<SampledTexture>& texture, const SamplerState& sampler, float u,
                               float v, float w = 0.0f, float dudx = 0.0f, float dvdx = 0.0f, float dudy = 0.0f,
                               float dvdy = 0.0f, const Palette* palette = nullptr, SampleBatchFn fn = nullptr) {
    TextureStage stage;
    stage.texture = texture;
    stage.sampler = sampler;
    if (palette) stage.palette = std::make_shared<Palette>(*palette);
    const SamplerBinding binding = makeSamplerBinding(stage);
    alignas(64) LaneArray coords[3];
    alignas(64) LaneArray out[4];
    for (unsigned i = 0; i < kBatchPixels; ++i) {
        const float right = float(i & 1), down = float((i >> 1) & 1);
        coords[0][i] = u + right * dudx + down * dudy;
        coords[1][i] = v + right * dvdx + down * dvdy;
        coords[2][i] = w;
    }
    (fn ? fn : sampleGeneric)(binding, coords, out);
    return {out[0][0], out[1][0], out[2][0], out[3][0]};
}

inline bool nearRgba(const format::Rgba& a, const format::Rgba& b, float tolerance = 0.5f / 255.0f) {
    return std::fabs(a.r - b.r) <= tolerance && std::fabs(a.g - b.g) <= tolerance &&
           std::fabs(a.b - b.b) <= tolerance && std::fabs(a.a - b.a) <= tolerance;
}

inline std::string str(const format::Rgba& c) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g, %g)", double(c.r), double(c.g), double(c.b), double(c.a));
    return text;
}

}  // namespace d3d8cpu::pipeline::test
