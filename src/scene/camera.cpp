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
constexpr float kMaxFramedFraction = 0.9F;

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

void Camera::setTarget(const glm::vec3& target) {
    glide_.reset();
    target_ = target;
}

void Camera::glideTargetTo(const glm::vec3& goal, double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        setTarget(goal);
        return;
    }
    glide_ = Glide{target_, goal, seconds, 0.0};
}

void Camera::advance(double seconds) {
    if (!glide_ || !(seconds > 0.0) || !std::isfinite(seconds)) {
        return;
    }
    glide_->elapsed += seconds;
    if (glide_->elapsed >= glide_->duration) {
        target_ = glide_->to;
        glide_.reset();
        return;
    }
    // Smoothstep: starts and stops without a jolt.
    const auto t = static_cast<float>(glide_->elapsed / glide_->duration);
    const float eased = t * t * (3.0F - 2.0F * t);
    target_ = glide_->from + (glide_->to - glide_->from) * eased;
}

void Camera::frame(const Bounds& bounds, float fraction) {
    glide_.reset();
    const float radius = bounds.empty ? 1.0F : std::max(bounds.radius(), 1e-6F);
    target_ = bounds.empty ? glm::vec3(0.0F) : bounds.center();
    sceneRadius_ = radius;
    const float halfFov = glm::radians(kFovyDegrees) * 0.5F;
    const float filled = std::isfinite(fraction) ? std::clamp(fraction, 0.01F, kMaxFramedFraction)
                                                 : kMaxFramedFraction;
    distance_ = radius / (filled * std::tan(halfFov));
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
