#pragma once

#include <cstddef>
#include <string>

#include "core/ply_header.hpp"

namespace igstudio {

// Fails when the declared element counts need more bytes than follow the header, so that a
// tiny file declaring billions of vertices is rejected before anything is allocated.
// `lastElement` is the last element that will be read.
void checkDeclaredCounts(const PlyHeader& header, std::size_t fileSize,
                         const std::string& sourceName, std::size_t lastElement);

// The fewest bytes one instance of `element` can take in `format`.
[[nodiscard]] std::size_t minimumInstanceBytes(const PlyElement& element, PlyFormat format);

}  // namespace igstudio
