#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

namespace igstudio {

// Runs job(0) .. job(count - 1), job(0) on this thread. A thread that cannot be started
// leaves its job to this thread rather than failing the load.
template <class Job>
void runInParallel(std::size_t count, const Job& job) {
    std::vector<std::thread> workers;
    std::vector<std::size_t> leftOver;
    for (std::size_t k = 1; k < count; ++k) {
        try {
            workers.emplace_back(job, k);
        } catch (const std::system_error&) {
            leftOver.push_back(k);
        }
    }
    job(0);
    for (const std::size_t k : leftOver) {
        job(k);
    }
    for (std::thread& worker : workers) {
        worker.join();
    }
}

// Runs job(0, w) .. job(count - 1, w) on `workers` threads (this one included), each taking
// the next job in order as it finishes one: jobs of unequal cost still keep every thread
// busy. w < workers names the thread, for what a thread reuses from job to job. A job may
// wait for what earlier jobs do first, since every earlier job has started.
template <class Job>
void runInOrderOnWorkers(std::size_t count, std::size_t workers, const Job& job) {
    std::atomic<std::size_t> next{0};
    const auto work = [&](std::size_t worker) {
        for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) {
            job(k, worker);
        }
    };
    runInParallel(std::min(std::max<std::size_t>(workers, 1), count), work);
}

}  // namespace igstudio
