// Headless devices for the tests that go through the public API: a windowed
// swap chain with no window (both HWNDs NULL), 640x480 A8R8G8B8 with an auto
// D24S8 depth buffer unless the options say otherwise -- the set-up of the
// conformance tests (reference §1.1, §3).
#pragma once

#include <d3d8.h>

namespace d3d8cpu::support {

struct DeviceOptions {
    UINT width = 640;
    UINT height = 480;
    D3DFORMAT format = D3DFMT_A8R8G8B8;
    UINT backBufferCount = 1;
    D3DSWAPEFFECT swapEffect = D3DSWAPEFFECT_DISCARD;
    BOOL autoDepthStencil = TRUE;
    D3DFORMAT depthFormat = D3DFMT_D24S8;
    DWORD presentFlags = 0;  // e.g. D3DPRESENTFLAG_LOCKABLE_BACKBUFFER
    D3DMULTISAMPLE_TYPE multiSample = D3DMULTISAMPLE_NONE;
    BOOL windowed = TRUE;  // FALSE: fullscreen in a display mode of the back buffer's size and format
    DWORD behavior = D3DCREATE_SOFTWARE_VERTEXPROCESSING;
    D3DDEVTYPE deviceType = D3DDEVTYPE_HAL;  // REF: the generic kernels on one thread
    // Non-zero: D3D8CPU_THREADS while the device is created (it reads the
    // variable once, then), for the tests that compare thread counts.
    unsigned threads = 0;
};

// The presentation parameters `options` describe.
D3DPRESENT_PARAMETERS presentParameters(const DeviceOptions& options);

// A device and its IDirect3D8. The destructor releases both and records a
// test failure if the device's last Release does not return 0 (nothing may
// keep hidden device references, reference §2.1).
class TestDevice {
public:
    explicit TestDevice(const DeviceOptions& options = {});
    ~TestDevice();
    TestDevice(const TestDevice&) = delete;
    TestDevice& operator=(const TestDevice&) = delete;

    IDirect3DDevice8* get() const { return m_device; }
    IDirect3DDevice8* operator->() const { return m_device; }
    IDirect3D8* direct3d() const { return m_d3d; }
    explicit operator bool() const { return m_device != nullptr; }
    HRESULT creationResult() const { return m_result; }

private:
    IDirect3D8* m_d3d = nullptr;
    IDirect3DDevice8* m_device = nullptr;
    HRESULT m_result = E_FAIL;
};

// Whether the device can make `format` surfaces with `type` samples
// (CheckDeviceMultiSampleType): tests of multisampling skip when it cannot,
// as the conformance tests do.
bool multisampleSupported(const TestDevice& device, D3DFORMAT format, D3DMULTISAMPLE_TYPE type);

// The reference count of a COM object, measured as AddRef then Release.
template <class T>
ULONG refCount(T* object) {
    object->AddRef();
    return object->Release();
}

}  // namespace d3d8cpu::support

// Declares `device` (a d3d8cpu::support::TestDevice built from the optional
// options) and stops the test if CreateDevice failed.
#define D3D8CPU_DEVICE(device, ...)                                 \
    ::d3d8cpu::support::TestDevice device{__VA_ARGS__};             \
    ASSERT_TRUE(device) << "CreateDevice failed: " << std::hex << device.creationResult()
