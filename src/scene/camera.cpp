#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

namespace igstudio {

namespace {

constexpr double kMinDistanceFraction = 0.02;  // of the scene radius
constexpr double kMaxDistanceFactor = 200.0;   // of the scene radius; also how far a pan goes
constexpr double kBoxMargin = 0.05;            // of the scene radius, between the eye and the box
constexpr double kFallbackFill = 0.8;          // of the view height, for the bounding sphere

double wrapDegrees(double degrees) {
    double wrapped = std::fmod(degrees, 360.0);
    if (wrapped < 0.0) {
        wrapped += 360.0;
    }
    return wrapped;
}

// Where the ray target + t * direction enters and leaves the box, if it meets it.
struct Span {
    double enter;
    double leave;
};

std::optional<Span> rayThroughBox(const glm::dvec3& origin, const glm::dvec3& direction,
                                  const Bounds& box) {
    double enter = -std::numeric_limits<double>::infinity();
    double leave = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        const double low = box.min[axis];
        const double high = box.max[axis];
        if (std::abs(direction[axis]) < 1e-12) {
            if (origin[axis] < low || origin[axis] > high) {
                return std::nullopt;
            }
            continue;
        }
        double a = (low - origin[axis]) / direction[axis];
        double b = (high - origin[axis]) / direction[axis];
        if (a > b) {
            std::swap(a, b);
        }
        enter = std::max(enter, a);
        leave = std::min(leave, b);
    }
    if (enter > leave) {
        return std::nullopt;
    }
    return Span{enter, leave};
}

// The length of `v`, without the overflow of squaring components over 1e154.
double lengthWithoutOverflow(const glm::dvec3& v) {
    const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(largest > 0.0) || !std::isfinite(largest)) {
        return largest;
    }
    return largest * glm::length(v / largest);
}

}  // namespace

double Camera::halfFovTangent() {
    return std::tan(glm::radians(static_cast<double>(kFovyDegrees)) * 0.5);
}

void Camera::orbit(double yawDegrees, double pitchDegrees) {
    // A turn too large to add (or not a number) leaves yaw where it is; pitch goes to its limit.
    if (std::isfinite(yawDegrees)) {
        yawDegrees_ = wrapDegrees(yawDegrees_ + wrapDegrees(yawDegrees));
    }
    if (!std::isnan(pitchDegrees)) {
        pitchDegrees_ =
            std::clamp(pitchDegrees_ + pitchDegrees, -static_cast<double>(kMaxPitchDegrees),
                       static_cast<double>(kMaxPitchDegrees));
    }
    placeEye();
}

void Camera::setAngles(double yawDegrees, double pitchDegrees) {
    yawDegrees_ = 0.0;
    pitchDegrees_ = 0.0;
    orbit(yawDegrees, pitchDegrees);
}

void Camera::setYaw(double yawDegrees) {
    if (std::isfinite(yawDegrees)) {
        yawDegrees_ = wrapDegrees(yawDegrees);
    }
    placeEye();
}

void Camera::dolly(double factor) {
    if (std::isnan(factor)) {
        return;
    }
    // From where the eye is, not from the chosen distance: each step moves the view. An
    // underflowed factor (0) means "as close as allowed"; an overflowed one "as far".
    chosenDistance_ =
        distanceWithinLimits(factor > 0.0 ? distance_ * factor : 0.0, inFrontOfBox(distance_));
    chosenInFront_ = inFrontOfBox(chosenDistance_);
    placeEye();
}

void Camera::pan(double dxPixels, double dyPixels, int viewHeight) {
    if (!std::isfinite(dxPixels) || !std::isfinite(dyPixels)) {
        return;
    }
    glide_.reset();
    const double largest = std::max(std::abs(dxPixels), std::abs(dyPixels));
    if (largest == 0.0) {
        return;
    }
    const double worldPerPixel = 2.0 * distance_ * halfFovTangent() / std::max(viewHeight, 1);
    const ViewAxes view = axes();
    // The scene follows the cursor, so the target moves the other way (screen y points down).
    // The drag is split into a direction of length 1 to sqrt(2) and its size, so that neither
    // overflows for any finite drag; a step too big for a double is as far as a pan goes.
    const glm::dvec3 direction = view.up * (dyPixels / largest) - view.right * (dxPixels / largest);
    const double limit = kMaxDistanceFactor * sceneRadius_;
    const double step = largest * worldPerPixel;
    glm::dvec3 offset = direction * (limit / glm::length(direction));
    if (std::isfinite(step)) {
        const glm::dvec3 moved = target_ - sceneCentre_ + direction * step;
        const double reach = lengthWithoutOverflow(moved);
        if (reach <= limit) {
            offset = moved;
        } else if (std::isfinite(reach)) {
            offset = moved * (limit / reach);
        }
    }
    target_ = sceneCentre_ + offset;
    placeEye();
}

