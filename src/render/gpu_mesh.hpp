#pragma once

#include <cstddef>

#include "core/mesh.hpp"

namespace igstudio {

// One mesh on the GPU, uploaded once: a vertex array for the triangles and one for the unique
// edges (GL_LINES), the points drawn from the same vertex buffer, and per-triangle data (face
// normals, chess colours) in buffer textures read with gl_PrimitiveID, so no vertex is duplicated.
// Edges and per-triangle data are built the first time a frame needs them. Whether back faces
// may be culled is decided once, at upload: only for closed, consistently oriented meshes
// whose triangles face outward (an open mesh like the chess board shows both sides).
class GpuMesh {
  public:
    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void drawTriangles() const;
    void drawPoints() const;
    void drawEdges(const Mesh& mesh);
    // Binds the per-triangle buffer textures to texture units.
    void bindChessClasses(const Mesh& mesh, int unit);
    void bindFaceNormals(const Mesh& mesh, int unit);
    // The triangle vertex array, bound, for passes that draw the triangles themselves.
    void bindTriangles() const;

    [[nodiscard]] bool hasColours() const { return hasColours_; }
    [[nodiscard]] bool hasTexcoords() const { return hasTexcoords_; }
    [[nodiscard]] std::size_t triangleCount() const { return triangleCount_; }
    [[nodiscard]] bool cullsBackFaces() const { return cullsBackFaces_; }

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
    BufferTexture chessClasses_;
    BufferTexture faceNormals_;
    std::size_t vertexCount_ = 0;
    std::size_t triangleCount_ = 0;
    std::size_t edgeCount_ = 0;
    bool edgesBuilt_ = false;
    bool hasColours_ = false;
    bool hasTexcoords_ = false;
    bool cullsBackFaces_ = false;
};

}  // namespace igstudio
