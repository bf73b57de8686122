// Worker threads that wait for a job by spinning a little (the next job of a
// draw usually follows within tens of microseconds), then sleep on a
// condition variable, and join a job only while its caller is still at it;
// a clean shutdown (every worker leaves its loop and is joined).
#include "core/worker_pool.h"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace d3d8cpu::core {
namespace {

// How long a waiting side spins before it sleeps. A futex wake-up took 12-40
// µs to start the worker on this VM (and as long again to wake the caller at
// the job's end), against a few hundred nanoseconds for a spinning thread to
// see the counter: a draw runs up to three jobs, a frame dozens. Bounded, so
// an idle pool sleeps and takes no CPU from other threads.
constexpr auto kSpinTime = std::chrono::microseconds(100);

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins until done() or kSpinTime has passed; true if done() became true.
template <class Done>
bool spinUntil(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + kSpinTime;
    for (unsigned i = 1;; ++i) {
        if (done()) return true;
        relax();
        if (i % 64 == 0) {
            // A thread this one waits for may share its CPU: let it run.
            std::this_thread::yield();
            if (std::chrono::steady_clock::now() > deadline) return done();
        }
    }
}

}  // namespace

WorkerPool::WorkerPool(unsigned participants) {
    const unsigned workers = std::max(participants, 1u) - 1;
    m_threads.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) m_threads.emplace_back([this, i] { workerLoop(i + 1); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(m_mutex);
        m_stop.store(true, std::memory_order_release);
    }
    m_wake.notify_all();
    for (std::thread& t : m_threads) t.join();
}

void WorkerPool::run(void (*job)(void* context, unsigned participant), void* context) {
    if (m_threads.empty()) {
        job(context, 0);
        return;
    }
    // Every worker that joined the previous job has finished it (run()
    // waited), so nothing reads these while they change.
    m_job = job;
    m_context = context;
    m_finished.store(0, std::memory_order_relaxed);
    const uint64_t generation = (m_state.load(std::memory_order_relaxed) >> 32) + 1;
    {
        // Under the mutex, so that a worker about to sleep either sees the
        // new generation or is woken by the notify.
        std::lock_guard lock(m_mutex);
        m_state.store(generation << 32, std::memory_order_release);
    }
    m_wake.notify_all();
    job(context, 0);
    // Closing the job: a worker that has not joined by now skips it, so a
    // late wake-up (milliseconds, at times, for a halted vCPU) delays
    // nothing. The joined workers' last writes are released by their
    // m_finished increments.
    const uint32_t joined = uint32_t(m_state.fetch_or(kClosed, std::memory_order_acq_rel) & kJoinedMask);
    auto finished = [this, joined] { return m_finished.load(std::memory_order_seq_cst) == joined; };
    if (joined == 0 || spinUntil(finished)) return;
    std::unique_lock lock(m_mutex);
    m_callerWaiting.store(true, std::memory_order_seq_cst);
    m_done.wait(lock, finished);
    m_callerWaiting.store(false, std::memory_order_relaxed);
}

void WorkerPool::workerLoop(unsigned participant) {
    uint64_t seen = 0;
    auto woken = [&] {
        return m_stop.load(std::memory_order_acquire) || (m_state.load(std::memory_order_acquire) >> 32) != seen;
    };
    for (;;) {
        if (!spinUntil(woken)) {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, woken);
        }
        if (m_stop.load(std::memory_order_acquire)) return;
        uint64_t state = m_state.load(std::memory_order_acquire);
        seen = state >> 32;
        // Join the job unless the caller has closed it (or a newer one has
        // started: then the next turn of the loop takes that one).
        bool joinedJob = false;
        while ((state & kClosed) == 0 && (state >> 32) == seen) {
            if (m_state.compare_exchange_weak(state, state + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
                joinedJob = true;
                break;
            }
        }
        if (!joinedJob) continue;
        m_job(m_context, participant);
        // seq_cst with the caller's m_callerWaiting store and m_finished
        // load: either it sees this increment or this sees it waiting.
        m_finished.fetch_add(1, std::memory_order_seq_cst);
        if (m_callerWaiting.load(std::memory_order_seq_cst)) {
            { std::lock_guard lock(m_mutex); }  // the caller is inside wait() once this is ours
            m_done.notify_one();
        }
    }
}

unsigned resolveThreadCount(unsigned requested) {
    if (requested == 0) requested = std::thread::hardware_concurrency();
    return std::clamp(requested, 1u, kMaxThreads);
}

}  // namespace d3d8cpu::core
