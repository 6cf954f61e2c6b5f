#include "scene/flatten.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/normals.hpp"

namespace igstudio {

Mesh flattenItems(const std::vector<DrawItem>& items) {
    Mesh flat;
    bool texcoords = true;
    bool colours = false;
    // Normals are what lighting uses: a part's own, or the mean ones the renderer computes
    // from its triangles. A point cloud without them has nothing to light it by, and gets none.
    bool normals = true;
    for (const DrawItem& item : items) {
        if (item.mesh) {
            texcoords = texcoords && item.mesh->hasTexcoords();
            colours = colours || item.mesh->hasColors() || item.litInOwnColour;
            normals = normals && (item.mesh->hasNormals() || item.mesh->triangleCount() > 0);
        }
    }
    std::size_t meshes = 0;
    for (const DrawItem& item : items) {
        if (!item.mesh) {
            continue;
        }
        ++meshes;
        const Mesh& mesh = *item.mesh;
        const auto base = static_cast<unsigned>(flat.positions.size());
        const auto firstTriangle = static_cast<std::uint32_t>(flat.triangles.size());
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(item.model)));
        for (const glm::vec3& p : mesh.positions) {
            flat.positions.emplace_back(item.model * glm::vec4(p, 1.0F));
        }
        if (normals) {
            const std::vector<glm::vec3> computed =
                mesh.hasNormals() ? std::vector<glm::vec3>() : vertexNormals(mesh);
            for (const glm::vec3& n : mesh.hasNormals() ? mesh.normals : computed) {
                const glm::vec3 turned = normalMatrix * n;
                const float length = glm::length(turned);
                flat.normals.push_back(length > 0.0F ? turned / length : n);
            }
        }
        if (colours) {
            // A part coloured by design (the crane's) is its colour at every vertex.
            if (mesh.hasColors()) {
                flat.colors.insert(flat.colors.end(), mesh.colors.begin(), mesh.colors.end());
            } else {
                flat.colors.insert(flat.colors.end(), mesh.vertexCount(),
                                   glm::vec4(item.colour, 1.0F));
            }
        }
        if (texcoords) {
            flat.texcoords.insert(flat.texcoords.end(), mesh.texcoords.begin(),
                                  mesh.texcoords.end());
        }
        // A mirroring transform turns triangles inside out: swap two corners to keep them CCW.
        const bool mirrored = glm::determinant(glm::mat3(item.model)) < 0.0F;
        for (const glm::uvec3& t : mesh.triangles) {
            flat.triangles.push_back(mirrored ? glm::uvec3(t.x, t.z, t.y) + base : t + base);
        }
        for (const glm::uvec2& segment : mesh.lines) {
            flat.lines.push_back(segment + glm::uvec2(base));
        }
        for (MaterialRange range : mesh.materialRanges) {
            range.firstTriangle += firstTriangle;
            flat.materialRanges.push_back(range);
        }
    }
    // Ranges cover every triangle or none: a part without them leaves the others' out.
    std::uint32_t covered = 0;
    for (const MaterialRange& range : flat.materialRanges) {
        covered += range.triangleCount;
    }
    if (meshes != 1 || covered != flat.triangleCount()) {
        flat.materialRanges.clear();
    }
    return flat;
}

}  // namespace igstudio
