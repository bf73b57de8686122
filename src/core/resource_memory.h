// The bytes behind a resource (a texture's levels, a surface, a buffer).
// Shared between the resource and the draws that still read or write it, so
// that a queued draw keeps its memory alive; the version lets the pipeline's
// caches (converted textures, say) notice that the contents changed.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace d3d8cpu::core {

// On cache lines of its own: the render thread reads the data pointer and
// changes the version every draw, while the API thread changes the reference
// count (in a block shared_ptr allocates apart, which must not share a line).
class alignas(64) ResourceMemory {
public:
    // Zero-filled, 64-byte aligned. Returns nullptr when the allocation fails.
    static std::shared_ptr<ResourceMemory> allocate(size_t bytes);

    ~ResourceMemory();
    ResourceMemory(const ResourceMemory&) = delete;
    ResourceMemory& operator=(const ResourceMemory&) = delete;

    uint8_t* data() { return m_data; }
    const uint8_t* data() const { return m_data; }
    size_t size() const { return m_size; }

    // Bumped by whoever changes the contents (unlock, copy, render).
    uint64_t version() const { return m_version.load(std::memory_order_acquire); }
    void markChanged() { m_version.fetch_add(1, std::memory_order_acq_rel); }

private:
    ResourceMemory(uint8_t* data, size_t size) : m_data(data), m_size(size) {}

    uint8_t* m_data;
    size_t m_size;
    std::atomic<uint64_t> m_version{0};
};

}  // namespace d3d8cpu::core
