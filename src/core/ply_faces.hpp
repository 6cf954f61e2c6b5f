#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

namespace igstudio {

// Faces that were not turned into triangles, reported once per load as a warning.
struct FaceDropStats {
    std::uint64_t outOfRange = 0;
    std::uint64_t firstOutOfRangeFace = 0;
    std::int64_t firstOutOfRangeIndex = 0;
    std::uint64_t degenerate = 0;  // fewer than 3 indices
    std::uint64_t firstDegenerateFace = 0;

    // `later` holds the stats of faces that come after all of ours in the file.
    void merge(const FaceDropStats& later);
    // Empty strings when nothing was dropped.
    [[nodiscard]] std::string outOfRangeWarning(const std::string& source,
                                                std::uint32_t vertexCount) const;
    [[nodiscard]] std::string degenerateWarning(const std::string& source) const;
};

// Receives the faces of one contiguous run of the face element and writes triangles into a
// preallocated region (one slot per face), spilling into its own vector only when polygons
// make more triangles than there were faces. Faces that reference a missing vertex or have
// fewer than 3 indices are dropped and counted.
class TriangleSink {
  public:
    TriangleSink(glm::uvec3* region, std::size_t regionOffset, std::size_t capacity,
                 std::uint32_t vertexCount)
        : region_(region),
          regionOffset_(regionOffset),
          capacity_(capacity),
          vertexCount_(vertexCount) {}

    // Indices as read from a 32-bit field: a negative int32 reinterpreted is >= any count we
    // accept, so one unsigned comparison checks both ends.
    void addTriangle(std::uint64_t face, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a >= vertexCount_ || b >= vertexCount_ || c >= vertexCount_) {
            const std::uint32_t bad = a >= vertexCount_ ? a : (b >= vertexCount_ ? b : c);
            dropOutOfRange(face, static_cast<std::int32_t>(bad) < 0
                                     ? static_cast<std::int64_t>(static_cast<std::int32_t>(bad))
                                     : static_cast<std::int64_t>(bad));
            return;
        }
        push(glm::uvec3(a, b, c));
    }

    void addPolygon(std::uint64_t face, std::span<const std::int64_t> indices);

    [[nodiscard]] const FaceDropStats& stats() const { return stats_; }
    [[nodiscard]] std::size_t regionOffset() const { return regionOffset_; }
    [[nodiscard]] std::size_t written() const { return written_; }
    [[nodiscard]] const std::vector<glm::uvec3>& overflow() const { return overflow_; }

  private:
    void push(const glm::uvec3& triangle) {
        if (written_ < capacity_) {
            region_[written_++] = triangle;
        } else {
            overflow_.push_back(triangle);
        }
    }
    void dropOutOfRange(std::uint64_t face, std::int64_t index);

    glm::uvec3* region_;
    std::size_t regionOffset_;
    std::size_t capacity_;
    std::size_t written_ = 0;
    std::uint32_t vertexCount_;
    std::vector<glm::uvec3> overflow_;
    FaceDropStats stats_;
};

// Joins the sinks' output (in file order) into `triangles`, whose storage holds their regions.
void assembleTriangles(std::vector<glm::uvec3>& triangles, std::span<const TriangleSink> sinks);

}  // namespace igstudio
