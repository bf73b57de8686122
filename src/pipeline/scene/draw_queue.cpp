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
    m_copies.resize(m_slots.size());
    if (m_deferred) {
        m_held.resize(kCapacity);
        m_thread = std::thread([this] { renderLoop(); });
    }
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
        if (!roomSeen(kCapacity - 1)) waitForRoom(kCapacity / 2, 0);
        draw = &m_slots[m_api.submitted.load(std::memory_order_relaxed) % kCapacity];  // only this thread writes it
    }
    m_acquired = draw;
    return *draw;
}

uint8_t* DrawQueue::acquiredCopy() {
    std::unique_ptr<uint8_t[]>& copy = m_copies[size_t(m_acquired - m_slots.data())];
    if (!copy) copy = std::make_unique_for_overwrite<uint8_t[]>(kSlotCopyBytes);
    return copy.get();
}

void DrawQueue::commit() {
    m_acquired = nullptr;
    if (!m_deferred) {
        m_clip.add(m_renderer.draw(m_slots[0]));
        release(m_slots[0]);
        m_api.submitted.store(m_api.submitted.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return;
    }
    const uint64_t index = m_api.submitted.load(std::memory_order_relaxed);
    const DrawCall& draw = m_slots[index % kCapacity];
    m_held[index % kCapacity] = {holdsInput(draw), holdsPalettes(draw)};
    const bool big = draw.input.primitiveCount >= kBigDrawPrimitives;
    // Only this thread writes its counters: a plain add, no locked one.
    m_api.bytes.store(m_api.bytes.load(std::memory_order_relaxed) + draw.input.copiedBytes, std::memory_order_relaxed);
    if (big) m_flags.urgent.store(true);
    // A plain (release) store for a small draw: a locked one waits until
    // every store of the freeze owns its cache line, some of them lines the
    // render thread read. The check of the sleeping flag may then run before
    // the store is seen and miss a render thread going to sleep: the next
    // draw's check, or waitForRoom, wakes it (see renderLoop).
    m_api.submitted.store(index + 1, big ? std::memory_order_seq_cst : std::memory_order_release);
    if (m_flags.renderSleeping.load() && (big || index + 1 - m_render.rendered.load() >= kWakeBatch))
        wakeRenderThread();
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

bool DrawQueue::holdsInput(const DrawCall& draw) {
    for (const StreamInput& stream : draw.input.streams)
        if (stream.keepAlive) return true;
    return bool(draw.input.indices.keepAlive);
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
    const uint64_t submitted = m_api.submitted.load(std::memory_order_relaxed);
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
    if (m_deferred && !roomSeen(0)) waitForRoom(0, 0);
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
    const size_t renderedBytes = m_render.bytes.load();  // before the count, as in readRenderSide
    const uint64_t queued = m_api.submitted.load() - m_render.rendered.load();
    const size_t queuedBytes = m_api.bytes.load() - renderedBytes;
    return queued <= pending && (queued == 0 || queuedBytes + bytes <= kByteBudget);
}

// The render side read again only when the values last read say no: they
// are never ahead of the real ones, so a yes from them holds.
bool DrawQueue::roomSeen(uint64_t pending) {
    auto room = [&] {
        const uint64_t queued = m_api.submitted.load(std::memory_order_relaxed) - m_api.renderedSeen;
        return queued <= pending &&
               (queued == 0 || m_api.bytes.load(std::memory_order_relaxed) - m_api.renderedBytesSeen <= kByteBudget);
    };
    if (room()) return true;
    readRenderSide();
    return room();
}

// The bytes first: then they are never newer than the count (the render
// thread adds them before it counts the draw), and the room they give holds.
void DrawQueue::readRenderSide() {
    m_api.renderedBytesSeen = m_render.bytes.load();
    m_api.renderedSeen = m_render.rendered.load();
}

void DrawQueue::waitForRoom(uint64_t pending, size_t bytes) {
    std::unique_lock lock(m_mutex);
    m_flags.waitPending.store(pending);
    m_flags.waitBytes.store(bytes);
    m_flags.apiWaiting.store(true);
    if (m_flags.renderSleeping.load()) {
        m_wake = true;
        m_work.notify_one();
    }
    m_space.wait(lock, [&] { return roomFor(pending, bytes); });
    m_flags.apiWaiting.store(false);
    readRenderSide();
}

void DrawQueue::wakeRenderThread() {
    {
        std::lock_guard lock(m_mutex);
        m_wake = true;
    }
    m_work.notify_one();
}

// Draws are prepared (their front ends run) as they come and rendered as a
// batch (Renderer::prepare, flush) once none is waiting or the batch has
// kBatchDraws: a batch never waits for a draw to come, and its slots are
// given back together.
void DrawQueue::renderLoop() {
    uint64_t batched = 0;  // draws prepared after m_render.rendered, not yet rendered
    for (;;) {
        const uint64_t index = m_render.rendered.load(std::memory_order_relaxed);  // only this thread writes it
        const uint64_t next = index + batched;
        if (m_render.submittedSeen == next) m_render.submittedSeen = m_api.submitted.load();
        if (m_render.submittedSeen == next && batched > 0) {
            renderBatch(index, batched);
            batched = 0;
            continue;
        }
        if (m_render.submittedSeen == next) {
            // Sequentially consistent flag and counters: either the API thread
            // sees the render thread asleep and wakes it, or the predicate sees
            // what it queued.
            std::unique_lock lock(m_mutex);
            m_flags.renderSleeping.store(true);
            // An API thread waiting for room (or for the end, in finish) is
            // woken by this thread only: it may have found this one awake
            // and so not have woken it.
            m_work.wait(lock, [&] {
                const uint64_t queued = m_api.submitted.load() - index;
                return m_stop || m_wake || m_flags.urgent.load() || queued >= kWakeBatch ||
                       (queued > 0 && m_flags.apiWaiting.load());
            });
            m_flags.renderSleeping.store(false);
            m_wake = false;
            m_flags.urgent.store(false);
            if (m_stop && m_api.submitted.load() == index) return;  // everything is rendered
            continue;
        }
        m_clip.add(m_renderer.prepare(m_slots[next % kCapacity]));
        ++batched;
        if (m_renderer.owning() ? batched >= kOwnedBatchDraws || m_renderer.ownedBalanced() : batched >= kBatchDraws) {
            renderBatch(index, batched);
            batched = 0;
        }
    }
}

// Renders the prepared draws [first, first + count) and gives their slots back.
void DrawQueue::renderBatch(uint64_t first, uint64_t count) {
    m_renderer.flush();
    size_t bytes = 0;
    for (uint64_t i = first; i < first + count; ++i) {
        DrawCall& draw = m_slots[i % kCapacity];
        bytes += draw.input.copiedBytes;
        const Held held = m_held[i % kCapacity];
        if (held.input) releaseInput(draw);
        if (held.palettes) releasePalettes(draw);
    }
    m_render.bytes.store(m_render.bytes.load(std::memory_order_relaxed) + bytes, std::memory_order_relaxed);
    m_render.rendered.store(first + count);
    if (m_flags.apiWaiting.load() && roomFor(m_flags.waitPending.load(), m_flags.waitBytes.load())) {
        std::lock_guard lock(m_mutex);  // the API thread is in wait() or sees the room itself
        m_space.notify_one();
    }
}

}  // namespace d3d8cpu::pipeline
