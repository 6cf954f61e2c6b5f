#include <gtest/gtest.h>

#include <memory>

#include "scene/crane/shown_crane.hpp"
#include "scene/shown_array.hpp"
#include "scene/shown_mesh.hpp"

namespace igstudio {
namespace {

// One triangle whose box is [-1, 1] x [0, 0] x [0, 0]: radius 1, so array neighbours are 3 apart.
std::shared_ptr<const Mesh> flatTriangle() {
    Mesh mesh;
    mesh.positions = {{-1.0F, 0.0F, 0.0F}, {1.0F, 0.0F, 0.0F}, {0.0F, 0.0F, 0.0F}};
    mesh.triangles = {{0, 1, 2}};
    return std::make_shared<const Mesh>(std::move(mesh));
}

glm::vec3 placeOf(const DrawItem& item) {
    return glm::vec3(item.model[3]);
}

TEST(ShownMesh, DrawsItsSeamVariantOnlyInTheTexturedStyles) {
    const auto plain = flatTriangle();
    const auto seams = flatTriangle();
    ShownMesh shown("triangle", plain);
    shown.setMeshes(plain, seams);
    EXPECT_EQ(shown.items(Showing{glm::mat4(1.0F), FillStyle::GouraudLit}).at(0).mesh, plain);
    EXPECT_EQ(shown.items(Showing{glm::mat4(1.0F), FillStyle::TextureUnlit}).at(0).mesh, seams);
    shown.setMeshes(plain);
    EXPECT_EQ(shown.items(Showing{glm::mat4(1.0F), FillStyle::TextureUnlit}).at(0).mesh, plain);
}

TEST(ShownArray, PlacesEveryCopyRowByRowFromTheTopLeft) {
    const ShownMesh one("triangle", flatTriangle());
    const ShownArray array(one, 3);
    const std::vector<DrawItem> items = array.items(Showing{});
    ASSERT_EQ(items.size(), 9U);
    for (std::uint32_t copy = 0; copy < 9; ++copy) {
        EXPECT_EQ(items[copy].pickObject, copy);
        EXPECT_EQ(items[copy].firstTriangle, 0U);
    }
    EXPECT_EQ(placeOf(items[0]), glm::vec3(-3.0F, 3.0F, 0.0F));
    EXPECT_EQ(placeOf(items[1]), glm::vec3(0.0F, 3.0F, 0.0F));
    EXPECT_EQ(placeOf(items[5]), glm::vec3(3.0F, 0.0F, 0.0F));
    EXPECT_EQ(placeOf(items[8]), glm::vec3(3.0F, -3.0F, 0.0F));
    const Bounds box = array.framingBounds(Showing{});
    EXPECT_EQ(box.min, glm::vec3(-4.0F, -3.0F, 0.0F));
    EXPECT_EQ(box.max, glm::vec3(4.0F, 3.0F, 0.0F));
    EXPECT_EQ(array.pickedCentre(Showing{}, 5), glm::vec3(3.0F, 0.0F, 0.0F));
}

TEST(ShownArray, OfOneIsTheObjectAsItIs) {
    const ShownMesh one("triangle", flatTriangle());
    const ShownArray array(one, 1);
    const std::vector<DrawItem> items = array.items(Showing{});
    ASSERT_EQ(items.size(), 1U);
    EXPECT_EQ(items[0].model, glm::mat4(1.0F));
    const Bounds box = array.framingBounds(Showing{});
    EXPECT_EQ(box.min, glm::vec3(-1.0F, 0.0F, 0.0F));
    EXPECT_EQ(box.max, glm::vec3(1.0F, 0.0F, 0.0F));
    EXPECT_FALSE(array.pickedCentre(Showing{}, 0).has_value());
    EXPECT_EQ(array.normalLength(Showing{}), one.normalLength(Showing{}));
}

TEST(ShownArray, NumbersEachCopysTrianglesPartAfterPart) {
    const ShownCrane crane;
    const ShownArray array(crane, 2);
    const std::vector<DrawItem> parts = crane.items(Showing{});
    const std::vector<DrawItem> items = array.items(Showing{});
    ASSERT_EQ(items.size(), 4 * parts.size());
    std::uint32_t expected = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        EXPECT_EQ(items[parts.size() + i].pickObject, 1U);
        EXPECT_EQ(items[parts.size() + i].firstTriangle, expected);
        expected += static_cast<std::uint32_t>(parts[i].mesh->triangleCount());
    }
    std::vector<NodeAxes> one;
    std::vector<NodeAxes> four;
    crane.appendNodeAxes(Showing{}, glm::mat4(1.0F), one);
    array.appendNodeAxes(Showing{}, glm::mat4(1.0F), four);
    EXPECT_GT(one.size(), 1U);
    EXPECT_EQ(four.size(), 4 * one.size());
}

TEST(ShownCrane, IsFramedTheSameInEveryPose) {
    ShownCrane crane;
    const Bounds before = crane.framingBounds(Showing{});
    const Bounds pose = boundsOfItems(crane.items(Showing{}));
    crane.crane().dof(0).setValue(200.0);
    crane.crane().dof(1).setValue(crane.crane().dof(1).max());
    const Bounds after = crane.framingBounds(Showing{});
    EXPECT_EQ(before.min, after.min);
    EXPECT_EQ(before.max, after.max);
    EXPECT_NE(boundsOfItems(crane.items(Showing{})).min, pose.min);
    // Its thin members get shorter normals than a mesh framed by the same box would.
    EXPECT_LT(crane.normalLength(Showing{}), 0.04F * framedDiagonal(before));
}

}  // namespace
}  // namespace igstudio
