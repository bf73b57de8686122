// Present and GetFrontBuffer, headless (reference §2.10, visual tests 38 and
// 7): the presented image lands at the top-left of a display-mode-sized
// A8R8G8B8 front buffer, through the gamma ramp; source and destination
// rectangles are honoured; DISCARD/FLIP chains rotate back-buffer contents,
// not identities; the depth buffer survives. Checked pixel by pixel.
#include <d3d8.h>
#include <gtest/gtest.h>

#include <cstdint>

#include "color_compare.h"
#include "readback.h"
#include "scoped_thread_count.h"
#include "test_device.h"

namespace {

using namespace d3d8cpu::support;

constexpr uint32_t kBlack = 0xff000000;

D3DDISPLAYMODE displayMode(IDirect3DDevice8* device) {
    D3DDISPLAYMODE mode{};
    EXPECT_EQ(device->GetDisplayMode(&mode), D3D_OK);
    return mode;
}

// The front buffer, read into a display-sized A8R8G8B8 image surface.
class FrontBuffer {
public:
    explicit FrontBuffer(IDirect3DDevice8* device) {
        const D3DDISPLAYMODE mode = displayMode(device);
        EXPECT_EQ(device->CreateImageSurface(mode.Width, mode.Height, D3DFMT_A8R8G8B8, &m_surface), D3D_OK);
        EXPECT_EQ(device->GetFrontBuffer(m_surface), D3D_OK);
        EXPECT_EQ(m_surface->LockRect(&m_locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    }
    ~FrontBuffer() {
        m_surface->UnlockRect();
        m_surface->Release();
    }
    uint32_t at(UINT x, UINT y) const {
        return reinterpret_cast<const uint32_t*>(static_cast<const uint8_t*>(m_locked.pBits) + y * m_locked.Pitch)[x];
    }

private:
    IDirect3DSurface8* m_surface = nullptr;
    D3DLOCKED_RECT m_locked{};
};

void clearRect(IDirect3DDevice8* device, LONG x1, LONG y1, LONG x2, LONG y2, D3DCOLOR colour) {
    const D3DRECT rect = {x1, y1, x2, y2};
    ASSERT_EQ(device->Clear(1, &rect, D3DCLEAR_TARGET, colour, 1.0f, 0), D3D_OK);
}

TEST(Present, FrontBufferStartsBlack) {
    D3D8CPU_DEVICE(device);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(0, 0), kBlack);
    EXPECT_EQ(front.at(320, 240), kBlack);
}

// The presented image at the top-left, opaque; the rest of the desktop black.
TEST(Present, PresentedImageAtTheTopLeft) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 320, .height = 200});
    const D3DDISPLAYMODE mode = displayMode(device.get());
    ASSERT_GT(mode.Width, 320u);
    ASSERT_GT(mode.Height, 200u);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0x00336699, 1.0f, 0), D3D_OK);
    clearRect(device.get(), 300, 190, 320, 200, 0x80ff8000);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(0, 0), 0xff336699u) << "alpha is opaque on the screen";
    EXPECT_EQ(front.at(299, 189), 0xff336699u);
    EXPECT_EQ(front.at(319, 199), 0xffff8000u);
    EXPECT_EQ(front.at(320, 199), kBlack);
    EXPECT_EQ(front.at(319, 200), kBlack);
    EXPECT_EQ(front.at(mode.Width - 1, mode.Height - 1), kBlack);
}

