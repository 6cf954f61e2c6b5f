#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// The vertices and triangles of a mesh laid out so that every triangle has a last corner of its
// own: a vertex that is the last corner of no other triangle. A `flat` value of a shader comes
// from a triangle's last vertex (its provoking vertex, the last one in OpenGL and OpenGL ES), so
// in this layout a value stored with that vertex is the triangle's own: its id, its face normal,
// its chess class, its other corners. That is how OpenGL ES 3.0, which has neither
// gl_PrimitiveID nor buffer textures, reads per-triangle data, and desktop OpenGL reads it the
// same way so that both draw the same pixels.
//
// Triangles keep their order and their corners' order, so they rasterise to the same pixels and
// depths as the mesh's own and the last corner stays the one flat shading is evaluated at; a
// triangle whose last vertex is already an earlier triangle's own gets a copy of it. (Rotating
// triangles to use a free corner instead would copy about as many vertices on a closed mesh,
// where there are twice as many triangles as vertices, and would move the provoking vertex.)
// The mesh's own vertices come first, unchanged, so anything drawn over them (points, edges)
// needs no change; the copies follow.
struct PerTriangleLayout {
    static constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

    // The mesh's triangles, each with its own vertex as its last corner z.
    std::vector<glm::uvec3> triangles;
    // For each vertex after the mesh's own, the mesh vertex it copies.
    std::vector<std::uint32_t> copiedVertices;
    // For each vertex of the layout, the triangle whose own last corner it is (kNoTriangle for
    // a vertex that is no triangle's).
    std::vector<std::uint32_t> ownerTriangle;

    [[nodiscard]] std::size_t vertexCount() const { return ownerTriangle.size(); }
};

[[nodiscard]] PerTriangleLayout perTriangleLayout(const Mesh& mesh);

// `values`, one per mesh vertex, extended with the values of the layout's copies.
template <typename T>
[[nodiscard]] std::vector<T> withCopiedVertices(const std::vector<T>& values,
                                                const PerTriangleLayout& layout) {
    std::vector<T> extended;
    extended.reserve(values.size() + layout.copiedVertices.size());
    extended.assign(values.begin(), values.end());
    for (const std::uint32_t source : layout.copiedVertices) {
        extended.push_back(values[source]);
    }
    return extended;
}

// One value per vertex of the layout: `ofTriangle(t)` at the vertex that is triangle t's own,
// `none` at the others.
template <typename T, typename OfTriangle>
[[nodiscard]] std::vector<T> perOwnedVertex(const PerTriangleLayout& layout,
                                            const OfTriangle& ofTriangle, const T& none = T{}) {
    std::vector<T> values(layout.vertexCount(), none);
    for (std::size_t vertex = 0; vertex < values.size(); ++vertex) {
        const std::uint32_t triangle = layout.ownerTriangle[vertex];
        if (triangle != PerTriangleLayout::kNoTriangle) {
            values[vertex] = ofTriangle(triangle);
        }
    }
    return values;
}

}  // namespace igstudio
