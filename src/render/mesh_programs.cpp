#include "render/mesh_programs.hpp"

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
            return {"TEXTURED"};
        case FillStyle::TextureFlatLit:
            return {"FLAT_LIT", "TEXTURED"};
        case FillStyle::TextureGouraudLit:
            return {"GOURAUD_LIT", "TEXTURED"};
        case FillStyle::PhongLit:
            return {"PHONG_LIT"};
    }
    return {"SOLID"};
}

}  // namespace

MeshPrograms::MeshPrograms() {
    const FillStyle gouraudStyles[2] = {FillStyle::GouraudLit, FillStyle::TextureGouraudLit};
    for (std::size_t edges = 0; edges < 2; ++edges) {
        const auto build = [edges](std::vector<std::string_view> defines) {
            if (edges != 0) {
                defines.emplace_back("EDGES");
            }
            return std::make_unique<ShaderProgram>(
                "mesh.vert", "mesh.frag", std::vector<std::string_view>{"lighting"}, defines);
        };
        for (std::size_t style = 0; style < kStyleCount; ++style) {
            programs_[edges][style] = build(definesOf(static_cast<FillStyle>(style)));
        }
        for (std::size_t i = 0; i < 2; ++i) {
            std::vector<std::string_view> defines = definesOf(gouraudStyles[i]);
            defines.emplace_back("FRONT_ONLY");
            frontOnlyGouraud_[edges][i] = build(std::move(defines));
        }
    }
}

ShaderProgram& MeshPrograms::forStyle(FillStyle style, bool hasTexcoords, bool backFacesCulled,
                                      bool edges) {
    const FillStyle drawn = drawnStyle(style, hasTexcoords);
    const std::size_t withEdges = edges ? 1 : 0;
    if (backFacesCulled && drawn == FillStyle::GouraudLit) {
        return *frontOnlyGouraud_[withEdges][0];
    }
    if (backFacesCulled && drawn == FillStyle::TextureGouraudLit) {
        return *frontOnlyGouraud_[withEdges][1];
    }
    return *programs_[withEdges][static_cast<std::size_t>(drawn)];
}

void setFrameUniforms(ShaderProgram& program, const Frame& frame) {
    program.use();
    program.set("uViewProjection", frame.projection * frame.view);
    program.set("uChessClasses", kChessUnit);
    program.set("uFaceNormals", kFaceNormalUnit);
    program.set("uTexture", kTextureUnit);
    program.set("uTriangleIndices", kTriangleIndexUnit);
    program.set("uPositions", kPositionUnit);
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
