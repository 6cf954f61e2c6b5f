#pragma once

#include "core/mesh.hpp"

namespace igstudio {

// A regular tetrahedron centred at the origin: four alternate corners of the cube [-1, 1]^3.
[[nodiscard]] Mesh makeTetrahedron();

// The cube [-1, 1]^3: 8 shared vertices, 12 triangles. Its face diagonals are chosen so
// that every vertex has an even number of edges, which makes the triangles 2-colourable
// (each triangle's three neighbours all have the other chess colour).
[[nodiscard]] Mesh makeCube();

}  // namespace igstudio
