// Building and reusing the sampled views of textures (sampled_texture_cache.h).
#include "api/sampled_texture_cache.h"

#include "api/base_texture.h"
#include "api/device_object.h"

namespace d3d8cpu::api {
namespace {

pipeline::TextureType textureTypeOf(D3DRESOURCETYPE type) {
    switch (type) {
    case D3DRTYPE_TEXTURE: return pipeline::TextureType::Texture2D;
    case D3DRTYPE_CUBETEXTURE: return pipeline::TextureType::Cube;
    case D3DRTYPE_VOLUMETEXTURE: return pipeline::TextureType::Volume;
    default: return pipeline::TextureType::None;
    }
}

const void* keyOf(const BaseTexture& texture) { return static_cast<const DeviceObject*>(&texture); }

}  // namespace

const std::shared_ptr<const pipeline::SampledTexture>& SampledTextureCache::view(BaseTexture& texture) {
    static const std::shared_ptr<const pipeline::SampledTexture> none;
    if (textureTypeOf(texture.type()) == pipeline::TextureType::None) return none;
    const void* key = keyOf(texture);
    const core::ResourceMemory* sampled = texture.sampledMemory();
    for (Entry& e : m_entries) {
        if (e.object == key && e.view->levels.front().memory.get() == sampled) return e.view;
    }
    Entry* slot = nullptr;
    for (Entry& e : m_entries) {
        if (e.object == key) slot = &e;  // the same texture, now sampled from other memory
    }
    if (!slot) {
        slot = &m_entries[m_next];
        m_next = (m_next + 1) % m_entries.size();
    }
    slot->object = key;
    slot->view = build(texture);
    return slot->view;
}

void SampledTextureCache::forget(const void* object) {
    for (Entry& e : m_entries) {
        if (e.object == object) e = Entry{};
    }
}

// A view on cache lines of its own: the render thread reads it every draw,
// while the API thread changes the reference count beside it (make_shared
// puts the count just before the object).
struct alignas(64) SampledTextureBox {
    pipeline::SampledTexture value;
};

// Each face's and level's memory as the draw must read it, shared so that
// the draw keeps it alive.
std::shared_ptr<const pipeline::SampledTexture> SampledTextureCache::build(BaseTexture& texture) {
    const auto box = std::make_shared<SampledTextureBox>();
    pipeline::SampledTexture* sampled = &box->value;
    sampled->type = textureTypeOf(texture.type());
    sampled->format = &texture.formatInfo();
    sampled->levelCount = texture.levelCount();
    sampled->faceCount = texture.faceCount();
    sampled->levels.reserve(size_t(sampled->levelCount) * sampled->faceCount);
    for (UINT face = 0; face < sampled->faceCount; ++face) {
        for (UINT level = 0; level < sampled->levelCount; ++level) {
            const SurfaceStorage storage = texture.sampledStorage(face, level);
            const format::SurfaceLayout& layout = texture.levelLayout(level);
            pipeline::TextureLevel view;
            view.memory = storage.memory;
            view.offset = storage.offset;
            view.pitch = storage.pitch;
            view.slicePitch = storage.slicePitch;
            view.width = layout.width;
            view.height = layout.height;
            view.depth = layout.depth;
            sampled->levels.push_back(std::move(view));
        }
    }
    return std::shared_ptr<const pipeline::SampledTexture>(box, sampled);
}

}  // namespace d3d8cpu::api
