#include "core/ply/ply_block_fetcher.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "core/load_error.hpp"
#include "core/ply/ply_memory.hpp"

namespace igstudio {

const char* BlockFetcher::fetch(std::size_t offset, std::size_t length) {
    if (descriptor_ < 0) {
        return bytes_.data() + offset;
    }
    if (capacity_ < length) {
        buffer_.reset();  // the old buffer goes before the new one is taken
        buffer_ = std::make_unique_for_overwrite<char[]>(length);
        capacity_ = length;
        adviseHugePages(buffer_.get(), length);
    }
    std::size_t done = 0;
    while (done < length) {
        const ssize_t got = pread(descriptor_, buffer_.get() + done, length - done,
                                  static_cast<off_t>(offset + done));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            const std::string why = got < 0 ? std::strerror(errno) : "the file ended early";
            throw LoadError(source_ + ": byte " + std::to_string(offset + done) +
                            ": cannot read: " + why + " (did the file change while loading?)");
        }
        done += static_cast<std::size_t>(got);
    }
    return buffer_.get();
}

}  // namespace igstudio
