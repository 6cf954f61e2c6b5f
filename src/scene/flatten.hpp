#pragma once

#include <vector>

#include "core/mesh.hpp"
#include "scene/draw_item.hpp"

namespace igstudio {

// One mesh holding every item in world space (its model matrix applied to positions and
// normals), triangles numbered item after item, as picking numbers them.
[[nodiscard]] Mesh flattenItems(const std::vector<DrawItem>& items);

}  // namespace igstudio
