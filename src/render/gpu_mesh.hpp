#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.hpp"
#include "core/triangle_chunks.hpp"

namespace igstudio {

// One mesh on the GPU, uploaded once: a vertex array for the triangles and one for the unique
// edges (GL_LINES), the points drawn from the same vertex buffer, and per-triangle data (face
// normals, chess colours) in buffer textures read with gl_PrimitiveID, so no vertex is duplicated.
// Edges and per-triangle data are built the first time a frame needs them. Whether back faces
// may be culled is decided once, at upload: only for closed, consistently oriented meshes
// whose triangles face outward (an open mesh like the chess board shows both sides).
// The boxes of runs of triangles are kept too, so that the pick pass draws only the runs that
// can reach its pixel.
class GpuMesh {
  public:
    // A run of a sphere's or a grid's index order is a strip of the surface: the shorter the
    // strip, the fewer triangles a pick draws besides the one under its pixel. At 64 a pick
    // on 1M triangles tests 15,625 boxes (about 0.4 ms on llvmpipe's machine) and draws a few
    // thousand triangles; at 4096 it drew a third of the mesh (docs/performance.md).
    static constexpr std::uint32_t kTrianglesPerChunk = 64;

    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void drawTriangles() const;
    // Triangles [first, first + count) of the index buffer; the triangle vertex array must be
    // bound (bindTriangles). gl_PrimitiveID counts from 0 at `first`.
    void drawTriangleRange(const TriangleRange& range) const;
    void drawPoints() const;
    void drawEdges(const Mesh& mesh);
    // The normals view's lines (core/normal_lines.hpp), face or vertex ones: built and uploaded
    // the first time each is drawn, then kept. Instanced GL_LINES, two vertices per normal (see
    // normal_line.vert).
    void drawNormalLines(const Mesh& mesh, bool faces);
    // Binds the per-triangle buffer textures to texture units.
    void bindChessClasses(const Mesh& mesh, int unit);
    void bindFaceNormals(const Mesh& mesh, int unit);
    // The triangle vertex array, bound, for passes that draw the triangles themselves.
    void bindTriangles() const;

    [[nodiscard]] bool hasColours() const { return hasColours_; }
    [[nodiscard]] bool hasTexcoords() const { return hasTexcoords_; }
    [[nodiscard]] std::size_t triangleCount() const { return triangleCount_; }
    [[nodiscard]] bool cullsBackFaces() const { return cullsBackFaces_; }
    [[nodiscard]] const std::vector<TriangleChunk>& chunks() const { return chunks_; }
    [[nodiscard]] std::size_t vertexCount() const { return vertexCount_; }
    // The box of the vertices, object space (a point cloud's point size is drawn from it).
    [[nodiscard]] const Bounds& bounds() const { return bounds_; }

  private:
    struct BufferTexture {
        unsigned buffer = 0;
        unsigned texture = 0;
    };

    unsigned trianglesVao_ = 0;
    unsigned edgesVao_ = 0;
    unsigned positionBuffer_ = 0;
    unsigned normalBuffer_ = 0;
    unsigned colourBuffer_ = 0;
    unsigned texcoordBuffer_ = 0;
    unsigned triangleBuffer_ = 0;
    unsigned edgeBuffer_ = 0;
    struct LineSet {
        unsigned vao = 0;
        unsigned origins = 0;
        unsigned directions = 0;
        std::size_t count = 0;
    };

    LineSet faceNormalLines_;
    LineSet vertexNormalLines_;
    BufferTexture chessClasses_;
    BufferTexture faceNormals_;
    std::size_t vertexCount_ = 0;
    std::size_t triangleCount_ = 0;
    std::size_t edgeCount_ = 0;
    bool edgesBuilt_ = false;
    bool hasColours_ = false;
    bool hasTexcoords_ = false;
    bool cullsBackFaces_ = false;
    std::vector<TriangleChunk> chunks_;
    Bounds bounds_;
};

}  // namespace igstudio
