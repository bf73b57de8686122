// Every benchmark scene (../bench/d3d8-bench, SCENES.md) rendered by the
// reference device (D3DDEVTYPE_REF: the generic kernels on one thread, the
// oracle) and by the HAL device (the fast paths), compared pixel by pixel.
// The tolerances are per scene and say where the fast paths' arithmetic is
// allowed to differ from the generic one:
//   fill, blend, geometry, small_draws: exact — colour interpolation,
//     blending and depth are the same arithmetic on both paths;
//   textured, multitex_fog, particles: 1 of 255 per channel — the fast
//     sampler filters on 0..255 with one scale at the end, the generic one in
//     [0, 1] per texel (ARCHITECTURE.md, "Pixel shading"), so a filtered
//     value can round the other way.
#include <gtest/gtest.h>

#include <d3d8.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "readback.h"
#include "scene.h"
#include "test_device.h"

namespace {

using d3d8cpu::support::DeviceOptions;
using d3d8cpu::support::TestDevice;

// A size other than the benchmark's, small enough for the generic kernels
// under the sanitizers, with tiles cut by both edges.
constexpr UINT kWidth = 320;
constexpr UINT kHeight = 200;

struct SceneTolerance {
    const char* scene;
    unsigned perChannel;
};

constexpr SceneTolerance kTolerances[] = {
    {"fill", 0},     {"blend", 0},        {"geometry", 0},  {"textured", 1},
    {"multitex_fog", 1}, {"particles", 1}, {"small_draws", 0}, {"shader", 0},
};

unsigned toleranceOf(const std::string& scene) {
    for (const SceneTolerance& entry : kTolerances)
        if (scene == entry.scene) return entry.perChannel;
    ADD_FAILURE() << "no tolerance stated for scene " << scene;
    return 0;
}

// The second frame as d3d8-bench draws it, read back before Present. Empty with
// `skipped` set when the scene cannot run on this renderer yet.
d3d8cpu::png::Image renderScene(const std::string& name, D3DDEVTYPE type, std::string& skipped) {
    DeviceOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.format = D3DFMT_X8R8G8B8;
    options.deviceType = type;
    TestDevice device(options);
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed for " << name;
        return {};
    }
    auto scene = d3d8bench::makeScene(name);
    if (!scene) {
        ADD_FAILURE() << "no scene " << name;
        return {};
    }
    skipped = scene->create(device.get(), kWidth, kHeight);
    if (!skipped.empty()) return {};
    // Two frames: the second one runs on what the first left cached
    // (texture views, frozen state), as every benchmark frame does.
    for (int frame = 0; frame < 2; ++frame) {
        EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00202040, 1.0f, 0), D3D_OK);
        EXPECT_EQ(device->BeginScene(), D3D_OK);
        EXPECT_TRUE(scene->draw(device.get()));
        EXPECT_EQ(device->EndScene(), D3D_OK);
    }
    skipped = scene->verify(device.get());
    if (!skipped.empty()) return {};
    d3d8cpu::png::Image image = d3d8cpu::support::renderTargetImage(device.get());
    scene.reset();  // the scene's resources go before the device
    return image;
}

class ReferenceDeviceScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceDeviceScene, FastPathsMatchTheReferenceDevice) {
    const std::string& name = GetParam();
    const unsigned tolerance = toleranceOf(name);
    std::string skipped;
    const d3d8cpu::png::Image reference = renderScene(name, D3DDEVTYPE_REF, skipped);
    if (!skipped.empty()) GTEST_SKIP() << skipped;
    const d3d8cpu::png::Image fast = renderScene(name, D3DDEVTYPE_HAL, skipped);
    ASSERT_TRUE(skipped.empty()) << "HAL skipped what REF rendered: " << skipped;
    ASSERT_EQ(reference.width, int(kWidth));
    ASSERT_EQ(reference.height, int(kHeight));
    ASSERT_EQ(fast.width, reference.width);
    ASSERT_EQ(fast.height, reference.height);

    unsigned worst = 0, outside = 0, differing = 0;
    int firstX = -1, firstY = -1;
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) {
            const uint32_t a = reference.at(x, y), b = fast.at(x, y);
            unsigned largest = 0;
            for (int shift = 0; shift < 24; shift += 8) {
                const int delta = int((a >> shift) & 0xFF) - int((b >> shift) & 0xFF);
                largest = std::max(largest, unsigned(std::abs(delta)));
            }
            worst = std::max(worst, largest);
            if (largest != 0) ++differing;
            if (largest > tolerance) {
                if (outside++ == 0) firstX = x, firstY = y;
            }
        }
    }
    EXPECT_EQ(outside, 0u) << name << ": " << outside << " pixels differ by more than " << tolerance
                           << " (largest " << worst << ", first at " << firstX << "," << firstY << ")";
    // The comparison must see a picture, not two empty frames.
    unsigned notBackground = 0;
    for (uint32_t pixel : reference.argb)
        if ((pixel & 0x00FFFFFF) != 0x00202040) ++notBackground;
    EXPECT_GT(notBackground, reference.argb.size() / 20) << name << " drew almost nothing";
    RecordProperty("pixels_differing", int(differing));
}

INSTANTIATE_TEST_SUITE_P(BenchScenes, ReferenceDeviceScene, ::testing::ValuesIn(d3d8bench::sceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
