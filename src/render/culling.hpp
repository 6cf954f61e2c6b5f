#pragma once

#include <glm/mat4x4.hpp>
#include <vector>

#include "core/mesh.hpp"
#include "core/triangle_chunks.hpp"

namespace igstudio {

// Back faces are culled in two cases. Those of a closed mesh facing outward are always hidden
// behind its front faces, so they are not drawn: about half the triangles of such a mesh never
// reach the rasteriser. Those of a single-sided material range (a glTF material without
// `doubleSided: true`, MaterialRange::doubleSided) are culled because the file says they are
// not to be seen. A model matrix that mirrors turns the triangles' counter-clockwise order into
// clockwise. The fill and the ID pass cull alike, so a pick finds what the fill shows.
void cullBackFacesIf(bool culled, const glm::mat4& model);
void stopCulling();

// A run of triangles and whether its back faces are culled.
struct SidedRange {
    TriangleRange triangles;
    bool culled = false;
};

// The mesh's triangles as runs culled alike: those of its single-sided material ranges culled,
// every triangle culled when `closed` (closed and facing outward). Adjacent runs that agree are
// merged.
[[nodiscard]] std::vector<SidedRange> sidedRanges(const Mesh& mesh, bool closed);

// Whether every triangle's back faces are culled: the front-lit programs then suffice.
[[nodiscard]] bool culledThroughout(const Mesh& mesh, bool closed);

// Whether the back face of triangle `triangle` is culled.
[[nodiscard]] bool culledTriangle(const Mesh& mesh, bool closed, std::uint32_t triangle);

}  // namespace igstudio
