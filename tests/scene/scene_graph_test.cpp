#include "scene/scene_graph.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "core/markup_escape.hpp"
#include "core/primitives.hpp"
#include "scene/graph_export.hpp"
#include "scene/shown_object.hpp"

namespace igstudio {
namespace scene_graph_test {

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, float tolerance = 1e-5F) {
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            EXPECT_NEAR(actual[column][row], expected[column][row], tolerance)
                << "column " << column << " row " << row;
        }
    }
}

glm::vec3 apply(const glm::mat4& matrix, glm::vec3 point) {
    return glm::vec3(matrix * glm::vec4(point, 1.0F));
}

std::vector<Dof> twoDofs(double first, double second) {
    std::vector<Dof> dofs{Dof({.name = "angle",
                               .kind = DofKind::rotation,
                               .atLimit = DofLimit::wrap,
                               .min = 0.0,
                               .max = 360.0}),
                          Dof({.name = "length",
                               .kind = DofKind::translation,
                               .atLimit = DofLimit::pingPong,
                               .min = 0.0,
                               .max = 10.0})};
    dofs[0].setValue(first);
    dofs[1].setValue(second);
    return dofs;
}

std::shared_ptr<SceneNode> makeNode(std::string name, std::vector<Transform> transforms) {
    auto node = std::make_shared<SceneNode>();
    node->name = std::move(name);
    node->transforms = std::move(transforms);
    return node;
}

TEST(Transform, FixedTransformsMatchGlm) {
    const glm::mat4 identity(1.0F);
    expectMatrixNear(Transform::translate({1, 2, 3}).matrix({}),
                     glm::translate(identity, {1, 2, 3}));
    expectMatrixNear(Transform::rotate(90.0F, {0, 1, 0}).matrix({}),
                     glm::rotate(identity, glm::radians(90.0F), {0, 1, 0}));
    expectMatrixNear(Transform::scale({2, 3, 4}).matrix({}), glm::scale(identity, {2, 3, 4}));
}

TEST(Transform, BoundTransformsAddTheDofValue) {
    const std::vector<Dof> dofs = twoDofs(90.0, 2.0);
    EXPECT_NEAR(apply(Transform::rotateBy(0, {0, 0, 1}).matrix(dofs), {1, 0, 0}).y, 1.0F, 1e-6F);
    EXPECT_NEAR(apply(Transform::rotateBy(0, {0, 0, 1}, 90.0F).matrix(dofs), {1, 0, 0}).x, -1.0F,
                1e-6F);
    const glm::vec3 moved =
        apply(Transform::translateBy(1, {0, 0.5F, 0}, {1, 0, 0}).matrix(dofs), {0, 0, 0});
    EXPECT_NEAR(moved.x, 1.0F, 1e-6F);
    EXPECT_NEAR(moved.y, 1.0F, 1e-6F);
    const glm::vec3 scaled =
        apply(Transform::scaleBy(1, {0, -0.25F, 0}, {1, 1, 1}).matrix(dofs), {1, 1, 1});
    EXPECT_NEAR(scaled.y, 0.5F, 1e-6F);
    EXPECT_NEAR(scaled.x, 1.0F, 1e-6F);
}

TEST(Transform, AMissingDofCountsAsZeroAndAZeroAxisAsNoRotation) {
    expectMatrixNear(Transform::translateBy(5, {1, 1, 1}, {0, 0, 0}).matrix({}), glm::mat4(1.0F));
    expectMatrixNear(Transform::rotate(45.0F, {0, 0, 0}).matrix({}), glm::mat4(1.0F));
}

TEST(SceneNode, TransformsApplyInListOrderFirstOutermost) {
    const auto node =
        makeNode("n", {Transform::translate({1, 0, 0}), Transform::rotate(90.0F, {0, 0, 1})});
    // The rotation acts on the point first, then the translation.
    const glm::vec3 p = apply(node->localMatrix({}), {1, 0, 0});
    EXPECT_NEAR(p.x, 1.0F, 1e-6F);
    EXPECT_NEAR(p.y, 1.0F, 1e-6F);
}

TEST(MatrixStack, PushCopiesTheTopAndPopRestoresIt) {
    MatrixStack stack;
    const glm::mat4 t = glm::translate(glm::mat4(1.0F), {1, 2, 3});
    stack.multiply(t);
    stack.push();
    EXPECT_EQ(stack.depth(), 2U);
    stack.multiply(glm::scale(glm::mat4(1.0F), {2, 2, 2}));
    EXPECT_NE(stack.top(), t);
    stack.pop();
    EXPECT_EQ(stack.top(), t);
    stack.pop();
    EXPECT_EQ(stack.top(), glm::mat4(1.0F));
    EXPECT_EQ(stack.depth(), 1U);
}

