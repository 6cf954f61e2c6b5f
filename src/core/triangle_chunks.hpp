#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// A run of consecutive triangles of a mesh, in index order, and the box around their vertices.
// Meshes built from grids, spheres, revolution and most PLY files are spatially coherent in
// index order, so a chunk's box is small next to the mesh's; a mesh in random order just gets
// boxes as big as the mesh.
struct TriangleChunk {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    Bounds box;
};

// A run of consecutive triangles to draw.
struct TriangleRange {
    std::uint32_t first = 0;
    std::uint32_t count = 0;

    bool operator==(const TriangleRange&) const = default;
};

// The mesh's triangles cut into chunks of `trianglesPerChunk` (the last one may be shorter).
[[nodiscard]] std::vector<TriangleChunk> triangleChunks(const Mesh& mesh,
                                                        std::uint32_t trianglesPerChunk);

// True when `box`, taken to clip space by `clipFromBox`, cannot reach the clip volume
// -w <= x, y, z <= w: all eight corners lie beyond one of its six planes (tested as the corner
// farthest along the plane's normal, which is the same thing). The planes are linear
// in clip space, so this holds for corners behind the eye of a perspective projection too.
// Conservative: a box that only misses by rounding is kept.
[[nodiscard]] bool boxOutsideClipVolume(const glm::mat4& clipFromBox, const Bounds& box);

// The chunks whose boxes are not outside the clip volume, adjacent ones merged into one range.
[[nodiscard]] std::vector<TriangleRange> rangesInClipVolume(
    const std::vector<TriangleChunk>& chunks, const glm::mat4& clipFromBox);

}  // namespace igstudio
