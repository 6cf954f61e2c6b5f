#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "core/ply/ply_header.hpp"

namespace igstudio {

// Finds where a PLY body ends while its bytes arrive, for inputs whose size is not known in
// advance (pipes, devices). Binary bodies are walked element by element (lists by their
// counts), ascii bodies line by line (one instance a line). It only locates the end; the body
// reader judges the bytes.
class PlyBodyExtent {
  public:
    explicit PlyBodyExtent(const PlyHeader& header);

    // `body` is every body byte received so far (it only grows between calls). Returns the
    // body's length once it is complete, else nothing. A binary list count that is negative
    // ends the scan there: the body reader then reports it.
    [[nodiscard]] std::optional<std::size_t> scan(std::span<const char> body);

    // The most bytes a body of this header may take: every declared instance at its largest
    // (lists of up to 255 items, ascii numbers of up to 40 characters) plus a fixed margin.
    // A stream that goes on longer is not the file its header describes.
    [[nodiscard]] std::uint64_t allowedBytes() const { return allowed_; }
    // The fewest bytes a body of this header can take (empty lists, one-digit numbers).
    [[nodiscard]] std::uint64_t smallestBytes() const { return smallest_; }

  private:
    std::optional<std::size_t> scanAscii(std::span<const char> body);
    std::optional<std::size_t> scanBinary(std::span<const char> body);
    // false when `body` does not yet hold the whole instance at position_.
    bool skipBinaryInstance(std::span<const char> body, const PlyElement& element);

    const PlyHeader& header_;
    std::uint64_t allowed_ = 0;
    std::uint64_t smallest_ = 0;
    std::size_t element_ = 0;
    std::uint64_t instance_ = 0;
    std::size_t position_ = 0;
    std::size_t searched_ = 0;  // ascii: no line break before this offset after position_
    std::optional<std::size_t> end_;
};

}  // namespace igstudio
