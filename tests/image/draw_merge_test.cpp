// Consecutive DrawPrimitiveUP triangle draws under one frozen state reach the
// renderer as one draw (api/draw_merge.h). Each sequence here is drawn twice:
// as it is (runs merge), and with a state the draws do not read changed
// before every draw (D3DRS_TEXTUREFACTOR, which no stage reads: nothing
// merges); the pictures and clip status must be the same, byte for byte.
// Then the calls that must let the merged draws render first: a lock, Clear,
// Present, a texture upload, the release of a texture they use. Run under
// D3D8CPU_THREADS=1, 2 and 8 (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster_image_test_support.h"

namespace d3d8cpu::test {
namespace {

struct TexVertex {
    float x, y, z, rhw;
    D3DCOLOR diffuse;
    float u, v;
};
constexpr DWORD kTexFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;

struct Draw {
    D3DPRIMITIVETYPE type;
    UINT primitives;
    std::vector<TexVertex> vertices;
};

// A small deterministic generator (no library RNG: the same on every platform).
struct Lcg {
    uint32_t state;
    uint32_t next() { return state = state * 1664525u + 1013904223u; }
    float in(float lo, float hi) { return lo + (hi - lo) * float(next() >> 8) / float(1u << 24); }
};

// Strips of 1..5 triangles (odd counts: the next draw's parity starts again),
// fans and lists, overlapping, wound either way, some reaching past the
// target's edges.
std::vector<Draw> mixedDraws(unsigned count, uint32_t seed) {
    Lcg rng{seed};
    std::vector<Draw> draws;
    for (unsigned k = 0; k < count; ++k) {
        Draw d;
        const unsigned kind = rng.next() >> 30;
        d.type = kind == 0 ? D3DPT_TRIANGLELIST : kind == 1 ? D3DPT_TRIANGLEFAN : D3DPT_TRIANGLESTRIP;
        d.primitives = 1 + (rng.next() >> 29) % 5;
        const unsigned vertices = d.type == D3DPT_TRIANGLELIST ? 3 * d.primitives : d.primitives + 2;
        const float cx = rng.in(-10, 138), cy = rng.in(-10, 106);
        for (unsigned i = 0; i < vertices; ++i) {
            const D3DCOLOR colour = 0x40000000u * (1 + (rng.next() >> 30) % 3) | (rng.next() >> 8);
            d.vertices.push_back({cx + rng.in(-12, 12), cy + rng.in(-12, 12), rng.in(0.1f, 0.9f), 1.0f, colour,
                                  rng.in(-1, 2), rng.in(-1, 2)});
        }
        draws.push_back(std::move(d));
    }
    return draws;
}

// A 4x4 texture of distinct texels.
IDirect3DTexture8* makeTexture(IDirect3DDevice8* device, uint32_t salt) {
    IDirect3DTexture8* texture = nullptr;
    EXPECT_EQ(device->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture), D3D_OK);
    if (!texture) return nullptr;
    D3DLOCKED_RECT rect;
    EXPECT_EQ(texture->LockRect(0, &rect, nullptr, 0), D3D_OK);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x)
            static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = 0xc0000000u | ((x * 0x40 + salt) << 16) |
                                                                        ((y * 0x40) << 8) | ((x ^ y) * 0x30 + salt);
    EXPECT_EQ(texture->UnlockRect(0), D3D_OK);
    return texture;
}

// Textured, blended (the order shows), depth-tested, culled.
void prepareBlended(IDirect3DDevice8* device, DWORD shade, DWORD cull) {
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG2), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_ALPHAARG2, D3DTA_DIFFUSE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_SHADEMODE, shade), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, cull), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(kTexFvf), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff203040, 1.0f, 0), D3D_OK);
}

