#include "core/ply/ply_memory.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>

namespace igstudio {

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (data == nullptr || bytes < kHugePage) {
        return;
    }
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + page - 1) / page * page;
    const std::uintptr_t last = (begin + bytes) / page * page;
    if (last > first) {
        // Only a hint: when the kernel refuses, the memory still works with small pages.
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
}

void prefaultFromTheEnd(const void* begin, const void* end,
                        const std::atomic<std::size_t>& filledBytes) {
    constexpr std::uintptr_t kStep = std::uintptr_t{2} << 20;
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto first = reinterpret_cast<std::uintptr_t>(begin);
    const std::uintptr_t floor = first / page * page;
    std::uintptr_t cursor = reinterpret_cast<std::uintptr_t>(end) / page * page;
    while (cursor > floor) {
        // Back to the huge page boundary below, so that each step faults in one huge page.
        const std::uintptr_t from = std::max((cursor - 1) / kStep * kStep, floor);
        if (from < first + filledBytes.load(std::memory_order_relaxed) + kStep) {
            return;
        }
        // Populating changes no byte, so pages the filler reaches meanwhile are unharmed.
        if (madvise(reinterpret_cast<void*>(from), cursor - from, MADV_POPULATE_WRITE) != 0) {
            return;
        }
        cursor = from;
    }
}

void ConsumedPages::release(const char* position) {
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    // Whole pages only, none shared with bytes before released_, which another thread may
    // still be reading (a discarded page would only be read again from the page cache).
    const std::uintptr_t first =
        (reinterpret_cast<std::uintptr_t>(released_) + page - 1) / page * page;
    const std::uintptr_t last = reinterpret_cast<std::uintptr_t>(position) / page * page;
    if (last > first) {
        // Only a saving: when the kernel refuses, the pages stay mapped and nothing is lost.
        madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
    }
    released_ = position;
}

}  // namespace igstudio
