#pragma once

#include <optional>
#include <vector>

#include "render/gl_errors.hpp"
#include "render/mesh_programs.hpp"
#include "render/mesh_store.hpp"
#include "render/texture.hpp"
#include "render/user_shader.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The fill layer: every item's triangles in the frame's style, one draw per item (one per
// material range where a textured style draws a mesh's own textures), through the mesh program
// of the style (mesh.vert and mesh.frag with its defines) or the user's program for a lit style.
// Styles that read per-triangle data (flat, chess, edges) draw through the per-triangle layout
// (GpuMesh), the others through the mesh's own vertices. The lines layer over a fill is drawn in
// the fill's own draw (EDGES), which is one pass over the triangles instead of two; lines or
// points drawn after the fill get a depth offset to win the depth test. A picked triangle is
// drawn once more, alone, in the selection's colour. Back faces of closed meshes are culled, and
// those of single-sided material ranges (render/culling.hpp), in one draw per range.
class FillPass {
  public:
    FillPass();

    // Returns, per item, whether its lines layer was drawn in the fill.
    std::vector<bool> draw(const Frame& frame, int width, int height, MeshStore& meshes,
                           UserPrograms* userPrograms, GlErrors& errors);

    void setTexture(const RgbaImage& image, const TextureSampler& sampler);
    void setMaterialTextures(const std::vector<std::optional<SampledImage>>& textures);

  private:
    void drawMaterialRanges(const Mesh& mesh, const GpuMesh& gpu, TriangleLayout layout,
                            bool ownTextures, bool culledThroughout, const glm::mat4& model);

    MeshPrograms programs_;
    Texture texture_{checkerImage()};
    std::vector<std::optional<Texture>> materialTextures_;
    Texture white_{RgbaImage{1, 1, {255, 255, 255, 255}}};
};

}  // namespace igstudio
