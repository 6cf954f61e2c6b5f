#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh.hpp"
#include "scene/crane/crane_dimensions.hpp"
#include "scene/dof.hpp"
#include "scene/draw_item.hpp"
#include "scene/primitive_meshes.hpp"
#include "scene/scene_graph.hpp"

namespace igstudio {

// A top-slewing tower crane (object 7): a concrete foundation, a lattice mast, and on top of it
// a slewing unit carrying the cab, the tower head, the jib with its trolley and hook, and the
// counter-jib with its counterweight. The ground is the plane y = kGroundY, the mast axis is the
// y axis, and every pose fits in [-1.5, 1.5]^3.
//
// Degrees of freedom (index 0..2 here; the keys and the graph call them DOF 1..3):
//   0 slewing:        rotation of everything above the mast about the vertical axis, degrees,
//                     [0, 360), wraps
//   1 trolley travel: distance of the trolley from the mast axis along the jib, [0.25, 1.40],
//                     so the trolley stays between the cab and the jib tip
//   2 hook height:    height of the hook's lowest point above the ground, [0.15, 1.96]: above
//                     the foundation slab, and at least a short cable below the trolley. The
//                     cable is a cylinder scaled to span exactly from the trolley to the hook.
class Crane {
  public:
    explicit Crane(const PrimitiveMeshes& meshes);

    static constexpr int kDofCount = 3;
    // Height of the ground (the bottom of the foundation) in model coordinates.
    static constexpr float kGroundY = crane_dimensions::kGroundY;

    // index is 0-based; out of range throws std::out_of_range.
    [[nodiscard]] Dof& dof(int index);
    [[nodiscard]] const Dof& dof(int index) const;
    [[nodiscard]] std::span<const Dof> dofs() const { return dofs_; }

    // One animation step: every DOF moves by its own speed for `seconds`.
    void advance(double seconds);
    // Every DOF back to its initial value and speed.
    void reset();

    void appendDrawItems(std::vector<DrawItem>& out,
                         const glm::mat4& parent = glm::mat4(1.0F)) const;
    // The frames of its transform nodes in the current pose (see appendNodeFrames).
    void appendNodeFrames(std::vector<NodeFrame>& out,
                          const glm::mat4& parent = glm::mat4(1.0F)) const;
    // A box that holds every pose (any slewing angle, trolley and hook anywhere in their
    // ranges): a camera that frames it never has to move while the crane animates.
    [[nodiscard]] Bounds envelope() const;

    [[nodiscard]] const SceneNode& root() const { return *root_; }
    // World matrix of the first node with that name (see the node names in toDot()).
    [[nodiscard]] std::optional<glm::mat4> worldMatrix(std::string_view nodeName) const;
    // The model graph as Graphviz DOT, made from the live graph and the current DOF values.
    [[nodiscard]] std::string toDot() const;

  private:
    std::shared_ptr<const SceneNode> root_;
    std::array<Dof, kDofCount> dofs_;
};

}  // namespace igstudio