// The device, the two textures and the state changes every rendering below
// makes: the texture switched every `run` draws; `apart`: the texture factor
// changed before every draw as well, so that none merges.
class SwitchingScene {
public:
    SwitchingScene(unsigned run, bool apart, DWORD shade, DWORD cull)
        : m_device(support::DeviceOptions{.width = 128, .height = 96}), m_run(run), m_apart(apart) {
        EXPECT_TRUE(m_device);
        if (!m_device) return;
        prepareBlended(m_device.get(), shade, cull);
        m_textures[0] = makeTexture(m_device.get(), 0);
        m_textures[1] = makeTexture(m_device.get(), 0x11);
    }
    ~SwitchingScene() {
        for (IDirect3DTexture8* t : m_textures)
            if (t) t->Release();
    }
    explicit operator bool() const { return bool(m_device); }
    IDirect3DDevice8* device() { return m_device.get(); }

    void beforeDraw(size_t k) {
        if (k % m_run == 0) {
            EXPECT_EQ(m_device->SetTexture(0, m_textures[(k / m_run) % 2]), D3D_OK);
        }
        if (m_apart) {
            EXPECT_EQ(m_device->SetRenderState(D3DRS_TEXTUREFACTOR, DWORD(k)), D3D_OK);
        }
    }
    png::Image image() {
        png::Image image = support::renderTargetImage(m_device.get());
        EXPECT_EQ(m_device->SetTexture(0, nullptr), D3D_OK);
        return image;
    }

private:
    support::TestDevice m_device;
    unsigned m_run;
    bool m_apart;
    IDirect3DTexture8* m_textures[2] = {};
};

// The draws, each by DrawPrimitiveUP.
png::Image render(const std::vector<Draw>& draws, unsigned run, bool apart, DWORD shade, DWORD cull) {
    SwitchingScene scene(run, apart, shade, cull);
    if (!scene) return {};
    IDirect3DDevice8* device = scene.device();
    for (size_t k = 0; k < draws.size(); ++k) {
        scene.beforeDraw(k);
        const Draw& d = draws[k];
        EXPECT_EQ(device->DrawPrimitiveUP(d.type, d.primitives, d.vertices.data(), sizeof(TexVertex)), D3D_OK);
    }
    png::Image image = scene.image();
    return image;
}

// The same draws with DrawPrimitive from one vertex buffer: each draw
// starting where the last ended (they merge), or `gap` vertices after it
// (they do not: the vertices between would join the clip codes).
png::Image renderFromBuffer(const std::vector<Draw>& draws, unsigned run, bool apart, DWORD shade, DWORD cull,
                            unsigned gap) {
    SwitchingScene scene(run, apart, shade, cull);
    if (!scene) return {};
    IDirect3DDevice8* device = scene.device();
    std::vector<TexVertex> all;
    std::vector<UINT> starts;
    for (const Draw& d : draws) {
        starts.push_back(UINT(all.size()));
        all.insert(all.end(), d.vertices.begin(), d.vertices.end());
        all.insert(all.end(), gap, TexVertex{64, 48, 0.5f, 1, 0xffffffff, 0, 0});
    }
    IDirect3DVertexBuffer8* vb = nullptr;
    EXPECT_EQ(device->CreateVertexBuffer(UINT(all.size() * sizeof(TexVertex)), D3DUSAGE_WRITEONLY, kTexFvf,
                                         D3DPOOL_MANAGED, &vb),
              D3D_OK);
    BYTE* bytes = nullptr;
    EXPECT_EQ(vb->Lock(0, 0, &bytes, 0), D3D_OK);
    std::copy(all.begin(), all.end(), reinterpret_cast<TexVertex*>(bytes));
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(device->SetStreamSource(0, vb, sizeof(TexVertex)), D3D_OK);
    for (size_t k = 0; k < draws.size(); ++k) {
        scene.beforeDraw(k);
        EXPECT_EQ(device->DrawPrimitive(draws[k].type, starts[k], draws[k].primitives), D3D_OK);
    }
    png::Image image = scene.image();
    EXPECT_EQ(device->SetStreamSource(0, nullptr, 0), D3D_OK);
    vb->Release();
    return image;
}

