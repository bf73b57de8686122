// The render thread and the hand-over of frozen draws (draw_queue.h): two
// counters for the ring, a mutex and condition variables only for sleeping.
#include "pipeline/scene/draw_queue.h"

#include <algorithm>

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
    m_slots.resize(m_deferred ? kCapacity : 1);
    if (m_deferred) {
        m_ahead.resize(kCapacity);
        m_prepared.resize(kPreparedEntries);
        m_preparedFor.resize(kPreparedEntries, 0);
    }
    if (m_deferred) m_thread = std::thread([this] { renderLoop(); });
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

DrawCall& DrawQueue::acquire() {
    DrawCall* draw = &m_slots[0];
    if (m_deferred) {
        // A full ring (or budget) lets the API thread go on once it is half empty.
        if (!roomFor(kCapacity - 1, 0)) waitForRoom(kCapacity / 2, 0);
        draw = &m_slots[m_submitted.load(std::memory_order_relaxed) % kCapacity];  // only this thread writes it
    }
    m_acquired = draw;
    return *draw;
}

void DrawQueue::commit() {
    m_acquired = nullptr;
    if (!m_deferred) {
        m_clip.add(m_renderer.draw(m_slots[0]));
        release(m_slots[0]);
        m_submitted.store(m_submitted.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return;
    }
    const uint64_t index = m_submitted.load(std::memory_order_relaxed);
    DrawCall& draw = m_slots[index % kCapacity];
    Ahead& ahead = m_ahead[index % kCapacity];
    ahead.prepared = nullptr;
    if (DrawFrontEnd::suits(draw)) {
        const uint64_t rendered = m_rendered.load();
        const size_t entry = m_nextPrepared % kPreparedEntries;
        if (index - rendered >= kPrepareBehind && m_preparedFor[entry] <= rendered) {
            m_frontEnd.prepare(draw, m_prepared[entry]);
            m_preparedFor[entry] = index + 1;
            ++m_nextPrepared;
            ahead.prepared = &m_prepared[entry];
        }
    }
    if (ahead.prepared) {
        // The tiles do not read the vertices and indices: their buffers (a UP
        // draw's copy) go back to the API thread's reuse now, and their
        // reference counts stay on this core.
        releaseInput(draw);
    }
    // Found on this thread, which froze the stages: the render thread then
    // does not walk the eight stages' cache lines after every draw to find none.
    ahead.palettes = holdsPalettes(draw);
    const bool big = draw.input.primitiveCount >= kBigDrawPrimitives;
    m_bytes.fetch_add(draw.input.copiedBytes);
    if (big) m_urgent.store(true);
    m_submitted.store(index + 1);
    if (m_renderSleeping.load() && (big || index + 1 - m_rendered.load() >= kWakeBatch)) wakeRenderThread();
}

// Lets go of what a rendered draw held for itself (buffers, user data,
// palettes) now, not when its slot is frozen into again. Its textures and
// targets are the same from draw to draw: the API thread lets go of them when
// it freezes a different one into the slot, or at the next finish(), so that
// their reference counts do not move between the two threads' cores per draw.
void DrawQueue::release(DrawCall& draw) {
    releaseInput(draw);
    releasePalettes(draw);
}

void DrawQueue::releasePalettes(DrawCall& draw) {
    for (TextureStage& stage : draw.pixel.stages)
        if (stage.palette) stage.palette.reset();
}

bool DrawQueue::holdsPalettes(const DrawCall& draw) {
    for (const TextureStage& stage : draw.pixel.stages)
        if (stage.palette) return true;
    return false;
}

void DrawQueue::releaseInput(DrawCall& draw) {
    for (StreamInput& stream : draw.input.streams)
        if (stream.keepAlive) stream.keepAlive.reset();
    if (draw.input.indices.keepAlive) draw.input.indices.keepAlive.reset();
}

// The textures and targets of the slots rendered since the last time, on the
// API thread while nothing renders; not the slot acquire() gave out (a freeze
// may flush: a MANAGED texture's upload), which is being frozen into.
void DrawQueue::releaseShared() {
    const uint64_t submitted = m_submitted.load(std::memory_order_relaxed);
    const uint64_t first = std::max(m_sharedReleased, submitted > m_slots.size() ? submitted - m_slots.size() : 0);
    for (uint64_t i = first; i < submitted; ++i) {
        DrawCall& draw = m_slots[i % m_slots.size()];
        if (&draw == m_acquired) continue;
        for (TextureStage& stage : draw.pixel.stages) stage.texture.reset();
        draw.output.color.memory.reset();
        draw.output.depthStencil.memory.reset();
    }
    m_sharedReleased = submitted;
}

ClipStatusChange DrawQueue::finish() {
    if (m_deferred && !roomFor(0, 0)) waitForRoom(0, 0);
    releaseShared();
    // Every draw is rendered: the render thread does not touch m_clip again
    // before the next commit.
    const ClipStatusChange change = m_clip;
    m_clip = ClipStatusChange{};
    return change;
}

// At most `pending` draws queued, and `bytes` more fit in the budget (always
// true of an empty queue).
bool DrawQueue::roomFor(uint64_t pending, size_t bytes) const {
    const uint64_t queued = m_submitted.load() - m_rendered.load();
    return queued <= pending && (queued == 0 || m_bytes.load() + bytes <= kByteBudget);
}

void DrawQueue::waitForRoom(uint64_t pending, size_t bytes) {
    std::unique_lock lock(m_mutex);
    m_waitPending.store(pending);
    m_waitBytes.store(bytes);
    m_apiWaiting.store(true);
    if (m_renderSleeping.load()) {
        m_wake = true;
        m_work.notify_one();
    }
    m_space.wait(lock, [&] { return roomFor(pending, bytes); });
    m_apiWaiting.store(false);
}

void DrawQueue::wakeRenderThread() {
    {
        std::lock_guard lock(m_mutex);
        m_wake = true;
    }
    m_work.notify_one();
}

void DrawQueue::renderLoop() {
    for (;;) {
        const uint64_t index = m_rendered.load(std::memory_order_relaxed);  // only this thread writes it
        if (m_submitted.load() == index) {
            // Sequentially consistent flag and counters: either the API thread
            // sees the render thread asleep and wakes it, or the predicate sees
            // what it queued.
            std::unique_lock lock(m_mutex);
            m_renderSleeping.store(true);
            m_work.wait(lock, [&] {
                return m_stop || m_wake || m_urgent.load() || m_submitted.load() - index >= kWakeBatch;
            });
            m_renderSleeping.store(false);
            m_wake = false;
            m_urgent.store(false);
            if (m_stop && m_submitted.load() == index) return;  // everything is rendered
            continue;
        }
        DrawCall& draw = m_slots[index % kCapacity];
        const size_t bytes = draw.input.copiedBytes;
        const Ahead& ahead = m_ahead[index % kCapacity];
        m_clip.add(ahead.prepared ? m_renderer.draw(draw, *ahead.prepared) : m_renderer.draw(draw));
        if (!ahead.prepared) releaseInput(draw);  // a prepared draw's went on the API thread
        if (ahead.palettes) releasePalettes(draw);
        m_bytes.fetch_sub(bytes);
        m_rendered.store(index + 1);
        if (m_apiWaiting.load() && roomFor(m_waitPending.load(), m_waitBytes.load())) {
            std::lock_guard lock(m_mutex);  // the API thread is in wait() or sees the room itself
            m_space.notify_one();
        }
    }
}

}  // namespace d3d8cpu::pipeline
