#pragma once

#include "render/gl_errors.hpp"
#include "render/mesh_store.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The normals view (key n): every item's face normals from their centroids, or its vertex
// normals, as instanced GL_LINES of one world length (normal_line.vert), built the first time
// each kind is shown (GpuMesh::drawNormalLines).
class NormalsPass {
  public:
    NormalsPass();

    void draw(const Frame& frame, MeshStore& meshes, GlErrors& errors);

  private:
    ShaderProgram program_{"normal_line.vert", "line.frag", {}};
};

// The world axes: X red, Y green, Z blue, from the origin, as one small line mesh.
class AxesPass {
  public:
    AxesPass();
    ~AxesPass();
    AxesPass(const AxesPass&) = delete;
    AxesPass& operator=(const AxesPass&) = delete;

    void draw(const Frame& frame, ShaderProgram& lineProgram, GlErrors& errors) const;

  private:
    unsigned vao_ = 0;
    unsigned buffer_ = 0;
};

}  // namespace igstudio
