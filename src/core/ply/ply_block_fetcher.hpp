#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace igstudio {

// Byte ranges of the file being parsed, for the readers' hot loops. Given the file's
// descriptor, a range is read (pread) into a small buffer that stays in cache: on these
// machines copying a page out of the page cache is about three times faster than touching it
// through a mapping (4-5 GB/s against 1.3-1.5 GB/s). Without one, a range is a view of the
// bytes themselves. Several fetchers may read one descriptor from different threads.
class BlockFetcher {
  public:
    BlockFetcher(std::span<const char> bytes, int descriptor, const std::string& source)
        : bytes_(bytes), descriptor_(descriptor), source_(source) {}

    // The bytes [offset, offset + length) of the file, which the caller knows to be within
    // it; valid until the next fetch. Throws LoadError naming the byte where the file can no
    // longer be read (it shrank or failed since it was opened).
    const char* fetch(std::size_t offset, std::size_t length);

  private:
    std::span<const char> bytes_;
    int descriptor_;
    const std::string& source_;
    std::unique_ptr<char[]> buffer_;  // not zeroed: every fetch overwrites what it returns
    std::size_t capacity_ = 0;
};

}  // namespace igstudio
