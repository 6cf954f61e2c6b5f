#pragma once

#include <atomic>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace igstudio {

class MeshCache;

// Holds a mesh's cache of derived data (core/mesh_cache.hpp), made when first asked for. A
// copied, moved or assigned mesh starts with an empty one: its arrays may change after that.
class MeshCacheSlot {
  public:
    MeshCacheSlot() = default;
    ~MeshCacheSlot();
    MeshCacheSlot(const MeshCacheSlot& /*other*/) noexcept {}
    MeshCacheSlot(MeshCacheSlot&& other) noexcept { other.clear(); }
    MeshCacheSlot& operator=(const MeshCacheSlot& other) noexcept;
    MeshCacheSlot& operator=(MeshCacheSlot&& other) noexcept;

    // The cache, made on the first call from any thread.
    [[nodiscard]] MeshCache& get() const;

  private:
    void clear() noexcept;

    mutable std::atomic<MeshCache*> cache_{nullptr};
};

// A run of a mesh's triangles drawn with one material's base colour texture: triangles
// [firstTriangle, firstTriangle + triangleCount), and `texture` an index into the model's
// textures (ModelReadResult::textures), -1 for none (the material's colour alone).
// `doubleSided` false is a glTF material drawn single-sided: its back faces are culled, so it is
// neither seen nor picked from behind (igstudio otherwise lights and draws both sides).
struct MaterialRange {
    std::uint32_t firstTriangle = 0;
    std::uint32_t triangleCount = 0;
    int texture = -1;
    bool doubleSided = true;

    friend bool operator==(const MaterialRange&, const MaterialRange&) = default;
};

// An indexed triangle mesh: shared vertices, counter-clockwise triangles seen from outside.
// The optional per-vertex arrays are either empty or exactly as long as `positions`.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> colors;  // RGBA in [0, 1]
    std::vector<glm::vec2> texcoords;
    // Where vertices were split so that normals can crease (splitAtCreases): for each vertex,
    // the one it was split from, which the topology (edges, closedness, chess colouring) takes
    // in its place. Empty when no vertex was split.
    std::vector<std::uint32_t> topologyVertex;
    // Empty (one texture for all, both sides drawn), or runs that cover the triangles in order:
    // the materials of a glTF or OBJ file whose materials have different textures, or of a glTF
    // with single-sided materials.
    std::vector<MaterialRange> materialRanges;
    // Segments the file draws as lines (a glTF lines primitive), shown in every style beside
    // the triangles; no part of the surface (edges, closedness and picking see triangles only).
    std::vector<glm::uvec2> lines;

    [[nodiscard]] std::size_t vertexCount() const { return positions.size(); }
    [[nodiscard]] std::size_t triangleCount() const { return triangles.size(); }
    [[nodiscard]] bool hasNormals() const { return !normals.empty(); }
    [[nodiscard]] bool hasColors() const { return !colors.empty(); }
    [[nodiscard]] bool hasTexcoords() const { return !texcoords.empty(); }

    // What is derived from the arrays (bounds, closedness, chess colouring, ...), each computed
    // once when first asked and shared by every thread. Ask only once the arrays stop changing,
    // as they do when the mesh is shared as a const Mesh.
    [[nodiscard]] MeshCache& derived() const { return derivedSlot.get(); }
    MeshCacheSlot derivedSlot;
};

struct Bounds {
    glm::vec3 min{0.0F};
    glm::vec3 max{0.0F};
    bool empty = true;

    [[nodiscard]] glm::vec3 center() const { return (min + max) * 0.5F; }
    [[nodiscard]] float radius() const;  // half the diagonal; 0 for an empty box
    void extend(const glm::vec3& point);
    void extend(const Bounds& other);
};

[[nodiscard]] Bounds computeBounds(const std::vector<glm::vec3>& points);
[[nodiscard]] inline Bounds computeBounds(const Mesh& mesh) {
    return computeBounds(mesh.positions);
}

// Checks the structural invariants every mesh in igstudio keeps (indices in range, optional
// arrays of the right size). Returns an empty string when the mesh is valid.
[[nodiscard]] std::string describeInvalidMesh(const Mesh& mesh);

}  // namespace igstudio
