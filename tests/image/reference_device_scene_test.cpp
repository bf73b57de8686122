// The REF device (generic kernels, one thread: the oracle) against HAL (the
// fast paths, every thread) on every d3d8-bench scene. Tolerance per scene,
// in 8-bit steps per channel: 0 where the fast paths do the generic
// arithmetic (output kernels, untextured shading: ARCHITECTURE.md,
// "Rasteriser and output"), 1 where the fast samplers filter raw 0..255
// values and scale once (within 1e-6 of the generic result before the
// output rounds it, "Pixel shading").
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "scene.h"
#include "support/readback.h"

namespace d3d8cpu::test {
namespace {

constexpr UINT kWidth = 320, kHeight = 240;

unsigned tolerance(const std::string& scene) {
    static const std::map<std::string, unsigned> perScene = {
        {"fill", 0}, {"blend", 0}, {"geometry", 0}, {"textured", 1},
        {"multitex_fog", 1}, {"particles", 1}, {"small_draws", 1}, {"shader", 0}};
    return perScene.at(scene);
}

// The scene's second frame on a device of `type`; empty when it skips.
png::Image sceneFrame(const std::string& name, D3DDEVTYPE type, std::string& skipped) {
    IDirect3D8* d3d = Direct3DCreate8(D3D_SDK_VERSION);
    if (!d3d) {
        ADD_FAILURE() << "Direct3DCreate8 failed";
        return {};
    }
    D3DPRESENT_PARAMETERS pp;
    std::memset(&pp, 0, sizeof pp);
    pp.BackBufferWidth = kWidth;
    pp.BackBufferHeight = kHeight;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    IDirect3DDevice8* device = nullptr;
    png::Image image;
    if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, type, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp,
                                 &device))) {
        ADD_FAILURE() << "CreateDevice failed";
        d3d->Release();
        return {};
    }
    {
        auto scene = d3d8bench::makeScene(name);
        skipped = scene->create(device, kWidth, kHeight);
        if (skipped.empty()) {
            for (int frame = 0; frame < 2; ++frame) {
                EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00202040, 1.0f, 0), D3D_OK);
                EXPECT_EQ(device->BeginScene(), D3D_OK);
                EXPECT_TRUE(scene->draw(device));
                EXPECT_EQ(device->EndScene(), D3D_OK);
            }
            image = support::renderTargetImage(device);
        }
    }
    EXPECT_EQ(device->Release(), 0u);
    d3d->Release();
    return image;
}

class ReferenceDeviceScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceDeviceScene, HalMatchesRefWithinTheSceneTolerance) {
    std::string skipped;
    const png::Image ref = sceneFrame(GetParam(), D3DDEVTYPE_REF, skipped);
    if (!skipped.empty()) GTEST_SKIP() << skipped;
    const png::Image hal = sceneFrame(GetParam(), D3DDEVTYPE_HAL, skipped);
    ASSERT_EQ(ref.argb.size(), size_t(kWidth) * kHeight);
    ASSERT_EQ(hal.argb.size(), ref.argb.size());
    unsigned worst = 0;
    size_t beyond = 0;
    for (size_t i = 0; i < ref.argb.size(); ++i) {
        unsigned pixelWorst = 0;
        for (int shift = 0; shift < 24; shift += 8) {
            const int a = int(ref.argb[i] >> shift & 0xff), b = int(hal.argb[i] >> shift & 0xff);
            pixelWorst = std::max(pixelWorst, unsigned(std::abs(a - b)));
        }
        worst = std::max(worst, pixelWorst);
        beyond += pixelWorst > tolerance(GetParam());
    }
    EXPECT_EQ(beyond, 0u) << "largest difference " << worst << ", tolerance " << tolerance(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceDeviceScene, ::testing::ValuesIn(d3d8bench::sceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace d3d8cpu::test