// The same draws with DrawIndexedPrimitiveUP: each draw's vertices stored
// backwards after two unused ones (MinVertexIndex 2), the indices leading
// back to the original order. `badEvery`: every such draw's last index
// points past its range (its last triangle is dropped, and it merges with nothing).
png::Image renderIndexedUp(const std::vector<Draw>& draws, unsigned run, bool apart, DWORD shade, DWORD cull,
                           unsigned badEvery) {
    SwitchingScene scene(run, apart, shade, cull);
    if (!scene) return {};
    IDirect3DDevice8* device = scene.device();
    for (size_t k = 0; k < draws.size(); ++k) {
        scene.beforeDraw(k);
        const Draw& d = draws[k];
        const UINT n = UINT(d.vertices.size());
        std::vector<TexVertex> stored(2, TexVertex{0, 0, 0.5f, 1, 0xffffffff, 0, 0});
        stored.insert(stored.end(), d.vertices.rbegin(), d.vertices.rend());
        stored.push_back(TexVertex{64, 0, 0.5f, 1, 0xffffffff, 0, 0});  // past the range
        std::vector<WORD> indices;
        for (UINT i = 0; i < n; ++i) indices.push_back(WORD(2 + n - 1 - i));
        if (badEvery && k % badEvery == 0) indices.back() = WORD(2 + n);
        EXPECT_EQ(device->DrawIndexedPrimitiveUP(d.type, 2, n, d.primitives, indices.data(), D3DFMT_INDEX16,
                                                 stored.data(), sizeof(TexVertex)),
                  D3D_OK);
    }
    png::Image image = scene.image();
    return image;
}

TEST(DrawMerge, MixedTriangleDrawsGiveThePicturesOfSeparateDraws) {
    const std::vector<Draw> draws = mixedDraws(400, 12345);
    struct Case {
        DWORD shade, cull;
        unsigned run;
    };
    // Flat shading: each triangle's first vertex gives the colour; culling:
    // a strip's odd triangles are wound the other way.
    for (const Case c : {Case{D3DSHADE_GOURAUD, D3DCULL_NONE, 10}, Case{D3DSHADE_FLAT, D3DCULL_CCW, 7},
                         Case{D3DSHADE_GOURAUD, D3DCULL_CW, 400}}) {
        const png::Image merged = render(draws, c.run, false, c.shade, c.cull);
        const png::Image apart = render(draws, c.run, true, c.shade, c.cull);
        ASSERT_EQ(merged.argb.size(), size_t(128) * 96);
        ASSERT_EQ(apart.argb.size(), merged.argb.size());
        size_t differing = 0;
        for (size_t i = 0; i < merged.argb.size(); ++i) differing += merged.argb[i] != apart.argb[i];
        EXPECT_EQ(differing, 0u) << "shade " << c.shade << " cull " << c.cull << " run " << c.run;
        for (unsigned gap : {0u, 3u}) {
            const png::Image buffer = renderFromBuffer(draws, c.run, false, c.shade, c.cull, gap);
            EXPECT_TRUE(buffer.argb == apart.argb) << "DrawPrimitive, gap " << gap << " run " << c.run;
        }
        const png::Image indexed = renderIndexedUp(draws, c.run, false, c.shade, c.cull, 0);
        EXPECT_TRUE(indexed.argb == apart.argb) << "DrawIndexedPrimitiveUP, run " << c.run;
        const png::Image bad = renderIndexedUp(draws, c.run, false, c.shade, c.cull, 7);
        const png::Image badApart = renderIndexedUp(draws, c.run, true, c.shade, c.cull, 7);
        EXPECT_TRUE(bad.argb == badApart.argb) << "DrawIndexedPrimitiveUP, indices past the range, run " << c.run;
        EXPECT_FALSE(bad.argb == apart.argb) << "the dropped triangles show";
        // The scene is not trivial: the draws cover much of the target.
        size_t background = 0;
        for (uint32_t p : merged.argb) background += p == 0xff203040u;
        EXPECT_LT(background, merged.argb.size() / 2);
    }
}

