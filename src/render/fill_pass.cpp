#include "render/fill_pass.hpp"

#include <algorithm>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <string_view>

#include "render/culling.hpp"
#include "render/gl.hpp"
#include "render/lines_pass.hpp"

namespace igstudio {

FillPass::FillPass() = default;

void FillPass::setTexture(const RgbaImage& image, const TextureSampler& sampler) {
    texture_ = Texture(image, sampler);
}

void FillPass::setMaterialTextures(const std::vector<std::optional<SampledImage>>& textures) {
    materialTextures_.clear();
    for (const std::optional<SampledImage>& texture : textures) {
        materialTextures_.push_back(
            texture ? std::optional<Texture>(std::in_place, texture->image, texture->sampler)
                    : std::nullopt);
    }
}

std::vector<bool> FillPass::draw(const Frame& frame, int width, int height, MeshStore& meshes,
                                 UserPrograms* userPrograms, GlErrors& errors) {
    texture_.bind(kTextureUnit);
    glPolygonOffset(1.0F, 1.0F);
    std::vector<bool> edgesDrawn(frame.items.size(), false);
    // Items of one frame can need different programs (a textured style on meshes with and
    // without texture coordinates): each gets the frame's uniforms once.
    std::vector<const ShaderProgram*> prepared;
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        const DrawItem& item = frame.items[i];
        const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
        GpuMesh& gpu = meshes.gpuMesh(mesh);
        const bool closed = mesh == item.mesh ? gpu.cullsBackFaces() : item.standInCullsBackFaces;
        // A stand-in has no material ranges: it is culled throughout where its mesh is.
        const bool culls = culledThroughout(*item.mesh, closed);
        const FillStyle drawn = drawnStyle(frame.style, gpu.hasTexcoords());
        const bool user = userPrograms != nullptr && frame.userShader && isLit(drawn);
        ShaderProgram* chosen = user ? &userPrograms->forStyle(drawn)
                                     : &programs_.forStyle(frame.style, gpu.hasTexcoords(), culls);
        // The lines layer drawn in the fill: no second pass over millions of edges (one as
        // long as the fill on llvmpipe), and no depth offset.
        if (frame.layers.lines && !user) {
            ShaderProgram* withEdges = programs_.withEdges(frame.style, gpu.hasTexcoords(), culls);
            if (withEdges != nullptr && gpu.triangleCount() != 0) {
                chosen = withEdges;
                edgesDrawn[i] = true;
            }
        }
        const PerTriangleData perTriangle{
            .faceNormals = drawn == FillStyle::FlatLit || drawn == FillStyle::TextureFlatLit,
            .chessClasses = drawn == FillStyle::Chess,
            .corners = edgesDrawn[i]};
        gpu.preparePerTriangle(*mesh, perTriangle);
        const TriangleLayout layout =
            perTriangle.any() ? TriangleLayout::PerTriangle : TriangleLayout::Shared;
        ShaderProgram& program = *chosen;
        // Lines and points drawn over the fill must win the depth test. Only then: the
        // offset costs llvmpipe work on every triangle.
        if (frame.layers.points || (frame.layers.lines && !edgesDrawn[i])) {
            glEnable(GL_POLYGON_OFFSET_FILL);
        } else {
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        if (std::find(prepared.begin(), prepared.end(), &program) == prepared.end()) {
            if (user) {
                UserPrograms::setFrameUniforms(program, frame, width, height);
            } else {
                setFrameUniforms(program, frame);
                program.set("uViewportSize",
                            glm::vec2(static_cast<float>(width), static_cast<float>(height)));
                program.set("uEdgeColour", kLineColour);
            }
            prepared.push_back(&program);
        }
        program.use();
        program.set("uModel", item.model);
        program.set("uClipFromObject", frame.projection * frame.view * item.model);
        program.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
        program.set("uUseVertexColour", gpu.hasColours());
        program.set("uColour", item.colour);
        program.set("uDiffuse", item.litInOwnColour ? item.colour : frame.material.diffuse);
        const bool selectedObject = frame.selection && frame.selection->object == item.pickObject;
        // The stand-in numbers its triangles otherwise: the selected one is shown again when
        // the full mesh is, once the view is still.
        int selectedTriangle = -1;
        if (selectedObject && mesh == item.mesh &&
            frame.selection->triangle >= item.firstTriangle &&
            frame.selection->triangle - item.firstTriangle < gpu.triangleCount()) {
            selectedTriangle = static_cast<int>(frame.selection->triangle - item.firstTriangle);
        }
        const std::string_view selectedName = user ? "igSelectedTriangle" : "uSelectedTriangle";
        program.set(selectedName, false);
        const bool highlighted = selectedObject && frame.items.size() > 1 &&
                                 frame.items.front().pickObject != frame.items.back().pickObject;
        program.set("uHighlighted", highlighted);
        if (user) {
            UserPrograms::setItemUniforms(program, frame, item, isTextured(drawn));
            program.set("igUseVertexColour", gpu.hasColours());
            program.set("igHighlighted", highlighted);
        }
        const bool ownTextures = isTextured(frame.style) && !materialTextures_.empty() &&
                                 mesh == item.mesh && !mesh->materialRanges.empty() &&
                                 gpu.hasTexcoords();
        // Single-sided ranges beside double-sided ones: each range is culled as it says.
        const bool sidesPerRange =
            mesh == item.mesh && !culls && sidedRanges(*mesh, false).size() > 1;
        cullBackFacesIf(culls, item.model);
        if (ownTextures || sidesPerRange) {
            drawMaterialRanges(*mesh, gpu, layout, ownTextures, culls, item.model);
        } else {
            gpu.drawTriangles(layout);
        }
        // The picked triangle again, alone, in the selection's colour: the same program and
        // vertices give the same depths, so it wins the LEQUAL test exactly where it was drawn.
        // (A per-triangle test in the shader would need a triangle id in every style's layout.)
        if (selectedTriangle >= 0) {
            program.set(selectedName, true);
            cullBackFacesIf(
                culledTriangle(*mesh, culls, static_cast<std::uint32_t>(selectedTriangle)),
                item.model);
            gpu.bindTriangles(layout);
            gpu.drawTriangleRange({static_cast<std::uint32_t>(selectedTriangle), 1});
            program.set(selectedName, false);
        }
    }
    stopCulling();
    glDisable(GL_POLYGON_OFFSET_FILL);
    errors.check(RenderPass::Fill);
    return edgesDrawn;
}

// Each material range with its own texture (where `ownTextures`), culled as it says.
void FillPass::drawMaterialRanges(const Mesh& mesh, const GpuMesh& gpu, TriangleLayout layout,
                                  bool ownTextures, bool culledThroughout, const glm::mat4& model) {
    gpu.bindTriangles(layout);
    for (const MaterialRange& range : mesh.materialRanges) {
        if (ownTextures) {
            const bool known = range.texture >= 0 &&
                               static_cast<std::size_t>(range.texture) < materialTextures_.size() &&
                               materialTextures_[static_cast<std::size_t>(range.texture)];
            (known ? *materialTextures_[static_cast<std::size_t>(range.texture)] : white_)
                .bind(kTextureUnit);
        }
        cullBackFacesIf(culledThroughout || !range.doubleSided, model);
        gpu.drawTriangleRange({range.firstTriangle, range.triangleCount});
    }
    texture_.bind(kTextureUnit);
}

}  // namespace igstudio
