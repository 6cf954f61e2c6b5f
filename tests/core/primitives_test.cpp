#include "core/primitives.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <set>
#include <utility>

#include "core/topology.hpp"

namespace igstudio {
namespace {

glm::vec3 faceNormalOf(const Mesh& mesh, const glm::uvec3& t) {
    const glm::vec3 a = mesh.positions[t.y] - mesh.positions[t.x];
    const glm::vec3 b = mesh.positions[t.z] - mesh.positions[t.x];
    return glm::cross(a, b);
}

void expectClosedAndOutward(const Mesh& mesh) {
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    const glm::vec3 centre = computeBounds(mesh).center();
    std::set<std::pair<unsigned, unsigned>> directed;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 centroid =
            (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0F;
        EXPECT_GT(glm::dot(faceNormalOf(mesh, t), centroid - centre), 0.0F);
        EXPECT_TRUE(directed.insert({t.x, t.y}).second);
        EXPECT_TRUE(directed.insert({t.y, t.z}).second);
        EXPECT_TRUE(directed.insert({t.z, t.x}).second);
    }
    // Closed and consistently oriented: every directed edge has its opposite.
    for (const auto& [a, b] : directed) {
        EXPECT_TRUE(directed.contains({b, a})) << a << "->" << b;
    }
}

TEST(Primitives, TetrahedronHasFourSharedVerticesAndOutwardTriangles) {
    const Mesh mesh = makeTetrahedron();
    EXPECT_EQ(mesh.vertexCount(), 4U);
    EXPECT_EQ(mesh.triangleCount(), 4U);
    expectClosedAndOutward(mesh);
    EXPECT_EQ(computeBounds(mesh).center(), glm::vec3(0.0F));
}

TEST(Primitives, CubeHasEightVerticesAndTwelveOutwardTriangles) {
    const Mesh mesh = makeCube();
    EXPECT_EQ(mesh.vertexCount(), 8U);
    EXPECT_EQ(mesh.triangleCount(), 12U);
    expectClosedAndOutward(mesh);
    const Bounds bounds = computeBounds(mesh);
    EXPECT_EQ(bounds.min, glm::vec3(-1.0F));
    EXPECT_EQ(bounds.max, glm::vec3(1.0F));
    // Each triangle's normal is exactly one of the six axis directions.
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 n = glm::normalize(faceNormalOf(mesh, t));
        EXPECT_FLOAT_EQ(glm::abs(n.x) + glm::abs(n.y) + glm::abs(n.z), 1.0F);
    }
}

TEST(Topology, CubeHasEighteenUniqueEdges) {
    // 12 cube edges and 6 face diagonals.
    EXPECT_EQ(uniqueEdges(makeCube()).size(), 18U);
    EXPECT_EQ(uniqueEdges(makeTetrahedron()).size(), 6U);
}

TEST(Topology, CubeChessColouringDiffersAcrossEverySharedEdge) {
    const Mesh mesh = makeCube();
    const auto colour = chessColouring(mesh);
    ASSERT_EQ(colour.size(), mesh.triangleCount());
    for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
        for (std::size_t j = i + 1; j < mesh.triangleCount(); ++j) {
            int shared = 0;
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < 3; ++b) {
                    shared += mesh.triangles[i][a] == mesh.triangles[j][b] ? 1 : 0;
                }
            }
            if (shared == 2) {
                EXPECT_NE(colour[i], colour[j]) << "triangles " << i << " and " << j;
            }
        }
    }
}

TEST(Topology, ChessColouringUsesBothColoursOnATetrahedron) {
    const auto colour = chessColouring(makeTetrahedron());
    ASSERT_EQ(colour.size(), 4U);
    EXPECT_EQ(colour[0], 0);
    int ones = 0;
    for (auto c : colour) {
        ones += c;
    }
    EXPECT_GE(ones, 1);
    EXPECT_LE(ones, 3);
}

TEST(Bounds, EmptyMeshHasEmptyBoundsAndZeroRadius) {
    const Bounds bounds = computeBounds(Mesh{});
    EXPECT_TRUE(bounds.empty);
    EXPECT_EQ(bounds.radius(), 0.0F);
}

TEST(Mesh, InvalidIndexIsDescribed) {
    Mesh mesh = makeTetrahedron();
    mesh.triangles.push_back({0, 1, 9});
    EXPECT_NE(describeInvalidMesh(mesh).find("triangle 4"), std::string::npos);
}

}  // namespace
}  // namespace igstudio
