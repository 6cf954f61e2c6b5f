#include "render/axes_pass.hpp"

#include <glm/ext/matrix_transform.hpp>

#include "render/gl.hpp"

namespace igstudio {

AxesPass::AxesPass() {
    lines_.write({{{0, 0, 0}, {0.85F, 0.1F, 0.1F, 1}},
                  {{1, 0, 0}, {0.85F, 0.1F, 0.1F, 1}},
                  {{0, 0, 0}, {0.1F, 0.6F, 0.1F, 1}},
                  {{0, 1, 0}, {0.1F, 0.6F, 0.1F, 1}},
                  {{0, 0, 0}, {0.1F, 0.2F, 0.9F, 1}},
                  {{0, 0, 1}, {0.1F, 0.2F, 0.9F, 1}}},
                 false);
}

void AxesPass::draw(const Frame& frame, ShaderProgram& lineProgram, GlErrors& errors) const {
    lineProgram.use();
    lineProgram.set("uViewProjection", frame.projection * frame.view);
    lineProgram.set("uModel", glm::scale(glm::mat4(1.0F), glm::vec3(frame.axesLength)));
    lineProgram.set("uUseVertexColour", true);
    lineProgram.set("uRoundPoints", false);
    lines_.draw(GL_LINES);
    errors.check(RenderPass::Axes);
}

}  // namespace igstudio
