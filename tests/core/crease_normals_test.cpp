// Normals split at a crease angle: exact normals and counts on tiny meshes, and the topology
// (edges, closedness, chess colours) unchanged by the split.
#include "core/crease_normals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "core/normals.hpp"
#include "core/topology.hpp"

namespace igstudio {
namespace {

// A unit cube of 8 shared vertices and 12 outward triangles, as a welded STL gives it.
Mesh weldedCube() {
    Mesh mesh;
    for (int i = 0; i < 8; ++i) {
        mesh.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.triangles.emplace_back(q[0], q[1], q[2]);
        mesh.triangles.emplace_back(q[0], q[2], q[3]);
    }
    return mesh;
}

TEST(CreaseNormals, ACubeSplitsIntoItsFacesEachWithItsOwnNormal) {
    Mesh cube = weldedCube();
    ASSERT_TRUE(isClosedAndConsistentlyOriented(cube));
    const std::vector<std::uint8_t> colours = chessColouring(cube);
    const std::size_t edges = uniqueEdges(cube).size();
    const std::vector<glm::uvec3> before = cube.triangles;

    splitAtCreases(cube, 30.0F);
    EXPECT_TRUE(describeInvalidMesh(cube).empty()) << describeInvalidMesh(cube);
    EXPECT_EQ(cube.positions.size(), 24U);  // each corner on three faces
    ASSERT_EQ(cube.normals.size(), 24U);
    const std::vector<glm::vec3> faces = faceNormals(cube);
    for (std::size_t t = 0; t < cube.triangles.size(); ++t) {
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = cube.triangles[t][c];
            EXPECT_EQ(cube.normals[v], faces[t]) << "triangle " << t << " corner " << c;
            EXPECT_EQ(cube.positions[v], cube.positions[cube.topologyVertex[v]]);
            EXPECT_EQ(cube.topologyVertex[v], before[t][c]);
        }
    }
    // The topology is the welded cube's.
    EXPECT_TRUE(isClosedAndConsistentlyOriented(cube));
    EXPECT_EQ(uniqueEdges(cube).size(), edges);
    EXPECT_EQ(chessColouring(cube), colours);
}

TEST(CreaseNormals, AtZeroOrAboveEveryAngleTheNormalsAreTheSeedsMean) {
    Mesh untouched = weldedCube();
    splitAtCreases(untouched, 0.0F);
    EXPECT_EQ(untouched.positions.size(), 8U);
    EXPECT_FALSE(untouched.hasNormals());
    EXPECT_TRUE(untouched.topologyVertex.empty());

    Mesh smooth = weldedCube();
    splitAtCreases(smooth, 180.0F);
    EXPECT_EQ(smooth.positions.size(), 8U);
    EXPECT_TRUE(smooth.topologyVertex.empty());
    const std::vector<glm::vec3> mean = vertexNormals(weldedCube());
    ASSERT_EQ(smooth.normals.size(), mean.size());
    for (std::size_t v = 0; v < mean.size(); ++v) {
        EXPECT_LT(glm::length(smooth.normals[v] - mean[v]), 1e-6F) << v;
    }
}

// A fan that turns 10 degrees from triangle to triangle, 90 in all: one smooth group at 30
// degrees (groups grow across the fan), split everywhere at 5.
TEST(CreaseNormals, GroupsGrowAcrossEdgesWhoseFacesTurnByLessThanTheAngle) {
    Mesh fan;
    fan.positions.emplace_back(0, 0, 0);
    constexpr int kSteps = 9;
    for (int i = 0; i <= kSteps; ++i) {
        const float angle = static_cast<float>(i) * 10.0F * std::numbers::pi_v<float> / 180.0F;
        fan.positions.emplace_back(1.0F, std::cos(angle), std::sin(angle));
    }
    for (std::uint32_t i = 1; i <= kSteps; ++i) {
        fan.triangles.emplace_back(0, i, i + 1);
    }
    Mesh smooth = fan;
    splitAtCreases(smooth, 30.0F);
    EXPECT_EQ(smooth.positions.size(), fan.positions.size());
    Mesh sharp = fan;
    splitAtCreases(sharp, 5.0F);
    // The apex and the 8 inner rim vertices are split into one copy per triangle.
    EXPECT_EQ(sharp.positions.size(), fan.positions.size() + (kSteps - 1) + (kSteps - 1));
    for (std::size_t t = 0; t < sharp.triangles.size(); ++t) {
        EXPECT_LT(glm::length(sharp.normals[sharp.triangles[t].x] - faceNormal(sharp, t)), 1e-6F);
    }
}

// Colours and texture coordinates go with each copy; triangles stay in their order.
TEST(CreaseNormals, CopiesKeepTheVertexAttributes) {
    Mesh cube = weldedCube();
    for (std::size_t v = 0; v < 8; ++v) {
        cube.colors.emplace_back(static_cast<float>(v) / 8.0F, 0.0F, 1.0F, 1.0F);
        cube.texcoords.emplace_back(static_cast<float>(v), 0.5F);
    }
    splitAtCreases(cube, 45.0F);
    ASSERT_EQ(cube.colors.size(), 24U);
    ASSERT_EQ(cube.texcoords.size(), 24U);
    for (std::size_t v = 0; v < 24; ++v) {
        const std::uint32_t source = cube.topologyVertex[v];
        EXPECT_EQ(cube.colors[v], cube.colors[source]);
        EXPECT_EQ(cube.texcoords[v], cube.texcoords[source]);
    }
}

}  // namespace
}  // namespace igstudio
