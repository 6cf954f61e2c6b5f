#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace igstudio {

class MappingGuard;

// A PLY file's bytes, memory-mapped when it is a regular file (no copy); otherwise (pipes,
// devices, /dev/stdin) read into memory as far as its header declares (readPlyStream).
// Throws LoadError "FILE: cannot open: reason".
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
    // Notes on the input itself (a stream that went on after its last element).
    [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }
    // Throws LoadError when the mapped file shrank since it was mapped (another program
    // truncated or rewrote it): what was read from it cannot be trusted.
    void checkUnchanged() const;

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    int descriptor_ = -1;
    std::vector<char> copy_;
    std::vector<std::string> warnings_;
    std::string name_;
    std::unique_ptr<MappingGuard> guard_;
};

}  // namespace igstudio
