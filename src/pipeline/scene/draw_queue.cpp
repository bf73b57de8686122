// The render thread and the hand-over of frozen draws (draw_queue.h). A slot
// is the API thread's until it is counted in, then the render thread's until
// it is rendered, released and counted out, so the mutex is held only for
// the counts.
#include "pipeline/scene/draw_queue.h"

namespace d3d8cpu::pipeline {

void ClipStatusChange::add(const DrawOutcome& outcome) {
    if (outcome.clipCodes == ScreenPrimitives::ClipCodes::Computed) {
        unionCodes |= outcome.clipUnion;
        intersection &= outcome.clipIntersection;
    } else if (outcome.clipCodes == ScreenPrimitives::ClipCodes::Disabled) {
        cleared = true;
        unionCodes = 0;
        intersection = 0;
    }
}

void ClipStatusChange::applyTo(uint32_t& clipUnion, uint32_t& clipIntersection) const {
    if (cleared) {
        clipUnion = unionCodes;
        clipIntersection = intersection;
    } else {
        clipUnion |= unionCodes;
        clipIntersection &= intersection;
    }
}

DrawQueue::DrawQueue(const RendererOptions& options)
    : m_renderer(options), m_deferred(!options.reference && options.threads > 1) {
    if (!m_deferred) return;
    m_slots.resize(kCapacity);
    m_thread = std::thread([this] { renderLoop(); });
}

DrawQueue::~DrawQueue() {
    if (!m_deferred) return;
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_work.notify_one();
    m_thread.join();
}

void DrawQueue::submit(DrawCall&& draw) {
    if (!m_deferred) {
        m_clip.add(m_renderer.draw(draw));
        return;
    }
    const bool big = draw.input.primitiveCount >= kBigDrawPrimitives;
    const size_t bytes = draw.input.copiedBytes;
    size_t slot;
    {
        std::unique_lock lock(m_mutex);
        // A full ring lets the API thread go on once it is half empty.
        if (m_count == kCapacity || !roomFor(kCapacity, bytes)) waitForRoom(lock, kCapacity / 2, bytes);
        slot = (m_head + m_count) % kCapacity;
    }
    m_slots[slot] = std::move(draw);
    std::lock_guard lock(m_mutex);
    ++m_count;
    m_bytes += bytes;
    if (big || m_count >= kWakeBatch) wakeRenderThread();
}

ClipStatusChange DrawQueue::finish() {
    std::unique_lock lock(m_mutex);
    if (m_count != 0) waitForRoom(lock, 0, 0);
    const ClipStatusChange change = m_clip;
    m_clip = ClipStatusChange{};
    return change;
}

// With m_mutex held: at most `count` draws queued, and `bytes` more fit in
// the budget (always true of an empty queue).
bool DrawQueue::roomFor(size_t count, size_t bytes) const {
    return m_count <= count && (m_count == 0 || m_bytes + bytes <= kByteBudget);
}

void DrawQueue::waitForRoom(std::unique_lock<std::mutex>& lock, size_t count, size_t bytes) {
    m_apiWaiting = true;
    m_waitCount = count;
    m_waitBytes = bytes;
    wakeRenderThread();
    m_space.wait(lock, [&] { return roomFor(count, bytes); });
    m_apiWaiting = false;
}

// With m_mutex held.
void DrawQueue::wakeRenderThread() {
    if (!m_renderSleeping || m_wake) return;
    m_wake = true;
    m_work.notify_one();
}

void DrawQueue::renderLoop() {
    std::unique_lock lock(m_mutex);
    for (;;) {
        if (m_count == 0) {
            if (m_stop) return;  // everything is rendered
            m_renderSleeping = true;
            m_work.wait(lock, [this] { return m_stop || m_wake; });
            m_renderSleeping = false;
            m_wake = false;
            continue;
        }
        DrawCall& draw = m_slots[m_head];
        const size_t bytes = draw.input.copiedBytes;
        lock.unlock();
        const DrawOutcome outcome = m_renderer.draw(draw);
        {
            // Lets go of what the draw held (buffers, textures, targets, user
            // data) now, not when the slot is reused.
            DrawCall done = std::move(draw);
        }
        lock.lock();
        m_clip.add(outcome);
        m_head = (m_head + 1) % kCapacity;
        --m_count;
        m_bytes -= bytes;
        if (m_apiWaiting && roomFor(m_waitCount, m_waitBytes)) m_space.notify_one();
    }
}

}  // namespace d3d8cpu::pipeline