TEST(Present, GetFrontBufferRules) {
    D3D8CPU_DEVICE(device);
    const D3DDISPLAYMODE mode = displayMode(device.get());
    IDirect3DSurface8* surface = nullptr;
    ASSERT_EQ(device->CreateImageSurface(mode.Width, mode.Height, D3DFMT_X8R8G8B8, &surface), D3D_OK);
    EXPECT_EQ(device->GetFrontBuffer(surface), D3DERR_INVALIDCALL) << "A8R8G8B8 only";
    surface->Release();
    ASSERT_EQ(device->CreateImageSurface(mode.Width - 1, mode.Height, D3DFMT_A8R8G8B8, &surface), D3D_OK);
    EXPECT_EQ(device->GetFrontBuffer(surface), D3DERR_INVALIDCALL) << "smaller than the display mode";
    surface->Release();
    EXPECT_EQ(device->GetFrontBuffer(nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device->CreateImageSurface(mode.Width, mode.Height, D3DFMT_A8R8G8B8, &surface), D3D_OK);
    D3DLOCKED_RECT locked{};
    ASSERT_EQ(surface->LockRect(&locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(device->GetFrontBuffer(surface), D3DERR_INVALIDCALL) << "locked";
    ASSERT_EQ(surface->UnlockRect(), D3D_OK);
    EXPECT_EQ(device->GetFrontBuffer(surface), D3D_OK);
    surface->Release();
}

// The source rectangle picks part of the back buffer, the destination
// rectangle places it in the window; different sizes stretch.
TEST(Present, SourceAndDestinationRectangles) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 64, .height = 64});
    clearRect(device.get(), 0, 0, 32, 64, 0xffff0000);
    clearRect(device.get(), 32, 0, 64, 64, 0xff00ff00);
    const RECT rightHalf = {32, 0, 64, 64};
    const RECT leftQuarter = {0, 0, 16, 64};
    ASSERT_EQ(device->Present(&rightHalf, &leftQuarter, nullptr, nullptr), D3D_OK);
    {
        FrontBuffer front(device.get());
        EXPECT_EQ(front.at(0, 0), 0xff00ff00u);
        EXPECT_EQ(front.at(15, 63), 0xff00ff00u);
        EXPECT_EQ(front.at(16, 0), kBlack) << "the rest of the window keeps what it showed";
    }
    const RECT topLeft = {0, 0, 32, 32};
    const RECT whole = {0, 0, 64, 64};
    clearRect(device.get(), 0, 0, 16, 16, 0xff0000ff);
    ASSERT_EQ(device->Present(&topLeft, &whole, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(0, 0), 0xff0000ffu);
    EXPECT_EQ(front.at(31, 31), 0xff0000ffu) << "16x16 blue stretched to 32x32";
    EXPECT_EQ(front.at(32, 32), 0xffff0000u);
    EXPECT_EQ(front.at(63, 63), 0xffff0000u);
    EXPECT_EQ(front.at(64, 0), kBlack) << "outside the window";
}

// Three lockable back buffers, DISCARD: after Present buffer 0 holds what
// buffer 1 held and buffer 1 what buffer 2 held; the surfaces and the bound
// render target stay the same objects (visual test_flip).
TEST(Present, RotatesContentsNotIdentities) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 32, .height = 32, .backBufferCount = 3,
                                         .presentFlags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER});
    IDirect3DSurface8* buffers[3] = {};
    const uint32_t colours[3] = {0xffff0000, 0xff00ff00, 0xff0000ff};
    for (UINT i = 0; i < 3; ++i) {
        ASSERT_EQ(device->GetBackBuffer(i, D3DBACKBUFFER_TYPE_MONO, &buffers[i]), D3D_OK);
        ASSERT_EQ(device->SetRenderTarget(buffers[i], nullptr), D3D_OK);
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, colours[i], 1.0f, 0), D3D_OK);
    }
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(surfacePixel(buffers[0], 5, 5), colours[1]);
    EXPECT_EQ(surfacePixel(buffers[1], 5, 5), colours[2]);
    for (UINT i = 0; i < 3; ++i) {
        IDirect3DSurface8* again = nullptr;
        ASSERT_EQ(device->GetBackBuffer(i, D3DBACKBUFFER_TYPE_MONO, &again), D3D_OK);
        EXPECT_EQ(again, buffers[i]);
        again->Release();
    }
    IDirect3DSurface8* target = nullptr;
    ASSERT_EQ(device->GetRenderTarget(&target), D3D_OK);
    EXPECT_EQ(target, buffers[2]);
    target->Release();
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(5, 5), colours[0]);
    for (IDirect3DSurface8* buffer : buffers) buffer->Release();
}

