#include "scene/framing.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace igstudio {

namespace {

// Perspective enlarges what is nearer than the target and parallel does not, so one distance
// cannot give both the same fill: perspective aims at 86% and never passes 90% (the outline
// stays inside the view), parallel is kept at 76% or more where both can hold.
constexpr double kAimedFill = 0.86;
constexpr double kWidestFill = 0.9;
constexpr double kLeastParallelFill = 0.76;

double halfFovTangent() {
    return std::tan(glm::radians(static_cast<double>(Camera::kFovyDegrees)) * 0.5);
}

}  // namespace

FramingFit::FramingFit(const glm::dvec3& target, const ViewAxes& axes, double aspect)
    : target_(target), axes_(axes), aspect_(aspect > 0.0 && std::isfinite(aspect) ? aspect : 1.0) {}

void FramingFit::add(const glm::dvec3& point) {
    const glm::dvec3 offset = point - target_;
    const double x = glm::dot(offset, axes_.right);
    const double y = glm::dot(offset, axes_.up);
    const double towardsEye = glm::dot(offset, axes_.back);
    const double half = std::max(std::abs(x) / aspect_, std::abs(y));
    if (!std::isfinite(half) || !std::isfinite(towardsEye)) {
        return;
    }
    empty_ = false;
    halfExtent_ = std::max(halfExtent_, half);
    // In perspective a point `towardsEye` nearer than the target is at fill F exactly when the
    // eye is half / (F tan(fovy / 2)) in front of it.
    const double tangent = halfFovTangent();
    aimedPerspective_ = std::max(aimedPerspective_, towardsEye + half / (kAimedFill * tangent));
    widestPerspective_ = std::max(widestPerspective_, towardsEye + half / (kWidestFill * tangent));
}

double FramingFit::distance() const {
    if (empty_ || !(halfExtent_ > 0.0)) {
        return 0.0;
    }
    const double parallelLimit = halfExtent_ / (kLeastParallelFill * halfFovTangent());
    if (aimedPerspective_ <= parallelLimit) {
        return aimedPerspective_;
    }
    return std::max(parallelLimit, widestPerspective_);
}

}  // namespace igstudio
