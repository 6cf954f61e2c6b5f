#include "core/triangle_chunks.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/vec4.hpp>

namespace igstudio {

namespace {

// The GPU transforms in float; the box is tested in double and must be this far beyond a plane,
// relative to the size of the terms, for the plane to count, so that rounding never drops a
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
        // Plain min/max rather than Bounds::extend per vertex: this runs over every vertex of
        // every triangle at upload.
        glm::vec3 low = mesh.positions[mesh.triangles[first][0]];
        glm::vec3 high = low;
        for (std::uint32_t t = first; t < first + chunk.count; ++t) {
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3& point = mesh.positions[mesh.triangles[t][corner]];
                low = glm::min(low, point);
                high = glm::max(high, point);
            }
        }
        chunk.box.extend(low);
        chunk.box.extend(high);
        chunks.push_back(chunk);
    }
    return chunks;
}

bool boxOutsideClipVolume(const glm::mat4& clipFromBox, const Bounds& box) {
    if (box.empty) {
        return true;
    }
    const glm::dvec3 centre = (glm::dvec3(box.min) + glm::dvec3(box.max)) * 0.5;
    const glm::dvec3 halfSize = (glm::dvec3(box.max) - glm::dvec3(box.min)) * 0.5;
    const glm::dmat4 transform(clipFromBox);
    const glm::dvec4 w = glm::row(transform, 3);
    for (int axis = 0; axis < 3; ++axis) {
        const glm::dvec4 coordinate = glm::row(transform, axis);
        for (const double side : {1.0, -1.0}) {
            // The plane w + side * coordinate = 0 in the box's space: a corner's value is
            // plane.xyz . corner + plane.w, largest at the corner the plane's normal points to.
            const glm::dvec4 plane = w + side * coordinate;
            const glm::dvec3 normal(plane);
            const double largest =
                glm::dot(normal, centre) + plane.w + glm::dot(glm::abs(normal), halfSize);
            const double size =
                glm::dot(glm::abs(normal), glm::abs(centre) + halfSize) + std::abs(plane.w);
            if (largest < -kRelativeTolerance * size) {
                return true;
            }
        }
    }
    return false;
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
