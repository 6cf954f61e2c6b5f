#include "core/ply/ply_faces.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/ply/ply_memory.hpp"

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
    outOfRangeFromOne += later.outOfRangeFromOne;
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

void TriangleSink::dropOutOfRangeTriangle(std::uint64_t face, std::uint32_t a, std::uint32_t b,
                                          std::uint32_t c, bool signedIndices) {
    const std::uint32_t bad = a >= vertexCount_ ? a : (b >= vertexCount_ ? b : c);
    const std::uint32_t written = bad + indexBase_;
    // Unsigned: a written 0 wraps past the count.
    const bool inRangeFromOne =
        a - 1 < vertexCount_ && b - 1 < vertexCount_ && c - 1 < vertexCount_;
    dropOutOfRange(face,
                   signedIndices ? static_cast<std::int64_t>(static_cast<std::int32_t>(written))
                                 : static_cast<std::int64_t>(written),
                   inRangeFromOne);
}

void TriangleSink::dropOutOfRange(std::uint64_t face, std::int64_t index, bool inRangeFromOne) {
    if (stats_.outOfRange == 0) {
        stats_.firstOutOfRangeFace = face;
        stats_.firstOutOfRangeIndex = index;
    }
    ++stats_.outOfRange;
    if (!inRangeFromOne) {
        ++stats_.outOfRangeFromOne;
    }
}

bool numbersVerticesFromOne(const FaceDropStats& dropped,
                            std::span<const glm::uvec3> keptTriangles) {
    if (dropped.outOfRange == 0 || dropped.outOfRangeFromOne > 0) {
        return false;
    }
    return std::none_of(keptTriangles.begin(), keptTriangles.end(),
                        [](const glm::uvec3& t) { return t.x == 0 || t.y == 0 || t.z == 0; });
}

void TriangleSink::addPolygon(std::uint64_t face, std::span<const std::int64_t> indices) {
    if (indices.size() < 3) {
        if (stats_.degenerate == 0) {
            stats_.firstDegenerateFace = face;
        }
        ++stats_.degenerate;
        return;
    }
    const auto count = static_cast<std::int64_t>(vertexCount_);
    const auto base = static_cast<std::int64_t>(indexBase_);
    for (const std::int64_t index : indices) {
        if (index - base < 0 || index - base >= count) {
            const bool inRangeFromOne =
                std::all_of(indices.begin(), indices.end(),
                            [count](std::int64_t i) { return i >= 1 && i <= count; });
            dropOutOfRange(face, index, inRangeFromOne);
            return;
        }
    }
    // A fan around the first corner: exact for the convex polygons files mostly contain; the
    // others are triangulated again once the positions are known.
    if (indices.size() > 3) {
        recordPolygon(indices.size());
    }
    const auto first = static_cast<std::uint32_t>(indices[0] - base);
    for (std::size_t i = 1; i + 1 < indices.size(); ++i) {
        push(face, glm::uvec3(first, static_cast<std::uint32_t>(indices[i] - base),
                              static_cast<std::uint32_t>(indices[i + 1] - base)));
    }
}

void TriangleSink::addStrips(std::uint64_t face, std::span<const std::int64_t> indices,
                             std::int64_t restart) {
    const auto count = static_cast<std::int64_t>(vertexCount_);
    const auto base = static_cast<std::int64_t>(indexBase_);
    std::size_t stripStart = 0;
    for (std::size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] == restart || indices[i] == -1) {
            stripStart = i + 1;
            continue;
        }
        if (i < stripStart + 2) {
            continue;
        }
        std::int64_t a = indices[i - 2];
        std::int64_t b = indices[i - 1];
        const std::int64_t c = indices[i];
        if ((i - stripStart) % 2 == 1) {
            std::swap(a, b);
        }
        if (a == b || b == c || a == c) {
            continue;
        }
        bool inRange = true;
        for (const std::int64_t index : {a, b, c}) {
            if (inRange && (index - base < 0 || index - base >= count)) {
                // A strip is never read again from 1: its restarts are not vertices.
                dropOutOfRange(face, index, false);
                inRange = false;
            }
        }
        if (inRange) {
            push(face, glm::uvec3(static_cast<std::uint32_t>(a - base),
                                  static_cast<std::uint32_t>(b - base),
                                  static_cast<std::uint32_t>(c - base)));
        }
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
