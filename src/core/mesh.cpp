#include "core/mesh.hpp"

#include <algorithm>
#include <cfloat>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace igstudio {

float Bounds::radius() const {
    // In double: the diagonal of a box at +-1e19 squares past the float range.
    if (empty) {
        return 0.0F;
    }
    const double radius = 0.5 * glm::length(glm::dvec3(max) - glm::dvec3(min));
    return static_cast<float>(std::min(radius, static_cast<double>(FLT_MAX)));
}

void Bounds::extend(const glm::vec3& point) {
    if (empty) {
        min = point;
        max = point;
        empty = false;
        return;
    }
    min = glm::min(min, point);
    max = glm::max(max, point);
}

void Bounds::extend(const Bounds& other) {
    if (other.empty) {
        return;
    }
    extend(other.min);
    extend(other.max);
}

Bounds computeBounds(const std::vector<glm::vec3>& points) {
    if (points.empty()) {
        return {};
    }
    // One branch-free loop: a big model's box is taken on every load.
    glm::vec3 low = points.front();
    glm::vec3 high = points.front();
    for (const glm::vec3& point : points) {
        low = glm::min(low, point);
        high = glm::max(high, point);
    }
    return {low, high, false};
}

std::string describeInvalidMesh(const Mesh& mesh) {
    const std::size_t count = mesh.positions.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        if (t.x >= count || t.y >= count || t.z >= count) {
            return "triangle " + std::to_string(i) + " references a vertex past the end (" +
                   std::to_string(count) + " vertices)";
        }
    }
    auto checkSize = [count](std::size_t size, const char* name) -> std::string {
        if (size != 0 && size != count) {
            return std::string(name) + " has " + std::to_string(size) + " entries for " +
                   std::to_string(count) + " vertices";
        }
        return {};
    };
    if (auto error = checkSize(mesh.normals.size(), "normals"); !error.empty()) {
        return error;
    }
    if (auto error = checkSize(mesh.colors.size(), "colors"); !error.empty()) {
        return error;
    }
    if (auto error = checkSize(mesh.texcoords.size(), "texcoords"); !error.empty()) {
        return error;
    }
    if (auto error = checkSize(mesh.topologyVertex.size(), "topologyVertex"); !error.empty()) {
        return error;
    }
    for (std::size_t v = 0; v < mesh.topologyVertex.size(); ++v) {
        if (mesh.topologyVertex[v] >= count) {
            return "vertex " + std::to_string(v) + " was split from a vertex past the end";
        }
    }
    std::uint64_t next = 0;
    for (std::size_t i = 0; i < mesh.materialRanges.size(); ++i) {
        if (mesh.materialRanges[i].firstTriangle != next) {
            return "material range " + std::to_string(i) + " starts at triangle " +
                   std::to_string(mesh.materialRanges[i].firstTriangle) + ", not " +
                   std::to_string(next);
        }
        next += mesh.materialRanges[i].triangleCount;
    }
    if (!mesh.materialRanges.empty() && next != mesh.triangles.size()) {
        return "the material ranges cover " + std::to_string(next) + " of " +
               std::to_string(mesh.triangles.size()) + " triangles";
    }
    return {};
}

}  // namespace igstudio
