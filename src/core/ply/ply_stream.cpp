#include "core/ply/ply_stream.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <span>
#include <string_view>

#include "core/load_error.hpp"
#include "core/ply/ply_body_extent.hpp"
#include "core/ply/ply_header.hpp"

namespace igstudio {
namespace {

// One read's most; a pipe delivers at most its buffer per read, which is enlarged to this.
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
// Bigger than any header parsePlyHeader accepts (1 MB), so it is the parser that refuses it.
constexpr std::size_t kHeaderLimit = (std::size_t{1} << 20) + kBlockBytes;
// After the declared end, a stream may still deliver this much (trailing blank lines, a last
// block) before it counts as going on.
constexpr std::uint64_t kMostReserved = std::uint64_t{512} << 20;
constexpr std::size_t kTrailingLook = std::size_t{64} << 10;

class BlockReader {
  public:
    BlockReader(int fd, const std::string& source) : fd_(fd), source_(source), block_(kBlockBytes) {
        // A 64 KB pipe buffer costs a switch to the writer every 64 KB; with 1 MB a pipe
        // streams about as fast as the reader parses. Not a pipe, or not allowed: no matter.
        fcntl(fd_, F_SETPIPE_SZ, static_cast<int>(kBlockBytes));
    }

    // Appends what one read returns (at most a block); false at the end of the stream. Read
    // into a block of its own, so growing `bytes` never zeroes memory that a short read
    // then does not fill.
    bool readBlock(std::vector<char>& bytes) {
        for (;;) {
            const ssize_t got = read(fd_, block_.data(), block_.size());
            if (got < 0 && errno == EINTR) {
                continue;
            }
            if (got < 0) {
                throw LoadError(source_ + ": byte " + std::to_string(bytes.size()) +
                                ": cannot read: " + std::strerror(errno));
            }
            bytes.insert(bytes.end(), block_.data(), block_.data() + got);
            ended_ = got == 0;
            return !ended_;
        }
    }
    [[nodiscard]] bool ended() const { return ended_; }

  private:
    int fd_;
    const std::string& source_;
    std::vector<char> block_;
    bool ended_ = false;
};

// The magic bytes: "ply" and a line end. Anything else is refused before more is read.
bool startsLikePly(const std::vector<char>& bytes) {
    const std::string_view start(bytes.data(), std::min<std::size_t>(bytes.size(), 4));
    const std::string_view magic = "ply\n";
    if (start.size() < 4) {
        return magic.starts_with(start);
    }
    return start == magic || start == "ply\r";
}

bool holdsHeaderEnd(const std::vector<char>& bytes) {
    return std::string_view(bytes.data(), bytes.size()).find("end_header") !=
           std::string_view::npos;
}

PlyHeader readHeader(BlockReader& reader, std::vector<char>& bytes, const std::string& source) {
    for (;;) {
        const bool more = reader.readBlock(bytes);
        if (!startsLikePly(bytes) || !more || bytes.size() >= kHeaderLimit ||
            holdsHeaderEnd(bytes)) {
            try {
                return parsePlyHeader(bytes, source);
            } catch (const LoadError&) {
                // A header cut between blocks ("end_hea" + "der") parses once more arrives.
                if (!more || !startsLikePly(bytes) || bytes.size() >= kHeaderLimit) {
                    throw;
                }
            }
        }
    }
}

bool onlyBlankLines(std::span<const char> bytes) {
    return std::all_of(bytes.begin(), bytes.end(),
                       [](char c) { return c == '\n' || c == '\r' || c == ' ' || c == '\t'; });
}

}  // namespace

PlyStreamBytes readPlyStream(int fd, const std::string& sourceName) {
    PlyStreamBytes result;
    std::vector<char>& bytes = result.bytes;
    BlockReader reader(fd, sourceName);
    const PlyHeader header = readHeader(reader, bytes, sourceName);
    PlyBodyExtent extent(header);
    // The smallest body the header allows, reserved once instead of grown by copies; capped,
    // since the count is not trusted yet, and only address space until bytes arrive.
    bytes.reserve(header.dataOffset + static_cast<std::size_t>(std::min<std::uint64_t>(
                                          extent.smallestBytes(), kMostReserved)));
    const auto bodySpan = [&] { return std::span<const char>(bytes).subspan(header.dataOffset); };
    std::optional<std::size_t> bodyLength = extent.scan(bodySpan());
    while (!bodyLength && !reader.ended()) {
        if (bytes.size() - header.dataOffset > extent.allowedBytes()) {
            throw LoadError(sourceName + ": byte " + std::to_string(bytes.size()) +
                            ": the stream goes on past the " +
                            std::to_string(extent.allowedBytes()) +
                            " bytes its header allows for the body; stopped reading");
        }
        reader.readBlock(bytes);
        bodyLength = extent.scan(bodySpan());
    }
    if (!bodyLength) {
        return result;  // ended early: the body reader says where
    }
    const std::size_t end = header.dataOffset + *bodyLength;
    while (!reader.ended() && bytes.size() - end <= kTrailingLook) {
        reader.readBlock(bytes);
    }
    if (reader.ended()) {
        return result;  // a finite stream is judged like a file, trailing bytes included
    }
    const bool blankAfter = onlyBlankLines(std::span<const char>(bytes).subspan(end));
    bytes.resize(end);
    bytes.shrink_to_fit();
    result.warnings.push_back(sourceName + ": byte " + std::to_string(end) +
                              ": the stream goes on " + (blankAfter ? "(with blank lines) " : "") +
                              "after the last element its header declares; the rest was not read");
    return result;
}

}  // namespace igstudio
