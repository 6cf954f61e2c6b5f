#include "scene/lighting.hpp"

#include <cmath>

namespace igstudio {

const std::array<Material, kMaterialCount>& materials() {
    static const std::array<Material, kMaterialCount> kMaterials = {{
        {"plastic", {0.12F, 0.14F, 0.18F}, {0.45F, 0.55F, 0.80F}, {0.60F, 0.60F, 0.60F}, 32.0F},
        {"brass", {0.33F, 0.22F, 0.03F}, {0.78F, 0.57F, 0.11F}, {0.99F, 0.94F, 0.81F}, 28.0F},
        {"matte clay", {0.20F, 0.12F, 0.08F}, {0.70F, 0.42F, 0.30F}, {0.02F, 0.02F, 0.02F}, 2.0F},
    }};
    return kMaterials;
}

Light whiteDirectionalLight() {
    Light light;
    light.position = glm::vec4(0.4F, 0.7F, 0.6F, 0.0F);
    light.ambient = glm::vec3(0.25F);
    light.diffuse = glm::vec3(0.85F);
    light.specular = glm::vec3(0.8F);
    return light;
}

Light magentaOrbitingLight(const glm::vec3& centre, float radius, float angleRadians) {
    Light light;
    const float orbit = 2.5F * radius;
    light.position = glm::vec4(centre.x + orbit * std::sin(angleRadians), centre.y + 0.8F * radius,
                               centre.z + orbit * std::cos(angleRadians), 1.0F);
    light.ambient = glm::vec3(0.0F);
    light.diffuse = glm::vec3(0.9F, 0.0F, 0.9F);
    light.specular = glm::vec3(1.0F, 0.0F, 1.0F);
    return light;
}

}  // namespace igstudio
