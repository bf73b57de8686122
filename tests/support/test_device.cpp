// Headless test devices (see test_device.h).
#include "test_device.h"

#include <gtest/gtest.h>

#include <cstring>
#include <optional>

#include "scoped_thread_count.h"

namespace d3d8cpu::support {

D3DPRESENT_PARAMETERS presentParameters(const DeviceOptions& options) {
    D3DPRESENT_PARAMETERS parameters;
    std::memset(&parameters, 0, sizeof parameters);
    parameters.BackBufferWidth = options.width;
    parameters.BackBufferHeight = options.height;
    parameters.BackBufferFormat = options.format;
    parameters.BackBufferCount = options.backBufferCount;
    parameters.MultiSampleType = options.multiSample;
    parameters.SwapEffect = options.swapEffect;
    parameters.Windowed = options.windowed;
    parameters.EnableAutoDepthStencil = options.autoDepthStencil;
    parameters.AutoDepthStencilFormat = options.autoDepthStencil ? options.depthFormat : D3DFMT_UNKNOWN;
    parameters.Flags = options.presentFlags;
    return parameters;
}

TestDevice::TestDevice(const DeviceOptions& options) {
    m_d3d = Direct3DCreate8(D3D_SDK_VERSION);
    if (m_d3d == nullptr) return;
    D3DPRESENT_PARAMETERS parameters = presentParameters(options);
    std::optional<ScopedThreadCount> threads;
    if (options.threads != 0) threads.emplace(options.threads);
    m_result = m_d3d->CreateDevice(D3DADAPTER_DEFAULT, options.deviceType, nullptr, options.behavior, &parameters,
                                   &m_device);
    if (FAILED(m_result)) m_device = nullptr;
}

TestDevice::~TestDevice() {
    if (m_device != nullptr) {
        EXPECT_EQ(m_device->Release(), 0u) << "the device kept hidden references";
    }
    if (m_d3d != nullptr) {
        EXPECT_EQ(m_d3d->Release(), 0u) << "IDirect3D8 kept hidden references";
    }
}

bool multisampleSupported(const TestDevice& device, D3DFORMAT format, D3DMULTISAMPLE_TYPE type) {
    return SUCCEEDED(device.direct3d()->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, format, TRUE,
                                                                    type));
}

}  // namespace d3d8cpu::support
