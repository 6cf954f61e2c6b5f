#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "render/gl_errors.hpp"
#include "render/mesh_store.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The colour of the lines layer, over a fill (drawn in it) or alone.
inline const glm::vec3 kLineColour(0.08F, 0.08F, 0.10F);

// The lines layer where the fill did not draw it (no fill, or the user's shader): each item's
// unique edges as GL_LINES through the line program, built on the first frame that shows them
// (GpuMesh::drawEdges). GL_LINES over an edge list, not polygon-mode lines, which are several
// times slower on software rasterisers.
class LinesPass {
  public:
    // `drawnInFill`: per item, whether the fill drew its lines already (FillPass::draw).
    static void draw(const Frame& frame, MeshStore& meshes, ShaderProgram& lineProgram,
                     const std::vector<bool>& drawnInFill, GlErrors& errors);
};

// The segments a model file gives (a glTF lines primitive, an OBJ's `l` lines): part of what
// the model is, so drawn with the fill or the lines layer, in the model's colours or the item's.
class FileLinesPass {
  public:
    static void draw(const Frame& frame, MeshStore& meshes, ShaderProgram& lineProgram,
                     GlErrors& errors);
};

}  // namespace igstudio
