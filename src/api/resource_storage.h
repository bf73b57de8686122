// Where the texels of one surface or volume live: a ResourceMemory shared
// with the draws that use it, an offset into it and the row and slice pitch.
// This is what the pipeline reads and writes; it never sees COM objects.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/resource_memory.h"

namespace d3d8cpu::api {

struct SurfaceStorage {
    std::shared_ptr<core::ResourceMemory> memory;
    size_t offset = 0;
    uint32_t pitch = 0;       // bytes from one row of blocks to the next
    uint32_t slicePitch = 0;  // bytes from one depth slice to the next (volumes; pitch x block rows otherwise)

    uint8_t* bits() const { return memory->data() + offset; }
};

// Where a SurfaceStorage is, for comparing: no reference held.
struct SurfaceAddress {
    const core::ResourceMemory* memory = nullptr;
    size_t offset = 0;
    uint32_t pitch = 0;
};

}  // namespace d3d8cpu::api
