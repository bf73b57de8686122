// Rendering behaviours of the reference (§1.3) that have no better home:
// test_sanity (readback orientation and format), test_color_clamping (the
// fixed-function stages clamp each result to [0, 1]) and
// test_dynamic_map_synchronization (a draw uses the vertex data present when
// it was issued, however the buffer is locked afterwards).
#include <gtest/gtest.h>

#include <d3d8.h>

#include <cstring>

#include "color_compare.h"
#include "readback.h"
#include "test_device.h"

namespace {

using d3d8cpu::support::renderTargetImage;
using d3d8cpu::support::renderTargetPixel;
using d3d8cpu::support::rgbNear;

struct ColorVertex {
    float x, y, z, rhw;
    DWORD diffuse;
};
constexpr DWORD kColorFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

struct ColorSpecularVertex {
    float x, y, z, rhw;
    DWORD diffuse, specular;
};

// test_sanity: the pixel at (x, y) of the readback is the pixel at column x,
// row y counted from the top, and Clear's colour arrives unchanged.
TEST(ReferenceVisual, ClearColourReadsBackAtTheRightPlace) {
    D3D8CPU_DEVICE(device);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_TRUE(rgbNear(renderTargetPixel(device.get(), 1, 1), 0x00ff0000, 0));
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ddee, 1.0f, 0), D3D_OK);
    EXPECT_TRUE(rgbNear(renderTargetPixel(device.get(), 639, 479), 0x0000ddee, 0));
}

// test_color_clamping, fixed-function part: stage 0 ADD(DIFFUSE, SPECULAR)
// saturates to white, so stage 1 MODULATE(TFACTOR 0x404040, CURRENT) gives
// 0x404040. Without the clamp after stage 0 the red channel would be
// (0x80 + 0xff) / 255 * 0x40 = 0x60 and blue (0xff + 0xff) / 255 * 0x40 = 0x80.
TEST(ReferenceVisual, EachStageResultIsClampedBeforeTheNextStage) {
    D3D8CPU_DEVICE(device);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_TEXTUREFACTOR, 0xff404040), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_ADD), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_SPECULAR), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TFACTOR), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_CURRENT), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    const DWORD diffuse = 0xff80ff80, specular = 0xffff80ff;
    const ColorSpecularVertex quad[4] = {{-0.5f, -0.5f, 0.1f, 1.0f, diffuse, specular},
                                         {639.5f, -0.5f, 0.1f, 1.0f, diffuse, specular},
                                         {-0.5f, 479.5f, 0.1f, 1.0f, diffuse, specular},
                                         {639.5f, 479.5f, 0.1f, 1.0f, diffuse, specular}};
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR), D3D_OK);
    ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(ColorSpecularVertex)), D3D_OK);
    EXPECT_TRUE(rgbNear(renderTargetPixel(device.get(), 320, 240), 0x00404040, 1));
}

// test_dynamic_map_synchronization: each row of 200 quads is written into a
// DYNAMIC buffer, the first quad after a DISCARD lock, every further one after
// a NOOVERWRITE lock, and each quad is drawn right after it is written. The
// rows reuse the same bytes, so a draw that read the buffer later than when it
// was issued would draw a later row's quad: the whole target must be green.
TEST(ReferenceVisual, DrawsUseTheVertexDataOfTheirTime) {
    D3D8CPU_DEVICE(device);
    constexpr UINT kQuadsPerRow = 200, kRowHeight = 16, kRows = 480 / kRowHeight;
    constexpr UINT kQuadBytes = 4 * sizeof(ColorVertex);
    IDirect3DVertexBuffer8* buffer = nullptr;
    ASSERT_EQ(device->CreateVertexBuffer(kQuadsPerRow * kQuadBytes, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY,
                                         kColorFvf, D3DPOOL_DEFAULT, &buffer),
              D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(kColorFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, buffer, sizeof(ColorVertex)), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    const float quadWidth = 640.0f / kQuadsPerRow;
    for (UINT row = 0; row < kRows; ++row) {
        const float top = float(row * kRowHeight) - 0.5f, bottom = top + kRowHeight;
        for (UINT quad = 0; quad < kQuadsPerRow; ++quad) {
            const float left = quad * quadWidth - 0.5f, right = left + quadWidth;
            const ColorVertex vertices[4] = {{left, top, 0.1f, 1.0f, 0xff00ff00},
                                             {right, top, 0.1f, 1.0f, 0xff00ff00},
                                             {left, bottom, 0.1f, 1.0f, 0xff00ff00},
                                             {right, bottom, 0.1f, 1.0f, 0xff00ff00}};
            BYTE* data = nullptr;
            const DWORD flags = quad == 0 ? D3DLOCK_DISCARD : D3DLOCK_NOOVERWRITE;
            ASSERT_EQ(buffer->Lock(quad * kQuadBytes, kQuadBytes, &data, flags), D3D_OK);
            std::memcpy(data, vertices, kQuadBytes);
            ASSERT_EQ(buffer->Unlock(), D3D_OK);
            ASSERT_EQ(device->DrawPrimitive(D3DPT_TRIANGLESTRIP, quad * 4, 2), D3D_OK);
        }
    }
    const auto image = renderTargetImage(device.get());
    ASSERT_EQ(image.width, 640);
    ASSERT_EQ(image.height, 480);
    UINT wrong = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if ((image.at(x, y) & 0x00ffffff) != 0x0000ff00) ++wrong;
    EXPECT_EQ(wrong, 0u);
    ASSERT_EQ(device->SetStreamSource(0, nullptr, 0), D3D_OK);
    EXPECT_EQ(buffer->Release(), 0u);
}

}  // namespace
