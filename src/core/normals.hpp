#pragma once

#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// One unit normal per triangle by the right-hand rule, cross(P1 - P0, P2 - P0) (seed 4.2.1):
// outward for counter-clockwise triangles. A degenerate triangle (no area, or coordinates so
// extreme the cross product is not finite) gets the zero vector, never NaN, so it adds
// nothing to its vertices' normals.
[[nodiscard]] std::vector<glm::vec3> faceNormals(const Mesh& mesh);
// The same written into `out` (one element per triangle; a shorter span gets the first ones),
// for memory that only feeds the GPU: a mapped buffer is written once, with no copy.
void writeFaceNormals(const Mesh& mesh, std::span<glm::vec3> out);
// The same for one triangle (faceNormals(mesh)[triangle] without the whole array).
[[nodiscard]] glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle);

// One unit normal per vertex: the normalised mean of the normals of the triangles that use it
// (seed 4.2.1). Where that mean vanishes (a vertex no triangle uses, only degenerate ones, or
// normals that cancel, as at the tip shared by two cones) it is kFallbackNormal: lighting
// always gets a unit vector, never NaN.
inline constexpr glm::vec3 kFallbackNormal{0.0F, 0.0F, 1.0F};
[[nodiscard]] std::vector<glm::vec3> vertexNormals(const Mesh& mesh,
                                                   std::span<const glm::vec3> faceNormals);
// The same as vertexNormals(mesh, faceNormals(mesh)) without the array of face normals, which
// for a big mesh is the largest temporary of a load.
[[nodiscard]] std::vector<glm::vec3> vertexNormals(const Mesh& mesh);

// Gives the mesh vertex normals: normals it already has (from a file) are kept, except that
// one which is not finite or has no length is replaced by the computed one; without normals
// (or with a wrong count) all are computed.
void ensureVertexNormals(Mesh& mesh);

}  // namespace igstudio
