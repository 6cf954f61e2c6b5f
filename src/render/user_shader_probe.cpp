#include "render/user_shader_probe.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <memory>

#include "core/normals.hpp"
#include "core/solids.hpp"

namespace igstudio {

namespace {

std::shared_ptr<const Mesh> probeSphere() {
    Mesh sphere = makeSphere();
    ensureVertexNormals(sphere);
    return std::make_shared<const Mesh>(std::move(sphere));
}

}  // namespace

Frame userShaderProbeFrame(FillStyle style) {
    Frame frame;
    frame.eye = glm::vec3(0.0F, 0.0F, 2.6F);
    frame.view = glm::lookAt(frame.eye, glm::vec3(0.0F), glm::vec3(0.0F, 1.0F, 0.0F));
    frame.projection = glm::perspective(
        glm::radians(45.0F), static_cast<float>(kProbeWidth) / static_cast<float>(kProbeHeight),
        0.1F, 10.0F);
    frame.axes = false;
    frame.style = style;
    frame.lights = {whiteDirectionalLight(), magentaOrbitingLight(glm::vec3(0.0F), 1.0F, 0.0F)};
    frame.material = materials()[0];
    DrawItem item;
    item.mesh = probeSphere();
    frame.items.push_back(std::move(item));
    return frame;
}

}  // namespace igstudio
