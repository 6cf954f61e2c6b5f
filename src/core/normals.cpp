#include "core/normals.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <utility>

#include "core/ply/ply_memory.hpp"
#include "core/ply/ply_parallel.hpp"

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

// Triangles [first, last)'s normals (normalOf(i) gives triangle i's) added into the sums of
// their vertices, and each vertex's count of them.
template <class NormalOf>
void accumulate(const Mesh& mesh, std::size_t first, std::size_t last, const NormalOf& normalOf,
                std::vector<glm::vec3>& sums, std::vector<unsigned>& valence) {
    for (std::size_t i = first; i < last; ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        const glm::vec3 normal = normalOf(i);
        sums[t.x] += normal;
        sums[t.y] += normal;
        sums[t.z] += normal;
        ++valence[t.x];
        ++valence[t.y];
        ++valence[t.z];
    }
}

glm::vec3 meanDirection(const glm::vec3& sum, unsigned valence) {
    const glm::vec3 mean = valence > 0 ? sum / static_cast<float>(valence) : sum;
    return glm::length(mean) > 1e-6F ? glm::normalize(mean) : kFallbackNormal;
}

// Below this many triangles a second thread costs more than it saves.
constexpr std::size_t kTrianglesPerThread = 200'000;

// The mean of the first `count` triangles' normals at each vertex, normalised; normalOf(i) gives
// triangle i's. Dividing by the number of triangles (the seed's mean) does not change the
// direction, but it makes "the mean vanishes" a test independent of the vertex's valence.
// A big mesh is done on two threads, each adding half of the triangles into sums of its own
// (the halves share vertices, so one array would race), then each finishing half the vertices.
template <class NormalOf>
std::vector<glm::vec3> meanNormals(const Mesh& mesh, std::size_t count, NormalOf&& normalOf) {
    const std::size_t vertices = mesh.positions.size();
    std::vector<glm::vec3> sums;
    resizeWithHugePages(sums, vertices, glm::vec3(0.0F));
    std::vector<unsigned> valence;
    resizeWithHugePages(valence, vertices, 0U);
    if (count < 2 * kTrianglesPerThread) {
        accumulate(mesh, 0, count, normalOf, sums, valence);
        for (std::size_t v = 0; v < vertices; ++v) {
            sums[v] = meanDirection(sums[v], valence[v]);
        }
        return sums;
    }
    std::vector<glm::vec3> secondSums;
    std::vector<unsigned> secondValence;
    const std::size_t half = count / 2;
    runInParallel(2, [&](std::size_t part) {
        if (part == 0) {
            accumulate(mesh, 0, half, normalOf, sums, valence);
            return;
        }
        resizeWithHugePages(secondSums, vertices, glm::vec3(0.0F));
        resizeWithHugePages(secondValence, vertices, 0U);
        accumulate(mesh, half, count, normalOf, secondSums, secondValence);
    });
    runInParallel(2, [&](std::size_t part) {
        const std::size_t first = part == 0 ? 0 : vertices / 2;
        const std::size_t last = part == 0 ? vertices / 2 : vertices;
        for (std::size_t v = first; v < last; ++v) {
            sums[v] = meanDirection(sums[v] + secondSums[v], valence[v] + secondValence[v]);
        }
    });
    return sums;
}

}  // namespace

void writeFaceNormals(const Mesh& mesh, std::span<glm::vec3> out) {
    const std::size_t count = std::min(out.size(), mesh.triangles.size());
    for (std::size_t i = 0; i < count; ++i) {
        out[i] = unitFaceNormal(mesh, mesh.triangles[i]);
    }
}

std::vector<glm::vec3> faceNormals(const Mesh& mesh) {
    // Big meshes: fresh memory is slow to touch here without huge pages (see ply_memory.hpp).
    // Reserved, not resized: every element is written once, so zeroing them first is waste.
    std::vector<glm::vec3> normals;
    reserveWithHugePages(normals, mesh.triangles.size());
    for (const glm::uvec3& triangle : mesh.triangles) {
        normals.push_back(unitFaceNormal(mesh, triangle));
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
