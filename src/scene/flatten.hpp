#pragma once

#include <vector>

#include "core/mesh.hpp"
#include "scene/draw_item.hpp"

namespace igstudio {

// One mesh holding every item in world space (its model matrix applied to positions and
// normals), triangles numbered item after item, as picking numbers them: what `export` writes.
// It keeps what the view shows: vertex normals (an item's own, or the mean ones lighting
// computes; none for a point cloud without them), vertex colours (an item's own, and a part
// coloured by design, the crane's, in its colour), texture coordinates when every item has
// them, and the material ranges of a single item.
[[nodiscard]] Mesh flattenItems(const std::vector<DrawItem>& items);

}  // namespace igstudio
