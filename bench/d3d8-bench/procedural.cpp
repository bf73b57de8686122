// Procedural meshes and textures of SCENES.md.
#include "procedural.h"

#include <algorithm>
#include <cmath>

namespace d3d8bench {
namespace {

constexpr float kPi = 3.14159265358979323846f;

template <class Mesh, class Index>
void addQuad(Mesh& mesh, Index a, Index b, Index c, Index d) {
    // Two triangles a-b-c and a-c-d.
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

Mesh<XyzNormal, uint16_t> sphere() {
    constexpr int kStacks = 128, kSlices = 256;
    Mesh<XyzNormal, uint16_t> m;
    for (int i = 0; i <= kStacks; ++i) {
        const float theta = kPi * float(i) / kStacks;
        for (int j = 0; j <= kSlices; ++j) {
            const float phi = 2 * kPi * float(j) / kSlices;
            const float x = std::sin(theta) * std::cos(phi), y = std::cos(theta), z = std::sin(theta) * std::sin(phi);
            m.vertices.push_back({x, y, z, x, y, z});
        }
    }
    for (int i = 0; i < kStacks; ++i) {
        for (int j = 0; j < kSlices; ++j) {
            const auto a = uint16_t(i * (kSlices + 1) + j), b = uint16_t(a + 1);
            const auto c = uint16_t(a + kSlices + 1), d = uint16_t(c + 1);
            // Clockwise seen from outside (D3D's front faces under CULL_CCW).
            m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
        }
    }
    return m;
}

Mesh<XyzNormalTex1, uint16_t> torus() {
    constexpr int kRing = 64, kTube = 32;
    constexpr float kMajor = 0.6f, kMinor = 0.25f;
    Mesh<XyzNormalTex1, uint16_t> m;
    for (int i = 0; i <= kRing; ++i) {
        const float u = float(i) / kRing, a = 2 * kPi * u;
        for (int j = 0; j <= kTube; ++j) {
            const float v = float(j) / kTube, b = 2 * kPi * v;
            const float nx = std::cos(b) * std::cos(a), ny = std::cos(b) * std::sin(a), nz = std::sin(b);
            m.vertices.push_back({(kMajor + kMinor * std::cos(b)) * std::cos(a),
                                  (kMajor + kMinor * std::cos(b)) * std::sin(a), kMinor * nz, nx, ny, nz, 2 * u, v});
        }
    }
    for (int i = 0; i < kRing; ++i) {
        for (int j = 0; j < kTube; ++j) {
            const auto a = uint16_t(i * (kTube + 1) + j), b = uint16_t(a + 1);
            const auto c = uint16_t(a + kTube + 1), d = uint16_t(c + 1);
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    }
    return m;
}

Mesh<XyzDiffuseTex2, uint32_t> terrain() {
    constexpr int kQuads = 256;
    Mesh<XyzDiffuseTex2, uint32_t> m;
    for (int j = 0; j <= kQuads; ++j) {
        for (int i = 0; i <= kQuads; ++i) {
            const float x = -10.0f + 20.0f * float(i) / kQuads, z = -10.0f + 20.0f * float(j) / kQuads;
            const float y = 0.5f * std::sin(x) * std::cos(z);
            const uint32_t c = uint32_t(std::clamp(128.0f + 254.0f * y, 0.0f, 255.0f));  // truncated
            // SCENES.md: uv0 = 4 (x, z) / 20, uv1 = (x, z) / 20, negative half included
            // (an offset of 10 would shift the noise texture by half its size).
            m.vertices.push_back({x, y, z, 0xFF000000u | c << 16 | c << 8 | c, 4 * x / 20, 4 * z / 20, x / 20, z / 20});
        }
    }
    for (uint32_t j = 0; j < kQuads; ++j) {
        for (uint32_t i = 0; i < kQuads; ++i) {
            const uint32_t a = j * (kQuads + 1) + i;
            addQuad(m, a, a + kQuads + 1, a + kQuads + 2, a + 1);
        }
    }
    return m;
}

Mesh<XyzrhwDiffuse, uint16_t> fullScreenQuads(uint32_t width, uint32_t height, uint32_t alpha) {
    const uint32_t palette[4] = {0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF};  // TL, TR, BR, BL
    const float w = float(width), h = float(height);
    const float corners[4][2] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    Mesh<XyzrhwDiffuse, uint16_t> m;
    for (int q = 0; q < 16; ++q) {
        const auto base = uint16_t(m.vertices.size());
        for (int k = 0; k < 4; ++k) {
            m.vertices.push_back({corners[k][0], corners[k][1], 0.5f, 1.0f, alpha << 24 | palette[(k + q) % 4]});
        }
        addQuad(m, base, uint16_t(base + 1), uint16_t(base + 2), uint16_t(base + 3));
    }
    return m;
}

Mesh<XyzrhwDiffuseTex1, uint16_t> particles(uint32_t width, uint32_t height) {
    Mesh<XyzrhwDiffuseTex1, uint16_t> m;
    Lcg rng(1);
    for (int n = 0; n < 10000; ++n) {
        const float x = float((rng.next() >> 16) % width), y = float((rng.next() >> 16) % height);
        const uint32_t color = 0xFF000000u | ((rng.next() >> 8) & 0xFFFFFFu);
        const auto base = uint16_t(m.vertices.size());
        m.vertices.push_back({x - 8, y - 8, 0, 1, color, 0, 0});
        m.vertices.push_back({x + 8, y - 8, 0, 1, color, 1, 0});
        m.vertices.push_back({x + 8, y + 8, 0, 1, color, 1, 1});
        m.vertices.push_back({x - 8, y + 8, 0, 1, color, 0, 1});
        addQuad(m, base, uint16_t(base + 1), uint16_t(base + 2), uint16_t(base + 3));
    }
    return m;
}

std::vector<XyzrhwDiffuseTex1> smallQuads(uint32_t width, uint32_t height) {
    std::vector<XyzrhwDiffuseTex1> v;
    Lcg rng(3);
    for (uint32_t k = 0; k < 20000; ++k) {
        const float x = float(uint64_t(8 * (k % 128)) * width / 1024);
        const float y = float(uint64_t(8 * ((k / 128) % 96)) * height / 768);
        const uint32_t color = 0xFF000000u | ((rng.next() >> 8) & 0xFFFFFFu);
        // Strip order: top-left, top-right, bottom-left, bottom-right.
        v.push_back({x, y, 0, 1, color, 0, 0});
        v.push_back({x + 8, y, 0, 1, color, 1, 0});
        v.push_back({x, y + 8, 0, 1, color, 0, 1});
        v.push_back({x + 8, y + 8, 0, 1, color, 1, 1});
    }
    return v;
}

std::vector<Image> checkerMips() {
    std::vector<Image> levels(1);
    levels[0].size = 256;
    for (uint32_t y = 0; y < 256; ++y) {
        for (uint32_t x = 0; x < 256; ++x) {
            levels[0].texels.push_back(((x / 32 + y / 32) & 1) ? 0xFF804020u : 0xFFE0E0E0u);
        }
    }
    while (levels.back().size > 1) {
        const Image& src = levels.back();
        Image dst;
        dst.size = src.size / 2;
        for (uint32_t y = 0; y < dst.size; ++y) {
            for (uint32_t x = 0; x < dst.size; ++x) {
                uint32_t texel = 0;
                for (int shift = 0; shift < 32; shift += 8) {
                    uint32_t sum = 0;
                    for (uint32_t k = 0; k < 4; ++k) sum += src.texels[(2 * y + k / 2) * src.size + 2 * x + k % 2] >> shift & 0xFF;
                    texel |= ((sum + 2) / 4) << shift;
                }
                dst.texels.push_back(texel);
            }
        }
        levels.push_back(std::move(dst));
    }
    return levels;
}

Image noise() {
    Image img;
    img.size = 64;
    Lcg rng(7);
    for (uint32_t i = 0; i < 64 * 64; ++i) {
        const uint32_t g = (rng.next() >> 16) & 0xFF;
        img.texels.push_back(0xFF000000u | g << 16 | g << 8 | g);
    }
    return img;
}

Image radialAlpha() {
    Image img;
    img.size = 32;
    for (uint32_t y = 0; y < 32; ++y) {
        for (uint32_t x = 0; x < 32; ++x) {
            const float dx = (float(x) + 0.5f - 16.0f) / 16.0f, dy = (float(y) + 0.5f - 16.0f) / 16.0f;
            const float alpha = std::max(0.0f, 1.0f - std::sqrt(dx * dx + dy * dy));
            img.texels.push_back(uint32_t(std::lround(alpha * 255.0f)) << 24 | 0xFFFFFFu);
        }
    }
    return img;
}

}  // namespace d3d8bench
