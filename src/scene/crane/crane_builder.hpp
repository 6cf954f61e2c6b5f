#pragma once

#include <memory>

#include "scene/primitive_meshes.hpp"
#include "scene/scene_graph.hpp"

namespace igstudio {

// The crane's model graph (see crane.hpp): built once, immutable, its transforms bound to the
// DOF indices in crane_dimensions.hpp. A missing cylinder, cone or sphere is replaced by the
// cube, and the graph names the mesh actually used.
[[nodiscard]] std::shared_ptr<const SceneNode> buildCraneGraph(const PrimitiveMeshes& meshes);

}  // namespace igstudio
