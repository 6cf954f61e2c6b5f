#include "core/normals.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <utility>

#include "core/ply/ply_memory.hpp"

namespace igstudio {
namespace {

bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Unit length, or zero when there is no direction. Scaling by the largest component first
// keeps tiny and huge vectors from underflowing or overflowing in the length.
glm::vec3 unitOrZero(const glm::vec3& v) {
    const glm::vec3 magnitude = glm::abs(v);
    const float largest = std::max({magnitude.x, magnitude.y, magnitude.z});
    if (!isFinite(v) || !(largest > 0.0F)) {
        return glm::vec3(0.0F);
    }
    const glm::vec3 scaled = v / largest;
    return scaled / glm::length(scaled);
}

bool isUsable(const glm::vec3& normal) {
    return isFinite(normal) && glm::dot(normal, normal) > 0.0F;
}

glm::vec3 unitFaceNormal(const Mesh& mesh, const glm::uvec3& t) {
    const glm::vec3& p0 = mesh.positions[t.x];
    const glm::vec3& p1 = mesh.positions[t.y];
    const glm::vec3& p2 = mesh.positions[t.z];
    const glm::vec3 normal = glm::cross(p1 - p0, p2 - p0);
    if (isFinite(normal) && normal != glm::vec3(0.0F)) {
        return unitOrZero(normal);
    }
    // Edges beyond 1e19 or below 1e-19 overflow or underflow their product in float (or
    // the triangle is degenerate): the same in double, which holds any product of floats.
    const glm::dvec3 q0(p0);
    const glm::dvec3 wide = glm::cross(glm::dvec3(p1) - q0, glm::dvec3(p2) - q0);
    const glm::dvec3 magnitude = glm::abs(wide);
    const double largest = std::max({magnitude.x, magnitude.y, magnitude.z});
    if (!(largest > 0.0) || !std::isfinite(largest)) {
        return glm::vec3(0.0F);
    }
    return glm::vec3(glm::normalize(wide / largest));
}

// The mean of the first `count` triangles' normals at each vertex, normalised; normalOf(i) gives
// triangle i's. Dividing by the number of triangles (the seed's mean) does not change the
// direction, but it makes "the mean vanishes" a test independent of the vertex's valence.
template <class NormalOf>
std::vector<glm::vec3> meanNormals(const Mesh& mesh, std::size_t count, NormalOf&& normalOf) {
    std::vector<glm::vec3> sums;
    resizeWithHugePages(sums, mesh.positions.size(), glm::vec3(0.0F));
    std::vector<unsigned> valence;
    resizeWithHugePages(valence, mesh.positions.size(), 0U);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        const glm::vec3 normal = normalOf(i);
        sums[t.x] += normal;
        sums[t.y] += normal;
        sums[t.z] += normal;
        ++valence[t.x];
        ++valence[t.y];
        ++valence[t.z];
    }
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const glm::vec3 mean = valence[v] > 0 ? sums[v] / static_cast<float>(valence[v]) : sums[v];
        sums[v] = glm::length(mean) > 1e-6F ? glm::normalize(mean) : kFallbackNormal;
    }
    return sums;
}

}  // namespace

std::vector<glm::vec3> faceNormals(const Mesh& mesh) {
    // Big meshes: fresh memory is slow to touch here without huge pages (see ply_memory.hpp).
    std::vector<glm::vec3> normals;
    resizeWithHugePages(normals, mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        normals[i] = unitFaceNormal(mesh, mesh.triangles[i]);
    }
    return normals;
}

glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle) {
    return unitFaceNormal(mesh, mesh.triangles[triangle]);
}

std::vector<glm::vec3> vertexNormals(const Mesh& mesh, std::span<const glm::vec3> faceNormals) {
    return meanNormals(mesh, std::min(mesh.triangles.size(), faceNormals.size()),
                       [&](std::size_t i) { return faceNormals[i]; });
}

std::vector<glm::vec3> vertexNormals(const Mesh& mesh) {
    return meanNormals(mesh, mesh.triangles.size(),
                       [&](std::size_t i) { return unitFaceNormal(mesh, mesh.triangles[i]); });
}

void ensureVertexNormals(Mesh& mesh) {
    const bool complete = mesh.normals.size() == mesh.positions.size() &&
                          std::all_of(mesh.normals.begin(), mesh.normals.end(), isUsable);
    if (complete) {
        return;
    }
    std::vector<glm::vec3> computed = vertexNormals(mesh);
    if (mesh.normals.size() != mesh.positions.size()) {
        mesh.normals = std::move(computed);
        return;
    }
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
        if (!isUsable(mesh.normals[v])) {
            mesh.normals[v] = computed[v];
        }
    }
}

}  // namespace igstudio