// A stride below the vertex's size makes the arrays overlap (each vertex
// reads into the next): such draws are not merged, and draw as apart.
TEST(DrawMerge, OverlappingStrideGivesThePicturesOfSeparateDraws) {
    auto renderOverlapping = [](bool apart) {
        support::TestDevice device(support::DeviceOptions{.width = 64, .height = 64});
        EXPECT_TRUE(device);
        prepare(device.get());
        EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
        // TlVertex is 20 bytes; at a 16-byte stride vertex i's colour is
        // vertex i+1's x, read as a D3DCOLOR.
        std::vector<float> floats;
        for (int q = 0; q < 6; ++q)
            for (float f : {4.0f + 9 * q, 4.0f, 0.5f, 1.0f, 12.0f + 9 * q, 4.0f, 0.5f, 1.0f, 4.0f + 9 * q, 40.0f, 0.5f,
                            1.0f, 12.0f + 9 * q, 40.0f, 0.5f, 1.0f, 0.0f})
                floats.push_back(f);
        for (int q = 0; q < 6; ++q) {
            if (apart) {
                EXPECT_EQ(device->SetRenderState(D3DRS_TEXTUREFACTOR, DWORD(q)), D3D_OK);
            }
            EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floats.data() + 17 * q, 16), D3D_OK);
        }
        return support::renderTargetImage(device.get());
    };
    const png::Image merged = renderOverlapping(false), apart = renderOverlapping(true);
    ASSERT_EQ(merged.argb.size(), size_t(64) * 64);
    EXPECT_TRUE(merged.argb == apart.argb);
}

// ---- clip status ----------------------------------------------------------

struct XyzVertex {
    float x, y, z;
    D3DCOLOR color;
};

DWORD frustumCode(const XyzVertex& v) {  // identity transforms: w = 1 (see draw_clip_status_test.cpp)
    DWORD code = 0;
    if (v.x < -1) code |= D3DCS_LEFT;
    if (v.x > 1) code |= D3DCS_RIGHT;
    if (v.y > 1) code |= D3DCS_TOP;
    if (v.y < -1) code |= D3DCS_BOTTOM;
    if (v.z < 0) code |= D3DCS_FRONT;
    if (v.z > 1) code |= D3DCS_BACK;
    return code;
}

