#include "core/stand_in.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <future>
#include <glm/geometric.hpp>
#include <memory>
#include <utility>
#include <vector>

#include "core/mesh_cache.hpp"
#include "core/normals.hpp"

namespace igstudio {

namespace {

// meshopt_simplify stops where collapsing more would change the topology or pass this error
// (relative to the mesh's extent); a stand-in drawn while moving may move its surface by 1%.
constexpr float kTargetError = 0.01F;
// The sloppy pass that brings a big mesh to twice the target clusters it on a grid no coarser
// than this error allows: with the whole 1%, the contours of a wavy grid 400 pixels wide
// moved by pixels (0.7% of its pixels off the still frame).
constexpr float kClusterError = 0.002F;
// Stopping above this share of the target counts as stalling.
constexpr double kStallFactor = 1.5;
// Meshes over this many times the target are first brought to it by the sloppy simplifier
// (2 rather than 4: meshopt_simplify then takes 0.65 s instead of 1.8 s on 4M triangles).
constexpr std::size_t kSloppyFirstFactor = 2;
constexpr std::size_t kStride = sizeof(glm::vec3);

static_assert(sizeof(glm::uvec3) == 3 * sizeof(unsigned), "triangles are read as flat indices");

// The mesh's triangles as the flat index array meshoptimizer reads, without a copy.
const unsigned* flatIndices(const Mesh& mesh) {
    return &mesh.triangles[0].x;
}

// An index buffer's room, left unwritten: meshoptimizer writes what it returns, and zeroing
// tens of MB that are never read costs as much as a simplifier pass on this machine.
std::unique_ptr<unsigned[]> indexRoom(std::size_t count) {
    return std::unique_ptr<unsigned[]>(new unsigned[count]);
}

// The vertices `indices` use, numbered anew in the order they are first met: `original[i]` is
// vertex i's number in the mesh, and `indices` are rewritten to the new numbers. meshopt_simplify
// sizes its tables by the vertex count, so after the sloppy pass it runs on these few.
std::vector<unsigned> compactVertices(std::vector<unsigned>& indices, std::size_t vertexCount) {
    std::vector<unsigned> remap(vertexCount);
    const std::size_t used =
        meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), indices.size(), vertexCount);
    std::vector<unsigned> original(used);
    for (unsigned& index : indices) {
        const unsigned compact = remap[index];
        original[compact] = index;
        index = compact;
    }
    return original;
}

template <typename T>
std::vector<T> picked(const std::vector<T>& values, const std::vector<unsigned>& original) {
    std::vector<T> result;
    if (values.empty()) {
        return result;
    }
    result.reserve(original.size());
    for (const unsigned index : original) {
        result.push_back(values[index]);
    }
    return result;
}

// Collapses leave a few sliver triangles folded over (0.5% of them on a 249k-triangle sphere):
// seen from outside they show their back, which the two-sided lighting of a mesh that is not
// culled shades as the inside, a dark speck. Turned to face the way their vertex normals do,
// they are lit as the surface around them.
void turnFoldedTriangles(Mesh& mesh) {
    for (glm::uvec3& triangle : mesh.triangles) {
        const glm::vec3& a = mesh.positions[triangle.x];
        const glm::vec3 face =
            glm::cross(mesh.positions[triangle.y] - a, mesh.positions[triangle.z] - a);
        const glm::vec3 vertices =
            mesh.normals[triangle.x] + mesh.normals[triangle.y] + mesh.normals[triangle.z];
        if (glm::dot(face, vertices) < 0.0F) {
            std::swap(triangle.y, triangle.z);
        }
    }
}

// Each vertex's normal as the mean of the full mesh's normals over the stand-in triangles
// around it, weighted by their areas: on a smooth surface that is the surface's own normal
// (the stand-in's face normals, averaged, vary from vertex to vertex with the shapes of the
// clustered triangles, and shaded a sphere with shards), and where the full mesh has detail
// finer than the stand-in it is the mean over the patch each vertex stands for.
std::vector<glm::vec3> patchNormals(const Mesh& standIn, const std::vector<glm::vec3>& kept) {
    std::vector<glm::vec3> normals(standIn.vertexCount(), glm::vec3(0.0F));
    for (const glm::uvec3& triangle : standIn.triangles) {
        const glm::vec3& a = standIn.positions[triangle.x];
        const float area = glm::length(
            glm::cross(standIn.positions[triangle.y] - a, standIn.positions[triangle.z] - a));
        const glm::vec3 mean = (kept[triangle.x] + kept[triangle.y] + kept[triangle.z]) * area;
        for (int c = 0; c < 3; ++c) {
            normals[triangle[c]] += mean;
        }
    }
    for (std::size_t v = 0; v < normals.size(); ++v) {
        const float length = glm::length(normals[v]);
        normals[v] = length > 0.0F ? normals[v] / length : kept[v];
    }
    return normals;
}

}  // namespace

bool wantsStandIn(const Mesh& mesh) {
    return mesh.triangleCount() > kStandInThreshold;
}

