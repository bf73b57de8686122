// Worker threads woken per job by a condition variable: no spinning, and a
// clean shutdown (every worker leaves its loop and is joined).
#include "core/worker_pool.h"

#include <algorithm>

namespace d3d8cpu::core {

WorkerPool::WorkerPool(unsigned participants) {
    const unsigned workers = std::max(participants, 1u) - 1;
    m_threads.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) m_threads.emplace_back([this, i] { workerLoop(i + 1); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_threads) t.join();
}

void WorkerPool::run(void (*job)(void* context, unsigned participant), void* context) {
    if (m_threads.empty()) {
        job(context, 0);
        return;
    }
    {
        std::lock_guard lock(m_mutex);
        m_job = job;
        m_context = context;
        m_running = unsigned(m_threads.size());
        ++m_generation;
    }
    m_wake.notify_all();
    job(context, 0);
    std::unique_lock lock(m_mutex);
    m_done.wait(lock, [this] { return m_running == 0; });
}

void WorkerPool::workerLoop(unsigned participant) {
    uint64_t seen = 0;
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
        if (m_stop) return;
        seen = m_generation;
        void (*job)(void*, unsigned) = m_job;
        void* context = m_context;
        lock.unlock();
        job(context, participant);
        lock.lock();
        if (--m_running == 0) m_done.notify_one();
    }
}

unsigned resolveThreadCount(unsigned requested) {
    if (requested == 0) requested = std::thread::hardware_concurrency();
    return std::clamp(requested, 1u, kMaxThreads);
}

}  // namespace d3d8cpu::core
