#include "render/node_axes_pass.hpp"

#include <array>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "render/gl.hpp"

namespace igstudio {

namespace {

// Widths in pixels, and how much longer a driven node's axes are than the others.
constexpr float kAxisWidth = 1.5F;
constexpr float kDrivenAxisWidth = 4.0F;
constexpr float kDrivenLengthFactor = 1.6F;
// The world axes' colours (renderer.cpp), so a node's frame reads like the world's.
constexpr std::array<glm::vec3, 3> kAxisColours = {
    glm::vec3(0.85F, 0.1F, 0.1F), glm::vec3(0.1F, 0.6F, 0.1F), glm::vec3(0.1F, 0.2F, 0.9F)};

void appendQuad(const glm::vec4& from, const glm::vec4& to, float widthPixels,
                const glm::vec2& halfViewport, const glm::vec4& colour,
                std::vector<ColouredVertex>& out) {
    // Behind the eye there is nothing to draw; the axes are small, so a crossing one is dropped.
    constexpr float kNear = 1e-6F;
    if (from.w <= kNear || to.w <= kNear) {
        return;
    }
    const glm::vec3 a = glm::vec3(from) / from.w;
    const glm::vec3 b = glm::vec3(to) / to.w;
    const glm::vec2 along = (glm::vec2(b) - glm::vec2(a)) * halfViewport;
    const float length = glm::length(along);
    // An axis seen end-on is a square of the line's width.
    const glm::vec2 direction = length > 1e-6F ? along / length : glm::vec2(1.0F, 0.0F);
    const glm::vec2 side =
        glm::vec2(-direction.y, direction.x) * (0.5F * widthPixels) / halfViewport;
    const glm::vec2 ahead =
        length > 1e-6F ? glm::vec2(0.0F) : direction * (0.5F * widthPixels) / halfViewport;
    const glm::vec3 offset(side, 0.0F);
    const glm::vec3 a0 = a - offset - glm::vec3(ahead, 0.0F);
    const glm::vec3 a1 = a + offset - glm::vec3(ahead, 0.0F);
    const glm::vec3 b0 = b - offset + glm::vec3(ahead, 0.0F);
    const glm::vec3 b1 = b + offset + glm::vec3(ahead, 0.0F);
    for (const glm::vec3& corner : {a0, b0, b1, a0, b1, a1}) {
        out.push_back(ColouredVertex{corner, colour});
    }
}

}  // namespace

std::vector<ColouredVertex> nodeAxesTriangles(const Frame& frame, int width, int height) {
    std::vector<ColouredVertex> vertices;
    vertices.reserve(frame.nodeAxes.size() * 3 * 6);
    const glm::mat4 viewProjection = frame.projection * frame.view;
    const glm::vec2 halfViewport(0.5F * static_cast<float>(width),
                                 0.5F * static_cast<float>(height));
    for (const NodeAxes& node : frame.nodeAxes) {
        const bool driven = node.dofColour.has_value();
        const float length = frame.nodeAxesLength * (driven ? kDrivenLengthFactor : 1.0F);
        const glm::vec3 origin(node.world[3]);
        const glm::vec4 from = viewProjection * glm::vec4(origin, 1.0F);
        for (int axis = 0; axis < 3; ++axis) {
            // The frame's axes may be scaled (a jib section is): only their directions count.
            const glm::vec3 column(node.world[axis]);
            const float size = glm::length(column);
            if (!(size > 0.0F)) {
                continue;
            }
            const glm::vec4 to = viewProjection * glm::vec4(origin + column / size * length, 1.0F);
            const glm::vec3 colour = driven ? *node.dofColour : kAxisColours[axis];
            appendQuad(from, to, driven ? kDrivenAxisWidth : kAxisWidth, halfViewport,
                       glm::vec4(colour, 1.0F), vertices);
        }
    }
    return vertices;
}

void NodeAxesPass::draw(const Frame& frame, int width, int height, ShaderProgram& lineProgram) {
    const std::vector<ColouredVertex> vertices = nodeAxesTriangles(frame, width, height);
    if (vertices.empty()) {
        return;
    }
    quads_.write(vertices, true);
    lineProgram.use();
    // The vertices are already in normalised device coordinates.
    lineProgram.set("uViewProjection", glm::mat4(1.0F));
    lineProgram.set("uModel", glm::mat4(1.0F));
    lineProgram.set("uUseVertexColour", true);
    lineProgram.set("uRoundPoints", false);
    glDisable(GL_DEPTH_TEST);
    quads_.draw(GL_TRIANGLES);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace igstudio
