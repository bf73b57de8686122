// A draw reuses the state groups frozen for the draw before while no Set*
// call changed them, and a queue slot keeps a group it already holds (issue
// 6: per-draw cost). These pin that every change between two draws is seen
// by the second, with 1 thread and with the queue of 2, nothing flushed in
// between: render states, texture stage states, textures alone, state blocks,
// the viewport, culling, more queued draws than the queue has slots, and
// back buffers traded at Present.
#include <gtest/gtest.h>


#include "support/readback.h"
#include "support/scoped_thread_count.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

struct Vertex {
    float x, y, z, rhw;
    DWORD diffuse;
    float u, v;
};
constexpr DWORD kFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;
constexpr DWORD kClear = 0xff101010;
constexpr DWORD kRed = 0xffff0000;

IDirect3DTexture8* solidTexture(IDirect3DDevice8* device, DWORD color) {
    IDirect3DTexture8* texture = nullptr;
    if (FAILED(device->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture))) return nullptr;
    D3DLOCKED_RECT rect;
    if (SUCCEEDED(texture->LockRect(0, &rect, nullptr, 0))) {
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = color;
        texture->UnlockRect(0);
    }
    return texture;
}

// A 4x4 red quad at cell (cx, cy) of a grid of 4-pixel cells (clockwise on screen).
void drawCell(IDirect3DDevice8* device, unsigned cx, unsigned cy) {
    const float x = float(cx * 4), y = float(cy * 4);
    const Vertex quad[4] = {{x, y, 0.5f, 1, kRed, 0, 0},
                            {x + 4, y, 0.5f, 1, kRed, 1, 0},
                            {x, y + 4, 0.5f, 1, kRed, 0, 1},
                            {x + 4, y + 4, 0.5f, 1, kRed, 1, 1}};
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(Vertex)), D3D_OK);
}

DWORD cell(const png::Image& image, unsigned cx, unsigned cy) { return image.at(int(cx * 4 + 2), int(cy * 4 + 2)); }

class DrawStateVersions : public ::testing::TestWithParam<unsigned> {};

TEST_P(DrawStateVersions, EveryChangeBetweenTwoDrawsIsSeenByTheSecond) {
    support::ScopedThreadCount threads(GetParam());
    D3D8CPU_DEVICE(device);
    IDirect3DDevice8* d = device.get();
    IDirect3DTexture8* white = solidTexture(d, 0xffffffff);
    IDirect3DTexture8* blue = solidTexture(d, 0xff0000ff);
    ASSERT_NE(white, nullptr);
    ASSERT_NE(blue, nullptr);
    ASSERT_EQ(d->Clear(0, nullptr, D3DCLEAR_TARGET, kClear, 1.0f, 0), D3D_OK);
    ASSERT_EQ(d->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(d->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(d->SetVertexShader(kFvf), D3D_OK);

    DWORD block = 0;
    ASSERT_EQ(d->BeginStateBlock(), D3D_OK);
    d->SetRenderState(D3DRS_TEXTUREFACTOR, 0xffffff00);
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
    ASSERT_EQ(d->EndStateBlock(&block), D3D_OK);

    drawCell(d, 0, 0);  // no texture: the default MODULATE passes the diffuse through
    d->SetRenderState(D3DRS_TEXTUREFACTOR, 0xff00ff00);
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
    drawCell(d, 1, 0);
    drawCell(d, 2, 0);  // nothing changed
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    d->SetTexture(0, white);
    drawCell(d, 3, 0);
    d->SetTexture(0, blue);  // the texture alone
    drawCell(d, 4, 0);
    d->SetTexture(0, nullptr);  // no texture: the stage passes the diffuse through
    drawCell(d, 5, 0);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    d->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ZERO);
    d->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    drawCell(d, 6, 0);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    drawCell(d, 7, 0);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW);
    drawCell(d, 8, 0);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    drawCell(d, 9, 0);
    const D3DVIEWPORT8 left{0, 0, 40, 480, 0.0f, 1.0f}, whole{0, 0, 640, 480, 0.0f, 1.0f};
    d->SetViewport(&left);
    drawCell(d, 10, 0);
    d->SetViewport(&whole);
    drawCell(d, 11, 0);
    ASSERT_EQ(d->ApplyStateBlock(block), D3D_OK);
    drawCell(d, 12, 0);

    const DWORD expected[] = {kRed,   0xff00ff00, 0xff00ff00, 0xffffffff, 0xff0000ff, kRed,       kClear,
                              kRed,   kClear,     kRed,       kClear,     kRed,       0xffffff00};
    const png::Image image = support::renderTargetImage(d);
    ASSERT_EQ(image.width, 640);
    for (unsigned k = 0; k < std::size(expected); ++k) EXPECT_EQ(cell(image, k, 0), expected[k]) << "draw " << k;
    d->DeleteStateBlock(block);
    white->Release();
    blue->Release();
}

