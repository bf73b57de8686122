// Small pre-transformed draws with two or more threads are walked by every
// participant for the tile rows it owns (the owned batch, renderer.h): each
// pixel must still end as the last draw over it left it, for draws inside a
// tile row, across two rows, partly off the target and overlapping each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "support/readback.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

constexpr int kWidth = 256, kHeight = 200;  // tile rows of 64: the last one partly on the target

struct Vertex {
    float x, y, z, rhw;
    DWORD color;
};
constexpr DWORD kFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

struct Quad {
    int x, y, size;  // quarter pixels: edges between pixel centres as well as on them
    DWORD color;
    bool merges = false;  // beside the one before, no state change between: one draw with it
    bool grid = false;    // the whole target in 4x4 cells, a big (parted) draw the small ones queue behind
};

// Squares of several sizes, overlapping, some over a tile row's edge (y 60
// to 70 crosses 64), some partly off the target, their edges on quarter
// pixels (some on pixel centres, some on a tile row's first or last one).
std::vector<Quad> quads() {
    std::vector<Quad> q;
    uint32_t seed = 777;
    auto next = [&](uint32_t range) {
        seed = seed * 1103515245u + 12345u;
        return int((seed >> 8) % range);
    };
    for (int i = 0; i < 1500; ++i) {
        if (i % 300 == 0) q.push_back({0, 0, 0, 0xFF000000u | DWORD(next(0x1000000)), false, true});
        const int size = 8 + next(i % 3 == 0 ? 160 : 40);
        // Every eighth square beside the one before (they merge).
        const bool merges = i % 8 == 6 && !q.empty();
        const int x = merges ? q.back().x + q.back().size : next(4 * kWidth + 64) - 32;
        const int y = merges ? q.back().y : next(4 * kHeight + 64) - 32;
        q.push_back({x, y, size, 0xFF000000u | DWORD(next(0x1000000)), merges});
        if (i % 7 == 0) q.push_back({x + 12, 4 * 60 + next(32), 8 + next(40), 0xFF000000u | DWORD(next(0x1000000))});
    }
    // Last, so that nothing covers them: squares ending a quarter pixel
    // either side of a tile row's first pixel centre, or starting a quarter
    // pixel either side of its last.
    for (int k = 0; k < 24; ++k) {
        const int row = 4 * 64 * (1 + k % 2), offset = (k / 2) % 3 - 1;  // -1, 0, +1 quarter
        const int y = k < 12 ? row + offset - 16 : row - 4 + offset;
        q.push_back({4 * (10 * k + 3), y, 16, 0xFF000000u | DWORD(next(0x1000000))});
    }
    return q;
}

// The expected picture: pixel centres at integer coordinates, so a square
// [x, x + size) covers the pixels whose centre p has x <= p < x + size (the
// top-left rule: its left and top edges are in, its right and bottom out;
// quarter pixels are exact in set-up's 1/256), the last square wins.
std::vector<uint32_t> expected(const std::vector<Quad>& q) {
    std::vector<uint32_t> image(size_t(kWidth) * kHeight, 0xFF102030u);
    for (const Quad& s : q) {
        if (s.grid) std::fill(image.begin(), image.end(), s.color);
        auto first = [](int quarters) { return std::max((quarters + 3 + 4 * 64) / 4 - 64, 0); };  // ceil(quarters / 4), at least 0
        for (int y = first(s.y); y < std::min(first(s.y + s.size), kHeight); ++y)
            for (int x = first(s.x); x < std::min(first(s.x + s.size), kWidth); ++x) image[size_t(y) * kWidth + x] = s.color;
    }
    return image;
}

std::vector<uint32_t> render(unsigned threads, const std::vector<Quad>& q) {
    support::TestDevice device({.width = kWidth, .height = kHeight, .threads = threads});
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed";
        return {};
    }
    IDirect3DDevice8* d = device.get();
    d->SetVertexShader(kFvf);
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    d->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    EXPECT_EQ(d->Clear(0, nullptr, D3DCLEAR_TARGET, 0xFF102030u, 1.0f, 0), D3D_OK);
    EXPECT_EQ(d->BeginScene(), D3D_OK);
    // Two textures the colour operation does not read, set in turn: each
    // keeps its pixel version, so the renderer's per-draw objects stay.
    IDirect3DTexture8* textures[2] = {};
    for (IDirect3DTexture8*& t : textures)
        EXPECT_EQ(d->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    bool which = false;
    for (size_t i = 0; i < q.size(); ++i) {
        // A texture switch (that changes no pixel) between squares far apart,
        // so that each is a draw of its own (small enough to be walked by
        // its rows' owners); runs of squares side by side merge into one.
        if (q[i].grid) {
            std::vector<Vertex> cells;
            for (int y = 0; y < kHeight; y += 4)
                for (int x = 0; x < kWidth; x += 4) {
                    const float x0 = float(x), y0 = float(y), x1 = x0 + 4, y1 = y0 + 4;
                    const DWORD c = q[i].color;
                    cells.insert(cells.end(), {{x0, y0, 0.5f, 1, c}, {x1, y0, 0.5f, 1, c}, {x0, y1, 0.5f, 1, c},
                                               {x1, y0, 0.5f, 1, c}, {x1, y1, 0.5f, 1, c}, {x0, y1, 0.5f, 1, c}});
                }
            EXPECT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(cells.size() / 3), cells.data(), sizeof(Vertex)), D3D_OK);
            continue;
        }
        if (!q[i].merges) d->SetTexture(0, textures[which = !which]);
        const float x0 = float(q[i].x) / 4, y0 = float(q[i].y) / 4, x1 = float(q[i].x + q[i].size) / 4,
                    y1 = float(q[i].y + q[i].size) / 4;
        const Vertex v[4] = {{x0, y0, 0.5f, 1, q[i].color},
                             {x1, y0, 0.5f, 1, q[i].color},
                             {x0, y1, 0.5f, 1, q[i].color},
                             {x1, y1, 0.5f, 1, q[i].color}};
        EXPECT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof(Vertex)), D3D_OK);
    }
    EXPECT_EQ(d->EndScene(), D3D_OK);
    d->SetTexture(0, nullptr);
    for (IDirect3DTexture8* t : textures)
        if (t) t->Release();
    return support::renderTargetImage(d).argb;
}

TEST(ThreadOwned, LastSquareOverEachPixelWins) {
    const std::vector<Quad> q = quads();
    const std::vector<uint32_t> want = expected(q);
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        const std::vector<uint32_t> image = render(threads, q);
        ASSERT_EQ(image.size(), want.size());
        size_t differing = 0, first = 0;
        for (size_t i = 0; i < image.size(); ++i) {
            if (image[i] != want[i] && differing++ == 0) first = i;
        }
        EXPECT_EQ(differing, 0u) << threads << " threads; first at (" << first % kWidth << ", " << first / kWidth
                                 << "): " << std::hex << image[first] << " against " << want[first];
    }
}

}  // namespace
}  // namespace d3d8cpu::test
