#include "render/mesh_programs.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "render/light_terms.hpp"

namespace igstudio {

namespace {

// The defines of mesh.vert and mesh.frag that make `style`'s program.
std::vector<std::string_view> definesOf(FillStyle style) {
    switch (style) {
        case FillStyle::Solid:
            return {"SOLID"};
        case FillStyle::Chess:
            return {"CHESS"};
        case FillStyle::FlatLit:
            return {"FLAT_LIT"};
        case FillStyle::GouraudLit:
            return {"GOURAUD_LIT"};
        case FillStyle::TextureUnlit:
            return {"TEXTURED", "TEXTURED_UNLIT"};
        case FillStyle::TextureFlatLit:
            return {"FLAT_LIT", "TEXTURED"};
        case FillStyle::TextureGouraudLit:
            return {"GOURAUD_LIT", "TEXTURED"};
        case FillStyle::PhongLit:
            return {"PHONG_LIT"};
    }
    return {"SOLID"};
}

// The styles lit front side only where back faces are culled, and their programs' indices.
struct FrontOnly {
    FillStyle style;
    std::size_t index;
};
constexpr FrontOnly kFrontOnly[] = {
    {FillStyle::GouraudLit, MeshPrograms::kStyleCount},
    {FillStyle::TextureGouraudLit, MeshPrograms::kStyleCount + 1},
    {FillStyle::FlatLit, MeshPrograms::kStyleCount + 2},
    {FillStyle::TextureFlatLit, MeshPrograms::kStyleCount + 3},
};
// The Gouraud ones are built with the others; the flat ones when first asked for.
constexpr std::size_t kEagerPrograms = MeshPrograms::kStyleCount + 2;

// The program's index in MeshPrograms' arrays: the styles, then the front-only ones.
std::size_t programIndex(FillStyle style, bool hasTexcoords, bool backFacesCulled) {
    const FillStyle drawn = drawnStyle(style, hasTexcoords);
    if (backFacesCulled) {
        for (const FrontOnly& frontOnly : kFrontOnly) {
            if (frontOnly.style == drawn) {
                return frontOnly.index;
            }
        }
    }
    return static_cast<std::size_t>(drawn);
}

std::unique_ptr<ShaderProgram> buildProgram(std::size_t index, bool edges) {
    std::vector<std::string_view> defines;
    if (index < MeshPrograms::kStyleCount) {
        defines = definesOf(static_cast<FillStyle>(index));
    } else {
        defines = definesOf(kFrontOnly[index - MeshPrograms::kStyleCount].style);
        defines.emplace_back("FRONT_ONLY");
    }
    if (edges) {
        defines.emplace_back("EDGES");
    }
    return std::make_unique<ShaderProgram>("mesh.vert", "mesh.frag",
                                           std::vector<std::string_view>{"lighting"}, defines);
}

}  // namespace

MeshPrograms::MeshPrograms() {
    for (std::size_t index = 0; index < kEagerPrograms; ++index) {
        programs_[index] = buildProgram(index, false);
    }
}

ShaderProgram& MeshPrograms::forStyle(FillStyle style, bool hasTexcoords, bool backFacesCulled) {
    const std::size_t index = programIndex(style, hasTexcoords, backFacesCulled);
    if (!programs_[index]) {
        programs_[index] = buildProgram(index, false);
    }
    return *programs_[index];
}

ShaderProgram* MeshPrograms::withEdges(FillStyle style, bool hasTexcoords, bool backFacesCulled) {
    const std::size_t index = programIndex(style, hasTexcoords, backFacesCulled);
    if (!edgePrograms_[index] && !edgeProgramFailed_[index]) {
        try {
            edgePrograms_[index] = buildProgram(index, true);
        } catch (const std::runtime_error&) {
            edgeProgramFailed_[index] = true;
        }
    }
    return edgePrograms_[index].get();
}

void setFrameUniforms(ShaderProgram& program, const Frame& frame) {
    program.use();
    program.set("uViewProjection", frame.projection * frame.view);
    program.set("uTexture", kTextureUnit);
    program.set("uChessColours[0]", chessColours()[0]);
    program.set("uChessColours[1]", chessColours()[1]);
    const LightTerms terms = lightTerms(frame.lights, frame.material);
    program.set("uLightCount", terms.count);
    for (std::size_t i = 0; i < terms.lights.size(); ++i) {
        std::string prefix = "uLights[";
        prefix.append(std::to_string(i)).append("].");
        program.set(prefix + "position", terms.lights[i].position);
        program.set(prefix + "diffuse", terms.lights[i].diffuse);
        program.set(prefix + "specular", terms.lights[i].specular);
    }
    program.set("uAmbient", terms.ambient);
    program.set("uShininess", terms.shininess);
    program.set("uEye", frame.eye);
}

}  // namespace igstudio
