#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/ply/ply_header.hpp"

namespace igstudio {

struct PlyCapacity {
    // Per element: how many instances the bytes after the header can hold at most, never more
    // than declared. Arrays are sized from this, so a tiny file declaring billions of vertices
    // allocates next to nothing, and the body reader then says where the data ran out.
    std::vector<std::uint64_t> instances;
    std::size_t firstShortElement = kNoIndex;  // the first element that cannot fit
};

// `lastElement` is the last element that will be read. Throws LoadError for an element that
// declares instances but no properties.
[[nodiscard]] PlyCapacity checkDeclaredCounts(const PlyHeader& header, std::size_t fileSize,
                                              const std::string& sourceName,
                                              std::size_t lastElement);

// The fewest bytes one instance of `element` can take in `format`.
[[nodiscard]] std::size_t minimumInstanceBytes(const PlyElement& element, PlyFormat format);

}  // namespace igstudio