std::size_t standInTarget(std::size_t triangles, std::size_t sceneTriangles) {
    if (sceneTriangles <= kStandInThreshold || triangles == 0) {
        return 0;
    }
    // triangles <= sceneTriangles, and kStandInTriangles * sceneTriangles fits in 64 bits for
    // any mesh that fits in memory, in doubles to be safe from overflow all the same.
    const double share = static_cast<double>(kStandInTriangles) * static_cast<double>(triangles) /
                         static_cast<double>(sceneTriangles);
    const std::size_t target = std::max(kMinStandInTriangles, static_cast<std::size_t>(share));
    return 2 * target <= triangles ? target : 0;
}

Mesh buildStandIn(const Mesh& mesh, std::size_t targetTriangles) {
    if (mesh.triangleCount() <= targetTriangles || mesh.positions.empty()) {
        return mesh;
    }
    // The full mesh's vertex normals, on the second core while this one simplifies.
    std::future<std::shared_ptr<const std::vector<glm::vec3>>> normals =
        std::async(mesh.hasNormals() ? std::launch::deferred : std::launch::async,
                   [&mesh] { return vertexNormalsOf(mesh); });
    const std::size_t indexCount = mesh.triangles.size() * 3;
    const std::size_t targetIndices = targetTriangles * 3;
    const float* positions = &mesh.positions[0].x;

    // `indices` into the vertices `original` names (all of the mesh's at first).
    std::vector<unsigned> indices;
    std::vector<unsigned> original;
    const bool clusteredFirst = indexCount > kSloppyFirstFactor * targetIndices;
    if (clusteredFirst) {
        // The topology-keeping simplifier costs about a second per million triangles; the
        // sloppy one, which clusters vertices, a tenth of that. It brings a big mesh near the
        // target first, leaving the careful pass little to do. Vertices that share a position
        // fall in one cluster, so split normals or colours need no welding for it.
        const std::unique_ptr<unsigned[]> coarse = indexRoom(indexCount);
        const std::size_t kept = meshopt_simplifySloppy(
            coarse.get(), flatIndices(mesh), indexCount, positions, mesh.positions.size(), kStride,
            kSloppyFirstFactor * targetIndices, kClusterError, nullptr);
        indices.assign(coarse.get(), coarse.get() + kept);
        original = compactVertices(indices, mesh.positions.size());
    } else {
        indices.assign(flatIndices(mesh), flatIndices(mesh) + indexCount);
    }
    const std::vector<glm::vec3> compactPositions =
        original.empty() ? std::vector<glm::vec3>() : picked(mesh.positions, original);
    const float* from = original.empty() ? positions : &compactPositions[0].x;
    const std::size_t vertexCount = original.empty() ? mesh.positions.size() : original.size();

    // Without texture coordinates nothing is lost by joining the vertices that share a
    // position (split normals, split colours): the simplifier then sees one connected surface.
    std::vector<unsigned> shadow = indices;
    if (!mesh.hasTexcoords()) {
        meshopt_generateShadowIndexBuffer(shadow.data(), indices.data(), indices.size(), from,
                                          vertexCount, kStride, kStride);
    }
    std::vector<unsigned> simplified(shadow.size());
    std::size_t kept =
        meshopt_simplify(simplified.data(), shadow.data(), shadow.size(), from, vertexCount,
                         kStride, targetIndices, kTargetError, 0, nullptr);
    const bool stalled =
        static_cast<double>(kept) > kStallFactor * static_cast<double>(targetIndices);
    if (stalled) {
        kept = meshopt_simplifySloppy(simplified.data(), shadow.data(), shadow.size(), from,
                                      vertexCount, kStride, targetIndices, 1.0F, nullptr);
    }
    simplified.resize(kept);
    // Cache and fetch order for the stand-in, on the few vertices it keeps, which are then
    // numbered as the mesh numbers them to read their attributes.
    std::vector<unsigned> used = compactVertices(simplified, vertexCount);
    meshopt_optimizeVertexCache(simplified.data(), simplified.data(), simplified.size(),
                                used.size());
    const std::vector<unsigned> fetchOrder = compactVertices(simplified, used.size());
    for (unsigned& index : used) {
        index = original.empty() ? index : original[index];
    }
    used = picked(used, fetchOrder);

    Mesh standIn;
    standIn.positions = picked(mesh.positions, used);
    standIn.normals = picked(*normals.get(), used);
    standIn.colors = picked(mesh.colors, used);
    standIn.texcoords = picked(mesh.texcoords, used);
    standIn.triangles.reserve(simplified.size() / 3);
    for (std::size_t i = 0; i + 2 < simplified.size(); i += 3) {
        standIn.triangles.emplace_back(simplified[i], simplified[i + 1], simplified[i + 2]);
    }
    turnFoldedTriangles(standIn);
    if (clusteredFirst || stalled) {
        standIn.normals = patchNormals(standIn, standIn.normals);
        // A sliver's own normal counts little in its vertices' means: it may face against
        // them again, and is turned to the surface around it as before.
        turnFoldedTriangles(standIn);
    }
    return standIn;
}

}  // namespace igstudio
