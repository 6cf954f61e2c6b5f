#pragma once

#include "render/gl_errors.hpp"
#include "render/mesh_store.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The points layer: each mesh's vertices as GL_POINTS from its vertex buffer (points as big as
// their spacing on screen, at most 6 pixels: a cube's few vertices are round dots, a dense mesh's
// small squares); and the meshes without triangles or lines (point clouds) in their own colours,
// lit by their normals where the style is lit (cloud.vert), as big as their spacing makes readable.
class PointsPass {
  public:
    PointsPass();

    void draw(const Frame& frame, int width, int height, MeshStore& meshes,
              ShaderProgram& lineProgram, GlErrors& errors);

  private:
    void drawClouds(const Frame& frame, int width, int height, MeshStore& meshes);

    ShaderProgram cloudProgram_{"cloud.vert", "line.frag", {"lighting"}};
};

}  // namespace igstudio