// More draws than the queue has slots (512), the texture switched every 10
// draws as in d3d8-bench's small_draws: slots come round again holding the
// versions of the draws 512 before.
TEST_P(DrawStateVersions, TexturesSwitchedOverManyQueuedDraws) {
    support::ScopedThreadCount threads(GetParam());
    D3D8CPU_DEVICE(device);
    IDirect3DDevice8* d = device.get();
    IDirect3DTexture8* white = solidTexture(d, 0xffffffff);
    IDirect3DTexture8* blue = solidTexture(d, 0xff0000ff);
    ASSERT_NE(white, nullptr);
    ASSERT_NE(blue, nullptr);
    ASSERT_EQ(d->Clear(0, nullptr, D3DCLEAR_TARGET, kClear, 1.0f, 0), D3D_OK);
    d->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    d->SetVertexShader(kFvf);
    constexpr unsigned kColumns = 160, kDraws = 1300;
    for (unsigned k = 0; k < kDraws; ++k) {
        if (k % 10 == 0) d->SetTexture(0, (k / 10) % 2 ? blue : white);
        drawCell(d, k % kColumns, k / kColumns);
    }
    d->SetTexture(0, nullptr);
    const png::Image image = support::renderTargetImage(d);
    ASSERT_EQ(image.width, 640);
    for (unsigned k = 0; k < kDraws; ++k) {
        const DWORD expected = (k / 10) % 2 ? 0xff0000ffu : 0xffffffffu;
        ASSERT_EQ(cell(image, k % kColumns, k / kColumns), expected) << "draw " << k;
    }
    white->Release();
    blue->Release();
}

// Present trades the back buffers' storages, no state changes: the next draw
// must render into the storage that is now the back buffer's.
TEST_P(DrawStateVersions, DrawsAfterPresentGoToTheNewBackBuffer) {
    support::ScopedThreadCount threads(GetParam());
    support::DeviceOptions options;
    options.swapEffect = D3DSWAPEFFECT_FLIP;
    options.backBufferCount = 2;
    D3D8CPU_DEVICE(device, options);
    IDirect3DDevice8* d = device.get();
    d->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetVertexShader(kFvf);
    for (unsigned frame = 0; frame < 3; ++frame) {
        ASSERT_EQ(d->Clear(0, nullptr, D3DCLEAR_TARGET, kClear, 1.0f, 0), D3D_OK);
        drawCell(d, frame, 0);
        const png::Image image = support::renderTargetImage(d);
        ASSERT_EQ(image.width, 640);
        for (unsigned k = 0; k < 3; ++k)
            EXPECT_EQ(cell(image, k, 0), k == frame ? kRed : kClear) << "frame " << frame << ", cell " << k;
        ASSERT_EQ(d->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    }
}

INSTANTIATE_TEST_SUITE_P(Threads, DrawStateVersions, ::testing::Values(1u, 2u));

}  // namespace
}  // namespace d3d8cpu::test
