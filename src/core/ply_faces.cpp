#include "core/ply_faces.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/ply_memory.hpp"

namespace igstudio {

void FaceDropStats::merge(const FaceDropStats& later) {
    if (outOfRange == 0 && later.outOfRange > 0) {
        firstOutOfRangeFace = later.firstOutOfRangeFace;
        firstOutOfRangeIndex = later.firstOutOfRangeIndex;
    }
    if (degenerate == 0 && later.degenerate > 0) {
        firstDegenerateFace = later.firstDegenerateFace;
    }
    outOfRange += later.outOfRange;
    degenerate += later.degenerate;
    for (FannedPolygon polygon : later.polygons) {
        polygon.firstTriangle += triangles;
        polygons.push_back(polygon);
    }
    triangles += later.triangles;
}

std::string FaceDropStats::outOfRangeWarning(const std::string& source,
                                             std::uint32_t vertexCount) const {
    if (outOfRange == 0) {
        return {};
    }
    return source + ": dropped " + std::to_string(outOfRange) +
           (outOfRange == 1 ? " face" : " faces") +
           " referencing a vertex out of range; the first is face " +
           std::to_string(firstOutOfRangeFace) + " with vertex index " +
           std::to_string(firstOutOfRangeIndex) + " (the file has " + std::to_string(vertexCount) +
           " vertices)";
}

std::string FaceDropStats::degenerateWarning(const std::string& source) const {
    if (degenerate == 0) {
        return {};
    }
    return source + ": dropped " + std::to_string(degenerate) +
           (degenerate == 1 ? " face" : " faces") +
           " with fewer than 3 vertices; the first is face " + std::to_string(firstDegenerateFace);
}

void TriangleSink::dropOutOfRange(std::uint64_t face, std::int64_t index) {
    if (stats_.outOfRange == 0) {
        stats_.firstOutOfRangeFace = face;
        stats_.firstOutOfRangeIndex = index;
    }
    ++stats_.outOfRange;
}

void TriangleSink::addPolygon(std::uint64_t face, std::span<const std::int64_t> indices) {
    if (indices.size() < 3) {
        if (stats_.degenerate == 0) {
            stats_.firstDegenerateFace = face;
        }
        ++stats_.degenerate;
        return;
    }
    for (const std::int64_t index : indices) {
        if (index < 0 || index >= static_cast<std::int64_t>(vertexCount_)) {
            dropOutOfRange(face, index);
            return;
        }
    }
    // A fan around the first corner: exact for the convex polygons files mostly contain; the
    // others are triangulated again once the positions are known.
    if (indices.size() > 3) {
        recordPolygon(indices.size());
    }
    const auto first = static_cast<std::uint32_t>(indices[0]);
    for (std::size_t i = 1; i + 1 < indices.size(); ++i) {
        push(face, glm::uvec3(first, static_cast<std::uint32_t>(indices[i]),
                              static_cast<std::uint32_t>(indices[i + 1])));
    }
}

void TriangleSink::recordPolygon(std::size_t corners) {
    const std::uint64_t first = written_ + overflow_.size();
    std::vector<FannedPolygon>& runs = stats_.polygons;
    if (!runs.empty() && runs.back().corners == corners &&
        runs.back().firstTriangle + runs.back().count * (corners - 2) == first) {
        ++runs.back().count;
        return;
    }
    runs.push_back({first, static_cast<std::uint32_t>(corners), 1});
}

void assembleTriangles(std::vector<glm::uvec3>& triangles, std::span<const TriangleSink> sinks) {
    const bool anyOverflow = std::any_of(
        sinks.begin(), sinks.end(), [](const TriangleSink& s) { return !s.overflow().empty(); });
    if (!anyOverflow) {
        // Close the gaps dropped faces left; regions only ever move towards the front.
        std::size_t end = 0;
        for (const TriangleSink& sink : sinks) {
            if (sink.regionOffset() != end && sink.written() > 0) {
                std::memmove(triangles.data() + end, triangles.data() + sink.regionOffset(),
                             sink.written() * sizeof(glm::uvec3));
            }
            end += sink.written();
        }
        triangles.resize(end);
        return;
    }
    std::size_t total = 0;
    for (const TriangleSink& sink : sinks) {
        total += sink.written() + sink.overflow().size();
    }
    std::vector<glm::uvec3> joined;
    joined.reserve(total);
    adviseHugePages(joined.data(), total * sizeof(glm::uvec3));
    for (const TriangleSink& sink : sinks) {
        const auto begin = triangles.begin() + static_cast<std::ptrdiff_t>(sink.regionOffset());
        joined.insert(joined.end(), begin, begin + static_cast<std::ptrdiff_t>(sink.written()));
        joined.insert(joined.end(), sink.overflow().begin(), sink.overflow().end());
    }
    triangles = std::move(joined);
}

}  // namespace igstudio
