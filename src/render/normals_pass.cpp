#include "render/normals_pass.hpp"

#include <cstddef>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/gl.hpp"
#include "render/node_axes_pass.hpp"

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

AxesPass::AxesPass() {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    const ColouredVertex vertices[] = {
        {{0, 0, 0}, {0.85F, 0.1F, 0.1F, 1}}, {{1, 0, 0}, {0.85F, 0.1F, 0.1F, 1}},
        {{0, 0, 0}, {0.1F, 0.6F, 0.1F, 1}},  {{0, 1, 0}, {0.1F, 0.6F, 0.1F, 1}},
        {{0, 0, 0}, {0.1F, 0.2F, 0.9F, 1}},  {{0, 0, 1}, {0.1F, 0.2F, 0.9F, 1}},
    };
    glGenBuffers(1, &buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(vertices), vertices, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColouredVertex), nullptr);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(ColouredVertex),
                          reinterpret_cast<const void*>(offsetof(ColouredVertex, colour)));
    glBindVertexArray(0);
}

AxesPass::~AxesPass() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vao_);
}

void AxesPass::draw(const Frame& frame, ShaderProgram& lineProgram, GlErrors& errors) const {
    lineProgram.use();
    lineProgram.set("uViewProjection", frame.projection * frame.view);
    lineProgram.set("uModel", glm::scale(glm::mat4(1.0F), glm::vec3(frame.axesLength)));
    lineProgram.set("uUseVertexColour", true);
    lineProgram.set("uRoundPoints", false);
    glBindVertexArray(vao_);
    glDrawArrays(GL_LINES, 0, 6);
    errors.check(RenderPass::Axes);
}

}  // namespace igstudio
