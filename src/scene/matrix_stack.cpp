#include "scene/matrix_stack.hpp"

namespace igstudio {

void MatrixStack::pop() {
    if (stack_.size() > 1) {
        stack_.pop_back();
    } else {
        stack_.back() = glm::mat4(1.0F);
    }
}

}  // namespace igstudio