struct SharedGraph {
    std::shared_ptr<const Mesh> mesh = std::make_shared<const Mesh>(makeCube());
    std::shared_ptr<SceneNode> root;
    std::shared_ptr<SceneNode> leaf;
};

// root -> arm (rotates by DOF 1) -> {left, right} -> the same leaf
SharedGraph makeSharedGraph() {
    SharedGraph graph;
    graph.leaf = makeNode("leaf", {Transform::scale({0.5F, 0.5F, 0.5F})});
    graph.leaf->geometry = Geometry{graph.mesh, "cube", {1, 0, 0}};
    auto left = makeNode("left", {Transform::translate({-1, 0, 0})});
    auto right = makeNode("right", {Transform::translateBy(1, {1, 0, 0}, {1, 0, 0})});
    left->children.push_back(graph.leaf);
    right->children.push_back(graph.leaf);
    auto arm = makeNode("arm", {Transform::rotateBy(0, {0, 1, 0})});
    arm->children = {left, right};
    graph.root = makeNode("root", {Transform::translate({0, 5, 0})});
    graph.root->children.push_back(arm);
    return graph;
}

TEST(SceneGraph, ASharedSubtreeIsDrawnOncePerPathWithOneMesh) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(0.0, 1.0);
    std::vector<DrawItem> items;
    appendDrawItems(*graph.root, dofs, glm::mat4(1.0F), items);
    ASSERT_EQ(items.size(), 2U);
    EXPECT_EQ(items[0].mesh, graph.mesh);
    EXPECT_EQ(items[1].mesh, graph.mesh);
    EXPECT_EQ(items[0].colour, glm::vec3(1, 0, 0));
    const glm::vec3 leftCentre = apply(items[0].model, {0, 0, 0});
    const glm::vec3 rightCentre = apply(items[1].model, {0, 0, 0});
    EXPECT_NEAR(leftCentre.x, -1.0F, 1e-6F);
    EXPECT_NEAR(leftCentre.y, 5.0F, 1e-6F);
    EXPECT_NEAR(rightCentre.x, 2.0F, 1e-6F);
}

TEST(SceneGraph, DrawItemsFollowTheParentAndTheDofs) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(90.0, 0.0);
    std::vector<DrawItem> items;
    appendDrawItems(*graph.root, dofs, glm::translate(glm::mat4(1.0F), {0, 0, 10}), items);
    ASSERT_EQ(items.size(), 2U);
    // Rotating +90 degrees about y takes +x to -z.
    const glm::vec3 right = apply(items[1].model, {0, 0, 0});
    EXPECT_NEAR(right.x, 0.0F, 1e-5F);
    EXPECT_NEAR(right.y, 5.0F, 1e-5F);
    EXPECT_NEAR(right.z, 9.0F, 1e-5F);
}

TEST(SceneGraph, WorldMatrixOfANamedNode) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(90.0, 3.0);
    const std::optional<glm::mat4> right = findWorldMatrix(*graph.root, dofs, "right");
    ASSERT_TRUE(right.has_value());
    glm::mat4 expected = glm::translate(glm::mat4(1.0F), {0, 5, 0});
    expected = glm::rotate(expected, glm::radians(90.0F), {0, 1, 0});
    expected = glm::translate(expected, {4, 0, 0});
    expectMatrixNear(*right, expected);
    EXPECT_FALSE(findWorldMatrix(*graph.root, dofs, "nowhere").has_value());
}

TEST(SceneGraph, DepthAndDistinctNodes) {
    const SharedGraph graph = makeSharedGraph();
    EXPECT_EQ(graphDepth(*graph.root), 4U);
    const std::vector<const SceneNode*> nodes = distinctNodes(*graph.root);
    ASSERT_EQ(nodes.size(), 5U);
    EXPECT_EQ(nodes.front(), graph.root.get());
    EXPECT_EQ(graphDepth(*graph.leaf), 1U);
}

TEST(SceneGraph, BoundsOfDrawItems) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(0.0, 0.0);
    std::vector<DrawItem> items;
    appendDrawItems(*graph.root, dofs, glm::mat4(1.0F), items);
    const Bounds bounds = boundsOfItems(items);
    EXPECT_FALSE(bounds.empty);
    EXPECT_NEAR(bounds.min.x, -1.5F, 1e-6F);
    EXPECT_NEAR(bounds.max.x, 1.5F, 1e-6F);
    EXPECT_NEAR(bounds.min.y, 4.5F, 1e-6F);
    EXPECT_NEAR(bounds.max.z, 0.5F, 1e-6F);
    EXPECT_TRUE(boundsOfItems(std::vector<DrawItem>{}).empty);
}

