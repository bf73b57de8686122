// The thread-count device option (D3D8CPU_THREADS): positive decimal counts
// are taken, anything else means every core, REF devices use one thread;
// a created device keeps the count the variable said at creation.
#include <d3d8.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "api/device.h"
#include "api/device_threads.h"
#include "core/worker_pool.h"

namespace {

using d3d8cpu::api::renderThreadOption;

unsigned everyCore() {
    const unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : std::min(cores, d3d8cpu::core::kMaxThreads);
}

TEST(RenderThreadOption, PositiveCountsAreTaken) {
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_HAL, "1"), 1u);
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_HAL, "2"), 2u);
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_HAL, "8"), 8u);
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_HAL, "1000"), d3d8cpu::core::kMaxThreads);
}

TEST(RenderThreadOption, UnsetOrInvalidMeansEveryCore) {
    for (const char* value : {static_cast<const char*>(nullptr), "", "0", "-3", "two", "4x", " "}) {
        EXPECT_EQ(renderThreadOption(D3DDEVTYPE_HAL, value), everyCore()) << (value ? value : "(unset)");
    }
}

TEST(RenderThreadOption, ReferenceDeviceUsesOneThread) {
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_REF, "8"), 1u);
    EXPECT_EQ(renderThreadOption(D3DDEVTYPE_REF, nullptr), 1u);
}

unsigned createdDeviceThreads(D3DDEVTYPE type, const char* value) {
    const char* old = std::getenv("D3D8CPU_THREADS");
    const std::string saved = old ? old : "";
    if (value) setenv("D3D8CPU_THREADS", value, 1);
    else unsetenv("D3D8CPU_THREADS");
    IDirect3D8* d3d = Direct3DCreate8(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS parameters;
    std::memset(&parameters, 0, sizeof parameters);
    parameters.BackBufferWidth = 16;
    parameters.BackBufferHeight = 16;
    parameters.BackBufferFormat = D3DFMT_X8R8G8B8;
    parameters.BackBufferCount = 1;
    parameters.SwapEffect = D3DSWAPEFFECT_DISCARD;
    parameters.Windowed = TRUE;
    IDirect3DDevice8* device = nullptr;
    unsigned threads = 0;
    if (d3d && SUCCEEDED(d3d->CreateDevice(D3DADAPTER_DEFAULT, type, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                           &parameters, &device))) {
        // Changing the variable later does not change the device.
        setenv("D3D8CPU_THREADS", "5", 1);
        threads = static_cast<d3d8cpu::api::Device*>(device)->renderThreads();
        device->Release();
    }
    if (d3d) d3d->Release();
    if (old) setenv("D3D8CPU_THREADS", saved.c_str(), 1);
    else unsetenv("D3D8CPU_THREADS");
    return threads;
}

TEST(RenderThreadOption, ReadWhenTheDeviceIsCreated) {
    EXPECT_EQ(createdDeviceThreads(D3DDEVTYPE_HAL, "3"), 3u);
    EXPECT_EQ(createdDeviceThreads(D3DDEVTYPE_HAL, nullptr), everyCore());
    EXPECT_EQ(createdDeviceThreads(D3DDEVTYPE_REF, "3"), 1u);
}

}  // namespace
