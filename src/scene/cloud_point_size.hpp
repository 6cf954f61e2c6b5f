#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>

#include "core/mesh.hpp"

namespace igstudio {

// The point size, in pixels, that makes a point cloud read as a surface rather than as dust:
// about the spacing its points would have if spread evenly over the part of a width x height
// view its box covers (projected with `modelViewProjection`), 1.5x that so that neighbours
// touch, within [kMinCloudPointSize, kMaxCloudPointSize]. Zooming in grows the points with the
// cloud; a denser cloud gets smaller points.
inline constexpr float kMinCloudPointSize = 2.0F;
inline constexpr float kMaxCloudPointSize = 16.0F;

[[nodiscard]] float cloudPointSize(const Bounds& bounds, const glm::mat4& modelViewProjection,
                                   int width, int height, std::size_t pointCount);

}  // namespace igstudio
