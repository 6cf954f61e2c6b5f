#include "scene/lighting.hpp"

#include <cmath>
#include <numbers>

namespace igstudio {

// Chosen to look right with both lights on: light 0 gives the shape, light 1 a magenta accent
// from the side that must tint, not drown, the material.
const std::array<Material, kMaterialCount>& materials() {
    static const std::array<Material, kMaterialCount> kMaterials = {{
        {"ivory plastic",
         {0.50F, 0.48F, 0.42F},
         {0.78F, 0.74F, 0.64F},
         {0.45F, 0.45F, 0.45F},
         40.0F},
        {"brass", {0.33F, 0.22F, 0.03F}, {0.78F, 0.57F, 0.11F}, {0.99F, 0.94F, 0.81F}, 28.0F},
        {"matte clay", {0.55F, 0.30F, 0.20F}, {0.72F, 0.40F, 0.27F}, {0.04F, 0.04F, 0.04F}, 4.0F},
    }};
    return kMaterials;
}

Light whiteDirectionalLight() {
    Light light;
    light.position = glm::vec4(0.3F, 0.8F, 0.5F, 0.0F);
    light.ambient = glm::vec3(0.3F);
    light.diffuse = glm::vec3(0.8F);
    light.specular = glm::vec3(0.7F);
    return light;
}

Light magentaOrbitingLight(const glm::vec3& centre, float radius, float angleRadians) {
    Light light;
    // It starts in front of the object as the default camera sees it (the camera sits at yaw
    // 35 degrees), 30 degrees to its left and about 30 degrees above, so with light 0 off it
    // still lights the side the camera sees; light 0 lights it from the right.
    const float orbit = 2.5F * radius;
    const float angle = angleRadians + std::numbers::pi_v<float> / 36.0F;
    light.position = glm::vec4(centre.x + orbit * std::sin(angle), centre.y + 1.5F * radius,
                               centre.z + orbit * std::cos(angle), 1.0F);
    light.ambient = glm::vec3(0.0F);
    light.diffuse = glm::vec3(0.45F, 0.0F, 0.45F);
    light.specular = glm::vec3(0.7F, 0.0F, 0.7F);
    return light;
}

}  // namespace igstudio
