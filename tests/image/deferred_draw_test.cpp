// Draws are queued and rendered by a render thread when the device has more
// than one thread (ARCHITECTURE.md, "Threads and the front end"); every read
// or write of memory a queued draw uses must wait for it. These pin the flush
// points that the golden tests do not reach: rewriting a dynamic vertex
// buffer with DISCARD after drawing from it (reference row 55,
// test_dynamic_map_synchronization), changing a MANAGED texture after
// drawing with it, and more draws than the queue holds. The image tests run
// under D3D8CPU_THREADS=1, 2 and 8 (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <vector>

#include "raster_image_test_support.h"

namespace d3d8cpu::test {
namespace {

constexpr UINT kWidth = 640, kHeight = 480;

// Every draw adds its colour to the target (ONE + ONE), cleared to black:
// a lost or repeated draw shows in the sum.
void prepareAdditive(IDirect3DDevice8* device) {
    prepare(device);
    ASSERT_EQ(device->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
}

TEST(DeferredDraws, DynamicBufferRewrittenWithDiscardAfterEachRow) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    constexpr UINT kQuadsPerRow = 40, kRows = 30, kSize = 16;
    IDirect3DVertexBuffer8* vb = nullptr;
    ASSERT_EQ(device->CreateVertexBuffer(kQuadsPerRow * 4 * sizeof(TlVertex), D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY,
                                         kTlFvf, D3DPOOL_DEFAULT, &vb),
              D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb, sizeof(TlVertex)), D3D_OK);
    for (UINT row = 0; row < kRows; ++row) {
        for (UINT q = 0; q < kQuadsPerRow; ++q) {
            BYTE* data = nullptr;
            const UINT offset = q * 4 * sizeof(TlVertex);
            ASSERT_EQ(vb->Lock(offset, 4 * sizeof(TlVertex), &data, q == 0 ? D3DLOCK_DISCARD : D3DLOCK_NOOVERWRITE),
                      D3D_OK);
            const float x0 = float(q * kSize), y0 = float(row * kSize), x1 = x0 + kSize, y1 = y0 + kSize;
            const TlVertex quad[4] = {{x0, y0, 0.5f, 1, 0xff00ff00}, {x1, y0, 0.5f, 1, 0xff00ff00},
                                      {x0, y1, 0.5f, 1, 0xff00ff00}, {x1, y1, 0.5f, 1, 0xff00ff00}};
            std::memcpy(data, quad, sizeof quad);
            ASSERT_EQ(vb->Unlock(), D3D_OK);
            ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, q * 4, 2), D3D_OK);
        }
    }
    const png::Image image = support::renderTargetImage(device.get());
    ASSERT_EQ(image.argb.size(), size_t(kWidth) * kHeight);
    size_t notGreen = 0;
    for (UINT y = 0; y < kRows * kSize; ++y)
        for (UINT x = 0; x < kQuadsPerRow * kSize; ++x) notGreen += (image.argb[y * kWidth + x] & 0xffffff) != 0x00ff00;
    EXPECT_EQ(notGreen, 0u);
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0), D3D_OK);
    vb->Release();
}

struct TexVertex {
    float x, y, z, rhw;
    float u, v;
};

TEST(DeferredDraws, ManagedTextureChangedBetweenDraws) {
    D3D8CPU_DEVICE(device);
    IDirect3DTexture8* texture = nullptr;
    ASSERT_EQ(device->CreateTexture(4, 4, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &texture), D3D_OK);
    auto fill = [&](DWORD color) {
        D3DLOCKED_RECT rect;
        ASSERT_EQ(texture->LockRect(0, &rect, nullptr, 0), D3D_OK);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = color;
        ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    };
    ASSERT_EQ(device->SetTexture(0, texture), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_TEX1), D3D_OK);
    const DWORD colors[] = {0x00ff0000, 0x0000ff00, 0x000000ff, 0x00ffff00, 0x00ff00ff, 0x0000ffff};
    for (size_t i = 0; i < std::size(colors); ++i) {
        fill(colors[i]);
        // A large quad (many tiles) per colour, side by side.
        const float x0 = float(i * 100), x1 = x0 + 100;
        const TexVertex quad[4] = {{x0, 0, 0.5f, 1, 0, 0}, {x1, 0, 0.5f, 1, 1, 0}, {x0, 400, 0.5f, 1, 0, 1},
                                   {x1, 400, 0.5f, 1, 1, 1}};
        ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TexVertex)), D3D_OK);
    }
    for (size_t i = 0; i < std::size(colors); ++i) {
        EXPECT_EQ(support::renderTargetPixel(device.get(), UINT(i * 100 + 50), 200) & 0xffffff, colors[i]) << i;
    }
    ASSERT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    texture->Release();
}

