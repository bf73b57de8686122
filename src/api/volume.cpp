// IDirect3DVolume8: the level of a volume texture, its container and LockBox.
#include "api/volume.h"

#include "api/api_error.h"
#include "api/base_texture.h"
#include "api/device.h"
#include "api/lock_rules.h"
#include "format/surface_layout.h"

namespace d3d8cpu::api {

namespace {
void zeroLockedBox(D3DLOCKED_BOX* locked) {
    locked->pBits = nullptr;
    locked->RowPitch = 0;
    locked->SlicePitch = 0;
}
}  // namespace

Volume::Volume(Device& device, BaseTexture& container, const D3DVOLUME_DESC& desc, UINT level, bool lockable)
    : DeviceObject(device, RefPolicy::Contained, &container), m_desc(desc), m_texture(container), m_level(level),
      m_lockable(lockable) {}

HRESULT Volume::QueryInterface(REFIID riid, void** ppvObj) {
    return queryInterface(this, riid, ppvObj, {&IID_IDirect3DVolume8});
}

HRESULT Volume::GetDevice(IDirect3DDevice8** ppDevice) {
    if (ppDevice == nullptr) return invalidCall("IDirect3DVolume8::GetDevice: NULL output pointer");
    device().AddRef();
    *ppDevice = &device();
    return D3D_OK;
}

HRESULT Volume::SetPrivateData(REFGUID refguid, const void* data, DWORD data_size, DWORD flags) {
    auto guard = device().lock();
    return privateData().set("IDirect3DVolume8::SetPrivateData", refguid, data, data_size, flags);
}

HRESULT Volume::GetPrivateData(REFGUID refguid, void* pData, DWORD* pSizeOfData) {
    auto guard = device().lock();
    return privateData().get("IDirect3DVolume8::GetPrivateData", refguid, pData, pSizeOfData);
}

HRESULT Volume::FreePrivateData(REFGUID refguid) {
    auto guard = device().lock();
    return privateData().free("IDirect3DVolume8::FreePrivateData", refguid);
}

// The volume texture's interfaces give the texture; IID_IDirect3DVolume8
// gives E_NOINTERFACE with NULL (reference §2.11).
HRESULT Volume::GetContainer(REFIID riid, void** ppContainer) {
    if (ppContainer == nullptr) return invalidCall("IDirect3DVolume8::GetContainer: NULL output pointer");
    return m_texture.comPointer()->QueryInterface(riid, ppContainer);
}

HRESULT Volume::GetDesc(D3DVOLUME_DESC* pDesc) {
    if (pDesc == nullptr) return invalidCall("IDirect3DVolume8::GetDesc: NULL description pointer");
    *pDesc = m_desc;
    return D3D_OK;
}

HRESULT Volume::LockBox(D3DLOCKED_BOX* locked_box, const D3DBOX* box, DWORD flags) {
    auto guard = device().lock();
    device().flushRendering();  // queued draws may sample it
    if (locked_box == nullptr) return invalidCall("IDirect3DVolume8::LockBox: NULL locked-box pointer");
    if (!m_lockable) {
        zeroLockedBox(locked_box);
        return invalidCall("IDirect3DVolume8::LockBox: a DEFAULT-pool volume without DYNAMIC usage is not lockable");
    }
    if (m_locked) {
        zeroLockedBox(locked_box);
        return invalidCall("IDirect3DVolume8::LockBox: the volume is already locked");
    }
    const format::FormatInfo& info = m_texture.formatInfo();
    TexelBox region{0, 0, 0, m_desc.Width, m_desc.Height, m_desc.Depth};
    if (box != nullptr) {
        region = boxFromD3DBox(*box);
        // Partial blocks fail in every pool for volumes.
        if (!lockBoxValid(info, region, m_desc.Width, m_desc.Height, m_desc.Depth, LockCheck::BlockAligned)) {
            zeroLockedBox(locked_box);
            return invalidCall("IDirect3DVolume8::LockBox: box {%u,%u,%u - %u,%u,%u} is empty, outside the %ux%ux%u "
                               "volume or not block-aligned",
                               box->Left, box->Top, box->Front, box->Right, box->Bottom, box->Back, m_desc.Width,
                               m_desc.Height, m_desc.Depth);
        }
    }
    const SurfaceStorage where = m_texture.storage(0, m_level);
    locked_box->pBits =
        where.bits() + format::blockOffset(info, where.pitch, where.slicePitch, region.left, region.top, region.front);
    locked_box->RowPitch = INT(where.pitch);
    locked_box->SlicePitch = INT(where.slicePitch);
    m_locked = true;
    m_lockFlags = flags;
    m_texture.lockedForWrite(0, m_level, region, flags);
    return D3D_OK;
}

HRESULT Volume::UnlockBox() {
    auto guard = device().lock();
    if (!m_locked) return invalidCall("IDirect3DVolume8::UnlockBox: the volume is not locked");
    m_locked = false;
    if ((m_lockFlags & D3DLOCK_READONLY) == 0) m_texture.storage(0, m_level).memory->markChanged();
    return D3D_OK;
}

}  // namespace d3d8cpu::api
