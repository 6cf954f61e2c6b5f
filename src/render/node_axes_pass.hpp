#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "render/coloured_vertices.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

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
    void draw(const Frame& frame, int width, int height, ShaderProgram& lineProgram);

  private:
    ColouredVertices quads_;
};

}  // namespace igstudio
