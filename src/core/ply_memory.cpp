#include "core/ply_memory.hpp"

#include <sys/mman.h>
#include <unistd.h>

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
