// Draws reuse the sampled view of a texture from draw to draw (issue 6:
// nothing built or allocated per draw); these pin that a reused view never
// shows stale texels: after a MANAGED texture's device copy is discarded and
// rebuilt, and after a texture is released and another takes its place.
#include <gtest/gtest.h>

#include "support/readback.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

struct Vertex {
    float x, y, z, rhw;
    float u, v;
};

IDirect3DTexture8* solidTexture(IDirect3DDevice8* device, D3DPOOL pool, DWORD color) {
    IDirect3DTexture8* texture = nullptr;
    if (FAILED(device->CreateTexture(4, 4, 1, 0, D3DFMT_X8R8G8B8, pool, &texture))) return nullptr;
    D3DLOCKED_RECT rect;
    if (SUCCEEDED(texture->LockRect(0, &rect, nullptr, 0))) {
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = color;
        texture->UnlockRect(0);
    }
    return texture;
}

// The texture stretched over the top-left 16x16 pixels; returns pixel (8, 8).
DWORD drawTextured(IDirect3DDevice8* device, IDirect3DTexture8* texture) {
    const Vertex quad[4] = {{0, 0, 0.5f, 1, 0, 0}, {16, 0, 0.5f, 1, 1, 0}, {0, 16, 0.5f, 1, 0, 1}, {16, 16, 0.5f, 1, 1, 1}};
    EXPECT_EQ(device->SetTexture(0, texture), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    EXPECT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    EXPECT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_TEX1), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(Vertex)), D3D_OK);
    EXPECT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    return support::renderTargetPixel(device, 8, 8) & 0x00ffffff;
}

TEST(DrawTextureViews, ManagedTextureAfterItsDeviceCopyIsDiscarded) {
    D3D8CPU_DEVICE(device);
    IDirect3DTexture8* texture = solidTexture(device.get(), D3DPOOL_MANAGED, 0x00ff0000);
    ASSERT_NE(texture, nullptr);
    EXPECT_EQ(drawTextured(device.get(), texture), 0x00ff0000u);
    // Drop the device copy, then write green without a dirty update: the
    // rebuilt device copy is uploaded whole, so the draw must show green.
    ASSERT_EQ(device->ResourceManagerDiscardBytes(0), D3D_OK);
    D3DLOCKED_RECT rect;
    ASSERT_EQ(texture->LockRect(0, &rect, nullptr, D3DLOCK_NO_DIRTY_UPDATE), D3D_OK);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) static_cast<DWORD*>(rect.pBits)[y * (rect.Pitch / 4) + x] = 0x0000ff00;
    ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    EXPECT_EQ(drawTextured(device.get(), texture), 0x0000ff00u);
    texture->Release();
}

TEST(DrawTextureViews, AnotherTextureInPlaceOfAReleasedOne) {
    D3D8CPU_DEVICE(device);
    const DWORD colors[] = {0x00ff0000, 0x000000ff, 0x0000ff00, 0x00ffff00};
    for (D3DPOOL pool : {D3DPOOL_MANAGED, D3DPOOL_DEFAULT}) {
        for (DWORD color : colors) {
            // DEFAULT textures cannot be locked: fill a SYSTEMMEM one and update.
            IDirect3DTexture8* texture = nullptr;
            if (pool == D3DPOOL_DEFAULT) {
                IDirect3DTexture8* source = solidTexture(device.get(), D3DPOOL_SYSTEMMEM, color);
                ASSERT_NE(source, nullptr);
                ASSERT_EQ(device->CreateTexture(4, 4, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &texture), D3D_OK);
                ASSERT_EQ(device->UpdateTexture(source, texture), D3D_OK);
                source->Release();
            } else {
                texture = solidTexture(device.get(), pool, color);
            }
            ASSERT_NE(texture, nullptr);
            EXPECT_EQ(drawTextured(device.get(), texture), color) << std::hex << color;
            texture->Release();
        }
    }
}

}  // namespace
}  // namespace d3d8cpu::test
