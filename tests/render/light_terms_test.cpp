#include "render/light_terms.hpp"

#include <gtest/gtest.h>

namespace igstudio {
namespace {

// Values exact in binary floating point, so products and sums compare exactly.
const Material kMaterial{
    "test", {0.5F, 0.25F, 0.125F}, {0.75F, 0.75F, 0.75F}, {0.5F, 0.25F, 1.0F}, 16.0F};

Light light(const glm::vec4& position, float ambient, float diffuse, float specular) {
    Light result;
    result.position = position;
    result.ambient = glm::vec3(ambient);
    result.diffuse = glm::vec3(diffuse);
    result.specular = glm::vec3(specular);
    return result;
}

TEST(LightTerms, BothLightsOnKeepTheirOrderAndTheProductsAreFormed) {
    const std::array<Light, 2> lights = {light({0.0F, 3.0F, 4.0F, 0.0F}, 0.5F, 0.25F, 0.5F),
                                         light({1.0F, 2.0F, 3.0F, 1.0F}, 0.25F, 0.75F, 2.0F)};
    const LightTerms terms = lightTerms(lights, kMaterial);
    ASSERT_EQ(terms.count, 2);
    // At infinity: the unit direction (3-4-5 triangle). Positional: the position as given.
    EXPECT_EQ(terms.lights[0].position, glm::vec4(0.0F, 0.6F, 0.8F, 0.0F));
    EXPECT_EQ(terms.lights[1].position, glm::vec4(1.0F, 2.0F, 3.0F, 1.0F));
    EXPECT_EQ(terms.lights[0].diffuse, glm::vec3(0.25F));
    EXPECT_EQ(terms.lights[1].diffuse, glm::vec3(0.75F));
    EXPECT_EQ(terms.lights[0].specular, glm::vec3(0.25F, 0.125F, 0.5F));  // Il_s * Ks
    EXPECT_EQ(terms.lights[1].specular, glm::vec3(1.0F, 0.5F, 2.0F));
    // Il_a * Ka of both: 0.5 * Ka + 0.25 * Ka.
    EXPECT_EQ(terms.ambient, glm::vec3(0.375F, 0.1875F, 0.09375F));
    EXPECT_EQ(terms.shininess, 16.0F);
}

TEST(LightTerms, ALightThatIsOffIsLeftOutAndTheNextMovesUp) {
    std::array<Light, 2> lights = {light({0.0F, 0.0F, 1.0F, 0.0F}, 0.5F, 0.25F, 0.5F),
                                   light({1.0F, 2.0F, 3.0F, 1.0F}, 0.25F, 0.75F, 2.0F)};
    lights[0].enabled = false;
    const LightTerms terms = lightTerms(lights, kMaterial);
    ASSERT_EQ(terms.count, 1);
    EXPECT_EQ(terms.lights[0].position, glm::vec4(1.0F, 2.0F, 3.0F, 1.0F));
    EXPECT_EQ(terms.lights[0].diffuse, glm::vec3(0.75F));
    EXPECT_EQ(terms.ambient, glm::vec3(0.125F, 0.0625F, 0.03125F));  // light 1's only
}

TEST(LightTerms, NoLightOnLeavesNoTermAndNoAmbient) {
    std::array<Light, 2> lights = {light({0.0F, 0.0F, 1.0F, 0.0F}, 0.5F, 0.25F, 0.5F),
                                   light({1.0F, 2.0F, 3.0F, 1.0F}, 0.25F, 0.75F, 2.0F)};
    lights[0].enabled = false;
    lights[1].enabled = false;
    const LightTerms terms = lightTerms(lights, kMaterial);
    EXPECT_EQ(terms.count, 0);
    EXPECT_EQ(terms.ambient, glm::vec3(0.0F));
}

}  // namespace
}  // namespace igstudio
