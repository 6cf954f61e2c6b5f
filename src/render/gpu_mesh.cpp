#include "render/gpu_mesh.hpp"

#include <glm/geometric.hpp>
#include <span>
#include <vector>

#include "core/mesh_cache.hpp"
#include "core/normal_lines.hpp"
#include "core/normals.hpp"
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

// A texture over `buffer`, read per element in the shaders (texelFetch). Made on unit 0, which
// no shader reads a buffer texture from: a pass binds several before drawing, and making one on
// the active unit would replace the one bound there.
void attachTexture(unsigned buffer, unsigned& texture, GLenum format) {
    glActiveTexture(GL_TEXTURE0);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
}

template <typename T>
void makeBufferTexture(unsigned& buffer, unsigned& texture, GLenum format,
                       const std::vector<T>& data) {
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, buffer);
    // An empty buffer texture is still a valid binding; give it one element (no copy of the
    // data otherwise: it can be tens of MB).
    const T one{};
    const bool empty = data.empty();
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>((empty ? 1 : data.size()) * sizeof(T)),
                 empty ? &one : data.data(), GL_STATIC_DRAW);
    attachTexture(buffer, texture, format);
}

// The same for `count` elements that only the GPU reads: `write` fills them straight in the
// mapped store, so no array of the mesh's size is filled and copied. Where the store cannot be
// mapped, or is lost while mapped, `write` fills a copy that is uploaded.
template <typename T, typename Write>
void makeWrittenBufferTexture(unsigned& buffer, unsigned& texture, GLenum format, std::size_t count,
                              const Write& write) {
    if (count == 0) {
        makeBufferTexture(buffer, texture, format, std::vector<T>());
        return;
    }
    const auto bytes = static_cast<GLsizeiptr>(count * sizeof(T));
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, buffer);
    glBufferData(GL_TEXTURE_BUFFER, bytes, nullptr, GL_STATIC_DRAW);
    void* mapped = glMapBufferRange(GL_TEXTURE_BUFFER, 0, bytes,
                                    GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    bool written = false;
    if (mapped != nullptr) {
        write(std::span(static_cast<T*>(mapped), count));
        written = glUnmapBuffer(GL_TEXTURE_BUFFER) == GL_TRUE;
    }
    if (!written) {
        std::vector<T> copy(count);
        write(std::span(copy));
        glBufferSubData(GL_TEXTURE_BUFFER, 0, bytes, copy.data());
    }
    attachTexture(buffer, texture, format);
}

void bindBufferTexture(unsigned texture, int unit) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_BUFFER, texture);
}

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
    glGenVertexArrays(1, &trianglesVao_);
    glBindVertexArray(trianglesVao_);
    positionBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.positions);
    attribute(kPositionAttribute, positionBuffer_, 3);
    // Meshes normally come with normals (ensureVertexNormals); uploaded without a copy.
    normalBuffer_ = mesh.hasNormals() ? uploadBuffer(GL_ARRAY_BUFFER, mesh.normals)
                                      : uploadBuffer(GL_ARRAY_BUFFER, vertexNormals(mesh));
    attribute(kNormalAttribute, normalBuffer_, 3);
    if (hasColours_) {
        colourBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.colors);
        attribute(kColourAttribute, colourBuffer_, 4);
    } else {
        glVertexAttrib4f(kColourAttribute, 1.0F, 1.0F, 1.0F, 1.0F);
    }
    if (hasTexcoords_) {
        texcoordBuffer_ = uploadBuffer(GL_ARRAY_BUFFER, mesh.texcoords);
        attribute(kTexcoordAttribute, texcoordBuffer_, 2);
    } else {
        glVertexAttrib2f(kTexcoordAttribute, 0.0F, 0.0F);
    }
    triangleBuffer_ = uploadBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles);
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    const GLuint buffers[] = {positionBuffer_,      normalBuffer_,      colourBuffer_,
                              texcoordBuffer_,      triangleBuffer_,    edgeBuffer_,
                              chessClasses_.buffer, faceNormals_.buffer};
    glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
    const GLuint lineBuffers[] = {faceNormalLines_.origins, faceNormalLines_.directions,
                                  vertexNormalLines_.origins, vertexNormalLines_.directions};
    glDeleteBuffers(static_cast<GLsizei>(std::size(lineBuffers)), lineBuffers);
    const GLuint textures[] = {chessClasses_.texture, faceNormals_.texture, triangleIndexTexture_,
                               positionTexture_};
    glDeleteTextures(static_cast<GLsizei>(std::size(textures)), textures);
    const GLuint arrays[] = {trianglesVao_, edgesVao_, faceNormalLines_.vao,
                             vertexNormalLines_.vao};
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

MeshDerivedData GpuMesh::derivedData() const {
    return MeshDerivedData{
        edgesBuilt_,        chessClasses_.texture != 0, faceNormals_.texture != 0,
        chunks_ != nullptr, bounds_.has_value(),        culling_};
}

void GpuMesh::bindTriangles() const {
    glBindVertexArray(trianglesVao_);
}

void GpuMesh::drawTriangles() const {
    glBindVertexArray(trianglesVao_);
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

void GpuMesh::bindChessClasses(const Mesh& mesh, int unit) {
    if (chessClasses_.texture == 0) {
        makeBufferTexture(chessClasses_.buffer, chessClasses_.texture, GL_R8UI,
                          *mesh.derived().chessColouring(mesh));
    }
    bindBufferTexture(chessClasses_.texture, unit);
}

bool GpuMesh::bindEdgeSources(int indexUnit, int positionUnit) {
    if (triangleIndexTexture_ == 0) {
        GLint largest = 0;
        glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &largest);
        const auto texels = static_cast<std::size_t>(largest);
        if (triangleCount_ == 0 || triangleCount_ > texels || vertexCount_ > texels) {
            return false;
        }
        attachTexture(triangleBuffer_, triangleIndexTexture_, GL_RGB32UI);
        attachTexture(positionBuffer_, positionTexture_, GL_RGB32F);
    }
    bindBufferTexture(triangleIndexTexture_, indexUnit);
    bindBufferTexture(positionTexture_, positionUnit);
    return true;
}

void GpuMesh::bindFaceNormals(const Mesh& mesh, int unit) {
    if (faceNormals_.texture == 0) {
        makeWrittenBufferTexture<glm::vec3>(
            faceNormals_.buffer, faceNormals_.texture, GL_RGB32F, mesh.triangles.size(),
            [&mesh](std::span<glm::vec3> out) { writeFaceNormals(mesh, out); });
    }
    bindBufferTexture(faceNormals_.texture, unit);
}

}  // namespace igstudio
