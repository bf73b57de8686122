// The frame scene: frozen draws queued on the API thread and rendered in
// submission order by a render thread, so that a draw call returns once it is
// frozen. The device flushes (finish) before anything reads or writes memory
// a queued draw may use. With one thread (or the REF device) draws render at
// once on the caller.
#pragma once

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
    // Wake-ups cost microseconds, as much as a small draw: the render thread is
    // woken once this many draws wait (or a big draw, or a flush), and a full
    // queue lets the API thread go on once it is half empty.
    static constexpr size_t kWakeBatch = 32;
    static constexpr uint32_t kBigDrawPrimitives = 64;

    explicit DrawQueue(const RendererOptions& options);
    ~DrawQueue();  // renders what is queued, then stops the render thread

    DrawQueue(const DrawQueue&) = delete;
    DrawQueue& operator=(const DrawQueue&) = delete;

    bool deferred() const { return m_deferred; }

    // Queues (or, immediate, renders) the draw; `draw` is left moved from.
    void submit(DrawCall&& draw);
    // Waits until every submitted draw is rendered and returns their effect
    // on the clip status since the last finish().
    ClipStatusChange finish();

private:
    void renderLoop();
    void wakeRenderThread();
    bool roomFor(size_t count, size_t bytes) const;
    void waitForRoom(std::unique_lock<std::mutex>& lock, size_t count, size_t bytes);

    Renderer m_renderer;  // used by the render thread only once it runs
    const bool m_deferred;

    std::mutex m_mutex;
    std::condition_variable m_work;   // a draw was queued, or stop
    std::condition_variable m_space;  // a slot became free / the queue emptied
    std::vector<DrawCall> m_slots;    // a ring of kCapacity draws
    size_t m_head = 0;                // the next draw to render
    size_t m_count = 0;               // queued draws, the one rendering included
    bool m_renderSleeping = false;    // the render thread waits on m_work
    bool m_wake = false;              // asks the sleeping render thread to start
    bool m_apiWaiting = false;        // the API thread waits on m_space for roomFor()
    size_t m_waitCount = 0;           // ... until at most this many draws are queued
    size_t m_waitBytes = 0;           // ... and this many more bytes fit
    size_t m_bytes = 0;               // copied bytes the queued draws hold
    bool m_stop = false;
    ClipStatusChange m_clip;
    std::thread m_thread;
};

}  // namespace d3d8cpu::pipeline
