// Same bits at any thread count (issue 6): every d3d8-bench scene and every
// example scene is rendered on devices created with D3D8CPU_THREADS=1, 2 and
// 8, and the frames must be equal byte for byte. Blended overlapping quads
// (fill, blend, particles), depth-tested meshes and thousands of small draws
// are all in there, so a tile rendered out of submission order, or by two
// threads at once, changes the picture.
#include <gtest/gtest.h>

#include <string>

#include "example_scenes.h"
#include "scene.h"
#include "support/readback.h"
#include "support/scoped_thread_count.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

constexpr unsigned kThreadCounts[] = {1, 2, 8};
// Big enough for several rows and columns of 64x64 tiles, small enough to be quick.
constexpr UINT kBenchWidth = 384, kBenchHeight = 256;

// One frame of a bench scene as d3d8-bench draws it (two frames, so that state
// carried from frame to frame is covered); empty when the scene skips.
png::Image benchFrame(const std::string& name, unsigned threads, std::string& skipped) {
    support::TestDevice device({.width = kBenchWidth,
                                .height = kBenchHeight,
                                .format = D3DFMT_X8R8G8B8,
                                .behavior = D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                .threads = threads});
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed";
        return {};
    }
    auto scene = d3d8bench::makeScene(name);
    skipped = scene->create(device.get(), kBenchWidth, kBenchHeight);
    if (!skipped.empty()) return {};
    for (int frame = 0; frame < 2; ++frame) {
        EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00202040, 1.0f, 0), D3D_OK);
        EXPECT_EQ(device->BeginScene(), D3D_OK);
        EXPECT_TRUE(scene->draw(device.get()));
        EXPECT_EQ(device->EndScene(), D3D_OK);
    }
    png::Image image = support::renderTargetImage(device.get());
    scene.reset();  // its resources go before the device
    return image;
}

class BenchSceneThreads : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchSceneThreads, SameBytesForEveryThreadCount) {
    std::string skipped;
    const png::Image one = benchFrame(GetParam(), 1, skipped);
    if (!skipped.empty()) GTEST_SKIP() << skipped;
    ASSERT_EQ(one.argb.size(), size_t(kBenchWidth) * kBenchHeight);
    for (unsigned threads : kThreadCounts) {
        if (threads == 1) continue;
        const png::Image other = benchFrame(GetParam(), threads, skipped);
        ASSERT_EQ(other.argb.size(), one.argb.size()) << threads << " threads";
        size_t differing = 0;
        for (size_t i = 0; i < one.argb.size(); ++i) differing += one.argb[i] != other.argb[i];
        EXPECT_EQ(differing, 0u) << threads << " threads against 1";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BenchSceneThreads, ::testing::ValuesIn(d3d8bench::sceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

png::Image exampleFrame(const examples::ExampleScene& scene, unsigned threads) {
    support::ScopedThreadCount count(threads);
    IDirect3D8* d3d = Direct3DCreate8(D3D_SDK_VERSION);
    IDirect3DDevice8* device = d3d ? examples::createDevice(d3d) : nullptr;
    png::Image image;
    if (device) {
        EXPECT_TRUE(scene.render(device));
        EXPECT_TRUE(examples::readRenderTarget(device, image));
        EXPECT_EQ(device->Release(), 0u);
    } else {
        ADD_FAILURE() << "CreateDevice failed";
    }
    if (d3d) d3d->Release();
    return image;
}

class ExampleSceneThreads : public ::testing::TestWithParam<examples::ExampleScene> {};

TEST_P(ExampleSceneThreads, SameBytesForEveryThreadCount) {
    const png::Image one = exampleFrame(GetParam(), 1);
    ASSERT_FALSE(one.argb.empty());
    for (unsigned threads : kThreadCounts) {
        if (threads == 1) continue;
        const png::Image other = exampleFrame(GetParam(), threads);
        EXPECT_TRUE(other.argb == one.argb) << threads << " threads against 1";
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleSceneThreads, ::testing::ValuesIn(examples::exampleScenes()),
                         [](const ::testing::TestParamInfo<examples::ExampleScene>& info) {
                             return std::string(info.param.name);
                         });

}  // namespace
}  // namespace d3d8cpu::test
