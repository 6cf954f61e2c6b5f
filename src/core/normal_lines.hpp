#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// The normals view's lines of one mesh, in the mesh's own space: line i starts at origins[i]
// and runs along the unit vector directions[i]. The length is not baked in: the renderer
// turns the direction with the normal matrix and gives every line the same length in world
// units, so a part scaled unevenly (the crane's) still shows perpendicular lines of one length.
struct NormalLines {
    std::vector<glm::vec3> origins;
    std::vector<glm::vec3> directions;
    // Every stride-th triangle or vertex has its line: 1 shows all of them.
    std::size_t stride = 1;
};

// Above this many triangles (or vertices) the lines are a uniform subset: more would cover
// the model with lines and cost llvmpipe more than the model itself.
inline constexpr std::size_t kMaxNormalLines = 200'000;

// The stride that keeps `count` lines within kMaxNormalLines: 1 up to it, then the smallest
// k with ceil(count / k) <= kMaxNormalLines.
[[nodiscard]] std::size_t normalLineStride(std::size_t count);

// One line per triangle (every stride-th), from its centroid along its face normal. Triangles
// without area (a zero face normal) have no line.
[[nodiscard]] NormalLines faceNormalLines(const Mesh& mesh);

// One line per vertex (every stride-th), from the vertex along its normal: the mesh's own
// normals where it has them, else the computed ones (none for a point cloud without normals).
[[nodiscard]] NormalLines vertexNormalLines(const Mesh& mesh);

}  // namespace igstudio
