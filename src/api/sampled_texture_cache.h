// The sampled views (pipeline::SampledTexture) of the textures draws bind,
// kept from draw to draw so that freezing a draw builds and allocates nothing
// while the textures stay the same (issue 6: per-draw cost).
#pragma once

#include <array>
#include <memory>

#include "pipeline/pixel/pixel_state.h"

namespace d3d8cpu::api {

class BaseTexture;

class SampledTextureCache {
public:
    // The view of `texture` as a draw samples it now; call after
    // prepareForDraw(). A cached view is reused while the memory the texture
    // is sampled from is the same: a view holds that memory, so a new device
    // copy (after an eviction) never has the address of the one cached.
    // The reference is the cache's: valid until the next view() or forget().
    const std::shared_ptr<const pipeline::SampledTexture>& view(BaseTexture& texture);
    // The texture object at `object` is going away.
    void forget(const void* object);

private:
    static std::shared_ptr<const pipeline::SampledTexture> build(BaseTexture& texture);

    struct Entry {
        const void* object = nullptr;
        std::shared_ptr<const pipeline::SampledTexture> view;
    };
    std::array<Entry, 16> m_entries;  // a few textures per frame is the common case
    unsigned m_next = 0;              // the entry a miss replaces (round robin)
};

}  // namespace d3d8cpu::api
