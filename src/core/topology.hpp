#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// Every undirected edge of the mesh once, as (smaller index, larger index), sorted.
// Drawn with GL_LINES: far cheaper than polygon-mode lines and no edge drawn twice.
[[nodiscard]] std::vector<glm::uvec2> uniqueEdges(const Mesh& mesh);

// One chess colour (0 or 1) per triangle such that triangles sharing an edge differ whenever
// the mesh allows it: a breadth-first 2-colouring of the triangle adjacency graph. On meshes
// whose adjacency is not bipartite (a tetrahedron) some neighbours must share a colour; the
// colouring still alternates along the search. Disconnected parts are coloured separately.
[[nodiscard]] std::vector<std::uint8_t> chessColouring(const Mesh& mesh);

}  // namespace igstudio
