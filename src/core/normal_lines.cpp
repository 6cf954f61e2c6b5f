#include "core/normal_lines.hpp"

#include "core/mesh_cache.hpp"
#include "core/normals.hpp"

namespace igstudio {

std::size_t normalLineStride(std::size_t count) {
    return count <= kMaxNormalLines ? 1 : (count + kMaxNormalLines - 1) / kMaxNormalLines;
}

NormalLines faceNormalLines(const Mesh& mesh) {
    NormalLines lines;
    lines.stride = normalLineStride(mesh.triangles.size());
    const std::vector<glm::vec3> normals = faceNormals(mesh);
    const std::size_t count = (mesh.triangles.size() + lines.stride - 1) / lines.stride;
    lines.origins.reserve(count);
    lines.directions.reserve(count);
    for (std::size_t t = 0; t < mesh.triangles.size(); t += lines.stride) {
        if (normals[t] == glm::vec3(0.0F)) {
            continue;
        }
        const glm::uvec3& corners = mesh.triangles[t];
        lines.origins.push_back(
            (mesh.positions[corners.x] + mesh.positions[corners.y] + mesh.positions[corners.z]) /
            3.0F);
        lines.directions.push_back(normals[t]);
    }
    return lines;
}

NormalLines vertexNormalLines(const Mesh& mesh) {
    NormalLines lines;
    lines.stride = normalLineStride(mesh.positions.size());
    // Normals of another count than the positions' are not the vertices' own (see
    // ensureVertexNormals): computed then, as the renderer does.
    const bool own = mesh.normals.size() == mesh.positions.size();
    // A point cloud without normals has nothing to compute them from: no lines rather than
    // the fallback's, which would all point the same way.
    if (!own && mesh.triangles.empty()) {
        return lines;
    }
    const std::shared_ptr<const std::vector<glm::vec3>> held = vertexNormalsOf(mesh);
    const std::vector<glm::vec3>& normals = *held;
    const std::size_t count = (mesh.positions.size() + lines.stride - 1) / lines.stride;
    lines.origins.reserve(count);
    lines.directions.reserve(count);
    for (std::size_t v = 0; v < mesh.positions.size(); v += lines.stride) {
        lines.origins.push_back(mesh.positions[v]);
        lines.directions.push_back(normals[v]);
    }
    return lines;
}

}  // namespace igstudio