TEST(DeferredDraws, MoreDrawsThanTheQueueHoldsKeepTheirOrder) {
    D3D8CPU_DEVICE(device);
    ASSERT_NO_FATAL_FAILURE(prepareAdditive(device.get()));
    // 600 additive draws over the same 4x4 pixels, each adding 1 to one
    // channel in turn: 200 in each channel unless a draw is lost.
    const D3DCOLOR steps[3] = {0xff000001, 0xff000100, 0xff010000};
    for (int i = 0; i < 600; ++i) drawRect(device.get(), 8, 8, 12, 12, steps[i % 3]);
    EXPECT_EQ(support::renderTargetPixel(device.get(), 9, 9) & 0xffffff, 0x00c8c8c8u);
    ASSERT_EQ(device->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE), D3D_OK);
    for (int i = 0; i < 700; ++i) drawRect(device.get(), 8, 8, 12, 12, i % 2 ? 0xff0000ff : 0xff00ff00);
    EXPECT_EQ(support::renderTargetPixel(device.get(), 9, 9) & 0xffffff, 0x0000ffu);  // the last (i = 699) is blue
    for (int i = 0; i < 100; ++i) drawRect(device.get(), 8, 8, 12, 12, 0xff010101);
    ASSERT_EQ(device->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE), D3D_OK);
    for (int i = 0; i < 100; ++i) drawRect(device.get(), 8, 8, 12, 12, 0xff010100);
    EXPECT_EQ(support::renderTargetPixel(device.get(), 9, 9) & 0xffffff, 0x656501u);  // 1 + 100 in red and green
}

TEST(DeferredDraws, BigUserArraysBeyondTheQueueByteBudget) {
    D3D8CPU_DEVICE(device);
    ASSERT_NO_FATAL_FAILURE(prepareAdditive(device.get()));
    // 200 draws of a 20,000-vertex list (400 KB each, 80 MB in all, beyond
    // DrawQueue::kByteBudget): one real triangle adding 1 to blue, the rest
    // degenerate.
    std::vector<TlVertex> list(19998, TlVertex{0, 0, 0.5f, 1, 0xff000001});
    list[0] = {8, 8, 0.5f, 1, 0xff000001};
    list[1] = {40, 8, 0.5f, 1, 0xff000001};
    list[2] = {8, 40, 0.5f, 1, 0xff000001};
    for (int i = 0; i < 200; ++i) {
        ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(list.size() / 3), list.data(), sizeof(TlVertex)),
                  D3D_OK);
    }
    EXPECT_EQ(support::renderTargetPixel(device.get(), 10, 10) & 0xffffff, 200u);
}

// A UP draw's arrays are copied into the queue slot's own buffer when they
// fit in DrawQueue::kSlotCopyBytes (vertices, then the indices), into the
// device's ring of buffers when not. 600 indexed draws (more than the queue
// holds, so every slot's buffer is written again while other slots wait),
// alternating between 4 vertices with 6 indices and 400 vertices with 600
// indices (about 8 KB), each adding 1 to one channel of the quad in turn:
// 200 in each channel unless a copy was overwritten before its draw rendered.
TEST(DeferredDraws, IndexedUserArraysInTheSlotAndInTheRing) {
    D3D8CPU_DEVICE(device);
    ASSERT_NO_FATAL_FAILURE(prepareAdditive(device.get()));
    constexpr UINT kFirst = 3;  // MinVertexIndex: the indices address the array absolutely
    const D3DCOLOR steps[3] = {0xff000001, 0xff000100, 0xff010000};
    std::vector<TlVertex> vertices[3];
    for (int c = 0; c < 3; ++c) {
        vertices[c].assign(kFirst + 400, TlVertex{0, 0, 0.5f, 1, steps[c]});
        vertices[c][kFirst + 0] = {20, 20, 0.5f, 1, steps[c]};
        vertices[c][kFirst + 1] = {28, 20, 0.5f, 1, steps[c]};
        vertices[c][kFirst + 2] = {20, 28, 0.5f, 1, steps[c]};
        vertices[c][kFirst + 3] = {28, 28, 0.5f, 1, steps[c]};
    }
    // The quad, then degenerate triangles on vertex kFirst + 4 (at 0, 0).
    std::vector<WORD> indices(600, WORD(kFirst + 4));
    const WORD quad[6] = {kFirst, kFirst + 1, kFirst + 2, kFirst + 2, kFirst + 1, kFirst + 3};
    std::copy(std::begin(quad), std::end(quad), indices.begin());
    for (int i = 0; i < 600; ++i) {
        const bool big = i % 2 != 0;
        const UINT vertexCount = big ? 400 : 4, triangles = big ? 200 : 2;
        ASSERT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, kFirst, vertexCount, triangles, indices.data(),
                                                 D3DFMT_INDEX16, vertices[i % 3].data(), sizeof(TlVertex)),
                  D3D_OK);
    }
    EXPECT_EQ(support::renderTargetPixel(device.get(), 24, 24) & 0xffffff, 0x00c8c8c8u);
    EXPECT_EQ(support::renderTargetPixel(device.get(), 30, 24) & 0xffffff, 0u);
}

}  // namespace
}  // namespace d3d8cpu::test
