#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "core/background_task.hpp"
#include "core/mesh.hpp"
#include "core/mesh_cache.hpp"
#include "core/triangle_chunks.hpp"

namespace igstudio {

// What of a mesh's derived data its GPU copy has uploaded so far (each when first needed; the
// CPU data comes from the mesh's own cache, Mesh::derived).
struct GpuMeshUploads {
    bool edges = false;
    bool chessColours = false;
    bool faceNormals = false;
    bool pickChunks = false;
    bool bounds = false;
    // Whether back faces are culled; none until a draw or pick has taken the test's answer.
    std::optional<bool> culling;
};

// The per-triangle data a draw reads (each uploaded the first time a draw asks for it).
struct PerTriangleData {
    bool faceNormals = false;   // flat shading
    bool chessClasses = false;  // the chess fill
    bool corners = false;       // the lines layer drawn in the fill
    bool ids = false;           // the ID pass
    [[nodiscard]] bool any() const { return faceNormals || chessClasses || corners || ids; }
};

// Which vertex array a triangle draw goes through: the mesh's own vertices and triangles, or the
// layout that gives each triangle a last vertex of its own (core/per_triangle_layout.hpp), whose
// vertices carry the per-triangle data as `flat` attributes.
enum class TriangleLayout { Shared, PerTriangle };

// One mesh on the GPU, uploaded once: a vertex array for the triangles and one for the unique
// edges (GL_LINES), the points drawn from the same vertex buffer. Styles and passes that read
// per-triangle data (face normals, chess classes, the corners for edges in the fill, the pick
// ids) draw through a second vertex array over the per-triangle layout, built the first time one
// of them draws: its vertex buffers hold the mesh's vertices and then the layout's copies, and
// the first array is pointed at them too, so the vertices are on the GPU once. OpenGL ES 3.0 has
// neither gl_PrimitiveID nor buffer textures; a flat attribute of a triangle's own last vertex
// works in both contexts.
// A first frame needs only positions, normals and triangles (and colours, texture
// coordinates); the rest is derived when first needed, so a big model's first picture waits for
// little else:
// - edges and per-triangle data the first time a frame needs them;
// - the boxes of runs of triangles (the pick pass draws only the runs that can reach its pixel)
//   on the first pick;
// - whether back faces may be culled (only for closed, consistently oriented meshes whose
//   triangles face outward: an open mesh like the chess board shows both sides) on a worker
//   thread that starts before the upload and runs while the buffers are copied; the first draw
//   takes its answer. Waiting for it there, rather than drawing both sides until it answers,
//   keeps every frame of a mesh alike: an unculled frame resolves a few silhouette pixels
//   differently, and a one-frame `igstudio render` would disagree with the window's later frames.
class GpuMesh {
  public:
    // The pick pass's runs of triangles (core/mesh_cache.hpp says why this many).
    static constexpr std::uint32_t kTrianglesPerChunk = kTrianglesPerPickChunk;

    // Called on the closedness test's thread before it starts, with its stop token: a test holds
    // the closedness test there to drop the mesh while it runs.
    using BeforeClosednessTest = std::function<void(const std::stop_token&)>;

    // Uploads `mesh`; the closedness test keeps a reference to it while it runs.
    explicit GpuMesh(const std::shared_ptr<const Mesh>& mesh,
                     BeforeClosednessTest beforeClosednessTest = {});
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void drawTriangles(TriangleLayout layout = TriangleLayout::Shared) const;
    // Triangles [first, first + count) through the vertex array bound (bindTriangles).
    void drawTriangleRange(const TriangleRange& range) const;
    void drawPoints() const;
    void drawEdges(const Mesh& mesh);
    // The segments the file gives (Mesh::lines), uploaded with the mesh.
    void drawFileLines() const;
    // The normals view's lines (core/normal_lines.hpp), face or vertex ones: built and uploaded
    // the first time each is drawn, then kept. Instanced GL_LINES, two vertices per normal (see
    // normal_line.vert).
    void drawNormalLines(const Mesh& mesh, bool faces);
    // Uploads what `data` names that is not on the GPU yet, with the per-triangle layout itself
    // the first time; the TriangleLayout::PerTriangle draws then read it.
    void preparePerTriangle(const Mesh& mesh, PerTriangleData data);
    // The triangle vertex array, bound, for passes that draw the triangles themselves.
    void bindTriangles(TriangleLayout layout = TriangleLayout::Shared) const;

    [[nodiscard]] bool hasColours() const { return hasColours_; }
    [[nodiscard]] bool hasTexcoords() const { return hasTexcoords_; }
    [[nodiscard]] std::size_t triangleCount() const { return triangleCount_; }
    [[nodiscard]] std::size_t fileLineCount() const { return fileLineCount_; }
    // Whether back faces may be culled; the first call waits for the closedness test.
    [[nodiscard]] bool cullsBackFaces();
    // The runs of kTrianglesPerChunk triangles with their boxes, for the pick pass.
    [[nodiscard]] const std::vector<TriangleChunk>& pickChunks(const Mesh& mesh);
    [[nodiscard]] std::size_t vertexCount() const { return vertexCount_; }
    // The box of the vertices, object space (a point cloud's point size is drawn from it).
    [[nodiscard]] const Bounds& bounds(const Mesh& mesh);
    [[nodiscard]] GpuMeshUploads uploads() const;

  private:
    void pointAtVertexBuffers(unsigned vao) const;

    unsigned trianglesVao_ = 0;
    unsigned perTriangleVao_ = 0;
    unsigned edgesVao_ = 0;
    unsigned positionBuffer_ = 0;
    unsigned normalBuffer_ = 0;
    unsigned colourBuffer_ = 0;
    unsigned texcoordBuffer_ = 0;
    unsigned triangleBuffer_ = 0;
    unsigned perTriangleIndexBuffer_ = 0;
    // The per-triangle attributes, one value per vertex of the per-triangle layout.
    unsigned faceNormalBuffer_ = 0;
    unsigned chessClassBuffer_ = 0;
    unsigned cornerBuffer_ = 0;
    unsigned triangleIdBuffer_ = 0;
    unsigned edgeBuffer_ = 0;
    unsigned fileLinesVao_ = 0;
    unsigned fileLineBuffer_ = 0;
    struct LineSet {
        unsigned vao = 0;
        unsigned origins = 0;
        unsigned directions = 0;
        std::size_t count = 0;
    };

    LineSet faceNormalLines_;
    LineSet vertexNormalLines_;
    std::shared_ptr<const PerTriangleLayout> layout_;
    std::size_t vertexCount_ = 0;
    std::size_t triangleCount_ = 0;
    std::size_t edgeCount_ = 0;
    std::size_t fileLineCount_ = 0;
    bool edgesBuilt_ = false;
    bool hasColours_ = false;
    bool hasTexcoords_ = false;
    std::optional<bool> culling_;
    BackgroundTask<bool> cullingTest_;
    std::shared_ptr<const std::vector<TriangleChunk>> chunks_;
    std::optional<Bounds> bounds_;
};

}  // namespace igstudio
