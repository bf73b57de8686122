// A fixed set of worker threads that run one job at a time, all of them
// together with the calling thread (participant 0); between jobs they spin
// briefly, then sleep on a condition variable. The renderer's tiles and
// geometry batches run on it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace d3d8cpu::core {

class WorkerPool {
public:
    // `participants` threads run each job: the caller plus participants - 1
    // workers (at least 1 participant; 1 starts no thread).
    explicit WorkerPool(unsigned participants);
    ~WorkerPool();  // wakes the workers, lets them finish, joins them

    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    unsigned participants() const { return unsigned(m_threads.size()) + 1; }

    // Calls job(context, 0) on the caller and job(context, p) on each worker
    // p in [1, participants()) that wakes before the caller's call has
    // returned (at most once each), and returns when every call has
    // returned. So a job must share its work through an atomic counter (or
    // the like): the caller alone may do all of it. One job runs at a time,
    // so run() is not reentrant.
    void run(void (*job)(void* context, unsigned participant), void* context);

    template <class Job>
    void run(Job& job) {
        run([](void* context, unsigned participant) { (*static_cast<Job*>(context))(participant); }, &job);
    }

private:
    void workerLoop(unsigned participant);

    std::mutex m_mutex;              // only for sleeping: the state below is atomic
    std::condition_variable m_wake;  // a new job, or shutdown
    std::condition_variable m_done;  // a joined worker finished, the caller sleeping
    // Written by run() before the new generation's release store, read by
    // the workers that join it.
    void (*m_job)(void*, unsigned) = nullptr;
    void* m_context = nullptr;
    // The job's generation (bits 32-63, counting jobs), kClosed once the
    // caller's own call has returned, and the number of workers that joined.
    static constexpr uint64_t kClosed = uint64_t(1) << 31;
    static constexpr uint64_t kJoinedMask = kClosed - 1;
    std::atomic<uint64_t> m_state{0};
    std::atomic<uint32_t> m_finished{0};  // joined workers whose call has returned
    std::atomic<bool> m_callerWaiting{false};
    std::atomic<bool> m_stop{false};
    std::vector<std::thread> m_threads;
};

// Work shared out by owner: a participant takes the items it owns first
// (counted off by its own cursor, a cache line of its own), then the items
// the other owners have left (a worker that woke late, an uneven split). So
// an item lands on its owner's thread, and in its core's cache, job after
// job, unless the owner falls behind. take(owner, i) does owner's item i
// and returns true, or returns false when the owner has no item i.
struct alignas(64) OwnerCursor {
    std::atomic<uint32_t> next{0};
};
// Every owner's cursor back to its first item, before a job hands them out.
inline void resetOwnerCursors(OwnerCursor* cursors, unsigned owners) {
    for (unsigned o = 0; o < owners; ++o) cursors[o].next.store(0, std::memory_order_relaxed);
}
template <class Take>
void takeOwnedFirst(OwnerCursor* cursors, unsigned owners, unsigned participant, Take take) {
    for (unsigned k = 0; k < owners; ++k) {
        const unsigned owner = (participant + k) % owners;
        while (take(owner, cursors[owner].next.fetch_add(1, std::memory_order_relaxed))) {
        }
    }
}

// The participant count for a requested thread count: 0 means every core
// (std::thread::hardware_concurrency(), at least 1); otherwise clamped to
// [1, kMaxThreads].
constexpr unsigned kMaxThreads = 64;
unsigned resolveThreadCount(unsigned requested);

}  // namespace d3d8cpu::core
