#pragma once

#include <glm/vec2.hpp>
#include <memory>
#include <optional>

#include "render/framebuffer.hpp"
#include "render/gl_errors.hpp"
#include "render/mesh_store.hpp"
#include "render/shader_program.hpp"
#include "scene/frame.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// The ID pass, the one pass both the pick and the pick buffer view (key b) draw: every item's
// triangles with the frame's matrices, depth test and culling, nothing else, into a
// single-sampled target of the view's size, through the per-triangle layout whose flat attribute
// is each triangle's id (GpuMesh). pick.frag writes the item and triangle, pick_colour.frag the
// seed's colour of the frame's running triangle number; the rasterisation is the same, so the two
// agree on every pixel. A pick draws one pixel (scissored) and only the runs of triangles whose
// box reaches it: the others cannot cover it, and llvmpipe would still shade their vertices.
class IdPass {
  public:
    IdPass();

    // The draw item and triangle at pixel (x, y), origin top-left; none over the background.
    // Leaves `restoreFramebuffer` bound.
    [[nodiscard]] std::optional<PickHit> pick(const Frame& frame, int width, int height, int x,
                                              int y, unsigned restoreFramebuffer, MeshStore& meshes,
                                              GlErrors& errors);
    // The pick buffer view, copied into `framebuffer` (and left bound).
    void drawPickBuffer(const Frame& frame, int width, int height, unsigned framebuffer,
                        MeshStore& meshes, GlErrors& errors);

  private:
    void drawIds(const Frame& frame, ShaderProgram& program, int width, int height,
                 const std::optional<glm::ivec2>& pixel, MeshStore& meshes);

    ShaderProgram pickProgram_{"pick.vert", "pick.frag", {}};
    ShaderProgram colourProgram_{"pick.vert", "pick_colour.frag", {}};
    std::unique_ptr<Framebuffer> pickTarget_;
    std::unique_ptr<Framebuffer> colourTarget_;
};

}  // namespace igstudio