TEST(GraphExport, DescribesNodesTransformsSharingAndDofs) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(30.0, 2.0);
    const std::string dot = graphToDot(*graph.root, dofs, "test", "A <test> & graph");
    EXPECT_EQ(dot.rfind("digraph \"test\" {", 0), 0U);
    for (const char* name : {"root", "arm", "left", "right", "leaf"}) {
        EXPECT_NE(dot.find(std::string("<b>") + name + "</b>"), std::string::npos) << name;
    }
    EXPECT_NE(dot.find("A &lt;test&gt; &amp; graph"), std::string::npos);
    EXPECT_NE(dot.find("DOF 1 rotation"), std::string::npos);
    EXPECT_NE(dot.find("DOF 2 translation"), std::string::npos);
    EXPECT_NE(dot.find("rotate 0° + DOF 1 about (0, 1, 0)"), std::string::npos);
    EXPECT_NE(dot.find("translate (1, 0, 0) + (1, 0, 0) · DOF 2"), std::string::npos);
    EXPECT_NE(dot.find("mesh: cube"), std::string::npos);
    // The shared leaf is one DOT node with an edge from each parent: n2 left, n3 leaf, n4 right.
    EXPECT_NE(dot.find("n2 -> n3;"), std::string::npos);
    EXPECT_NE(dot.find("n4 -> n3;"), std::string::npos);
    EXPECT_NE(dot.find("dof0 -> n1"), std::string::npos);
    EXPECT_NE(dot.find("dof1 -> n4"), std::string::npos);
    EXPECT_EQ(dot.back(), '\n');
}

TEST(GraphExport, EscapesHtmlSpecialCharacters) {
    EXPECT_EQ(escapeMarkup("a<b>&\"c\"'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;");
}

}  // namespace scene_graph_test
}  // namespace igstudio

namespace igstudio {
namespace scene_graph_test {

// The frames view's nodes: every transform node once per path, leaves and bare groups never.
TEST(SceneGraph, NodeFramesAreTheTransformNodesOncePerPath) {
    const SharedGraph graph = makeSharedGraph();
    const std::vector<Dof> dofs = twoDofs(0.0, 1.0);
    std::vector<NodeFrame> frames;
    appendNodeFrames(*graph.root, dofs, glm::mat4(1.0F), frames);
    // root, arm, left, right; the shared leaf only places its cube, in both paths.
    ASSERT_EQ(frames.size(), 4U);
    expectMatrixNear(frames[0].world, glm::translate(glm::mat4(1.0F), {0, 5, 0}));
    EXPECT_FALSE(frames[0].dof.has_value());
    expectMatrixNear(frames[1].world, glm::translate(glm::mat4(1.0F), {0, 5, 0}));
    EXPECT_EQ(frames[1].dof, std::optional<std::size_t>(0));
    expectMatrixNear(frames[2].world, glm::translate(glm::mat4(1.0F), {-1, 5, 0}));
    EXPECT_FALSE(frames[2].dof.has_value());
    // DOF 2 moves `right` by 1 from its offset 1.
    expectMatrixNear(frames[3].world, glm::translate(glm::mat4(1.0F), {2, 5, 0}));
    EXPECT_EQ(frames[3].dof, std::optional<std::size_t>(1));
}

TEST(SceneGraph, NodeFramesFollowTheDofsAndSkipBareGroups) {
    SharedGraph graph = makeSharedGraph();
    // A group without transforms between root and arm has its parent's frame: none of its own.
    auto bare = makeNode("bare", {});
    bare->children = graph.root->children;
    graph.root->children = {bare};
    // A leaf driven by a DOF (as the crane's cable) has one.
    auto driven = makeNode("driven", {Transform::scaleBy(1, {0, 1, 0}, {1, 1, 1})});
    driven->geometry = Geometry{graph.mesh, "cube", {0, 1, 0}};
    bare->children.push_back(driven);
    const std::vector<Dof> dofs = twoDofs(90.0, 0.0);
    std::vector<NodeFrame> frames;
    appendNodeFrames(*graph.root, dofs, glm::translate(glm::mat4(1.0F), {0, 0, 10}), frames);
    ASSERT_EQ(frames.size(), 5U);
    // Rotating +90 degrees about y takes `left`'s -x to +z.
    EXPECT_NEAR(frames[2].world[3].x, 0.0F, 1e-5F);
    EXPECT_NEAR(frames[2].world[3].y, 5.0F, 1e-5F);
    EXPECT_NEAR(frames[2].world[3].z, 11.0F, 1e-5F);
    EXPECT_EQ(frames[4].dof, std::optional<std::size_t>(1));
    expectMatrixNear(frames[4].world, glm::translate(glm::mat4(1.0F), {0, 5, 10}));
}

}  // namespace scene_graph_test
}  // namespace igstudio
