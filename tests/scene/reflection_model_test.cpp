#include "scene/reflection_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace igstudio {
namespace reflection_model_test {

// Values that are exact in binary floating point, so sums can be compared exactly.
const Material kGrey{
    "grey", {0.25F, 0.25F, 0.25F}, {0.5F, 0.25F, 0.125F}, {0.125F, 0.25F, 0.5F}, 8.0F};

Light directional(const glm::vec3& towards, const glm::vec3& colour) {
    Light light;
    light.position = glm::vec4(towards, 0.0F);
    light.ambient = 0.5F * colour;
    light.diffuse = colour;
    light.specular = colour;
    return light;
}

Light off() {
    Light light;
    light.enabled = false;
    return light;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-6F) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(ReflectionModel, FacingTheLightWithTheEyeOnTheReflectedRaySumsAllThreeTerms) {
    const std::array<Light, 2> lights = {directional({0, 0, 1}, glm::vec3(1.0F)), off()};
    const glm::vec3 colour = shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, lights, {0, 0, 5});
    // Ia * Ka + Id * Kd * 1 + Is * Ks * 1^n.
    EXPECT_EQ(colour, 0.5F * kGrey.ambient + kGrey.diffuse + kGrey.specular);
}

TEST(ReflectionModel, ResultIsClampedToOnePerChannel) {
    const Material bright{
        "bright", {0.5F, 0.0F, 0.0F}, {0.75F, 0.5F, 0.0F}, {0.5F, 0.25F, 0.0F}, 1.0F};
    const std::array<Light, 2> lights = {directional({0, 0, 1}, glm::vec3(1.0F)), off()};
    const glm::vec3 colour = shade({0, 0, 0}, {0, 0, 1}, bright.diffuse, bright, lights, {0, 0, 5});
    // Red: 0.25 + 0.75 + 0.5 = 1.5 clamped to 1; green 0.75 stays; blue 0.
    EXPECT_EQ(colour, glm::vec3(1.0F, 0.75F, 0.0F));
}

TEST(ReflectionModel, DiffuseFollowsTheCosineOfTheAngleToTheLight) {
    // The light 60 degrees from the normal: cos(alpha) = 0.5. The eye far from the reflected
    // ray (which points away from it) so there is no highlight.
    const float angle = std::numbers::pi_v<float> / 3.0F;
    const glm::vec3 towards(std::sin(angle), 0.0F, std::cos(angle));
    const std::array<Light, 2> lights = {directional(towards, glm::vec3(1.0F)), off()};
    const glm::vec3 colour =
        shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, lights, {5, 0, 0.1F});
    const glm::vec3 reflected = glm::reflect(-towards, glm::vec3(0, 0, 1));
    const float cosBeta =
        std::max(glm::dot(reflected, glm::normalize(glm::vec3(5, 0, 0.1F))), 0.0F);
    EXPECT_EQ(cosBeta, 0.0F);
    expectNear(colour, 0.5F * kGrey.ambient + 0.5F * kGrey.diffuse);
}

TEST(ReflectionModel, SpecularFollowsTheCosineOfBetaToThePowerN) {
    // Light along the normal, so R = N; the eye 60 degrees off it: cos(beta) = 0.5, 0.5^8.
    const std::array<Light, 2> lights = {directional({0, 0, 1}, glm::vec3(1.0F)), off()};
    const float angle = std::numbers::pi_v<float> / 3.0F;
    const glm::vec3 eye(4.0F * std::sin(angle), 0.0F, 4.0F * std::cos(angle));
    const glm::vec3 colour = shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, lights, eye);
    expectNear(colour,
               0.5F * kGrey.ambient + kGrey.diffuse + std::pow(0.5F, 8.0F) * kGrey.specular);
}

TEST(ReflectionModel, ALightBehindTheSurfaceAddsOnlyItsAmbientTerm) {
    const std::array<Light, 2> lights = {directional({0, 0, -1}, glm::vec3(1.0F)), off()};
    const glm::vec3 colour = shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, lights, {0, 0, -5});
    EXPECT_EQ(colour, 0.5F * kGrey.ambient);
}

