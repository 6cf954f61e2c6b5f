#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <stop_token>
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

// Whether the triangles (those with three distinct indices) form closed surfaces with one
// consistent orientation: every directed edge (a, b) is used by exactly one triangle and its
// reverse (b, a) by exactly one other. Such a mesh shows only one side of its triangles from
// outside, which is what makes back-face culling safe. False for a mesh without triangles.
[[nodiscard]] bool isClosedAndConsistentlyOriented(const Mesh& mesh);
// The same, for a worker thread: none when `stop` is requested before the answer is known.
[[nodiscard]] std::optional<bool> isClosedAndConsistentlyOriented(const Mesh& mesh,
                                                                  const std::stop_token& stop);

// Whether back faces of `mesh` can be culled: closed, consistently oriented, and facing outward
// (positive volume). None when `stop` is requested first.
[[nodiscard]] std::optional<bool> isClosedAndFacingOutward(const Mesh& mesh,
                                                           const std::stop_token& stop);

// The volume enclosed by a closed mesh, positive when its triangles face outward
// (counter-clockwise seen from outside), negative when it is inside out.
[[nodiscard]] double signedVolume(const Mesh& mesh);

}  // namespace igstudio
