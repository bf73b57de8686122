// The device's last frozen state groups, kept from draw to draw (issue 6:
// per-draw cost): a group is converted into the pipeline's terms again only
// after a Set* call that can change it, and numbered, so that a queue slot
// (and the renderer's per-draw objects) holding that number holds its contents.
#pragma once

#include <array>
#include <cstdint>

#include <d3d8.h>

#include "pipeline/draw_call.h"

namespace d3d8cpu::api {

class BaseTexture;
class Surface;

// The groups a Set* call may change (Device::stateChanged).
enum FrozenGroup : unsigned {
    kFrozenGeometry = 1,  // vertex layout, VertexState, PrimitiveState
    kFrozenPixel = 2,     // PixelState (the bound textures are checked per draw)
    kFrozenOutput = 4,    // OutputState, RasterState (the targets are checked per draw)
    kFrozenAll = 7,
};

struct FrozenGeometry {
    uint64_t version = 0;
    bool layoutOk = false;
    pipeline::VertexInputLayout layout;
    size_t stream0Extent = 0;  // bytes of a vertex in stream 0 the layout reads (UP copies)
    pipeline::VertexState vertex;
    pipeline::PrimitiveState primitive;
};

// What the pixel group was frozen with besides the states: per stage before
// the cascade's end, the bound texture, its sampled view and LOD.
struct FrozenPixel {
    uint64_t version = 0;     // 0: unused
    uint64_t generation = 0;  // FrozenState::pixelGeneration when converted
    unsigned activeStages = 0;  // stages before the first COLOROP DISABLE
    bool palette = false;       // a palette texture: its palette is copied per draw
    std::array<const BaseTexture*, pipeline::kMaxTextureStages> bound{};
    std::array<const pipeline::SampledTexture*, pipeline::kMaxTextureStages> views{};
    std::array<DWORD, pipeline::kMaxTextureStages> lods{};
    pipeline::PixelState pixel;
};

// A bound target as it was frozen (back buffers trade storages at Present,
// so the storages are compared per draw).
struct FrozenTarget {
    const Surface* surface = nullptr;
    const core::ResourceMemory* memory = nullptr;
    size_t offset = 0;
    uint32_t pitch = 0;
    bool operator==(const FrozenTarget&) const = default;
};

struct FrozenOutput {
    uint64_t version = 0;
    bool drawable = false;  // false: draws change no pixel (freezeOutput's answer)
    FrozenTarget color, depth;
    pipeline::OutputState output;
    pipeline::RasterState raster;
};

struct FrozenState {
    unsigned changed = kFrozenAll;  // groups to convert again at the next draw
    uint64_t lastVersion = 0;       // versions are unique: 1, 2, ... over the device's life
    FrozenGeometry geometry;
    // The pixel group for the last few sets of textures under the current
    // pixel states (applications switch between a few textures: a switch back
    // finds its group, version included, and the renderer its kernels).
    // pixelGeneration counts the Set* calls that changed the pixel states;
    // only entries of the current generation are used.
    static constexpr unsigned kPixelEntries = 4;
    std::array<FrozenPixel, kPixelEntries> pixels;
    unsigned pixel = 0;      // the entry the last draw used
    unsigned nextPixel = 0;  // the entry the next conversion replaces (round robin)
    uint64_t pixelGeneration = 0;
    FrozenOutput output;

    uint64_t nextVersion() { return ++lastVersion; }
};

}  // namespace d3d8cpu::api
