#include "scene/flatten.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace igstudio {

Mesh flattenItems(const std::vector<DrawItem>& items) {
    Mesh flat;
    bool normals = true;
    bool colours = true;
    bool texcoords = true;
    for (const DrawItem& item : items) {
        if (item.mesh) {
            normals = normals && item.mesh->hasNormals();
            colours = colours && item.mesh->hasColors();
            texcoords = texcoords && item.mesh->hasTexcoords();
        }
    }
    for (const DrawItem& item : items) {
        if (!item.mesh) {
            continue;
        }
        const Mesh& mesh = *item.mesh;
        const auto base = static_cast<unsigned>(flat.positions.size());
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(item.model)));
        for (const glm::vec3& p : mesh.positions) {
            flat.positions.emplace_back(item.model * glm::vec4(p, 1.0F));
        }
        if (normals) {
            for (const glm::vec3& n : mesh.normals) {
                const glm::vec3 turned = normalMatrix * n;
                const float length = glm::length(turned);
                flat.normals.push_back(length > 0.0F ? turned / length : n);
            }
        }
        if (colours) {
            flat.colors.insert(flat.colors.end(), mesh.colors.begin(), mesh.colors.end());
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
    }
    return flat;
}

}  // namespace igstudio
