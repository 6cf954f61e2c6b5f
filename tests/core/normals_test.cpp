#include "core/normals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "core/ply/ply_reader.hpp"
#include "core/primitives.hpp"
#include "core/solids.hpp"

namespace igstudio {
namespace {

bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(FaceNormals, CubeFacesAreExactAxisDirections) {
    const Mesh cube = makeCube();
    const std::vector<glm::vec3> normals = faceNormals(cube);
    ASSERT_EQ(normals.size(), 12U);
    const std::vector<glm::vec3> expected = {{0, 0, -1}, {0, 0, -1}, {0, 0, 1}, {0, 0, 1},
                                             {0, -1, 0}, {0, -1, 0}, {0, 1, 0}, {0, 1, 0},
                                             {-1, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    EXPECT_EQ(normals, expected);
}

TEST(FaceNormals, FollowTheRightHandRuleWithUnitLength) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {3, 0, 0}, {0, 5, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 1}};
    const std::vector<glm::vec3> normals = faceNormals(mesh);
    EXPECT_EQ(normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(normals[1], glm::vec3(0, 0, -1));
}

TEST(FaceNormals, DegenerateTrianglesGiveZeroNeverNaN) {
    const float huge = std::numeric_limits<float>::max();
    Mesh mesh;
    mesh.positions = {{0, 0, 0},      {1, 1, 1},    {2, 2, 2},    {1e-30F, 0, 0},
                      {0, 1e-30F, 0}, {huge, 0, 0}, {0, huge, 0}, {-huge, -huge, 0}};
    mesh.triangles = {{0, 0, 0}, {0, 1, 2}, {0, 1, 1}, {0, 3, 4}, {0, 5, 6}, {7, 5, 6}};
    const std::vector<glm::vec3> normals = faceNormals(mesh);
    EXPECT_EQ(normals[0], glm::vec3(0.0F));
    EXPECT_EQ(normals[1], glm::vec3(0.0F));  // collinear
    EXPECT_EQ(normals[2], glm::vec3(0.0F));
    // A tiny but real triangle still has its direction (its cross product underflows).
    for (const glm::vec3& n : normals) {
        EXPECT_TRUE(isFinite(n));
        const float length = glm::length(n);
        EXPECT_TRUE(length == 0.0F || std::abs(length - 1.0F) < 1e-6F) << length;
    }
}

// Found by revolve_fuzz (tests/corpus/revolve/cross_product_beyond_float_range): edges of
// 6e29 made the float cross product inf - inf, and the normal NaN.
TEST(FaceNormals, HugeAndTinyTrianglesKeepTheirExactDirection) {
    const float huge = std::numeric_limits<float>::max();
    Mesh mesh;
    mesh.positions = {{-6e29F, -6e29F, 0},   {6e29F, -6e29F, 0},   {-6e29F, 6e29F, 0},
                      {-huge, -huge, -huge}, {huge, -huge, -huge}, {-huge, -huge, huge},
                      {1e-25F, 0, 0},        {0, 1e-25F, 0},       {0, 0, 1e-25F}};
    mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    const std::vector<glm::vec3> normals = faceNormals(mesh);
    EXPECT_EQ(normals[0], glm::vec3(0.0F, 0.0F, 1.0F));
    EXPECT_EQ(normals[1], glm::vec3(0.0F, -1.0F, 0.0F));
    const float third = 1.0F / std::sqrt(3.0F);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(normals[2][c], third, 1e-6F);
    }
}

TEST(VertexNormals, ACubeCornerIsTheNormalisedMeanOfItsFaces) {
    const Mesh cube = makeCube();
    const std::vector<glm::vec3> faces = faceNormals(cube);
    const std::vector<glm::vec3> normals = vertexNormals(cube, faces);
    ASSERT_EQ(normals.size(), 8U);
    // Corner 0 (-1,-1,-1) is in 6 triangles, two on each of its three faces: the mean points
    // along the diagonal.
    EXPECT_NEAR(glm::distance(normals[0], glm::normalize(glm::vec3(-1, -1, -1))), 0.0F, 1e-6F);
    EXPECT_NEAR(glm::distance(normals[7], glm::normalize(glm::vec3(1, 1, 1))), 0.0F, 1e-6F);
    // Corner 1 (1,-1,-1) is in one z = -1 triangle, one y = -1 and two x = +1: the seed's
    // plain mean of the four, so a face counts as often as it has triangles there.
    const glm::vec3 mean =
        (glm::vec3(0, 0, -1) + glm::vec3(0, -1, 0) + 2.0F * glm::vec3(1, 0, 0)) / 4.0F;
    EXPECT_NEAR(glm::distance(normals[1], glm::normalize(mean)), 0.0F, 1e-6F);
    for (const glm::vec3& n : normals) {
        EXPECT_NEAR(glm::length(n), 1.0F, 1e-6F);
    }
}

TEST(VertexNormals, IsolatedOrCancellingVerticesGetTheFallback) {
    Mesh mesh;
    // Two triangles back to back share all three vertices; vertex 3 is used by nothing and
    // vertex 4 only by a degenerate triangle.
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {2, 2, 2}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 1}, {4, 4, 4}};
    const std::vector<glm::vec3> normals = vertexNormals(mesh, faceNormals(mesh));
    ASSERT_EQ(normals.size(), 5U);
    for (const glm::vec3& n : normals) {
        EXPECT_EQ(n, kFallbackNormal);
    }
}

