#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/polygon_triangulation.hpp"

namespace igstudio {

// Faces that were not turned into triangles, reported once per load as a warning; and the
// polygons that were fanned, for triangulateConcavePolygons once the positions are read.
struct FaceDropStats {
    std::uint64_t outOfRange = 0;
    std::uint64_t firstOutOfRangeFace = 0;
    std::int64_t firstOutOfRangeIndex = 0;
    std::uint64_t degenerate = 0;  // fewer than 3 indices
    std::uint64_t firstDegenerateFace = 0;
    // Dropped faces that would not be in range either if the file numbered its vertices from 1.
    std::uint64_t outOfRangeFromOne = 0;
    std::vector<FannedPolygon> polygons;  // first triangles counted from the first of ours
    std::uint64_t triangles = 0;          // how many triangles ours are

    // `later` holds the stats of faces that come after all of ours in the file.
    void merge(const FaceDropStats& later);
    // Empty strings when nothing was dropped.
    [[nodiscard]] std::string outOfRangeWarning(const std::string& source,
                                                std::uint32_t vertexCount) const;
    [[nodiscard]] std::string degenerateWarning(const std::string& source) const;
};

// Receives the faces of one contiguous run of the face element, starting at face
// `firstFace`, and writes their triangles into the shared array at one slot per face. A
// polygon makes more triangles than it has slots, and the slots after it may belong to the
// next run (another thread), so from then on the run's triangles go to its own vector; a run
// that is the only one may use every slot.
// Faces that reference a missing vertex or have fewer than 3 indices are dropped and counted.
// `indexBase` is the number the file gives its first vertex: 0, or 1 for the files that count
// from 1 (see numbersVerticesFromOne).
class TriangleSink {
  public:
    TriangleSink(std::span<glm::uvec3> triangles, std::size_t firstFace, std::uint32_t vertexCount,
                 bool onlyRun, std::uint32_t indexBase = 0)
        : triangles_(triangles),
          firstFace_(firstFace),
          vertexCount_(vertexCount),
          indexBase_(indexBase),
          onlyRun_(onlyRun) {}

    // The only run of the faces, appending to `triangles` (empty, with room reserved for one
    // triangle per face): nothing is written twice, as the slots of a sized array would be
    // (zeroed by the resize first).
    TriangleSink(std::vector<glm::uvec3>& triangles, std::uint32_t vertexCount,
                 std::uint32_t indexBase = 0)
        : firstFace_(0),
          vertexCount_(vertexCount),
          indexBase_(indexBase),
          onlyRun_(true),
          appendTo_(&triangles) {}

    // Indices as read from a 32-bit field: a negative int32 reinterpreted is >= any count we
    // accept, so one unsigned comparison checks both ends. `signedIndices` says how the
    // warning shows a bad index: as the int32 or the uint32 the file holds.
    // With base 1, a written 0 wraps to a value past every count, so it is dropped too.
    void addTriangle(std::uint64_t face, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                     bool signedIndices) {
        a -= indexBase_;
        b -= indexBase_;
        c -= indexBase_;
        if (a >= vertexCount_ || b >= vertexCount_ || c >= vertexCount_) {
            dropOutOfRangeTriangle(face, a, b, c, signedIndices);
            return;
        }
        push(face, glm::uvec3(a, b, c));
    }

    void addPolygon(std::uint64_t face, std::span<const std::int64_t> indices);
    // One list of a "tristrips" element: strips separated by `restart`, each triangle wound
    // like the first (every second one has its first two corners swapped). The triangles that
    // repeat a corner, which join strips, are left out without a word; one with a corner out
    // of range is dropped and counted as a face of `face`.
    void addStrips(std::uint64_t face, std::span<const std::int64_t> indices, std::int64_t restart);

    // What was dropped and fanned; call once, when the run is over.
    [[nodiscard]] FaceDropStats takeStats() {
        stats_.triangles = written_ + overflow_.size();
        return std::move(stats_);
    }
    [[nodiscard]] std::size_t regionOffset() const { return firstFace_; }
    [[nodiscard]] std::size_t written() const { return written_; }
    [[nodiscard]] const std::vector<glm::uvec3>& overflow() const { return overflow_; }

  private:
    void push(std::uint64_t face, const glm::uvec3& triangle) {
        if (appendTo_ != nullptr) {
            appendTo_->push_back(triangle);
            ++written_;
            return;
        }
        const std::size_t slot = firstFace_ + written_;
        if ((slot <= face || onlyRun_) && slot < triangles_.size() && overflow_.empty()) {
            triangles_[slot] = triangle;
            ++written_;
        } else {
            overflow_.push_back(triangle);
        }
    }
    void dropOutOfRangeTriangle(std::uint64_t face, std::uint32_t a, std::uint32_t b,
                                std::uint32_t c, bool signedIndices);
    void dropOutOfRange(std::uint64_t face, std::int64_t index, bool inRangeFromOne);
    void recordPolygon(std::size_t corners);

    std::span<glm::uvec3> triangles_;
    std::size_t firstFace_;
    std::size_t written_ = 0;
    std::uint32_t vertexCount_;
    std::uint32_t indexBase_;
    bool onlyRun_;
    std::vector<glm::uvec3> overflow_;
    std::vector<glm::uvec3>* appendTo_ = nullptr;
    FaceDropStats stats_;
};

// Whether a file's faces number its vertices from 1: some faces were dropped, every one of them
// would be in range counting from 1, and no face kept uses vertex 0. (Then the largest index
// is exactly the vertex count.) A face list that uses index 0 somewhere is never read from 1.
[[nodiscard]] bool numbersVerticesFromOne(const FaceDropStats& dropped,
                                          std::span<const glm::uvec3> keptTriangles);

// Joins the sinks' output (in file order) into `triangles`, whose storage holds their regions.
void assembleTriangles(std::vector<glm::uvec3>& triangles, std::span<const TriangleSink> sinks);

}  // namespace igstudio
