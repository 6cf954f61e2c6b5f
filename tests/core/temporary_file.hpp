#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace igstudio::test {

// A regular file holding `bytes` in the temporary folder, removed again at the end of scope:
// what readPly maps, unlike the bytes readPlyFromMemory is given. One at a time per process:
// the process id keeps apart the tests that CTest runs at the same time.
class TemporaryFile {
  public:
    explicit TemporaryFile(const std::string& bytes)
        : path_(std::filesystem::temp_directory_path() /
                ("igstudio_test_" + std::to_string(getpid()) + ".ply")) {
        std::ofstream(path_, std::ios::binary) << bytes;
    }
    ~TemporaryFile() { std::filesystem::remove(path_); }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

}  // namespace igstudio::test
