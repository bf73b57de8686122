// The internal side of IDirect3DBaseTexture8, shared by 2-D, cube and volume
// textures: the memory of every face and level, the dirty regions, and the
// separate device copy of MANAGED textures -- what SetTexture binds and what
// a draw samples.
//
// Pools (reference §1.4.9): one copy serves the application and the draws
// for DEFAULT (DYNAMIC or not), SYSTEMMEM and SCRATCH textures. A MANAGED
// texture keeps the application's copy (what Lock returns) and a device copy
// (what draws sample), refreshed from the dirty regions when it is drawn or
// PreLoad'ed and dropped by ResourceManagerDiscardBytes.
#pragma once

#include <d3d8.h>

#include <array>
#include <memory>

#include "api/dirty_region.h"
#include "api/resource.h"
#include "api/resource_storage.h"
#include "api/texture_layout.h"

namespace d3d8cpu::api {

// Validated creation parameters of any texture (faces 6 for cube textures,
// depth 1 unless a volume texture; levels already resolved from 0).
struct TextureCreation {
    D3DRESOURCETYPE type;
    UINT width, height, depth;
    UINT levels;
    UINT faces;
    DWORD usage;
    D3DFORMAT format;
    D3DPOOL pool;
};

// A texture's memory before the texture object exists.
struct TextureAllocation {
    std::optional<TextureLayout> layout;
    std::shared_ptr<core::ResourceMemory> memory;
    size_t videoMemory = 0;
};

class BaseTexture : public Resource {
public:
    ~BaseTexture() override;

    // Lays out and allocates the memory of a texture (nothing is allocated
    // when a size is absurd). D3D_OK, E_OUTOFMEMORY or D3DERR_OUTOFVIDEOMEMORY.
    static HRESULT allocate(const char* method, Device& device, const TextureCreation& creation,
                            TextureAllocation& out);

    D3DFORMAT format() const { return m_creation.format; }
    const format::FormatInfo& formatInfo() const { return m_layout.format(); }
    UINT levelCount() const { return m_layout.levelCount(); }
    UINT faceCount() const { return m_layout.faceCount(); }
    const TextureLayout& layout() const { return m_layout; }
    const format::SurfaceLayout& levelLayout(UINT level) const { return m_layout.at(0, level).layout; }

    // The application's copy of a face and level: what LockRect / LockBox return.
    SurfaceStorage storage(UINT face, UINT level) const;
    // What a draw samples: the device copy of a MANAGED texture once
    // prepareForDraw() has made one, otherwise the application's copy.
    SurfaceStorage sampledStorage(UINT face, UINT level) const;
    // Which memory sampledStorage() gives (every face and level is in it),
    // without a copy of the reference: a draw's freeze asks every time.
    const core::ResourceMemory* sampledMemory() const { return m_deviceMemory ? m_deviceMemory.get() : m_memory.get(); }
    // storage()'s memory, offset and pitch, without a copy of the reference.
    SurfaceAddress storageAddress(UINT face, UINT level) const;
    // Called by a draw (and PreLoad) before sampling: a MANAGED texture
    // uploads its dirty regions (everything after an eviction).
    void prepareForDraw();
    // ResourceManagerDiscardBytes: the device copy goes; the next draw uploads again.
    void evictDeviceCopy();

    // A lock of a level for writing: dirties the locked box unless the lock
    // is READONLY or NO_DIRTY_UPDATE.
    void lockedForWrite(UINT face, UINT level, const TexelBox& box, DWORD flags);
    // The device wrote texels of a level (CopyRects, GetFrontBuffer, rendering).
    void contentsChanged(UINT face, UINT level, const TexelBox& box);
    // AddDirtyRect / AddDirtyBox: NULL dirties the face; a box must lie inside level 0.
    HRESULT addDirty(const char* method, UINT face, const TexelBox* box);
    DirtyRegion& dirtyRegion(UINT face) { return m_dirty[face]; }

    // IDirect3DBaseTexture8::SetLOD / GetLOD: only MANAGED textures keep a LOD.
    DWORD setLod(DWORD lod);
    DWORD lod() const { return m_lod; }

    void preLoad() override { prepareForDraw(); }

    // True while any level (of any face) is locked.
    virtual bool anyLevelLocked() const = 0;

protected:
    BaseTexture(Device& device, const TextureCreation& creation, TextureAllocation allocation);

    const TextureCreation& creation() const { return m_creation; }

private:
    void copyToDeviceCopy(UINT face, UINT level, const TexelBox& box);

    const TextureCreation m_creation;
    const TextureLayout m_layout;
    const std::shared_ptr<core::ResourceMemory> m_memory;
    std::shared_ptr<core::ResourceMemory> m_deviceMemory;  // MANAGED only, while uploaded
    std::array<DirtyRegion, 6> m_dirty;
    size_t m_videoMemory;  // DEFAULT: the texture; MANAGED: its device copy
    DWORD m_lod = 0;
};

// The IDirect3DBaseTexture8 methods, written once for the three texture classes.
template <class Interface, class Base>
class TextureMethods : public ResourceMethods<Interface, Base> {
public:
    using ResourceMethods<Interface, Base>::ResourceMethods;

    DWORD STDMETHODCALLTYPE SetLOD(DWORD LODNew) override {
        auto guard = this->device().lock();
        return this->setLod(LODNew);
    }
    DWORD STDMETHODCALLTYPE GetLOD() override { return this->lod(); }
    DWORD STDMETHODCALLTYPE GetLevelCount() override { return this->levelCount(); }
};

}  // namespace d3d8cpu::api
