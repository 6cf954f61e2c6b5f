#pragma once

#include <memory>
#include <utility>

#include "core/mesh.hpp"
#include "core/normals.hpp"

namespace igstudio {

// `mesh` turned inside out: every triangle's winding reversed and the normals recomputed from
// it, so they point inwards, as in the course files whose triangles face inward.
inline std::shared_ptr<const Mesh> insideOut(Mesh mesh) {
    for (auto& triangle : mesh.triangles) {
        std::swap(triangle[1], triangle[2]);
    }
    mesh.normals.clear();
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

}  // namespace igstudio
