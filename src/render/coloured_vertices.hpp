#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace igstudio {

// A vertex of the line program with its own colour (attribute locations 0 and 2).
struct ColouredVertex {
    glm::vec3 position;
    glm::vec4 colour;
};

// A vertex array of coloured vertices for the line program: the world axes (written once) and
// the frames view's quads (written each frame).
class ColouredVertices {
  public:
    ColouredVertices();
    ~ColouredVertices();
    ColouredVertices(const ColouredVertices&) = delete;
    ColouredVertices& operator=(const ColouredVertices&) = delete;

    // `streamed`: rewritten every frame, a hint to the driver.
    void write(const std::vector<ColouredVertex>& vertices, bool streamed);
    // Draws the vertices written as `mode` primitives (GL_LINES, GL_TRIANGLES).
    void draw(unsigned mode) const;

  private:
    unsigned vao_ = 0;
    unsigned buffer_ = 0;
    int count_ = 0;
};

}  // namespace igstudio
