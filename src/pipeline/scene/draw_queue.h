// The frame scene: frozen draws queued on the API thread and rendered in
// submission order by a render thread, so that a draw call returns once it is
// frozen. The device flushes (finish) before anything reads or writes memory
// a queued draw may use. With one thread (or the REF device) draws render at
// once on the caller.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "pipeline/draw_call.h"
#include "pipeline/renderer.h"

namespace d3d8cpu::pipeline {

// What the draws rendered since the last finish() do to the device's
// D3DCLIPSTATUS8, in order: ORs into the union, ANDs into the intersection,
// and CLIPPING FALSE draws setting both to zero first.
struct ClipStatusChange {
    bool cleared = false;
    uint32_t unionCodes = 0;
    uint32_t intersection = 0xffffffffu;

    void add(const DrawOutcome& outcome);
    void applyTo(uint32_t& clipUnion, uint32_t& clipIntersection) const;
};

class DrawQueue {
public:
    // Draws waiting at most (the budget of the scene: the API thread waits
    // for room beyond it, so memory stays bounded whatever the frame holds).
    static constexpr size_t kCapacity = 512;
    // ... and at most this many bytes of copied application data (UP draws)
    // unless the queue is empty.
    static constexpr size_t kByteBudget = size_t(64) << 20;
    // Wake-ups cost microseconds, as much as a small draw: a sleeping render
    // thread is woken once this many draws wait (or a big draw, or a flush),
    // and a full queue lets the API thread go on once it is half empty.
    static constexpr uint64_t kWakeBatch = 32;
    static constexpr uint32_t kBigDrawPrimitives = 64;
    // The render thread renders at most this many draws as one batch
    // (Renderer::prepare, flush), fewer when no more are waiting.
    static constexpr uint64_t kBatchDraws = 64;
    // ... or, for a batch of small draws every participant walks
    // (Renderer::owning), once it is balanced over the tile rows' owners or
    // holds this many: each walk should have work for about as long.
    static constexpr uint64_t kOwnedBatchDraws = 256;

    explicit DrawQueue(const RendererOptions& options);
    ~DrawQueue();  // renders what is queued, then stops the render thread

    DrawQueue(const DrawQueue&) = delete;
    DrawQueue& operator=(const DrawQueue&) = delete;

    bool deferred() const { return m_deferred; }

    // The slot to freeze the next draw into (waits for room). It holds
    // whatever an earlier draw left: the freeze code sets every part, or
    // keeps a state group whose version (DrawCall::versions) it already
    // holds. Freezing in place writes the draw once, on the API thread, and
    // the render thread reads it where it is.
    DrawCall& acquire();
    // The acquired slot's own buffer of kSlotCopyBytes for what a draw copies
    // (a UP draw's arrays): the slot's until its draw is rendered, so that
    // the copy needs no reference count moving between the threads' cores.
    static constexpr size_t kSlotCopyBytes = 4096;
    uint8_t* acquiredCopy();
    // Queues (or, immediate, renders) the draw frozen into acquire()'s slot.
    // Without commit() the slot is simply given out again.
    void commit();
    // Waits until every submitted draw is rendered and returns their effect
    // on the clip status since the last finish().
    ClipStatusChange finish();
    // Work on the API thread spread over the renderer's threads (Renderer::
    // forEachBand); only after finish() and before the next acquire(), when
    // no draw renders.
    void forEachBand(uint32_t count, void (*rows)(void* context, uint32_t first, uint32_t end), void* context) {
        m_renderer.forEachBand(count, rows, context);
    }

private:
    void renderLoop();
    void renderBatch(uint64_t first, uint64_t count);
    void release(DrawCall& draw);
    static void releaseInput(DrawCall& draw);  // the streams' and indices' buffers
    static void releasePalettes(DrawCall& draw);
    static bool holdsInput(const DrawCall& draw);
    static bool holdsPalettes(const DrawCall& draw);
    void releaseShared();
    void wakeRenderThread();
    bool roomFor(uint64_t pending, size_t bytes) const;
    bool roomSeen(uint64_t pending);  // API thread: roomFor, reading the render side only when needed
    void readRenderSide();            // API thread: m_api's copies of the render side's counters
    void waitForRoom(uint64_t pending, size_t bytes);

    Renderer m_renderer;  // used by the render thread only once it runs
    const bool m_deferred;

    // A single-producer single-consumer ring: slot i % kCapacity belongs to
    // the API thread until m_api.submitted passes i, then to the render
    // thread until m_render.rendered passes i. The counters are the hand-over (no lock per
    // draw); the mutex and condition variables only put a side to sleep.
    std::vector<DrawCall> m_slots;  // kCapacity slots (one when immediate)
    // Beside each slot, found by the API thread when it commits the draw, so
    // that the render thread does not walk the slot's sixteen streams and
    // eight stages (cache lines the API thread writes) to release nothing.
    struct alignas(64) Held {  // a line each: the API thread writes one while the render thread reads another
        bool input = false;     // a stream or the indices hold a buffer
        bool palettes = false;  // a stage holds a palette copy
    };
    std::vector<Held> m_held;  // kCapacity entries when deferred
    std::vector<std::unique_ptr<uint8_t[]>> m_copies;  // beside each slot, made on first use

    // The hand-over's counters, each on its own cache line with what only its
    // thread writes: on this machine a cache line moving between the cores
    // costs about 0.3 µs, as much as a small draw's whole work. Each thread
    // keeps the last value it read of the other's counter and reads it
    // again only when that one says the queue is full (or empty).
    struct alignas(64) ApiCounters {
        std::atomic<uint64_t> submitted{0};
        std::atomic<size_t> bytes{0};  // copied bytes of the draws submitted so far
        uint64_t renderedSeen = 0;     // m_render.rendered, as last read
        size_t renderedBytesSeen = 0;  // m_render.bytes, as last read
    };
    struct alignas(64) RenderCounters {
        std::atomic<uint64_t> rendered{0};
        std::atomic<size_t> bytes{0};  // copied bytes of the draws rendered so far
        uint64_t submittedSeen = 0;    // m_api.submitted, as last read
    };
    // Written when a side goes to sleep or wakes (read every draw, so apart
    // from the counters that change every draw).
    struct alignas(64) Flags {
        std::atomic<bool> renderSleeping{false};
        std::atomic<bool> urgent{false};  // a big draw is queued
        std::atomic<bool> apiWaiting{false};
        std::atomic<uint64_t> waitPending{0};  // the API thread waits for at most this many queued draws
        std::atomic<size_t> waitBytes{0};      // ... and this many more bytes to fit
    };
    ApiCounters m_api;
    RenderCounters m_render;
    Flags m_flags;
    uint64_t m_sharedReleased = 0;  // API thread: slots before this let go of their textures and targets
    DrawCall* m_acquired = nullptr;  // API thread: the slot being frozen into (acquired, not committed)
    ClipStatusChange m_clip;  // the render thread's until finish() has seen every draw rendered

    std::mutex m_mutex;
    std::condition_variable m_work;   // wakes the render thread
    std::condition_variable m_space;  // wakes the API thread
    bool m_wake = false;              // under m_mutex
    bool m_stop = false;              // under m_mutex
    std::thread m_thread;
};

}  // namespace d3d8cpu::pipeline
