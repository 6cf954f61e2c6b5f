// The layout that gives every triangle a last vertex of its own (core/per_triangle_layout.hpp):
// exact on tiny meshes, and its invariants over the solids and a model.
#include "core/per_triangle_layout.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/primitives.hpp"
#include "core/solids.hpp"

namespace igstudio {
namespace per_triangle_layout_test {

// Every triangle's last corner is its own, its other corners are the mesh's, a copy copies the
// vertex it replaces, and the triangles keep their order and corners' order.
void expectLayoutOf(const Mesh& mesh) {
    const PerTriangleLayout layout = perTriangleLayout(mesh);
    const std::size_t own = mesh.positions.size();
    ASSERT_EQ(layout.triangles.size(), mesh.triangles.size());
    ASSERT_EQ(layout.vertexCount(), own + layout.copiedVertices.size());
    std::set<std::uint32_t> lastCorners;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 laid = layout.triangles[t];
        const glm::uvec3 original = mesh.triangles[t];
        EXPECT_EQ(laid.x, original.x);
        EXPECT_EQ(laid.y, original.y);
        EXPECT_EQ(layout.ownerTriangle[laid.z], t);
        EXPECT_TRUE(lastCorners.insert(laid.z).second) << "triangle " << t;
        const std::uint32_t source = laid.z < own ? laid.z : layout.copiedVertices[laid.z - own];
        EXPECT_EQ(source, original.z);
    }
    // A copy is made only for a last corner already taken: at most one per triangle beyond the
    // vertices, and none where every triangle's last corner differs.
    EXPECT_LE(layout.copiedVertices.size(), mesh.triangles.size());
}

TEST(PerTriangleLayout, ACubeCopiesOnlyTheLastCornersTwoTrianglesShare) {
    const Mesh cube = makeCube();
    const PerTriangleLayout layout = perTriangleLayout(cube);
    expectLayoutOf(cube);
    std::set<std::uint32_t> distinctLast;
    for (const glm::uvec3& triangle : cube.triangles) {
        distinctLast.insert(triangle.z);
    }
    EXPECT_EQ(layout.copiedVertices.size(), cube.triangles.size() - distinctLast.size());
}

TEST(PerTriangleLayout, OneTriangleIsItsOwnLayout) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}};
    const PerTriangleLayout layout = perTriangleLayout(mesh);
    EXPECT_TRUE(layout.copiedVertices.empty());
    EXPECT_EQ(layout.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(layout.ownerTriangle,
              (std::vector<std::uint32_t>{PerTriangleLayout::kNoTriangle,
                                          PerTriangleLayout::kNoTriangle, 0}));
}

TEST(PerTriangleLayout, TwoTrianglesEndingAtOneVertexCopyIt) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
    const PerTriangleLayout layout = perTriangleLayout(mesh);
    EXPECT_EQ(layout.copiedVertices, std::vector<std::uint32_t>{2});
    EXPECT_EQ(layout.triangles[1], glm::uvec3(1, 3, 4));
    EXPECT_EQ(withCopiedVertices(mesh.positions, layout).back(), mesh.positions[2]);
    const std::vector<int> owned = perOwnedVertex<int>(
        layout, [](std::uint32_t t) { return int(t) + 10; }, -1);
    EXPECT_EQ(owned, (std::vector<int>{-1, -1, 10, -1, 11}));
}

TEST(PerTriangleLayout, HoldsOnTheSolidsAndAPointCloud) {
    expectLayoutOf(makeTetrahedron());
    expectLayoutOf(makeSphere(32));
    expectLayoutOf(makeCylinder(16));
    expectLayoutOf(makeCone(16));
    Mesh cloud;
    cloud.positions = {{0, 0, 0}, {1, 2, 3}};
    const PerTriangleLayout layout = perTriangleLayout(cloud);
    EXPECT_TRUE(layout.triangles.empty());
    EXPECT_EQ(layout.vertexCount(), 2U);
}

}  // namespace per_triangle_layout_test
}  // namespace igstudio
