#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <vector>

namespace igstudio {

// A stack of matrices, the CPU form of glPushMatrix / glMultMatrix / glPopMatrix. It always
// holds at least one matrix; popping the last one leaves the identity.
class MatrixStack {
  public:
    explicit MatrixStack(const glm::mat4& base = glm::mat4(1.0F)) : stack_{base} {}

    [[nodiscard]] const glm::mat4& top() const { return stack_.back(); }
    void push() { stack_.push_back(stack_.back()); }
    void pop();
    void multiply(const glm::mat4& matrix) { stack_.back() = stack_.back() * matrix; }
    [[nodiscard]] std::size_t depth() const { return stack_.size(); }

  private:
    std::vector<glm::mat4> stack_;
};

}  // namespace igstudio