// One FLIP back buffer trades places with the front buffer; a COPY chain
// keeps its back buffer.
TEST(Present, FlipAndCopyWithOneBackBuffer) {
    {
        D3D8CPU_DEVICE(device, DeviceOptions{.width = 16, .height = 16, .swapEffect = D3DSWAPEFFECT_FLIP});
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff112233, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        EXPECT_EQ(renderTargetPixel(device.get(), 1, 1), 0u) << "the front buffer was never drawn";
        ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        EXPECT_EQ(renderTargetPixel(device.get(), 1, 1), 0xff112233u);
    }
    {
        D3D8CPU_DEVICE(device, DeviceOptions{.width = 16, .height = 16, .swapEffect = D3DSWAPEFFECT_COPY});
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff112233, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        EXPECT_EQ(renderTargetPixel(device.get(), 1, 1), 0xff112233u);
        FrontBuffer front(device.get());
        EXPECT_EQ(front.at(15, 15), 0xff112233u);
    }
}

// Present shows the frame through the gamma ramp; the back buffer keeps its values.
TEST(Present, AppliesTheGammaRamp) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 16, .height = 16});
    D3DGAMMARAMP ramp;
    for (unsigned i = 0; i < 256; ++i) {
        ramp.red[i] = WORD((255 - i) * 257);
        ramp.green[i] = WORD(i / 2 * 257);
        ramp.blue[i] = WORD(i * 257);
    }
    device->SetGammaRamp(D3DSGR_NO_CALIBRATION, &ramp);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff20c040, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(3, 3), 0xff000000u | (255u - 0x20) << 16 | (0xc0u / 2) << 8 | 0x40u);
    EXPECT_EQ(renderTargetPixel(device.get(), 3, 3), 0xff20c040u);
}

// Every row is converted once whatever bands the renderer's threads split
// the rows into (swap_chain.cpp converts each tile row on the thread that
// rendered it): a back buffer of all different pixels, after a draw (so the
// renderer and its threads exist), shown 5 pixels right and 70 down (the
// bands start above the frame, and one band holds rows of two tile rows of
// the frame), through a ramp, on devices of 1, 2 and 8 threads.
TEST(Present, EveryRowConvertedWhateverTheThreads) {
    constexpr UINT kWidth = 200, kHeight = 330;
    constexpr LONG kRight = 5, kDown = 70;
    auto pattern = [](UINT x, UINT y) { return 0x5a000000u | (x & 0xff) << 16 | (y & 0xff) << 8 | ((x * 7 + y * 13) & 0xff); };
    D3DGAMMARAMP ramp;
    for (unsigned i = 0; i < 256; ++i) {
        ramp.red[i] = WORD((255 - i) * 257);
        ramp.green[i] = WORD(((i * 5) & 0xff) << 8);
        ramp.blue[i] = WORD(i * 257);
    }
    auto shown = [&](uint32_t c) {
        return 0xff000000u | uint32_t(ramp.red[(c >> 16) & 0xff] >> 8) << 16 |
               uint32_t(ramp.green[(c >> 8) & 0xff] >> 8) << 8 | uint32_t(ramp.blue[c & 0xff] >> 8);
    };
    for (unsigned threads : {1u, 2u, 8u}) {
        SCOPED_TRACE(threads);
        ScopedThreadCount count(threads);
        D3D8CPU_DEVICE(device, DeviceOptions{.width = kWidth, .height = kHeight,
                                             .presentFlags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER});
        struct Vertex {
            float x, y, z, rhw;
            D3DCOLOR colour;
        };
        const Vertex triangle[3] = {{0, 0, 0.5f, 1, 0xffffffff}, {8, 0, 0.5f, 1, 0xffffffff}, {0, 8, 0.5f, 1, 0xffffffff}};
        ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE), D3D_OK);
        ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof(Vertex)), D3D_OK);
        IDirect3DSurface8* back = nullptr;
        ASSERT_EQ(device->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back), D3D_OK);
        D3DLOCKED_RECT locked{};
        ASSERT_EQ(back->LockRect(&locked, nullptr, 0), D3D_OK);
        for (UINT y = 0; y < kHeight; ++y)
            for (UINT x = 0; x < kWidth; ++x)
                reinterpret_cast<uint32_t*>(static_cast<uint8_t*>(locked.pBits) + y * locked.Pitch)[x] = pattern(x, y);
        ASSERT_EQ(back->UnlockRect(), D3D_OK);
        back->Release();
        device->SetGammaRamp(D3DSGR_NO_CALIBRATION, &ramp);
        const RECT source = {0, 0, kWidth, kHeight};
        const RECT destination = {kRight, kDown, LONG(kWidth) + kRight, LONG(kHeight) + kDown};
        ASSERT_EQ(device->Present(&source, &destination, nullptr, nullptr), D3D_OK);
        FrontBuffer front(device.get());
        unsigned wrong = 0;
        for (UINT y = 0; y < kHeight + kDown + 2; ++y)
            for (UINT x = 0; x < kWidth + kRight + 2; ++x) {
                const bool inFrame = x >= UINT(kRight) && y >= UINT(kDown) && x < kWidth && y < kHeight;
                const uint32_t expected = inFrame ? shown(pattern(x - kRight, y - kDown)) : kBlack;
                if (front.at(x, y) != expected && ++wrong <= 3)
                    ADD_FAILURE() << "(" << x << ", " << y << "): " << std::hex << front.at(x, y) << " expected "
                                  << expected;
            }
        EXPECT_EQ(wrong, 0u);
    }
}

