#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/lighting.hpp"

namespace igstudio {

// The factors of the reflection model (scene/reflection_model.hpp) that are the same at every
// point of a frame, formed once per frame for render/shaders/lighting.glsl so that no vertex or
// fragment recomputes them. The lights that are on come first, `count` of them, in their order.
struct LightTerms {
    struct Term {
        glm::vec4 position{0.0F};  // w == 0: the unit direction towards a light at infinity
        glm::vec3 diffuse{0.0F};   // Il_d
        glm::vec3 specular{0.0F};  // Il_s * Ks
    };
    int count = 0;
    std::array<Term, 2> lights{};
    glm::vec3 ambient{0.0F};  // the sum of Il_a * Ka over the lights that are on
    float shininess = 0.0F;   // n
};

[[nodiscard]] LightTerms lightTerms(const std::array<Light, 2>& lights, const Material& material);

}  // namespace igstudio
