#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh.hpp"
#include "scene/dof.hpp"
#include "scene/draw_item.hpp"
#include "scene/matrix_stack.hpp"

namespace igstudio {

enum class TransformKind { translate, rotate, scale };

// One geometric transformation of a node. A fixed one uses `vector` (the offset, the rotation
// axis or the scale factors) and `angleDegrees`. One bound to a DOF adds the DOF's value:
//   translate: offset = vector + perUnit * value
//   scale:     factors = vector + perUnit * value
//   rotate:    angle = angleDegrees + value (degrees) about the axis `vector`
struct Transform {
    TransformKind kind = TransformKind::translate;
    glm::vec3 vector{0.0F};
    float angleDegrees = 0.0F;
    std::optional<std::size_t> dof;  // 0-based index of the driving DOF
    glm::vec3 perUnit{0.0F};

    [[nodiscard]] static Transform translate(glm::vec3 offset);
    [[nodiscard]] static Transform rotate(float degrees, glm::vec3 axis);
    [[nodiscard]] static Transform scale(glm::vec3 factors);
    [[nodiscard]] static Transform translateBy(std::size_t dof, glm::vec3 perUnit,
                                               glm::vec3 offset = glm::vec3(0.0F));
    [[nodiscard]] static Transform rotateBy(std::size_t dof, glm::vec3 axis,
                                            float offsetDegrees = 0.0F);
    [[nodiscard]] static Transform scaleBy(std::size_t dof, glm::vec3 perUnit, glm::vec3 factors);

    // The matrix for the current DOF values; a DOF index past the end counts as value 0.
    [[nodiscard]] glm::mat4 matrix(std::span<const Dof> dofs) const;
};

// A mesh drawn in the node's frame, named after the primitive it instances.
struct Geometry {
    std::shared_ptr<const Mesh> mesh;
    std::string meshName;
    glm::vec3 colour{0.55F, 0.62F, 0.78F};
};

// A node of the model graph. Its transforms apply, in list order (the first is the outermost,
// as with successive glTranslate/glRotate/glScale calls), to its own geometry and to all its
// children. A child may be shared by several parents: the subtree is then instanced once per
// path, and the graph is a DAG whose shared parts are described only once.
struct SceneNode {
    std::string name;
    std::vector<Transform> transforms;
    std::optional<Geometry> geometry;
    std::vector<std::shared_ptr<const SceneNode>> children;

    [[nodiscard]] glm::mat4 localMatrix(std::span<const Dof> dofs) const;
};

// Appends one DrawItem per geometry instance, in depth-first order.
void appendDrawItems(const SceneNode& root, std::span<const Dof> dofs, const glm::mat4& parent,
                     std::vector<DrawItem>& out);

// The frame a transform node sets up for its geometry and children (the frames view).
struct NodeFrame {
    glm::mat4 world{1.0F};
    std::optional<std::size_t> dof;  // the first DOF driving one of its transforms
};

// One NodeFrame per instance of every transform node, depth first: a node with transforms and
// children, or with a transform driven by a DOF. Leaves that only place their geometry, and
// groups without transforms (their frame is their parent's), have none.
void appendNodeFrames(const SceneNode& root, std::span<const Dof> dofs, const glm::mat4& parent,
                      std::vector<NodeFrame>& out);

// The world matrix of the first node named `name` met depth-first (the frame its geometry and
// children are drawn in), or nothing when there is no such node.
[[nodiscard]] std::optional<glm::mat4> findWorldMatrix(const SceneNode& root,
                                                       std::span<const Dof> dofs,
                                                       std::string_view name,
                                                       const glm::mat4& parent = glm::mat4(1.0F));

// Number of nodes on the longest path from the root to a leaf (a lone root has depth 1).
[[nodiscard]] std::size_t graphDepth(const SceneNode& root);

// Distinct nodes, shared ones counted once, in depth-first order of first visit.
[[nodiscard]] std::vector<const SceneNode*> distinctNodes(const SceneNode& root);

}  // namespace igstudio