// Merged draws fold the clip codes of the same vertices: ClipUnion ORs
// every vertex's codes in, ClipIntersection ANDs them in (D3DCLIPSTATUS8);
// D3DRS_CLIPPING FALSE zeroes both. Expected values from the documented planes.
TEST(DrawMerge, ClipStatusFoldsEveryMergedVertex) {
    const std::vector<std::vector<XyzVertex>> strips = {
        {{-0.5f, -0.5f, 0.5f, 0xffff0000}, {2.0f, -0.5f, 0.5f, 0xffff0000}, {-0.5f, 0.5f, 0.5f, 0xffff0000},
         {2.0f, 0.5f, 0.5f, 0xffff0000}},
        {{-3.0f, 2.0f, 0.5f, 0xff00ff00}, {-2.0f, 2.0f, 1.5f, 0xff00ff00}, {-3.0f, 3.0f, 0.5f, 0xff00ff00}},
        {{-2.0f, 1.5f, 0.2f, 0xff0000ff}, {-1.5f, 3.0f, 0.2f, 0xff0000ff}, {-2.5f, 1.2f, 2.0f, 0xff0000ff},
         {-4.0f, 1.1f, 0.3f, 0xff0000ff}, {-1.1f, 5.0f, 0.3f, 0xff0000ff}},
    };
    DWORD expectUnion = 0, expectIntersection = 0xffffffffu;
    for (const auto& strip : strips)
        for (const XyzVertex& v : strip) {
            expectUnion |= frustumCode(v);
            expectIntersection &= frustumCode(v);
        }
    ASSERT_EQ(expectIntersection, 0u) << "the first strip has vertices inside";
    DWORD laterUnion = 0, laterIntersection = 0xffffffffu;  // strips 1 and 2
    for (size_t s = 1; s < strips.size(); ++s)
        for (const XyzVertex& v : strips[s]) {
            laterUnion |= frustumCode(v);
            laterIntersection &= frustumCode(v);
        }
    ASSERT_NE(laterIntersection, 0u) << "strips 1 and 2 are all above and left";

    for (bool apart : {false, true}) {
        D3D8CPU_DEVICE(device, support::DeviceOptions{.width = 64, .height = 64});
        D3DMATRIX identity{};
        identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
        for (D3DTRANSFORMSTATETYPE t : {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION})
            ASSERT_EQ(device->SetTransform(t, &identity), D3D_OK);
        ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
        ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
        ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE), D3D_OK);
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
        auto drawAll = [&](size_t from) {
            for (size_t s = from; s < strips.size(); ++s) {
                if (apart) {
                    ASSERT_EQ(device->SetRenderState(D3DRS_TEXTUREFACTOR, DWORD(s)), D3D_OK);
                }
                ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, UINT(strips[s].size() - 2), strips[s].data(),
                                                  sizeof(XyzVertex)),
                          D3D_OK);
            }
        };
        const D3DCLIPSTATUS8 start = {0, 0xffffffffu};
        ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
        drawAll(1);
        D3DCLIPSTATUS8 status{};
        ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
        EXPECT_EQ(status.ClipUnion, laterUnion) << "apart " << apart;
        EXPECT_EQ(status.ClipIntersection, laterIntersection) << "apart " << apart;
        ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
        drawAll(0);
        ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
        EXPECT_EQ(status.ClipUnion, expectUnion) << "apart " << apart;
        EXPECT_EQ(status.ClipIntersection, 0u) << "apart " << apart;
        // CLIPPING FALSE zeroes both; the draws after it fold in again.
        ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
        drawAll(0);
        ASSERT_EQ(device->SetRenderState(D3DRS_CLIPPING, FALSE), D3D_OK);
        drawAll(2);
        ASSERT_EQ(device->SetRenderState(D3DRS_CLIPPING, TRUE), D3D_OK);
        drawAll(1);
        ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
        EXPECT_EQ(status.ClipUnion, laterUnion) << "apart " << apart;
        EXPECT_EQ(status.ClipIntersection, 0u) << "the zero intersection stays zero; apart " << apart;
        // Red (strip 0) reaches the middle of the target.
        EXPECT_EQ(pixel(device.get(), 40, 32), 0xff0000u);
    }
}

// DrawPrimitive calls merge only when each starts where the last ended:
// the vertices between two draws (here far right of the frustum) are
// processed by neither, so their codes stay out of the union.
TEST(DrawMerge, ClipStatusOfDrawPrimitiveLeavesTheVerticesBetweenOut) {
    D3D8CPU_DEVICE(device, support::DeviceOptions{.width = 64, .height = 64});
    D3DMATRIX identity{};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    for (D3DTRANSFORMSTATETYPE t : {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION})
        ASSERT_EQ(device->SetTransform(t, &identity), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE), D3D_OK);
    // Strips at 0 and 8 (above the top), 4..7 right of the frustum, 12..15
    // contiguous after the second (left).
    std::vector<XyzVertex> v(16, XyzVertex{5.0f, 0.0f, 0.5f, 0xffffffff});
    for (int i = 0; i < 4; ++i) {
        v[i] = {-0.5f + 0.25f * i, 1.5f, 0.5f, 0xffffffff};
        v[8 + i] = {-0.5f + 0.25f * i, 2.0f, 0.5f, 0xffffffff};
        v[12 + i] = {-3.0f, -0.5f + 0.25f * i, 0.5f, 0xffffffff};
    }
    IDirect3DVertexBuffer8* vb = nullptr;
    ASSERT_EQ(device->CreateVertexBuffer(UINT(v.size() * sizeof(XyzVertex)), 0, 0, D3DPOOL_MANAGED, &vb), D3D_OK);
    BYTE* bytes = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &bytes, 0), D3D_OK);
    std::copy(v.begin(), v.end(), reinterpret_cast<XyzVertex*>(bytes));
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb, sizeof(XyzVertex)), D3D_OK);
    const D3DCLIPSTATUS8 start = {0, 0xffffffffu};
    ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 8, 2), D3D_OK);
    D3DCLIPSTATUS8 status{};
    ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_TOP));
    EXPECT_EQ(status.ClipIntersection, DWORD(D3DCS_TOP));
    ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 8, 2), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 12, 2), D3D_OK);
    ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_TOP | D3DCS_LEFT));
    EXPECT_EQ(status.ClipIntersection, 0u);
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0), D3D_OK);
    vb->Release();
}

