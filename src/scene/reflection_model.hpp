#pragma once

#include <array>
#include <glm/vec3.hpp>

#include "scene/lighting.hpp"

namespace igstudio {

// The seed's reflection model (section 4.2.2), the same equation as
// src/render/shaders/lighting.glsl, so tests can predict the pixels the renderer draws:
//   I = sum over the lights that are on of  Ia * Ka + Id * Kd * cos(alpha) + Is * Ks * cos^n(beta)
// per RGB channel, clamped to 1. alpha lies between the unit normal N and the direction L to the
// light, beta between L reflected about N and the direction O to the eye; a light behind the
// surface (cos(alpha) <= 0) adds its ambient term only. `diffuse` is Kd: the material's, or white
// where a texture modulates the result. `normal` need not be unit length.
// One light's three terms of the equation at a point (zero for a light that is off), unclamped.
struct LightContribution {
    glm::vec3 ambient{0.0F};   // Ia * Ka
    glm::vec3 diffuse{0.0F};   // Id * Kd * cos(alpha)
    glm::vec3 specular{0.0F};  // Is * Ks * cos^n(beta)
};

// The terms of each light; shade() is their sum over both lights, clamped to 1.
[[nodiscard]] std::array<LightContribution, 2> lightContributions(
    const glm::vec3& position, const glm::vec3& normal, const glm::vec3& diffuse,
    const Material& material, const std::array<Light, 2>& lights, const glm::vec3& eye);

// The sum of the terms, clamped to 1 per channel, as the shaders return it.
[[nodiscard]] glm::vec3 sumClamped(const std::array<LightContribution, 2>& contributions);

[[nodiscard]] glm::vec3 shade(const glm::vec3& position, const glm::vec3& normal,
                              const glm::vec3& diffuse, const Material& material,
                              const std::array<Light, 2>& lights, const glm::vec3& eye);

// The direction from `position` towards `light`, unit length.
[[nodiscard]] glm::vec3 directionToLight(const Light& light, const glm::vec3& position);

}  // namespace igstudio
