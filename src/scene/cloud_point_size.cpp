#include "scene/cloud_point_size.hpp"

#include <algorithm>
#include <cmath>
#include <glm/vec4.hpp>

namespace igstudio {

namespace {

constexpr float kOverlap = 1.5F;

}  // namespace

float cloudPointSize(const Bounds& bounds, const glm::mat4& modelViewProjection, int width,
                     int height, std::size_t pointCount) {
    if (bounds.empty || pointCount == 0 || width <= 0 || height <= 0) {
        return kMinCloudPointSize;
    }
    // The screen rectangle of the box's corners, clamped to the view; corners behind the eye
    // are left out (the camera is then inside the cloud, which covers the whole view).
    float low[2] = {1.0F, 1.0F};
    float high[2] = {-1.0F, -1.0F};
    bool anyInFront = false;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 p((corner & 1) != 0 ? bounds.max.x : bounds.min.x,
                          (corner & 2) != 0 ? bounds.max.y : bounds.min.y,
                          (corner & 4) != 0 ? bounds.max.z : bounds.min.z, 1.0F);
        const glm::vec4 clip = modelViewProjection * p;
        if (clip.w <= 0.0F) {
            low[0] = low[1] = -1.0F;
            high[0] = high[1] = 1.0F;
            continue;
        }
        anyInFront = true;
        for (int axis = 0; axis < 2; ++axis) {
            const float ndc = std::clamp(clip[axis] / clip.w, -1.0F, 1.0F);
            low[axis] = std::min(low[axis], ndc);
            high[axis] = std::max(high[axis], ndc);
        }
    }
    if (!anyInFront) {
        return kMinCloudPointSize;
    }
    const float covered = std::max(high[0] - low[0], 0.0F) * 0.5F * static_cast<float>(width) *
                          std::max(high[1] - low[1], 0.0F) * 0.5F * static_cast<float>(height);
    const float spacing = std::sqrt(covered / static_cast<float>(pointCount));
    return std::clamp(kOverlap * spacing, kMinCloudPointSize, kMaxCloudPointSize);
}

}  // namespace igstudio