// A DrawIndexedPrimitiveUP processes the vertices its indices reach, not
// its whole range: with clip codes (untransformed, CLIPPING on) such draws
// are not merged, or a vertex at the end of one range (here right of the
// frustum, referenced by no index) would count.
TEST(DrawMerge, ClipStatusOfIndexedUpDrawsLeavesUnreferencedVerticesOut) {
    D3D8CPU_DEVICE(device, support::DeviceOptions{.width = 64, .height = 64});
    D3DMATRIX identity{};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    for (D3DTRANSFORMSTATETYPE t : {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION})
        ASSERT_EQ(device->SetTransform(t, &identity), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
    const XyzVertex v[5] = {{-0.5f, 1.5f, 0.5f, 0xffffffff},
                            {0.5f, 1.5f, 0.5f, 0xffffffff},
                            {-0.5f, 0.5f, 0.5f, 0xffff0000},
                            {0.5f, 0.5f, 0.5f, 0xffff0000},
                            {5.0f, 0.0f, 0.5f, 0xffffffff}};  // in the range, not indexed
    const WORD indices[4] = {0, 1, 2, 3};
    const D3DCLIPSTATUS8 start = {0, 0xffffffffu};
    ASSERT_EQ(device->SetClipStatus(&start), D3D_OK);
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLESTRIP, 0, 5, 2, indices, D3DFMT_INDEX16, v,
                                                 sizeof(XyzVertex)),
                  D3D_OK);
    }
    D3DCLIPSTATUS8 status{};
    ASSERT_EQ(device->GetClipStatus(&status), D3D_OK);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_TOP));
    EXPECT_EQ(status.ClipIntersection, 0u);
    // The quad's part inside (y 0.5 .. 1: rows 0..15), white to red: full red.
    EXPECT_EQ(pixel(device.get(), 32, 12) & 0xff0000u, 0xff0000u);
}

// SetStreamSource changes no frozen state: a DrawPrimitive after it, even
// starting where the last ended, reads the new buffer.
TEST(DrawMerge, DrawPrimitiveAfterSetStreamSourceReadsTheNewBuffer) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    auto buffer = [&](D3DCOLOR colour) {
        std::vector<TlVertex> v;
        for (int q = 0; q < 2; ++q) {
            const float x0 = float(q * 8), x1 = x0 + 8;
            for (TlVertex t : {TlVertex{x0, 0, 0.5f, 1, colour}, TlVertex{x1, 0, 0.5f, 1, colour},
                               TlVertex{x0, 8, 0.5f, 1, colour}, TlVertex{x1, 8, 0.5f, 1, colour}})
                v.push_back(t);
        }
        IDirect3DVertexBuffer8* vb = nullptr;
        EXPECT_EQ(device->CreateVertexBuffer(UINT(v.size() * sizeof(TlVertex)), 0, kTlFvf, D3DPOOL_MANAGED, &vb),
                  D3D_OK);
        BYTE* bytes = nullptr;
        EXPECT_EQ(vb->Lock(0, 0, &bytes, 0), D3D_OK);
        std::copy(v.begin(), v.end(), reinterpret_cast<TlVertex*>(bytes));
        EXPECT_EQ(vb->Unlock(), D3D_OK);
        return vb;
    };
    IDirect3DVertexBuffer8* red = buffer(0xffff0000);
    IDirect3DVertexBuffer8* green = buffer(0xff00ff00);
    ASSERT_EQ(device->SetStreamSource(0, red, sizeof(TlVertex)), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, green, sizeof(TlVertex)), D3D_OK);
    ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 4, 2), D3D_OK);
    EXPECT_EQ(pixel(device.get(), 4, 4), 0xff0000u);
    EXPECT_EQ(pixel(device.get(), 12, 4), 0x00ff00u);
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0), D3D_OK);
    red->Release();
    green->Release();
}

