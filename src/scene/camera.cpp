#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace igstudio {

namespace {

constexpr float kMinDistanceFraction = 0.02F;  // of the scene radius
constexpr float kMaxDistanceFactor = 200.0F;   // of the scene radius
// The bounding sphere spans about half the view height when framed.
constexpr float kFramedFraction = 0.5F;

float wrapDegrees(float degrees) {
    float wrapped = std::fmod(degrees, 360.0F);
    if (wrapped < 0.0F) {
        wrapped += 360.0F;
    }
    return wrapped;
}

}  // namespace

void Camera::orbit(float yawDegrees, float pitchDegrees) {
    yawDegrees_ = wrapDegrees(yawDegrees_ + yawDegrees);
    pitchDegrees_ = std::clamp(pitchDegrees_ + pitchDegrees, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void Camera::dolly(float factor) {
    if (!(factor > 0.0F) || !std::isfinite(factor)) {
        return;
    }
    distance_ = std::clamp(distance_ * factor, sceneRadius_ * kMinDistanceFraction,
                           sceneRadius_ * kMaxDistanceFactor);
}

void Camera::frame(const Bounds& bounds) {
    const float radius = bounds.empty ? 1.0F : std::max(bounds.radius(), 1e-6F);
    target_ = bounds.empty ? glm::vec3(0.0F) : bounds.center();
    sceneRadius_ = radius;
    const float halfFov = glm::radians(kFovyDegrees) * 0.5F;
    distance_ = radius / (kFramedFraction * std::tan(halfFov));
}

glm::vec3 Camera::eye() const {
    const float yaw = glm::radians(yawDegrees_);
    const float pitch = glm::radians(pitchDegrees_);
    const glm::vec3 direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                              std::cos(pitch) * std::cos(yaw));
    return target_ + distance_ * direction;
}

glm::mat4 Camera::viewMatrix() const {
    return glm::lookAt(eye(), target_, glm::vec3(0.0F, 1.0F, 0.0F));
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
    const float safeAspect = aspect > 0.0F && std::isfinite(aspect) ? aspect : 1.0F;
    // Depth range wide enough for the framed scene in front of and behind the target.
    const float depthReach = 3.0F * sceneRadius_;
    const float far = distance_ + depthReach;
    if (projection_ == Projection::Parallel) {
        const float halfHeight = distance_ * std::tan(glm::radians(kFovyDegrees) * 0.5F);
        const float halfWidth = halfHeight * safeAspect;
        return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, distance_ - depthReach,
                          far);
    }
    const float near = std::max(distance_ - depthReach, distance_ * 0.01F);
    return glm::perspective(glm::radians(kFovyDegrees), safeAspect, near, far);
}

}  // namespace igstudio
