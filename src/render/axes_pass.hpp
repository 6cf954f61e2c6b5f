#pragma once

#include "render/coloured_vertices.hpp"
#include "render/gl_errors.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The world axes: X red, Y green, Z blue, from the origin, as one small line mesh.
class AxesPass {
  public:
    AxesPass();

    void draw(const Frame& frame, ShaderProgram& lineProgram, GlErrors& errors) const;

  private:
    ColouredVertices lines_;
};

}  // namespace igstudio