TEST(VertexNormals, SphereVertexNormalsApproachTheExactOnes) {
    const Mesh sphere = makeSphere(64, 32);
    const std::vector<glm::vec3> computed = vertexNormals(sphere, faceNormals(sphere));
    for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
        EXPECT_GT(glm::dot(computed[i], sphere.normals[i]), 0.999F) << i;
    }
}

TEST(EnsureVertexNormals, KeepsGoodNormalsAndRepairsOnlyBadOnes) {
    Mesh cube = makeCube();
    ensureVertexNormals(cube);
    ASSERT_EQ(cube.normals.size(), 8U);
    EXPECT_NEAR(glm::distance(cube.normals[0], glm::normalize(glm::vec3(-1))), 0.0F, 1e-6F);

    Mesh fromFile = makeCube();
    const glm::vec3 odd{0.0F, 1.0F, 0.0F};
    fromFile.normals.assign(8, odd);
    fromFile.normals[3] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    fromFile.normals[5] = glm::vec3(0.0F);
    ensureVertexNormals(fromFile);
    EXPECT_EQ(fromFile.normals[0], odd);
    EXPECT_EQ(fromFile.normals[3], cube.normals[3]);
    EXPECT_EQ(fromFile.normals[5], cube.normals[5]);

    Mesh wrongCount = makeCube();
    wrongCount.normals.assign(3, odd);
    ensureVertexNormals(wrongCount);
    EXPECT_EQ(wrongCount.normals, cube.normals);
}

TEST(VertexNormals, WithoutTheFaceNormalArrayTheyAreTheSame) {
    Mesh beethoven = readPly(IGSTUDIO_DATA_MODELS "/meshes/beethoven.ply").mesh;
    beethoven.triangles.emplace_back(0, 0, 1);  // a degenerate triangle adds nothing
    for (const Mesh& mesh : {beethoven, makeCube(), makeCone(7), Mesh{}}) {
        EXPECT_EQ(vertexNormals(mesh), vertexNormals(mesh, faceNormals(mesh)));
    }
}

TEST(FaceNormals, WrittenIntoASpanTheyAreTheSame) {
    const Mesh cone = makeCone(9);
    std::vector<glm::vec3> out(cone.triangleCount() + 1, glm::vec3(7.0F));
    writeFaceNormals(cone, std::span(out).first(cone.triangleCount()));
    const std::vector<glm::vec3> expected = faceNormals(cone);
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), out.begin()));
    EXPECT_EQ(out.back(), glm::vec3(7.0F));  // nothing written past the span
    std::vector<glm::vec3> shorter(2);
    writeFaceNormals(cone, shorter);
    EXPECT_EQ(shorter[1], expected[1]);
}

TEST(VertexNormals, ABigMeshDoneOnTwoThreadsIsTheMeanOfItsFaces) {
    // Over the size at which the triangles are split between two threads; a sphere's vertex
    // normals at the seam and poles gather triangles from both halves.
    const Mesh sphere = makeSphere(800, 400);
    ASSERT_GT(sphere.triangleCount(), 500'000U);
    const std::vector<glm::vec3> faces = faceNormals(sphere);
    std::vector<glm::dvec3> sums(sphere.vertexCount(), glm::dvec3(0.0));
    for (std::size_t i = 0; i < sphere.triangleCount(); ++i) {
        for (int corner = 0; corner < 3; ++corner) {
            sums[sphere.triangles[i][corner]] += glm::dvec3(faces[i]);
        }
    }
    const std::vector<glm::vec3> normals = vertexNormals(sphere);
    ASSERT_EQ(normals.size(), sphere.vertexCount());
    for (std::size_t v = 0; v < normals.size(); ++v) {
        const glm::vec3 expected(glm::normalize(sums[v]));
        ASSERT_LT(glm::length(normals[v] - expected), 1e-5F) << "vertex " << v;
    }
    EXPECT_EQ(vertexNormals(sphere, faces).size(), normals.size());
}

}  // namespace
}  // namespace igstudio
