#include "scene/scene_graph.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <unordered_set>

namespace igstudio {
namespace {

float dofValue(std::span<const Dof> dofs, std::optional<std::size_t> index) {
    if (!index || *index >= dofs.size()) {
        return 0.0F;
    }
    return static_cast<float>(dofs[*index].value());
}

void appendItems(const SceneNode& node, std::span<const Dof> dofs, MatrixStack& stack,
                 std::vector<DrawItem>& out) {
    stack.push();
    for (const Transform& transform : node.transforms) {
        stack.multiply(transform.matrix(dofs));
    }
    if (node.geometry && node.geometry->mesh) {
        DrawItem item;
        item.mesh = node.geometry->mesh;
        item.model = stack.top();
        item.colour = node.geometry->colour;
        out.push_back(std::move(item));
    }
    for (const auto& child : node.children) {
        if (child) {
            appendItems(*child, dofs, stack, out);
        }
    }
    stack.pop();
}

bool findMatrix(const SceneNode& node, std::span<const Dof> dofs, std::string_view name,
                MatrixStack& stack, glm::mat4& found) {
    stack.push();
    stack.multiply(node.localMatrix(dofs));
    bool hit = node.name == name;
    if (hit) {
        found = stack.top();
    }
    for (const auto& child : node.children) {
        if (hit) {
            break;
        }
        hit = child && findMatrix(*child, dofs, name, stack, found);
    }
    stack.pop();
    return hit;
}

void appendFrames(const SceneNode& node, std::span<const Dof> dofs, MatrixStack& stack,
                  std::vector<NodeFrame>& out) {
    stack.push();
    stack.multiply(node.localMatrix(dofs));
    const auto driven = std::find_if(node.transforms.begin(), node.transforms.end(),
                                     [](const Transform& t) { return t.dof.has_value(); });
    const bool hasChildren = std::any_of(node.children.begin(), node.children.end(),
                                         [](const auto& child) { return child != nullptr; });
    if (driven != node.transforms.end() || (hasChildren && !node.transforms.empty())) {
        out.push_back(NodeFrame{stack.top(), driven != node.transforms.end()
                                                 ? driven->dof
                                                 : std::optional<std::size_t>{}});
    }
    for (const auto& child : node.children) {
        if (child) {
            appendFrames(*child, dofs, stack, out);
        }
    }
    stack.pop();
}

void collectDistinct(const SceneNode& node, std::unordered_set<const SceneNode*>& seen,
                     std::vector<const SceneNode*>& out) {
    if (!seen.insert(&node).second) {
        return;
    }
    out.push_back(&node);
    for (const auto& child : node.children) {
        if (child) {
            collectDistinct(*child, seen, out);
        }
    }
}

}  // namespace

Transform Transform::translate(glm::vec3 offset) {
    Transform t;
    t.kind = TransformKind::translate;
    t.vector = offset;
    return t;
}

Transform Transform::rotate(float degrees, glm::vec3 axis) {
    Transform t;
    t.kind = TransformKind::rotate;
    t.vector = axis;
    t.angleDegrees = degrees;
    return t;
}

Transform Transform::scale(glm::vec3 factors) {
    Transform t;
    t.kind = TransformKind::scale;
    t.vector = factors;
    return t;
}

Transform Transform::translateBy(std::size_t dof, glm::vec3 perUnit, glm::vec3 offset) {
    Transform t = translate(offset);
    t.dof = dof;
    t.perUnit = perUnit;
    return t;
}

Transform Transform::rotateBy(std::size_t dof, glm::vec3 axis, float offsetDegrees) {
    Transform t = rotate(offsetDegrees, axis);
    t.dof = dof;
    return t;
}

Transform Transform::scaleBy(std::size_t dof, glm::vec3 perUnit, glm::vec3 factors) {
    Transform t = scale(factors);
    t.dof = dof;
    t.perUnit = perUnit;
    return t;
}

glm::mat4 Transform::matrix(std::span<const Dof> dofs) const {
    const float value = dofValue(dofs, dof);
    const glm::mat4 identity(1.0F);
    switch (kind) {
        case TransformKind::translate:
            return glm::translate(identity, vector + perUnit * value);
        case TransformKind::rotate:
            // A zero axis would make glm divide by zero: no rotation is the honest answer.
            if (vector == glm::vec3(0.0F)) {
                return identity;
            }
            return glm::rotate(identity, glm::radians(angleDegrees + value), vector);
        case TransformKind::scale:
            return glm::scale(identity, vector + perUnit * value);
    }
    return identity;
}

glm::mat4 SceneNode::localMatrix(std::span<const Dof> dofs) const {
    glm::mat4 result(1.0F);
    for (const Transform& transform : transforms) {
        result = result * transform.matrix(dofs);
    }
    return result;
}

void appendDrawItems(const SceneNode& root, std::span<const Dof> dofs, const glm::mat4& parent,
                     std::vector<DrawItem>& out) {
    MatrixStack stack(parent);
    appendItems(root, dofs, stack, out);
}

void appendNodeFrames(const SceneNode& root, std::span<const Dof> dofs, const glm::mat4& parent,
                      std::vector<NodeFrame>& out) {
    MatrixStack stack(parent);
    appendFrames(root, dofs, stack, out);
}

std::optional<glm::mat4> findWorldMatrix(const SceneNode& root, std::span<const Dof> dofs,
                                         std::string_view name, const glm::mat4& parent) {
    MatrixStack stack(parent);
    glm::mat4 found(1.0F);
    if (findMatrix(root, dofs, name, stack, found)) {
        return found;
    }
    return std::nullopt;
}

std::size_t graphDepth(const SceneNode& root) {
    std::size_t deepestChild = 0;
    for (const auto& child : root.children) {
        if (child) {
            deepestChild = std::max(deepestChild, graphDepth(*child));
        }
    }
    return 1 + deepestChild;
}

std::vector<const SceneNode*> distinctNodes(const SceneNode& root) {
    std::unordered_set<const SceneNode*> seen;
    std::vector<const SceneNode*> out;
    collectDistinct(root, seen, out);
    return out;
}

}  // namespace igstudio