TEST(ReflectionModel, DisabledLightsAddNothingAndBothLightsAdd) {
    const Light white = directional({0, 0, 1}, glm::vec3(1.0F));
    Light magenta = directional({0, 0, 1}, glm::vec3(0.25F, 0.0F, 0.25F));
    EXPECT_EQ(shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {off(), off()}, {0, 0, 5}),
              glm::vec3(0.0F));
    const glm::vec3 one =
        shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {white, off()}, {0, 0, 5});
    const glm::vec3 other =
        shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {off(), magenta}, {0, 0, 5});
    const glm::vec3 both =
        shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {white, magenta}, {0, 0, 5});
    EXPECT_EQ(both, glm::min(one + other, glm::vec3(1.0F)));
    // The magenta light has no green: green comes from the white one only.
    EXPECT_EQ(other.y, 0.0F);
}

TEST(ReflectionModel, APositionalLightShinesFromWhereItIs) {
    Light lamp = directional({0, 0, 0}, glm::vec3(1.0F));
    lamp.position = glm::vec4(3.0F, 0.0F, 4.0F, 1.0F);  // 5 away from the origin
    // At the origin L = (0.6, 0, 0.8): cos(alpha) = 0.8. Eye on the reflected ray.
    const glm::vec3 eye(-6.0F, 0.0F, 8.0F);
    const glm::vec3 colour = shade({0, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {lamp, off()}, eye);
    expectNear(colour, 0.5F * kGrey.ambient + 0.8F * kGrey.diffuse + kGrey.specular);
    // Right under the lamp, at (3, 0, 0), the light falls along the normal.
    const glm::vec3 below =
        shade({3, 0, 0}, {0, 0, 1}, kGrey.diffuse, kGrey, {lamp, off()}, {3, 0, 5});
    expectNear(below, 0.5F * kGrey.ambient + kGrey.diffuse + kGrey.specular);
}

TEST(ReflectionModel, TheNormalNeedNotBeUnitLengthAndDiffuseIsTheGivenColour) {
    const std::array<Light, 2> lights = {directional({0, 0, 1}, glm::vec3(1.0F)), off()};
    const glm::vec3 white(1.0F);
    EXPECT_EQ(shade({0, 0, 0}, {0, 0, 7}, white, kGrey, lights, {0, 0, 5}),
              glm::min(0.5F * kGrey.ambient + white + kGrey.specular, glm::vec3(1.0F)));
}

TEST(ReflectionModel, SceneLightsAreWhiteAtInfinityAndMagentaNearby) {
    const Light white = whiteDirectionalLight();
    EXPECT_EQ(white.position.w, 0.0F);
    EXPECT_EQ(white.diffuse.x, white.diffuse.y);
    EXPECT_EQ(white.diffuse.y, white.diffuse.z);
    EXPECT_EQ(white.specular.x, white.specular.z);
    const Light magenta = magentaOrbitingLight({0, 0, 0}, 1.0F, 0.0F);
    EXPECT_EQ(magenta.position.w, 1.0F);
    EXPECT_GT(magenta.diffuse.x, 0.0F);
    EXPECT_EQ(magenta.diffuse.y, 0.0F);
    EXPECT_EQ(magenta.diffuse.x, magenta.diffuse.z);
    EXPECT_GT(magenta.specular.x, 0.0F);
    EXPECT_EQ(magenta.specular.y, 0.0F);
    EXPECT_EQ(magenta.specular.x, magenta.specular.z);
    // A quarter turn of the orbit moves it, at the same distance from the centre.
    const Light turned = magentaOrbitingLight({0, 0, 0}, 1.0F, std::numbers::pi_v<float> / 2.0F);
    EXPECT_NEAR(glm::length(glm::vec3(turned.position)), glm::length(glm::vec3(magenta.position)),
                1e-5F);
    EXPECT_GT(glm::distance(glm::vec3(turned.position), glm::vec3(magenta.position)), 1.0F);
}

TEST(ReflectionModel, ThreeDistinctNamedMaterials) {
    const auto& all = materials();
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_FALSE(all[i].name.empty());
        EXPECT_GT(all[i].shininess, 0.0F);
        for (std::size_t j = i + 1; j < all.size(); ++j) {
            EXPECT_NE(all[i].name, all[j].name);
            EXPECT_NE(all[i].diffuse, all[j].diffuse);
        }
    }
}

}  // namespace reflection_model_test
}  // namespace igstudio
