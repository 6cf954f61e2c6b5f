#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string_view>

namespace igstudio {

// A light of the seed's model. position.w == 0: a direction towards the light (at infinity).
struct Light {
    bool enabled = true;
    glm::vec4 position{0.0F, 0.0F, 1.0F, 0.0F};
    glm::vec3 ambient{0.0F};
    glm::vec3 diffuse{1.0F};
    glm::vec3 specular{1.0F};
    friend bool operator==(const Light&, const Light&) = default;
};

struct Material {
    std::string_view name;
    glm::vec3 ambient;
    glm::vec3 diffuse;
    glm::vec3 specular;
    float shininess;
    friend bool operator==(const Material&, const Material&) = default;
};

inline constexpr int kMaterialCount = 3;
[[nodiscard]] const std::array<Material, kMaterialCount>& materials();

// Light 0: white, at infinity, from above, right and in front.
[[nodiscard]] Light whiteDirectionalLight();
// Light 1: magenta diffuse and specular at a finite position orbiting `centre` at `radius`;
// `angleRadians` is its place on the orbit, 0 where it starts: in front, above and to the left.
[[nodiscard]] Light magentaOrbitingLight(const glm::vec3& centre, float radius, float angleRadians);

}  // namespace igstudio
