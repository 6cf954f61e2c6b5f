#include "core/per_triangle_layout.hpp"

namespace igstudio {

PerTriangleLayout perTriangleLayout(const Mesh& mesh) {
    PerTriangleLayout layout;
    layout.triangles.reserve(mesh.triangles.size());
    layout.ownerTriangle.assign(mesh.positions.size(), PerTriangleLayout::kNoTriangle);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        glm::uvec3 corners = mesh.triangles[t];
        const auto triangle = static_cast<std::uint32_t>(t);
        if (layout.ownerTriangle[corners.z] != PerTriangleLayout::kNoTriangle) {
            layout.copiedVertices.push_back(corners.z);
            corners.z = static_cast<std::uint32_t>(layout.ownerTriangle.size());
            layout.ownerTriangle.push_back(PerTriangleLayout::kNoTriangle);
        }
        layout.ownerTriangle[corners.z] = triangle;
        layout.triangles.push_back(corners);
    }
    return layout;
}

}  // namespace igstudio