// ---- what must render the merged draws first -------------------------------

// Each draw of a run paints its own 8x8 square; the calls between them see
// (or keep) what was drawn before them.
void drawSquare(IDirect3DDevice8* device, int column, D3DCOLOR colour) {
    const float x = float(column * 8);
    drawRect(device, x, 0, x + 8, 8, colour);
}

TEST(DrawMerge, ClearAfterMergedDrawsClearsWhatTheyDrew) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    for (int c = 0; c < 4; ++c) drawSquare(device.get(), c, 0xffff0000);
    const D3DRECT columns12 = {8, 0, 24, 8};
    ASSERT_EQ(device->Clear(1, &columns12, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    drawSquare(device.get(), 2, 0xff00ff00);
    drawSquare(device.get(), 5, 0xff00ff00);
    EXPECT_EQ(pixel(device.get(), 4, 4), 0xff0000u);
    EXPECT_EQ(pixel(device.get(), 12, 4), 0x0000ffu);
    EXPECT_EQ(pixel(device.get(), 20, 4), 0x00ff00u);
    EXPECT_EQ(pixel(device.get(), 28, 4), 0xff0000u);
    EXPECT_EQ(pixel(device.get(), 36, 4), 0x000000u);
    EXPECT_EQ(pixel(device.get(), 44, 4), 0x00ff00u);
}

TEST(DrawMerge, LockedRenderTargetShowsMergedDrawsThenMoreDrawsFollow) {
    D3D8CPU_DEVICE(device, support::DeviceOptions{.presentFlags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER});
    prepare(device.get());
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    for (int c = 0; c < 3; ++c) drawSquare(device.get(), c, 0xff00ff00);
    IDirect3DSurface8* back = nullptr;
    ASSERT_EQ(device->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back), D3D_OK);
    D3DLOCKED_RECT rect;
    ASSERT_EQ(back->LockRect(&rect, nullptr, 0), D3D_OK);
    auto at = [&](int x, int y) -> DWORD& {
        return reinterpret_cast<DWORD*>(static_cast<BYTE*>(rect.pBits) + y * rect.Pitch)[x];
    };
    EXPECT_EQ(at(4, 4) & 0xffffff, 0x00ff00u);
    EXPECT_EQ(at(20, 4) & 0xffffff, 0x00ff00u);
    at(12, 4) = 0xff123456;  // written under the lock, between two runs
    ASSERT_EQ(back->UnlockRect(), D3D_OK);
    back->Release();
    for (int c = 3; c < 5; ++c) drawSquare(device.get(), c, 0xffff00ff);
    EXPECT_EQ(pixel(device.get(), 12, 4), 0x123456u);
    EXPECT_EQ(pixel(device.get(), 36, 4), 0xff00ffu);
}

TEST(DrawMerge, PresentShowsTheMergedDraws) {
    D3D8CPU_DEVICE(device, support::DeviceOptions{.width = 64, .height = 64});
    prepare(device.get());
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    for (int c = 0; c < 4; ++c) drawSquare(device.get(), c, 0xff0000ff);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    D3DDISPLAYMODE mode{};
    ASSERT_EQ(device->GetDisplayMode(&mode), D3D_OK);
    IDirect3DSurface8* front = nullptr;
    ASSERT_EQ(device->CreateImageSurface(mode.Width, mode.Height, D3DFMT_A8R8G8B8, &front), D3D_OK);
    ASSERT_EQ(device->GetFrontBuffer(front), D3D_OK);
    EXPECT_EQ(support::surfacePixel(front, 4, 4), 0xff0000ffu);
    EXPECT_EQ(support::surfacePixel(front, 28, 4), 0xff0000ffu);
    EXPECT_EQ(support::surfacePixel(front, 36, 4), 0xff000000u);
    front->Release();
}

