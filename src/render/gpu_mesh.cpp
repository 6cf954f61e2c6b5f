#include "render/gpu_mesh.hpp"

#include <glm/geometric.hpp>
#include <vector>

#include "core/mesh_cache.hpp"
#include "core/normal_lines.hpp"
#include "core/normals.hpp"
#include "core/per_triangle_layout.hpp"
#include "core/topology.hpp"
#include "render/gl.hpp"

namespace igstudio {

namespace {

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kNormalAttribute = 1;
constexpr GLuint kColourAttribute = 2;
constexpr GLuint kTexcoordAttribute = 3;

template <typename T>
GLuint uploadBuffer(GLenum target, const std::vector<T>& data) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(target, buffer);
    glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_STATIC_DRAW);
    return buffer;
}

void attribute(GLuint index, GLuint buffer, GLint components) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, 0, nullptr);
}

constexpr GLuint kFaceNormalAttribute = 4;
constexpr GLuint kChessClassAttribute = 5;
constexpr GLuint kCornerAAttribute = 6;
constexpr GLuint kCornerBAttribute = 7;
constexpr GLuint kTriangleIdAttribute = 8;

// An integer attribute (a shader's `in uint`), read as the integer it is.
void integerAttribute(GLuint index, GLuint buffer, GLenum type) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(index);
    glVertexAttribIPointer(index, 1, type, 0, nullptr);
}

// The first two corners of a triangle, at its own last vertex (the edges drawn in the fill).
struct TriangleCorners {
    glm::vec3 a{0.0F};
    glm::vec3 b{0.0F};
};

}  // namespace

GpuMesh::GpuMesh(const std::shared_ptr<const Mesh>& shared,
                 BeforeClosednessTest beforeClosednessTest)
    : vertexCount_(shared->positions.size()),
      triangleCount_(shared->triangles.size()),
      hasColours_(shared->hasColors()),
      hasTexcoords_(shared->hasTexcoords()) {
    if (shared->triangles.empty()) {
        culling_ = false;
    } else {
        cullingTest_ =
            BackgroundTask<bool>([shared, beforeClosednessTest = std::move(beforeClosednessTest)](
                                     const std::stop_token& stop) {
                if (beforeClosednessTest) {
                    beforeClosednessTest(stop);
                }
                return shared->derived().closedAndFacingOutward(*shared, stop);
            });
    }
    const Mesh& mesh = *shared;
    positionBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.positions);
    // Meshes normally come with normals (ensureVertexNormals); uploaded without a copy.
    normalBuffer_ = uploadBuffer(
        GL_ARRAY_BUFFER,
        mesh.hasNormals() ? mesh.normals : *mesh.derived().computedVertexNormals(mesh));
    if (hasColours_) {
        colourBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.colors);
    }
    if (hasTexcoords_) {
        texcoordBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.texcoords);
    }
    glGenVertexArrays(1, &trianglesVao_);
    pointAtVertexBuffers(trianglesVao_);
    triangleBuffer_ = uploadBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles);
    if (!mesh.lines.empty()) {
        fileLineCount_ = mesh.lines.size();
        glGenVertexArrays(1, &fileLinesVao_);
        glBindVertexArray(fileLinesVao_);
        attribute(kPositionAttribute, positionBuffer_, 3);
        if (hasColours_) {
            attribute(kColourAttribute, colourBuffer_, 4);
        }
        fileLineBuffer_ = uploadBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.lines);
    }
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    const GLuint buffers[] = {positionBuffer_,   normalBuffer_,           colourBuffer_,
                              texcoordBuffer_,   triangleBuffer_,         edgeBuffer_,
                              fileLineBuffer_,   perTriangleIndexBuffer_, faceNormalBuffer_,
                              chessClassBuffer_, cornerBuffer_,           triangleIdBuffer_};
    glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
    const GLuint lineBuffers[] = {faceNormalLines_.origins, faceNormalLines_.directions,
                                  vertexNormalLines_.origins, vertexNormalLines_.directions};
    glDeleteBuffers(static_cast<GLsizei>(std::size(lineBuffers)), lineBuffers);
    const GLuint arrays[] = {trianglesVao_,          edgesVao_,     faceNormalLines_.vao,
                             vertexNormalLines_.vao, fileLinesVao_, perTriangleVao_};
    glDeleteVertexArrays(static_cast<GLsizei>(std::size(arrays)), arrays);
}

bool GpuMesh::cullsBackFaces() {
    if (!culling_) {
        culling_ = cullingTest_.wait().value_or(false);
    }
    return *culling_;
}

