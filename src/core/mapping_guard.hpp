#pragma once

#include <cstddef>

namespace igstudio {

// Keeps a read through a file mapping from killing the process when the file is truncated
// under it (another program rewrote it mid-load): while a guard lives, a SIGBUS inside its
// range maps zero pages over the rest of the range and marks the guard, so the read goes on
// and the reader can refuse the result with a message. SIGBUS elsewhere keeps its old action.
class MappingGuard {
  public:
    MappingGuard(const void* begin, std::size_t size);
    ~MappingGuard();
    MappingGuard(const MappingGuard&) = delete;
    MappingGuard& operator=(const MappingGuard&) = delete;

    // True once a read in the range found the file shorter than the mapping.
    [[nodiscard]] bool faulted() const;

  private:
    int slot_ = -1;  // -1: every slot was taken (very many files open at once): unguarded
};

}  // namespace igstudio
