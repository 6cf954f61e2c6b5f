#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace igstudio {

// A run of `count` polygons of `corners` corners each, one after the other in a loaded file,
// as the reader fanned them: each one's corners - 2 triangles, (c0, c1, c2), (c0, c2, c3), ...
// around its first corner, the first polygon's starting at `firstTriangle`. A file of quads is
// one run, so the reader records it at almost no cost.
struct FannedPolygon {
    std::uint64_t firstTriangle = 0;
    std::uint32_t corners = 0;
    std::uint64_t count = 1;
};

// Re-triangulates the fanned polygons that are not convex by ear clipping in their own plane
// (the Newell plane: exact for planar polygons, the best fit for slightly warped ones), writing
// the same number of triangles into the same slots, wound like the polygon. A fan is exact for
// convex polygons, which files mostly hold: those are only checked. A polygon that is not simple
// (its outline crosses itself) keeps its fan: it has no inside to triangulate.
void triangulateConcavePolygons(std::span<const glm::vec3> positions,
                                std::span<glm::uvec3> triangles,
                                std::span<const FannedPolygon> polygons);

// The ear-clipping triangulation of one simple polygon given by its corners' positions, as
// indices into `corners`; empty when the polygon is not simple or is degenerate.
[[nodiscard]] std::vector<glm::uvec3> earClip(std::span<const glm::vec3> corners);

}  // namespace igstudio
