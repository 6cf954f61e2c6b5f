#include "scene/reflection_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace igstudio {

glm::vec3 directionToLight(const Light& light, const glm::vec3& position) {
    const glm::vec3 towards = glm::vec3(light.position);
    return glm::normalize(light.position.w == 0.0F ? towards : towards - position);
}

std::array<LightContribution, 2> lightContributions(
    const glm::vec3& position, const glm::vec3& normal, const glm::vec3& diffuse,
    const Material& material, const std::array<Light, 2>& lights, const glm::vec3& eye) {
    const glm::vec3 n = glm::normalize(normal);
    const glm::vec3 toEye = glm::normalize(eye - position);
    std::array<LightContribution, 2> contributions{};
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        if (!light.enabled) {
            continue;
        }
        LightContribution& terms = contributions[i];
        const glm::vec3 toLight = directionToLight(light, position);
        const float cosAlpha = std::max(glm::dot(n, toLight), 0.0F);
        terms.ambient = light.ambient * material.ambient;
        terms.diffuse = light.diffuse * diffuse * cosAlpha;
        if (cosAlpha > 0.0F) {
            const glm::vec3 reflected = glm::reflect(-toLight, n);
            const float cosBeta = std::max(glm::dot(reflected, toEye), 0.0F);
            terms.specular =
                light.specular * material.specular * std::pow(cosBeta, material.shininess);
        }
    }
    return contributions;
}

glm::vec3 sumClamped(const std::array<LightContribution, 2>& contributions) {
    glm::vec3 intensity(0.0F);
    for (const LightContribution& terms : contributions) {
        intensity += terms.ambient + terms.diffuse + terms.specular;
    }
    return glm::min(intensity, glm::vec3(1.0F));
}

glm::vec3 shade(const glm::vec3& position, const glm::vec3& normal, const glm::vec3& diffuse,
                const Material& material, const std::array<Light, 2>& lights,
                const glm::vec3& eye) {
    return sumClamped(lightContributions(position, normal, diffuse, material, lights, eye));
}

}  // namespace igstudio
