#pragma once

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

}  // namespace igstudio
