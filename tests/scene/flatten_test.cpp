#include "scene/flatten.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "core/normals.hpp"
#include "core/primitives.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

TEST(Flatten, OneItemWithIdentityIsTheMeshItself) {
    Mesh cube = makeCube();
    ensureVertexNormals(cube);
    DrawItem item;
    item.mesh = std::make_shared<const Mesh>(cube);
    const Mesh flat = flattenItems({item});
    EXPECT_EQ(flat.positions, cube.positions);
    EXPECT_EQ(flat.triangles, cube.triangles);
    ASSERT_EQ(flat.normals.size(), cube.normals.size());
    for (std::size_t i = 0; i < cube.normals.size(); ++i) {
        // Renormalised after the (identity) normal matrix: equal to rounding.
        EXPECT_LT(glm::length(flat.normals[i] - cube.normals[i]), 1e-6F) << i;
    }
}

TEST(Flatten, ItemsAreTransformedAndNumberedOneAfterTheOther) {
    const auto cube = std::make_shared<const Mesh>(makeCube());
    DrawItem first;
    first.mesh = cube;
    DrawItem second;
    second.mesh = cube;
    second.model = glm::translate(glm::mat4(1.0F), glm::vec3(10.0F, 0.0F, 0.0F));
    const Mesh flat = flattenItems({first, second});
    ASSERT_EQ(flat.vertexCount(), 16U);
    ASSERT_EQ(flat.triangleCount(), 24U);
    EXPECT_EQ(flat.positions[8], cube->positions[0] + glm::vec3(10.0F, 0.0F, 0.0F));
    EXPECT_EQ(flat.triangles[12], cube->triangles[0] + glm::uvec3(8U));
}

TEST(Flatten, AMirroringTransformKeepsTrianglesFacingOutward) {
    DrawItem item;
    item.mesh = std::make_shared<const Mesh>(makeCube());
    item.model = glm::scale(glm::mat4(1.0F), glm::vec3(-1.0F, 1.0F, 1.0F));
    const Mesh flat = flattenItems({item});
    for (const glm::uvec3& t : flat.triangles) {
        const glm::vec3 centroid =
            (flat.positions[t.x] + flat.positions[t.y] + flat.positions[t.z]) / 3.0F;
        const glm::vec3 normal = glm::cross(flat.positions[t.y] - flat.positions[t.x],
                                            flat.positions[t.z] - flat.positions[t.x]);
        EXPECT_GT(glm::dot(normal, centroid), 0.0F);
    }
}

TEST(Flatten, TheCraneFlattensToEveryPartsTriangles) {
    Viewer viewer;
    viewer.pressKey("7");
    const Mesh flat = flattenItems(viewer.currentObjectItems());
    EXPECT_EQ(flat.triangleCount(), viewer.currentTriangleCount());
    EXPECT_EQ(describeInvalidMesh(flat), "");
}

// What export writes keeps what the view shows: a part coloured by design is its colour at
// every vertex, and a part without normals gets the mean ones lighting computes.
TEST(Flatten, APartColouredByDesignKeepsItsColourAndGetsTheNormalsLightingUses) {
    DrawItem plain;
    plain.mesh = std::make_shared<const Mesh>(makeCube());
    DrawItem painted = plain;
    painted.colour = glm::vec3(0.9F, 0.5F, 0.1F);
    painted.litInOwnColour = true;
    const Mesh flat = flattenItems({plain, painted});
    ASSERT_EQ(flat.colors.size(), 16U);
    EXPECT_EQ(flat.colors[0], glm::vec4(plain.colour, 1.0F));
    EXPECT_EQ(flat.colors[8], glm::vec4(0.9F, 0.5F, 0.1F, 1.0F));
    const std::vector<glm::vec3> mean = vertexNormals(makeCube());
    ASSERT_EQ(flat.normals.size(), 16U);
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_LT(glm::length(flat.normals[i] - mean[i % 8]), 1e-6F) << i;
    }
    // Without a part coloured by design, no colours: the style's colour is not the model's.
    EXPECT_TRUE(flattenItems({plain}).colors.empty());
}

}  // namespace
}  // namespace igstudio
