// Vertex and index buffers. Locks follow the runtime (reference §2.4): every
// pool can be locked, locks nest, any flag combination is accepted, and a
// DISCARD lock returns the same memory with its contents.
#include "api/buffers.h"

#include "api/api_error.h"
#include "api/device.h"

namespace d3d8cpu::api {

HRESULT BufferStorage::allocate(const char* method, Device& device, UINT length, D3DPOOL pool,
                                std::shared_ptr<core::ResourceMemory>& memory, size_t& videoMemory) {
    videoMemory = 0;
    if (pool == D3DPOOL_DEFAULT) {
        if (!device.reserveVideoMemory(length))
            return failWith(D3DERR_OUTOFVIDEOMEMORY, "%s: %u bytes exceed the available video memory", method, length);
        videoMemory = length;
    }
    memory = core::ResourceMemory::allocate(length);
    if (!memory) {
        device.releaseVideoMemory(videoMemory);
        videoMemory = 0;
        return failWith(E_OUTOFMEMORY, "%s: cannot allocate %u bytes", method, length);
    }
    return D3D_OK;
}

BufferStorage::~BufferStorage() { m_device.releaseVideoMemory(m_videoMemory); }

// SizeToLock 0 means "to the end"; the size is not otherwise checked, only an
// offset that would leave the allocation is refused.
HRESULT BufferStorage::lock(const char* method, UINT offset, UINT size, BYTE** data, DWORD flags) {
    (void)size;
    if (data == nullptr) return invalidCall("%s: NULL data pointer", method);
    // Queued draws read the buffer: a lock that may write where they read
    // waits for them. READONLY does not write, NOOVERWRITE promises not to
    // touch what pending draws use (reference §2.4 on the flags).
    if ((flags & (D3DLOCK_READONLY | D3DLOCK_NOOVERWRITE)) == 0) m_device.flushRendering();
    if (offset > m_memory->size()) {
        *data = nullptr;
        return invalidCall("%s: offset %u beyond the %zu-byte buffer", method, offset, m_memory->size());
    }
    *data = m_memory->data() + offset;
    ++m_lockCount;
    if ((flags & D3DLOCK_READONLY) == 0) m_written = true;
    return D3D_OK;
}

HRESULT BufferStorage::unlock(const char* method) {
    if (m_lockCount == 0) return invalidCall("%s: the buffer is not locked", method);
    if (--m_lockCount == 0 && m_written) {
        m_written = false;
        m_memory->markChanged();
    }
    return D3D_OK;
}

VertexBuffer::VertexBuffer(Device& device, const D3DVERTEXBUFFER_DESC& desc,
                           std::shared_ptr<core::ResourceMemory> memory, size_t videoMemory)
    : ResourceMethods(device, RefPolicy::Standalone, D3DRTYPE_VERTEXBUFFER, desc.Pool, desc.Usage), m_desc(desc),
      m_storage(device, std::move(memory), videoMemory) {}

HRESULT VertexBuffer::create(Device& device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool, VertexBuffer** out) {
    std::shared_ptr<core::ResourceMemory> memory;
    size_t videoMemory = 0;
    const HRESULT hr = BufferStorage::allocate("CreateVertexBuffer", device, length, pool, memory, videoMemory);
    if (FAILED(hr)) return hr;
    D3DVERTEXBUFFER_DESC desc{};
    desc.Format = D3DFMT_VERTEXDATA;
    desc.Type = D3DRTYPE_VERTEXBUFFER;
    desc.Usage = usage;
    desc.Pool = pool;
    desc.Size = length;
    desc.FVF = fvf;
    auto* buffer = new VertexBuffer(device, desc, std::move(memory), videoMemory);
    device.adoptObject(*buffer);
    *out = buffer;
    return D3D_OK;
}

HRESULT VertexBuffer::QueryInterface(REFIID riid, void** ppvObj) {
    return queryInterface(this, riid, ppvObj, {&IID_IDirect3DResource8, &IID_IDirect3DVertexBuffer8});
}

HRESULT VertexBuffer::Lock(UINT OffsetToLock, UINT SizeToLock, BYTE** ppbData, DWORD Flags) {
    auto guard = device().lock();
    return m_storage.lock("IDirect3DVertexBuffer8::Lock", OffsetToLock, SizeToLock, ppbData, Flags);
}

HRESULT VertexBuffer::Unlock() {
    auto guard = device().lock();
    return m_storage.unlock("IDirect3DVertexBuffer8::Unlock");
}

HRESULT VertexBuffer::GetDesc(D3DVERTEXBUFFER_DESC* pDesc) {
    if (pDesc == nullptr) return invalidCall("IDirect3DVertexBuffer8::GetDesc: NULL description pointer");
    *pDesc = m_desc;
    return D3D_OK;
}

IndexBuffer::IndexBuffer(Device& device, const D3DINDEXBUFFER_DESC& desc,
                         std::shared_ptr<core::ResourceMemory> memory, size_t videoMemory)
    : ResourceMethods(device, RefPolicy::Standalone, D3DRTYPE_INDEXBUFFER, desc.Pool, desc.Usage), m_desc(desc),
      m_storage(device, std::move(memory), videoMemory) {}

HRESULT IndexBuffer::create(Device& device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                            IndexBuffer** out) {
    std::shared_ptr<core::ResourceMemory> memory;
    size_t videoMemory = 0;
    const HRESULT hr = BufferStorage::allocate("CreateIndexBuffer", device, length, pool, memory, videoMemory);
    if (FAILED(hr)) return hr;
    D3DINDEXBUFFER_DESC desc{};
    desc.Format = format;
    desc.Type = D3DRTYPE_INDEXBUFFER;
    desc.Usage = usage;
    desc.Pool = pool;
    desc.Size = length;
    auto* buffer = new IndexBuffer(device, desc, std::move(memory), videoMemory);
    device.adoptObject(*buffer);
    *out = buffer;
    return D3D_OK;
}

HRESULT IndexBuffer::QueryInterface(REFIID riid, void** ppvObj) {
    return queryInterface(this, riid, ppvObj, {&IID_IDirect3DResource8, &IID_IDirect3DIndexBuffer8});
}

HRESULT IndexBuffer::Lock(UINT OffsetToLock, UINT SizeToLock, BYTE** ppbData, DWORD Flags) {
    auto guard = device().lock();
    return m_storage.lock("IDirect3DIndexBuffer8::Lock", OffsetToLock, SizeToLock, ppbData, Flags);
}

HRESULT IndexBuffer::Unlock() {
    auto guard = device().lock();
    return m_storage.unlock("IDirect3DIndexBuffer8::Unlock");
}

HRESULT IndexBuffer::GetDesc(D3DINDEXBUFFER_DESC* pDesc) {
    if (pDesc == nullptr) return invalidCall("IDirect3DIndexBuffer8::GetDesc: NULL description pointer");
    *pDesc = m_desc;
    return D3D_OK;
}

}  // namespace d3d8cpu::api
