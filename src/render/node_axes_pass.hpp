#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// A vertex of the line program with its own colour (attribute locations 0 and 2).
struct ColouredVertex {
    glm::vec3 position;
    glm::vec4 colour;
};

// The frames view's axes as screen-facing quads of a fixed width in pixels, in normalised
// device coordinates: core profile OpenGL promises no line wider than one pixel, and quads let
// the driven nodes be thicker than the others in the same single draw call.
[[nodiscard]] std::vector<ColouredVertex> nodeAxesTriangles(const Frame& frame, int width,
                                                            int height);

// Draws the frames view with the line program: one buffer rewritten per frame (the axes move
// with the degrees of freedom and the camera), one glDrawArrays, over everything (no depth
// test: a node's origin is often inside its part).
class NodeAxesPass {
  public:
    NodeAxesPass();
    ~NodeAxesPass();
    NodeAxesPass(const NodeAxesPass&) = delete;
    NodeAxesPass& operator=(const NodeAxesPass&) = delete;

    void draw(const Frame& frame, int width, int height, ShaderProgram& lineProgram);

  private:
    unsigned vao_ = 0;
    unsigned buffer_ = 0;
};

}  // namespace igstudio
