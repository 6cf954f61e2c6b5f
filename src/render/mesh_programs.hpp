#pragma once

#include <array>
#include <memory>

#include "render/shader_program.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The texture unit of the image the textured styles read (unit 4 is the overlays').
inline constexpr int kTextureUnit = 3;

// The fill programs, one per fill style, each made from mesh.vert and mesh.frag with that
// style's defines. All are built at construction, so a shader that does not compile fails there,
// not in the first frame of its style. Each also has a variant that draws the lines layer in the
// fill (EDGES), built the first time it is asked for: each program takes about 8 ms to build on
// llvmpipe, and most sessions never show lines over a fill. Needs a current context for its
// whole life.
class MeshPrograms {
  public:
    MeshPrograms();

    // The program that fills a mesh in `style`. Without texture coordinates a textured style is
    // drawn as its untextured lighting: the unlit texture as Gouraud. `backFacesCulled`: the
    // Gouraud and flat programs then light the front side only (FRONT_ONLY), since no back face
    // is drawn; lighting both sides made a culled 1M-triangle Gouraud frame about 1.2x as long.
    // The flat ones are built the first time they are asked for (few sessions show F3 or F6).
    ShaderProgram& forStyle(FillStyle style, bool hasTexcoords, bool backFacesCulled = false);
    // The same program drawing the mesh's edges too (the lines layer over the fill, see
    // mesh.frag); null where it could not be built (the lines are then drawn on their own).
    [[nodiscard]] ShaderProgram* withEdges(FillStyle style, bool hasTexcoords,
                                           bool backFacesCulled);

    static constexpr std::size_t kStyleCount = static_cast<std::size_t>(FillStyle::PhongLit) + 1;

  private:
    // The styles, then GouraudLit, TextureGouraudLit, FlatLit and TextureFlatLit with FRONT_ONLY.
    static constexpr std::size_t kProgramCount = kStyleCount + 4;
    std::array<std::unique_ptr<ShaderProgram>, kProgramCount> programs_;
    std::array<std::unique_ptr<ShaderProgram>, kProgramCount> edgePrograms_;
    std::array<bool, kProgramCount> edgeProgramFailed_{};
};

// What every item of `frame` shares: the view-projection, the light terms, the eye, the chess
// colours and the texture units. Leaves `program` in use.
void setFrameUniforms(ShaderProgram& program, const Frame& frame);

}  // namespace igstudio
