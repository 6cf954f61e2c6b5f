#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <vector>

#include "core/lazy_value.hpp"
#include "core/mesh.hpp"
#include "core/per_triangle_layout.hpp"
#include "core/triangle_chunks.hpp"

namespace igstudio {

// A simplified copy of a mesh at one target size (core/stand_in.hpp).
struct StandInLevel {
    std::size_t target = 0;
    std::shared_ptr<const Mesh> mesh;
    // The original is closed and faces outward, so its back faces are culled: the stand-in's
    // may be too. meshopt_simplify leaves a few edges unpaired, so the stand-in's own topology
    // would say no and have it drawn two-sided, twice the fill.
    bool cullsBackFaces = false;
};

// The triangles of a pick chunk: a run of a sphere's or a grid's index order is a strip of the
// surface, and the shorter the strip, the fewer triangles a pick draws besides the one under its
// pixel. At 64 a pick on 1M triangles tests 15,625 boxes (about 0.4 ms on llvmpipe's machine)
// and draws a few thousand triangles; at 4096 it drew a third of the mesh (docs/performance.md).
inline constexpr std::uint32_t kTrianglesPerPickChunk = 64;

// What is derived from one mesh's arrays, each piece computed over the whole mesh once, when
// first asked, and then shared by the viewer, the renderer and the inspector on any thread
// (Mesh::derived). The renderer keeps its GPU buffers itself; this holds CPU data only.
class MeshCache {
  public:
    // The box of the vertices, object space.
    [[nodiscard]] Bounds bounds(const Mesh& mesh);
    // Whether back faces may be culled: closed, consistently oriented, facing outward
    // (core/topology.hpp). None when `stop` is asked before the answer is known.
    [[nodiscard]] std::optional<bool> closedAndFacingOutward(const Mesh& mesh,
                                                             const std::stop_token& stop);
    // The answer if it is known, without computing it.
    [[nodiscard]] std::optional<bool> knownClosedAndFacingOutward() const;
    // One chess class (0 or 1) per triangle (core/topology.hpp).
    [[nodiscard]] std::shared_ptr<const std::vector<std::uint8_t>> chessColouring(const Mesh& mesh);
    // Runs of kTrianglesPerPickChunk triangles with their boxes, for the pick pass.
    [[nodiscard]] std::shared_ptr<const std::vector<TriangleChunk>> pickChunks(const Mesh& mesh);
    // The layout that gives each triangle a last corner of its own (core/per_triangle_layout.hpp).
    [[nodiscard]] std::shared_ptr<const PerTriangleLayout> perTriangleLayout(const Mesh& mesh);
    // Vertex normals computed from the faces (core/normals.hpp), for a mesh that has none of its
    // own: the GPU upload and the inspector both need them.
    [[nodiscard]] std::shared_ptr<const std::vector<glm::vec3>> computedVertexNormals(
        const Mesh& mesh);

    // The stand-ins built so far (by scene/stand_ins.hpp's queue), smallest target first.
    [[nodiscard]] std::vector<StandInLevel> standIns() const;
    [[nodiscard]] std::optional<StandInLevel> standIn(std::size_t target) const;
    void keepStandIn(StandInLevel level);
    // Drops the stand-ins of every other target: a size no longer shown holds no memory.
    void dropStandInsExcept(std::size_t target);

    // How many passes over the whole mesh this cache has made: one per piece computed (a
    // stopped closedness test counts none). A frame that asks again makes none.
    [[nodiscard]] std::size_t passes() const { return passes_.load(std::memory_order_relaxed); }

  private:
    template <class Make>
    auto counted(const Make& make) {
        return [this, &make] {
            auto made = make();
            if (made) {
                passes_.fetch_add(1, std::memory_order_relaxed);
            }
            return made;
        };
    }

    LazyValue<Bounds> bounds_;
    LazyValue<bool> closed_;
    LazyValue<std::shared_ptr<const std::vector<std::uint8_t>>> chess_;
    LazyValue<std::shared_ptr<const std::vector<TriangleChunk>>> chunks_;
    LazyValue<std::shared_ptr<const PerTriangleLayout>> perTriangleLayout_;
    LazyValue<std::shared_ptr<const std::vector<glm::vec3>>> computedVertexNormals_;
    mutable std::mutex standInsMutex_;
    std::vector<StandInLevel> standIns_;
    std::atomic<std::size_t> passes_{0};
};

// The mesh's vertex normals: its own, or those computed from its faces, once, in its cache. The
// pointer keeps computed ones alive; a mesh's own live as long as the mesh.
[[nodiscard]] std::shared_ptr<const std::vector<glm::vec3>> vertexNormalsOf(const Mesh& mesh);

}  // namespace igstudio
