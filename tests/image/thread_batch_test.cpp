// With two or more threads the render thread renders runs of queued draws as
// one batch (Renderer::prepare, flush): each tile once through all the
// batch's draws in submission order. The picture must be the one draw after
// draw gives (one thread): order-sensitive blending of many overlapping
// draws, big parted draws among small ones, more textures than the
// renderer's per-draw caches hold, and a switch of render target whose
// texture the next draws sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "support/readback.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

constexpr UINT kWidth = 256, kHeight = 192;
constexpr unsigned kTextures = 6;  // more than the renderer's four pixel entries

struct Vertex {
    float x, y, z, rhw;
    DWORD color;
    float u, v;
};
constexpr DWORD kFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;

// A grid of cols x rows cells over the whole target as a triangle list
// (2 cols rows triangles: 1,024 or more are set up in parts).
std::vector<Vertex> grid(int cols, int rows, float z, DWORD alpha) {
    std::vector<Vertex> v;
    auto corner = [&](int c, int r) {
        const DWORD red = DWORD(c * 255 / cols), green = DWORD(r * 255 / rows), blue = DWORD((c * 5 + r * 11) & 0xFF);
        return Vertex{float(kWidth) * float(c) / float(cols), float(kHeight) * float(r) / float(rows),
                      z + 0.002f * float((c * 3 + r) % 7), 1.0f, alpha << 24 | red << 16 | green << 8 | blue,
                      float(c) / 4.0f, float(r) / 4.0f};
    };
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const Vertex a = corner(c, r), b = corner(c + 1, r), d = corner(c, r + 1), e = corner(c + 1, r + 1);
            v.insert(v.end(), {a, b, d, b, e, d});
        }
    }
    return v;
}

void quad(IDirect3DDevice8* device, float x, float y, float size, DWORD color) {
    const Vertex q[4] = {{x, y, 0.3f, 1, color, 0, 0},
                         {x + size, y, 0.3f, 1, color, 1, 0},
                         {x, y + size, 0.3f, 1, color, 0, 1},
                         {x + size, y + size, 0.3f, 1, color, 1, 1}};
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(Vertex)), D3D_OK);
}

IDirect3DTexture8* makeTexture(IDirect3DDevice8* device, unsigned k) {
    IDirect3DTexture8* texture = nullptr;
    EXPECT_EQ(device->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture), D3D_OK);
    if (!texture) return nullptr;
    D3DLOCKED_RECT locked{};
    EXPECT_EQ(texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
    for (UINT y = 0; y < 8; ++y) {
        auto* row = reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch);
        for (UINT x = 0; x < 8; ++x)
            row[x] = DWORD(0x50 + 0x18 * k) << 24 | DWORD(40 * k + 16 * x) << 16 | DWORD(30 * y) << 8 | DWORD(255 - 40 * k);
    }
    EXPECT_EQ(texture->UnlockRect(0), D3D_OK);
    return texture;
}

std::vector<uint32_t> render(unsigned threads) {
    support::TestDevice device({.width = kWidth, .height = kHeight, .threads = threads});
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed";
        return {};
    }
    IDirect3DDevice8* d = device.get();
    IDirect3DTexture8* textures[kTextures] = {};
    for (unsigned k = 0; k < kTextures; ++k) textures[k] = makeTexture(d, k);
    IDirect3DTexture8* target = nullptr;
    EXPECT_EQ(d->CreateTexture(64, 64, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &target), D3D_OK);
    IDirect3DSurface8 *targetSurface = nullptr, *backBuffer = nullptr, *depth = nullptr;
    if (target) target->GetSurfaceLevel(0, &targetSurface);
    d->GetRenderTarget(&backBuffer);
    d->GetDepthStencilSurface(&depth);

    d->SetVertexShader(kFvf);
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    d->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    d->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    EXPECT_EQ(d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(d->BeginScene(), D3D_OK);
    // An opaque parted grid, then overlapping blended quads, a texture of
    // their own each (so that no two merge), a blended parted grid over
    // them all, and more quads.
    const std::vector<Vertex> below = grid(48, 32, 0.5f, 0xFF), above = grid(40, 30, 0.2f, 0x60);
    EXPECT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(below.size() / 3), below.data(), sizeof(Vertex)), D3D_OK);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    uint32_t seed = 12345;
    auto next = [&](uint32_t range) {
        seed = seed * 1103515245u + 12345u;
        return (seed >> 8) % range;
    };
    for (unsigned i = 0; i < 480; ++i) {
        if (i == 300) {
            d->SetTexture(0, textures[0]);
            EXPECT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(above.size() / 3), above.data(), sizeof(Vertex)),
                      D3D_OK);
        }
        d->SetTexture(0, textures[i % kTextures]);
        quad(d, float(next(kWidth - 16)) - 8.0f, float(next(kHeight - 16)) - 8.0f, float(8 + next(40)),
             0x80FFFFFF | next(0x1000000));
    }
    // Quads into the texture target (no depth buffer), then, on the back
    // buffer again, quads sampling it.
    if (targetSurface && backBuffer) {
        EXPECT_EQ(d->SetRenderTarget(targetSurface, nullptr), D3D_OK);
        d->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
        d->SetTexture(0, nullptr);
        d->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
        quad(d, 0, 0, 64, 0xFF204060);
        d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        for (unsigned i = 0; i < 40; ++i) {
            d->SetTexture(0, textures[i % kTextures]);
            quad(d, float(next(56)), float(next(56)), 8.0f, 0x80FFFFFF);
        }
        EXPECT_EQ(d->SetRenderTarget(backBuffer, depth), D3D_OK);
        d->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        for (unsigned i = 0; i < 40; ++i) {
            d->SetTexture(0, i % 2 ? target : textures[i % kTextures]);
            quad(d, float(next(kWidth - 48)), float(next(kHeight - 48)), 48.0f, 0xC0FFFFFF);
        }
    }
    EXPECT_EQ(d->EndScene(), D3D_OK);
    d->SetTexture(0, nullptr);
    std::vector<uint32_t> image = support::renderTargetImage(d).argb;
    for (IDirect3DTexture8* t : textures)
        if (t) t->Release();
    if (targetSurface) targetSurface->Release();
    if (target) target->Release();
    if (backBuffer) backBuffer->Release();
    if (depth) depth->Release();
    return image;
}

TEST(ThreadBatch, SameBytesAsDrawAfterDraw) {
    const std::vector<uint32_t> one = render(1);
    ASSERT_EQ(one.size(), size_t(kWidth) * kHeight);
    // The picture has the grids and the quads (a lost draw would leave
    // fewer colours).
    std::vector<uint32_t> sorted = one;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_GT(std::unique(sorted.begin(), sorted.end()) - sorted.begin(), 2000);
    for (unsigned threads : {2u, 8u}) {
        const std::vector<uint32_t> other = render(threads);
        ASSERT_EQ(other.size(), one.size());
        size_t differing = 0;
        for (size_t i = 0; i < one.size(); ++i) differing += one[i] != other[i];
        EXPECT_EQ(differing, 0u) << threads << " threads against 1";
    }
}

}  // namespace
}  // namespace d3d8cpu::test