const std::vector<TriangleChunk>& GpuMesh::pickChunks(const Mesh& mesh) {
    if (!chunks_) {
        chunks_ = mesh.derived().pickChunks(mesh);
    }
    return *chunks_;
}

const Bounds& GpuMesh::bounds(const Mesh& mesh) {
    if (!bounds_) {
        bounds_ = mesh.derived().bounds(mesh);
    }
    return *bounds_;
}

GpuMeshUploads GpuMesh::uploads() const {
    return GpuMeshUploads{edgesBuilt_,        chessClassBuffer_ != 0, faceNormalBuffer_ != 0,
                          chunks_ != nullptr, bounds_.has_value(),    culling_};
}

void GpuMesh::bindTriangles(TriangleLayout layout) const {
    // A mesh without triangles has no per-triangle layout (and nothing to draw through it).
    const bool perTriangle = layout == TriangleLayout::PerTriangle && perTriangleVao_ != 0;
    glBindVertexArray(perTriangle ? perTriangleVao_ : trianglesVao_);
}

void GpuMesh::drawTriangles(TriangleLayout layout) const {
    bindTriangles(layout);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangleCount_ * 3), GL_UNSIGNED_INT,
                   nullptr);
}

void GpuMesh::drawTriangleRange(const TriangleRange& range) const {
    const std::size_t firstIndex = std::size_t{range.first} * 3;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(std::size_t{range.count} * 3),
                   GL_UNSIGNED_INT, reinterpret_cast<const void*>(firstIndex * sizeof(GLuint)));
}

void GpuMesh::drawPoints() const {
    glBindVertexArray(trianglesVao_);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vertexCount_));
}

