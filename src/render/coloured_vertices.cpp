#include "render/coloured_vertices.hpp"

#include <cstddef>

#include "render/gl.hpp"

namespace igstudio {

ColouredVertices::ColouredVertices() {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColouredVertex), nullptr);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(ColouredVertex),
                          reinterpret_cast<const void*>(offsetof(ColouredVertex, colour)));
    glBindVertexArray(0);
}

ColouredVertices::~ColouredVertices() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vao_);
}

void ColouredVertices::write(const std::vector<ColouredVertex>& vertices, bool streamed) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ColouredVertex)),
                 vertices.data(), streamed ? GL_STREAM_DRAW : GL_STATIC_DRAW);
    count_ = static_cast<int>(vertices.size());
}

void ColouredVertices::draw(unsigned mode) const {
    glBindVertexArray(vao_);
    glDrawArrays(mode, 0, count_);
}

}  // namespace igstudio
