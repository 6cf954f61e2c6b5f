#pragma once

#include <span>
#include <string>
#include <string_view>

#include "scene/dof.hpp"
#include "scene/scene_graph.hpp"

namespace igstudio {

// The model graph as Graphviz DOT text: one box per distinct node (a shared subtree is drawn
// once, with an edge from each parent), listing its transforms in order and its mesh; one
// ellipse per DOF ("DOF n", its kind, name, value and limits) with a dashed edge to every node
// whose transforms it drives, and the driven transforms themselves labelled "DOF n".
[[nodiscard]] std::string graphToDot(const SceneNode& root, std::span<const Dof> dofs,
                                     std::string_view graphName, std::string_view title);

}  // namespace igstudio
