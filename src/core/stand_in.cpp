#include "core/stand_in.hpp"

#include <meshoptimizer.h>

#include <vector>

#include "core/normals.hpp"

namespace igstudio {

namespace {

// meshopt_simplify stops where collapsing more would change the topology or pass this error
// (relative to the mesh's extent); a stand-in drawn while moving may move its surface by 1%.
constexpr float kTargetError = 0.01F;
// Stopping above this share of the target counts as stalling.
constexpr double kStallFactor = 1.5;
// Meshes over this many times the target are first brought to it by the sloppy simplifier.
constexpr std::size_t kSloppyFirstFactor = 4;

std::vector<unsigned> flatIndices(const Mesh& mesh) {
    std::vector<unsigned> indices;
    indices.reserve(mesh.triangles.size() * 3);
    for (const glm::uvec3& triangle : mesh.triangles) {
        indices.push_back(triangle.x);
        indices.push_back(triangle.y);
        indices.push_back(triangle.z);
    }
    return indices;
}

template <typename T>
std::vector<T> remapped(const std::vector<T>& values, const std::vector<unsigned>& remap,
                        std::size_t count) {
    std::vector<T> result(values.empty() ? 0 : count);
    for (std::size_t i = 0; i < remap.size() && !values.empty(); ++i) {
        if (remap[i] != ~0U) {
            result[remap[i]] = values[i];
        }
    }
    return result;
}

}  // namespace

bool wantsStandIn(const Mesh& mesh) {
    return mesh.triangleCount() > kStandInThreshold;
}

Mesh buildStandIn(const Mesh& mesh, std::size_t targetTriangles) {
    if (mesh.triangleCount() <= targetTriangles || mesh.positions.empty()) {
        return mesh;
    }
    const std::vector<unsigned> indices = flatIndices(mesh);
    const std::size_t vertexCount = mesh.positions.size();
    const float* positions = &mesh.positions[0].x;
    constexpr std::size_t kStride = sizeof(glm::vec3);

    // Without texture coordinates nothing is lost by joining the vertices that share a
    // position (split normals, split colours): the simplifier then sees one connected surface.
    std::vector<unsigned> source = indices;
    if (!mesh.hasTexcoords()) {
        meshopt_generateShadowIndexBuffer(source.data(), indices.data(), indices.size(), positions,
                                          vertexCount, kStride, kStride);
    }
    const std::size_t targetIndices = targetTriangles * 3;
    std::vector<unsigned> simplified(source.size());
    std::size_t kept = source.size();
    const unsigned* from = source.data();
    std::vector<unsigned> coarse;
    if (source.size() > kSloppyFirstFactor * targetIndices) {
        // The topology-keeping simplifier costs about a second per million triangles; the
        // sloppy one, which clusters vertices, a tenth of that. It brings a big mesh near the
        // target first, leaving the careful pass little to do.
        coarse.resize(source.size());
        kept = meshopt_simplifySloppy(coarse.data(), source.data(), source.size(), positions,
                                      vertexCount, kStride, kSloppyFirstFactor * targetIndices,
                                      kTargetError, nullptr);
        coarse.resize(kept);
        from = coarse.data();
    }
    kept = meshopt_simplify(simplified.data(), from, kept, positions, vertexCount, kStride,
                            targetIndices, kTargetError, 0, nullptr);
    if (static_cast<double>(kept) > kStallFactor * static_cast<double>(targetIndices)) {
        kept = meshopt_simplifySloppy(simplified.data(), source.data(), source.size(), positions,
                                      vertexCount, kStride, targetIndices, 1.0F, nullptr);
    }
    simplified.resize(kept);
    meshopt_optimizeVertexCache(simplified.data(), simplified.data(), simplified.size(),
                                vertexCount);
    std::vector<unsigned> remap(vertexCount);
    const std::size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), simplified.data(),
                                                              simplified.size(), vertexCount);

    Mesh standIn;
    standIn.positions = remapped(mesh.positions, remap, used);
    standIn.normals = remapped(mesh.hasNormals() ? mesh.normals : vertexNormals(mesh), remap, used);
    standIn.colors = remapped(mesh.colors, remap, used);
    standIn.texcoords = remapped(mesh.texcoords, remap, used);
    standIn.triangles.reserve(simplified.size() / 3);
    for (std::size_t i = 0; i + 2 < simplified.size(); i += 3) {
        standIn.triangles.emplace_back(remap[simplified[i]], remap[simplified[i + 1]],
                                       remap[simplified[i + 2]]);
    }
    return standIn;
}

}  // namespace igstudio
