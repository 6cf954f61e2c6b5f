#include "render/normals_pass.hpp"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/gl.hpp"

namespace igstudio {

namespace {

const glm::vec3 kFaceNormalColour(0.95F, 0.45F, 0.0F);
const glm::vec3 kVertexNormalColour(0.0F, 0.45F, 0.85F);

}  // namespace

NormalsPass::NormalsPass() = default;

void NormalsPass::draw(const Frame& frame, MeshStore& meshes, GlErrors& errors) {
    const bool faces = frame.normals == NormalsView::Face;
    program_.use();
    program_.set("uViewProjection", frame.projection * frame.view);
    program_.set("uLength", frame.normalLength);
    program_.set("uColour", faces ? kFaceNormalColour : kVertexNormalColour);
    program_.set("uRoundPoints", false);
    for (const DrawItem& item : frame.items) {
        program_.set("uModel", item.model);
        program_.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
        meshes.gpuMesh(item.mesh).drawNormalLines(*item.mesh, faces);
    }
    errors.check(RenderPass::Normals);
}

}  // namespace igstudio
