#include "core/triangle_chunks.hpp"

#include <algorithm>
#include <cmath>
#include <glm/vec4.hpp>

namespace igstudio {

namespace {

// The GPU transforms in float; corners are transformed in double and must be this far beyond a
// plane, relative to their size, for the plane to count, so that rounding never drops a
// triangle the GPU would draw.
constexpr double kRelativeTolerance = 1e-5;

}  // namespace

std::vector<TriangleChunk> triangleChunks(const Mesh& mesh, std::uint32_t trianglesPerChunk) {
    std::vector<TriangleChunk> chunks;
    const auto total = static_cast<std::uint32_t>(mesh.triangles.size());
    chunks.reserve((total + trianglesPerChunk - 1) / trianglesPerChunk);
    for (std::uint32_t first = 0; first < total; first += trianglesPerChunk) {
        TriangleChunk chunk;
        chunk.first = first;
        chunk.count = std::min(trianglesPerChunk, total - first);
        for (std::uint32_t t = first; t < first + chunk.count; ++t) {
            for (int corner = 0; corner < 3; ++corner) {
                chunk.box.extend(mesh.positions[mesh.triangles[t][corner]]);
            }
        }
        chunks.push_back(chunk);
    }
    return chunks;
}

bool boxOutsideClipVolume(const glm::mat4& clipFromBox, const Bounds& box) {
    if (box.empty) {
        return true;
    }
    const glm::dmat4 transform(clipFromBox);
    // Per plane (x, y, z against -w and +w), whether every corner seen so far is beyond it.
    bool allBeyond[6] = {true, true, true, true, true, true};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 point((corner & 1) != 0 ? box.max.x : box.min.x,
                               (corner & 2) != 0 ? box.max.y : box.min.y,
                               (corner & 4) != 0 ? box.max.z : box.min.z, 1.0);
        const glm::dvec4 clip = transform * point;
        for (int axis = 0; axis < 3; ++axis) {
            const double tolerance = kRelativeTolerance * (std::abs(clip[axis]) + std::abs(clip.w));
            allBeyond[2 * axis] = allBeyond[2 * axis] && clip[axis] + clip.w < -tolerance;
            allBeyond[2 * axis + 1] = allBeyond[2 * axis + 1] && clip.w - clip[axis] < -tolerance;
        }
    }
    return std::any_of(std::begin(allBeyond), std::end(allBeyond), [](bool b) { return b; });
}

std::vector<TriangleRange> rangesInClipVolume(const std::vector<TriangleChunk>& chunks,
                                              const glm::mat4& clipFromBox) {
    std::vector<TriangleRange> ranges;
    for (const TriangleChunk& chunk : chunks) {
        if (boxOutsideClipVolume(clipFromBox, chunk.box)) {
            continue;
        }
        if (!ranges.empty() && ranges.back().first + ranges.back().count == chunk.first) {
            ranges.back().count += chunk.count;
        } else {
            ranges.push_back({chunk.first, chunk.count});
        }
    }
    return ranges;
}

}  // namespace igstudio