std::optional<Camera::Blocked> Camera::blockedAlongView() const {
    if (!box_) {
        return std::nullopt;
    }
    const std::optional<Span> span = rayThroughBox(target_, axes().back, *box_);
    if (!span || span->leave <= 0.0) {
        return std::nullopt;
    }
    const double margin = kBoxMargin * sceneRadius_;
    return Blocked{span->enter - margin, span->leave + margin};
}

bool Camera::inFrontOfBox(double distance) const {
    const std::optional<Blocked> blocked = blockedAlongView();
    return blocked && blocked->before > kMinDistanceFraction * sceneRadius_ &&
           distance <= blocked->before;
}

double Camera::distanceWithinLimits(double chosen, bool inFront) const {
    const double closest = kMinDistanceFraction * sceneRadius_;
    const double farthest = kMaxDistanceFactor * sceneRadius_;
    double distance = std::clamp(chosen, closest, farthest);
    const std::optional<Blocked> blocked = blockedAlongView();
    if (blocked && distance > blocked->before && distance < blocked->after) {
        // In front of the box (between it and the target) only when the target lies outside
        // the box and the distance was chosen there.
        distance = inFront && blocked->before > closest ? blocked->before : blocked->after;
    }
    return distance;
}

void Camera::placeEye() {
    distance_ = distanceWithinLimits(chosenDistance_, chosenInFront_);
}

double Camera::closestDistance() const {
    const double closest = kMinDistanceFraction * sceneRadius_;
    const std::optional<Blocked> blocked = blockedAlongView();
    return blocked ? std::max(closest, blocked->after) : closest;
}

void Camera::setTarget(const glm::vec3& target) {
    glide_.reset();
    target_ = target;
    placeEye();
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
    } else {
        // Smoothstep: starts and stops without a jolt.
        const double t = glide_->elapsed / glide_->duration;
        const double eased = t * t * (3.0 - 2.0 * t);
        target_ = glide_->from + (glide_->to - glide_->from) * eased;
    }
    placeEye();
}

void Camera::frame(const Bounds& bounds, double distance, const std::optional<glm::dvec3>& target) {
    glide_.reset();
    box_.reset();
    double radius = 1.0;
    glm::dvec3 centre(0.0);
    if (!bounds.empty) {
        const glm::dvec3 low(bounds.min);
        const glm::dvec3 high(bounds.max);
        centre = 0.5 * (low + high);
        radius = 0.5 * glm::length(high - low);
        if (!(radius > 0.0) || !std::isfinite(radius)) {
            // A single point: give it a size from its distance to the origin.
            radius = std::max(glm::length(centre) * 1e-6, 1.0);
        } else {
            box_ = bounds;
        }
    }
    sceneCentre_ = centre;
    const bool finiteTarget =
        target && std::isfinite(target->x) && std::isfinite(target->y) && std::isfinite(target->z);
    target_ = finiteTarget ? *target : centre;
    sceneRadius_ = radius;
    chosenInFront_ = false;
    chosenDistance_ = distance > 0.0 && std::isfinite(distance)
                          ? distance
                          : radius / (kFallbackFill * halfFovTangent());
    placeEye();
}

ViewAxes Camera::axes() const {
    const double yaw = glm::radians(yawDegrees_);
    const double pitch = glm::radians(pitchDegrees_);
    const glm::dvec3 back(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                          std::cos(pitch) * std::cos(yaw));
    // As lookAt builds them, with world up (0, 1, 0).
    const glm::dvec3 right = glm::normalize(glm::cross(-back, glm::dvec3(0.0, 1.0, 0.0)));
    return {right, glm::cross(right, -back), back};
}

glm::vec3 Camera::eye() const {
    return glm::vec3(target_ + distance_ * axes().back);
}

glm::mat4 Camera::viewMatrix() const {
    return glm::mat4(
        glm::lookAt(target_ + distance_ * axes().back, target_, glm::dvec3(0.0, 1.0, 0.0)));
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
    const double safeAspect = aspect > 0.0F && std::isfinite(aspect) ? aspect : 1.0;
    // Depth range wide enough for the framed scene in front of and behind the target, wherever
    // a pan has moved the target.
    const double depthReach = 3.0 * sceneRadius_ + glm::length(target_ - sceneCentre_);
    const double far = distance_ + depthReach;
    if (projection_ == Projection::Parallel) {
        const double halfHeight = distance_ * halfFovTangent();
        const double halfWidth = halfHeight * safeAspect;
        return glm::mat4(glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight,
                                    distance_ - depthReach, far));
    }
    const double near = std::max(distance_ - depthReach, distance_ * 0.01);
    return glm::mat4(
        glm::perspective(glm::radians(static_cast<double>(kFovyDegrees)), safeAspect, near, far));
}

}  // namespace igstudio
