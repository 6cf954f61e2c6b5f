#include "core/ply_block_fetcher.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/load_error.hpp"

namespace igstudio {

const char* BlockFetcher::fetch(std::size_t offset, std::size_t length) {
    if (descriptor_ < 0) {
        return bytes_.data() + offset;
    }
    if (buffer_.size() < length) {
        buffer_.resize(length);
    }
    std::size_t done = 0;
    while (done < length) {
        const ssize_t got = pread(descriptor_, buffer_.data() + done, length - done,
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
    return buffer_.data();
}

}  // namespace igstudio
