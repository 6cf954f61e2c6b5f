#pragma once

#include <array>
#include <cstddef>
#include <glm/vec3.hpp>

namespace igstudio {

// One colour per degree of freedom of the hierarchical model, for the frames view's driven
// nodes: far from the axes' red, green and blue and from the crane's yellow, grey and red, so
// a student (and a test) tells them apart from everything else in the picture.
inline constexpr std::array<glm::vec3, 3> kDofColours = {
    glm::vec3(0.0F, 0.85F, 0.85F),  // DOF 1, slewing: cyan
    glm::vec3(0.9F, 0.0F, 0.9F),    // DOF 2, trolley travel: magenta
    glm::vec3(0.55F, 0.3F, 1.0F),   // DOF 3, hook height: violet
};

[[nodiscard]] constexpr glm::vec3 dofColour(std::size_t index) {
    return kDofColours[index % kDofColours.size()];
}

}  // namespace igstudio