// A MANAGED texture changed between two draws with no Set* call between
// them: the first draws with the old texels, the second with the new.
TEST(DrawMerge, TextureChangedBetweenDrawsWithoutAStateChange) {
    D3D8CPU_DEVICE(device);
    IDirect3DTexture8* texture = nullptr;
    ASSERT_EQ(device->CreateTexture(4, 4, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &texture), D3D_OK);
    auto fill = [&](DWORD colour) {
        D3DLOCKED_RECT rect;
        ASSERT_EQ(texture->LockRect(0, &rect, nullptr, 0), D3D_OK);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = colour;
        ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    };
    ASSERT_EQ(device->SetTexture(0, texture), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1), D3D_OK);
    const DWORD colours[] = {0x00ff0000, 0x0000ff00, 0x000000ff};
    for (int i = 0; i < 3; ++i) {
        fill(colours[i]);
        for (int k = 0; k < 2; ++k) {  // two draws of a colour: they merge
            const float x0 = float(i * 16 + k * 8), x1 = x0 + 8;
            const TexVertex quad[4] = {{x0, 0, 0.5f, 1, 0xffffffff, 0, 0}, {x1, 0, 0.5f, 1, 0xffffffff, 1, 0},
                                       {x0, 8, 0.5f, 1, 0xffffffff, 0, 1}, {x1, 8, 0.5f, 1, 0xffffffff, 1, 1}};
            ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TexVertex)), D3D_OK);
        }
    }
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 2; ++k) EXPECT_EQ(pixel(device.get(), UINT(i * 16 + k * 8 + 4), 4), colours[i]) << i << k;
    ASSERT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    texture->Release();
}

// The application's array may change after each call (the draw copied it),
// and the texture the run uses may be released before anything renders.
TEST(DrawMerge, ArrayReusedAndTextureReleasedWhileTheRunWaits) {
    D3D8CPU_DEVICE(device);
    IDirect3DTexture8* texture = nullptr;
    ASSERT_EQ(device->CreateTexture(1, 1, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &texture), D3D_OK);
    D3DLOCKED_RECT rect;
    ASSERT_EQ(texture->LockRect(0, &rect, nullptr, 0), D3D_OK);
    *static_cast<DWORD*>(rect.pBits) = 0x00808080;
    ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    ASSERT_EQ(device->SetTexture(0, texture), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(kTexFvf), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    TexVertex quad[4];
    const D3DCOLOR colours[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff};
    for (int c = 0; c < 4; ++c) {
        const float x0 = float(c * 8), x1 = x0 + 8;
        const TexVertex q[4] = {{x0, 0, 0.5f, 1, colours[c], 0, 0}, {x1, 0, 0.5f, 1, colours[c], 1, 0},
                                {x0, 8, 0.5f, 1, colours[c], 0, 1}, {x1, 8, 0.5f, 1, colours[c], 1, 1}};
        std::copy(q, q + 4, quad);
        ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TexVertex)), D3D_OK);
    }
    ASSERT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(texture->Release(), 0u);
    // MODULATE of 0x80 grey and the diffuse colour (the default stage reads texture and diffuse).
    EXPECT_EQ(pixel(device.get(), 4, 4), 0x800000u);
    EXPECT_EQ(pixel(device.get(), 12, 4), 0x008000u);
    EXPECT_EQ(pixel(device.get(), 20, 4), 0x000080u);
    EXPECT_EQ(pixel(device.get(), 28, 4), 0x808080u);
}

}  // namespace
}  // namespace d3d8cpu::test
