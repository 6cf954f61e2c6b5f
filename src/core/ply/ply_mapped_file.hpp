#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <vector>

namespace igstudio {

// A whole file's bytes, memory-mapped when it is a regular file (no copy), read into memory
// otherwise (pipes, /dev/stdin). Throws LoadError "FILE: cannot open: reason".
class MappedFile {
  public:
    explicit MappedFile(const std::filesystem::path& file);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    [[nodiscard]] std::span<const char> bytes() const { return {data_, size_}; }
    // A private read-only mapping, whose pages can be discarded and read again from the file.
    [[nodiscard]] bool isMapping() const { return descriptor_ >= 0; }
    // The open file behind a mapping (for pread), or -1.
    [[nodiscard]] int descriptor() const { return descriptor_; }

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    int descriptor_ = -1;
    std::vector<char> copy_;
};

}  // namespace igstudio
