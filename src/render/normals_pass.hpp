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

}  // namespace igstudio
