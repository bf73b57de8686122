// A fixed set of worker threads that run one job at a time, all of them
// together with the calling thread (participant 0), and sleep on a condition
// variable between jobs. The renderer's tiles and geometry batches run on it.
#pragma once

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

    // Calls job(context, participant) once for each participant in
    // [0, participants()), the caller taking 0, and returns when all calls
    // have returned. Jobs share work among themselves (e.g. an atomic
    // counter); one job runs at a time, so run() is not reentrant.
    void run(void (*job)(void* context, unsigned participant), void* context);

    template <class Job>
    void run(Job& job) {
        run([](void* context, unsigned participant) { (*static_cast<Job*>(context))(participant); }, &job);
    }

private:
    void workerLoop(unsigned participant);

    std::mutex m_mutex;
    std::condition_variable m_wake;  // a new job, or shutdown
    std::condition_variable m_done;  // the last worker finished the job
    void (*m_job)(void*, unsigned) = nullptr;
    void* m_context = nullptr;
    uint64_t m_generation = 0;  // counts jobs; a worker runs each generation once
    unsigned m_running = 0;     // workers still inside the current job
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

// The participant count for a requested thread count: 0 means every core
// (std::thread::hardware_concurrency(), at least 1); otherwise clamped to
// [1, kMaxThreads].
constexpr unsigned kMaxThreads = 64;
unsigned resolveThreadCount(unsigned requested);

}  // namespace d3d8cpu::core