// A 16-bit back buffer (fullscreen in a 16-bit mode: windowed chains take
// the desktop's format) is shown converted to 8 bits per channel.
TEST(Present, ConvertsTheBackBufferFormat) {
    D3D8CPU_DEVICE(device, DeviceOptions{.format = D3DFMT_R5G6B5, .windowed = FALSE});
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    clearRect(device.get(), 8, 0, 16, 16, 0xff00ff00);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(0, 0), 0xffff0000u);
    EXPECT_EQ(front.at(15, 15), 0xff00ff00u);
}

// Depth cleared before a Present is still there after it (visual z_range_test).
TEST(Present, DepthSurvivesPresent) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 32, .height = 32, .depthFormat = D3DFMT_D16_LOCKABLE});
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xffffffff, 0.75f, 0), D3D_OK);
    ASSERT_EQ(device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 0.0f, 0), D3D_OK);
    IDirect3DSurface8* depth = nullptr;
    ASSERT_EQ(device->GetDepthStencilSurface(&depth), D3D_OK);
    D3DLOCKED_RECT locked{};
    ASSERT_EQ(depth->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<const uint16_t*>(locked.pBits)[3], uint16_t(0.75 * 65535 + 0.5));
    ASSERT_EQ(depth->UnlockRect(), D3D_OK);
    depth->Release();
}

// An additional chain presents into its own window, not the device's front buffer.
TEST(Present, AdditionalChainsPresentElsewhere) {
    D3D8CPU_DEVICE(device, DeviceOptions{.width = 16, .height = 16});
    D3DPRESENT_PARAMETERS parameters = presentParameters(DeviceOptions{.width = 16, .height = 16});
    IDirect3DSwapChain8* chain = nullptr;
    ASSERT_EQ(device->CreateAdditionalSwapChain(&parameters, &chain), D3D_OK);
    IDirect3DSurface8* backBuffer = nullptr;
    ASSERT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &backBuffer), D3D_OK);
    IDirect3DSurface8* own = nullptr;
    ASSERT_EQ(device->GetRenderTarget(&own), D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(backBuffer, nullptr), D3D_OK);
    ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffabcdef, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(own, nullptr), D3D_OK);
    ASSERT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    FrontBuffer front(device.get());
    EXPECT_EQ(front.at(1, 1), kBlack);
    own->Release();
    backBuffer->Release();
    chain->Release();
}

}  // namespace
