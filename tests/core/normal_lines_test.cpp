#include "core/normal_lines.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/primitives.hpp"

namespace igstudio {
namespace {

// Two triangles of one quad in z = 0, and one without area.
Mesh tinyMesh() {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {3, 3, 0}};
    mesh.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 0, 1}};
    return mesh;
}

TEST(NormalLines, FaceLinesStartAtCentroidsAlongTheFaceNormal) {
    const NormalLines lines = faceNormalLines(tinyMesh());
    EXPECT_EQ(lines.stride, 1U);
    // The degenerate triangle has no normal and so no line.
    const std::vector<glm::vec3> origins = {{1, 1, 0}, {2, 2, 0}};
    const std::vector<glm::vec3> directions = {{0, 0, 1}, {0, 0, 1}};
    EXPECT_EQ(lines.origins, origins);
    EXPECT_EQ(lines.directions, directions);
}

TEST(NormalLines, CubeFaceLinesPointOutOfEachFace) {
    const Mesh cube = makeCube();
    const NormalLines lines = faceNormalLines(cube);
    ASSERT_EQ(lines.origins.size(), 12U);
    for (std::size_t i = 0; i < 12; ++i) {
        // The centroid lies on the face the normal leaves: its coordinate along the normal is 1.
        EXPECT_FLOAT_EQ(glm::dot(lines.origins[i], lines.directions[i]), 1.0F) << i;
    }
}

TEST(NormalLines, VertexLinesUseTheMeshsOwnNormals) {
    Mesh mesh = tinyMesh();
    mesh.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
    const NormalLines lines = vertexNormalLines(mesh);
    EXPECT_EQ(lines.stride, 1U);
    EXPECT_EQ(lines.origins, mesh.positions);
    EXPECT_EQ(lines.directions, mesh.normals);
}

TEST(NormalLines, VertexLinesComputeNormalsWhenTheMeshHasNone) {
    const NormalLines lines = vertexNormalLines(tinyMesh());
    ASSERT_EQ(lines.directions.size(), 4U);
    for (const glm::vec3& direction : lines.directions) {
        EXPECT_EQ(direction, glm::vec3(0, 0, 1));
    }
}

TEST(NormalLines, APointCloudHasVertexLinesOnlyWithItsOwnNormals) {
    Mesh cloud;
    cloud.positions = {{0, 0, 0}, {1, 2, 3}};
    EXPECT_TRUE(faceNormalLines(cloud).origins.empty());
    EXPECT_TRUE(vertexNormalLines(cloud).origins.empty());
    cloud.normals = {{0, 1, 0}, {1, 0, 0}};
    const NormalLines lines = vertexNormalLines(cloud);
    EXPECT_EQ(lines.origins, cloud.positions);
    EXPECT_EQ(lines.directions, cloud.normals);
}

TEST(NormalLines, StrideKeepsBigMeshesWithinTheLimit) {
    EXPECT_EQ(normalLineStride(0), 1U);
    EXPECT_EQ(normalLineStride(kMaxNormalLines), 1U);
    EXPECT_EQ(normalLineStride(kMaxNormalLines + 1), 2U);
    EXPECT_EQ(normalLineStride(2 * kMaxNormalLines), 2U);
    EXPECT_EQ(normalLineStride(2 * kMaxNormalLines + 1), 3U);
}

TEST(NormalLines, BigMeshesShowEveryKthTriangleAndVertex) {
    // A strip of 2 * kMaxNormalLines + 2 triangles over as many + 4 vertices: stride 3.
    Mesh mesh;
    const std::size_t columns = kMaxNormalLines + 2;
    for (std::size_t c = 0; c < columns; ++c) {
        mesh.positions.emplace_back(static_cast<float>(c), 0.0F, 0.0F);
        mesh.positions.emplace_back(static_cast<float>(c), 1.0F, 0.0F);
    }
    for (std::size_t c = 0; c + 1 < columns; ++c) {
        const auto v = static_cast<unsigned>(2 * c);
        mesh.triangles.emplace_back(v, v + 2, v + 1);
        mesh.triangles.emplace_back(v + 2, v + 3, v + 1);
    }
    const NormalLines faces = faceNormalLines(mesh);
    ASSERT_EQ(faces.stride, 3U);
    ASSERT_EQ(faces.origins.size(), (mesh.triangles.size() + 2) / 3);
    // Line 1 is triangle 3: the second triangle of the second column.
    EXPECT_EQ(faces.origins[1], (mesh.positions[4] + mesh.positions[5] + mesh.positions[3]) / 3.0F);
    const NormalLines vertices = vertexNormalLines(mesh);
    ASSERT_EQ(vertices.stride, 3U);
    EXPECT_EQ(vertices.origins[2], mesh.positions[6]);
}

}  // namespace
}  // namespace igstudio
