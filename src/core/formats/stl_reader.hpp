#pragma once

#include <span>
#include <string>

#include "core/formats/model_reader.hpp"

namespace igstudio {

// Whether `bytes` are a binary STL by size: 84 + 50 * (the count at byte 80) bytes.
[[nodiscard]] bool hasBinaryStlSize(std::span<const char> bytes);

// STL, binary or ascii (by content: a binary file whose header starts with "solid" is binary
// when its size says so). Corners are welded by exact position into an indexed mesh; the
// file's facet normals are not kept (normals are computed, smooth). Throws LoadError
// "SOURCE: byte N: ..." (binary) or "SOURCE: line N: ..." (ascii).
[[nodiscard]] ModelReadResult readStl(std::span<const char> bytes, const std::string& source);

}  // namespace igstudio
