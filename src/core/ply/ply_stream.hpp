#pragma once

#include <string>
#include <vector>

namespace igstudio {

// What was read of a PLY from a pipe, a device or /dev/stdin.
struct PlyStreamBytes {
    std::vector<char> bytes;  // the header and the body it declares, nothing more
    std::vector<std::string> warnings;
};

// Reads a PLY from `fd`, which is not a regular file, in blocks and only as far as its
// header declares: the magic bytes are checked first (/dev/zero fails at once), the header is
// read up to end_header, then the body up to its last element. A stream that goes on after
// that is left unread with one warning; one that goes on longer than the header allows fails.
// Memory stays proportional to the declared model, never to the stream. Throws LoadError
// naming `sourceName` and the line or byte.
[[nodiscard]] PlyStreamBytes readPlyStream(int fd, const std::string& sourceName);

}  // namespace igstudio
