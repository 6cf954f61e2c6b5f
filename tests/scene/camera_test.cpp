#include "scene/camera.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace igstudio {
namespace {

// Where the view matrix puts the target: straight ahead at the camera's distance.
void expectAimedAtTarget(const Camera& camera) {
    const glm::vec4 seen = camera.viewMatrix() * glm::vec4(camera.target(), 1.0F);
    EXPECT_NEAR(seen.x, 0.0F, 1e-4F);
    EXPECT_NEAR(seen.y, 0.0F, 1e-4F);
    EXPECT_NEAR(seen.z, -camera.distance(), 1e-4F * camera.distance());
}

TEST(Camera, OrbitKeepsAimingAtTheTargetFromTheSameDistance) {
    Camera camera;
    camera.setTarget(glm::vec3(2.0F, -1.0F, 0.5F));
    const float distance = camera.distance();
    for (int step = 0; step < 200; ++step) {
        camera.orbit(7.3F, step % 2 == 0 ? 11.0F : -4.0F);
        expectAimedAtTarget(camera);
        EXPECT_NEAR(glm::length(camera.eye() - camera.target()), distance, 1e-4F * distance);
    }
    EXPECT_LE(camera.pitchDegrees(), Camera::kMaxPitchDegrees);
}

TEST(Camera, DollyNeverReachesTheTarget) {
    Camera camera;
    for (int step = 0; step < 500; ++step) {
        camera.dolly(0.5F);
    }
    EXPECT_GT(camera.distance(), 0.0F);
    EXPECT_GT(glm::length(camera.eye() - camera.target()), 0.0F);
    expectAimedAtTarget(camera);
    camera.dolly(0.0F);
    camera.dolly(-2.0F);
    EXPECT_GT(camera.distance(), 0.0F);
}

TEST(Camera, ParallelHalfHeightMatchesPerspectiveAtTheTarget) {
    Camera camera;
    camera.frame(Bounds{glm::vec3(-1.0F), glm::vec3(1.0F), false});
    camera.dolly(0.7F);
    const glm::vec3 up(0.0F, 1.0F, 0.0F);
    // A point one unit above the target, in the plane through the target facing the camera.
    const glm::vec3 side = glm::normalize(glm::cross(camera.eye() - camera.target(), up));
    const glm::vec3 above =
        camera.target() + glm::normalize(glm::cross(side, camera.eye() - camera.target()));
    const auto ndcY = [&](const Camera& c) {
        const glm::vec4 clip = c.projectionMatrix(1.5F) * c.viewMatrix() * glm::vec4(above, 1.0F);
        return clip.y / clip.w;
    };
    const float perspective = ndcY(camera);
    camera.setProjection(Projection::Parallel);
    EXPECT_NEAR(ndcY(camera), perspective, 1e-5F);
    EXPECT_NEAR(1.0F / camera.projectionMatrix(1.0F)[1][1],
                camera.distance() * std::tan(glm::radians(Camera::kFovyDegrees) / 2.0F), 1e-5F);
}

TEST(Camera, GlideMovesTheTargetSmoothlyAndArrives) {
    Camera camera;
    const glm::vec3 goal(3.0F, -6.0F, 0.0F);
    const float distance = camera.distance();
    const float yaw = camera.yawDegrees();
    camera.glideTargetTo(goal, 0.5);
    EXPECT_TRUE(camera.gliding());
    EXPECT_EQ(camera.target(), glm::vec3(0.0F));
    float previous = glm::length(goal);
    for (int step = 0; step < 4; ++step) {
        camera.advance(0.1);
        const float left = glm::length(goal - camera.target());
        EXPECT_LT(left, previous);
        EXPECT_GT(left, 0.0F);
        previous = left;
        expectAimedAtTarget(camera);
    }
    // Halfway in time is halfway in space (smoothstep is symmetric).
    Camera half;
    half.glideTargetTo(goal, 0.5);
    half.advance(0.25);
    EXPECT_NEAR(glm::length(half.target() - goal * 0.5F), 0.0F, 1e-5F);
    camera.advance(0.1);
    EXPECT_FALSE(camera.gliding());
    EXPECT_EQ(camera.target(), goal);
    EXPECT_EQ(camera.distance(), distance);
    EXPECT_EQ(camera.yawDegrees(), yaw);
}

TEST(Camera, FramingOrJumpingEndsAGlide) {
    Camera camera;
    camera.glideTargetTo(glm::vec3(5.0F), 1.0);
    camera.frame(Bounds{glm::vec3(-1.0F), glm::vec3(1.0F), false});
    EXPECT_FALSE(camera.gliding());
    camera.advance(2.0);
    EXPECT_EQ(camera.target(), glm::vec3(0.0F));
    camera.glideTargetTo(glm::vec3(5.0F), 1.0);
    camera.setTarget(glm::vec3(1.0F));
    camera.advance(2.0);
    EXPECT_EQ(camera.target(), glm::vec3(1.0F));
    // No duration (or a bad one) jumps at once.
    camera.glideTargetTo(glm::vec3(2.0F), 0.0);
    EXPECT_EQ(camera.target(), glm::vec3(2.0F));
    EXPECT_FALSE(camera.gliding());
}

}  // namespace
}  // namespace igstudio
