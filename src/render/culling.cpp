#include "render/culling.hpp"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/gl.hpp"

namespace igstudio {

void cullBackFacesIfClosed(bool closed, const glm::mat4& model) {
    if (!closed) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(glm::determinant(glm::mat3(model)) < 0.0F ? GL_CW : GL_CCW);
}

void stopCulling() {
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

}  // namespace igstudio
