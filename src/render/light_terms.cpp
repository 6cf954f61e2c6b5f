#include "render/light_terms.hpp"

#include <glm/geometric.hpp>

namespace igstudio {

LightTerms lightTerms(const std::array<Light, 2>& lights, const Material& material) {
    LightTerms terms;
    terms.shininess = material.shininess;
    for (const Light& light : lights) {
        if (!light.enabled) {
            continue;
        }
        LightTerms::Term& term = terms.lights[static_cast<std::size_t>(terms.count++)];
        term.position = light.position.w == 0.0F
                            ? glm::vec4(glm::normalize(glm::vec3(light.position)), 0.0F)
                            : light.position;
        term.diffuse = light.diffuse;
        term.specular = light.specular * material.specular;
        terms.ambient += light.ambient * material.ambient;
    }
    return terms;
}

}  // namespace igstudio