void GpuMesh::drawFileLines() const {
    if (fileLineCount_ == 0) {
        return;
    }
    glBindVertexArray(fileLinesVao_);
    glDrawElements(GL_LINES, static_cast<GLsizei>(fileLineCount_ * 2), GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::drawEdges(const Mesh& mesh) {
    if (!edgesBuilt_) {
        edgesBuilt_ = true;
        const std::vector<glm::uvec2> edges = uniqueEdges(mesh);
        edgeCount_ = edges.size();
        glGenVertexArrays(1, &edgesVao_);
        glBindVertexArray(edgesVao_);
        attribute(kPositionAttribute, positionBuffer_, 3);
        edgeBuffer_ = uploadBuffer(GL_ELEMENT_ARRAY_BUFFER, edges);
    }
    glBindVertexArray(edgesVao_);
    glDrawElements(GL_LINES, static_cast<GLsizei>(edgeCount_ * 2), GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::drawNormalLines(const Mesh& mesh, bool faces) {
    LineSet& set = faces ? faceNormalLines_ : vertexNormalLines_;
    if (set.vao == 0) {
        const NormalLines lines = faces ? faceNormalLines(mesh) : vertexNormalLines(mesh);
        set.count = lines.origins.size();
        glGenVertexArrays(1, &set.vao);
        glBindVertexArray(set.vao);
        set.origins = uploadBuffer(GL_ARRAY_BUFFER, lines.origins);
        attribute(kPositionAttribute, set.origins, 3);
        glVertexAttribDivisor(kPositionAttribute, 1);
        set.directions = uploadBuffer(GL_ARRAY_BUFFER, lines.directions);
        attribute(kNormalAttribute, set.directions, 3);
        glVertexAttribDivisor(kNormalAttribute, 1);
    }
    if (set.count == 0) {
        return;
    }
    glBindVertexArray(set.vao);
    glDrawArraysInstanced(GL_LINES, 0, 2, static_cast<GLsizei>(set.count));
}

void GpuMesh::pointAtVertexBuffers(unsigned vao) const {
    glBindVertexArray(vao);
    attribute(kPositionAttribute, positionBuffer_, 3);
    attribute(kNormalAttribute, normalBuffer_, 3);
    if (hasColours_) {
        attribute(kColourAttribute, colourBuffer_, 4);
    } else {
        glDisableVertexAttribArray(kColourAttribute);
        glVertexAttrib4f(kColourAttribute, 1.0F, 1.0F, 1.0F, 1.0F);
    }
    if (hasTexcoords_) {
        attribute(kTexcoordAttribute, texcoordBuffer_, 2);
    } else {
        glDisableVertexAttribArray(kTexcoordAttribute);
        glVertexAttrib2f(kTexcoordAttribute, 0.0F, 0.0F);
    }
}

void GpuMesh::preparePerTriangle(const Mesh& mesh, PerTriangleData data) {
    if (!data.any() || triangleCount_ == 0) {
        return;
    }
    if (!layout_) {
        layout_ = mesh.derived().perTriangleLayout(mesh);
        // The vertex buffers again, with the layout's copies after the mesh's own vertices; the
        // arrays over the mesh's own vertices read the same buffers from now on.
        const GLuint old[] = {positionBuffer_, normalBuffer_, colourBuffer_, texcoordBuffer_};
        positionBuffer_ =
            uploadBuffer(GL_ARRAY_BUFFER, withCopiedVertices(mesh.positions, *layout_));
        normalBuffer_ = uploadBuffer(
            GL_ARRAY_BUFFER,
            withCopiedVertices(
                mesh.hasNormals() ? mesh.normals : *mesh.derived().computedVertexNormals(mesh),
                *layout_));
        if (hasColours_) {
            colourBuffer_ =
                uploadBuffer(GL_ARRAY_BUFFER, withCopiedVertices(mesh.colors, *layout_));
        }
        if (hasTexcoords_) {
            texcoordBuffer_ =
                uploadBuffer(GL_ARRAY_BUFFER, withCopiedVertices(mesh.texcoords, *layout_));
        }
        glGenVertexArrays(1, &perTriangleVao_);
        for (const unsigned vao : {trianglesVao_, perTriangleVao_, edgesVao_}) {
            if (vao != 0) {
                pointAtVertexBuffers(vao);
            }
        }
        if (fileLinesVao_ != 0) {
            glBindVertexArray(fileLinesVao_);
            attribute(kPositionAttribute, positionBuffer_, 3);
            if (hasColours_) {
                attribute(kColourAttribute, colourBuffer_, 4);
            }
        }
        glDeleteBuffers(static_cast<GLsizei>(std::size(old)), old);
        glBindVertexArray(perTriangleVao_);
        perTriangleIndexBuffer_ = uploadBuffer(GL_ELEMENT_ARRAY_BUFFER, layout_->triangles);
    }
    glBindVertexArray(perTriangleVao_);
    const PerTriangleLayout& layout = *layout_;
    if (data.faceNormals && faceNormalBuffer_ == 0) {
        std::vector<glm::vec3> faceNormals(mesh.triangles.size());
        writeFaceNormals(mesh, faceNormals);
        faceNormalBuffer_ = uploadBuffer(
            GL_ARRAY_BUFFER,
            perOwnedVertex<glm::vec3>(layout, [&](std::uint32_t t) { return faceNormals[t]; }));
        attribute(kFaceNormalAttribute, faceNormalBuffer_, 3);
    }
    if (data.chessClasses && chessClassBuffer_ == 0) {
        const auto classes = mesh.derived().chessColouring(mesh);
        chessClassBuffer_ = uploadBuffer(
            GL_ARRAY_BUFFER,
            perOwnedVertex<std::uint8_t>(layout, [&](std::uint32_t t) { return (*classes)[t]; }));
        integerAttribute(kChessClassAttribute, chessClassBuffer_, GL_UNSIGNED_BYTE);
    }
    if (data.corners && cornerBuffer_ == 0) {
        cornerBuffer_ = uploadBuffer(
            GL_ARRAY_BUFFER, perOwnedVertex<TriangleCorners>(layout, [&](std::uint32_t t) {
                const glm::uvec3 corners = mesh.triangles[t];
                return TriangleCorners{mesh.positions[corners.x], mesh.positions[corners.y]};
            }));
        glBindBuffer(GL_ARRAY_BUFFER, cornerBuffer_);
        for (const GLuint index : {kCornerAAttribute, kCornerBAttribute}) {
            glEnableVertexAttribArray(index);
            glVertexAttribPointer(
                index, 3, GL_FLOAT, GL_FALSE, sizeof(TriangleCorners),
                reinterpret_cast<const void*>(index == kCornerAAttribute ? 0 : sizeof(glm::vec3)));
        }
    }
    if (data.ids && triangleIdBuffer_ == 0) {
        triangleIdBuffer_ =
            uploadBuffer(GL_ARRAY_BUFFER, perOwnedVertex<std::uint32_t>(
                                              layout, [](std::uint32_t t) { return t; }, 0U));
        integerAttribute(kTriangleIdAttribute, triangleIdBuffer_, GL_UNSIGNED_INT);
    }
    glBindVertexArray(0);
}

}  // namespace igstudio
