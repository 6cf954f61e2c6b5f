#include "core/solids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>

#include "solid_checks.hpp"

namespace igstudio {
namespace solids_test {

using testing::enclosedVolume;
using testing::expectWatertightSolid;

void expectInCube(const Mesh& mesh) {
    const Bounds bounds = computeBounds(mesh);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(bounds.min[c], -1.0F - 1e-6F);
        EXPECT_LE(bounds.max[c], 1.0F + 1e-6F);
    }
    EXPECT_FLOAT_EQ(bounds.min.y, -1.0F);
    EXPECT_FLOAT_EQ(bounds.max.y, 1.0F);
}

void expectUnitNormals(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const glm::vec3& n : mesh.normals) {
        EXPECT_NEAR(glm::length(n), 1.0F, 1e-5F);
    }
}

// The area of a regular polygon of unit circumradius.
double polygonArea(int sides) {
    return 0.5 * sides * std::sin(2.0 * std::numbers::pi / sides);
}

TEST(Solids, ConeHasACentreARingAndAnApex) {
    for (int sides : {3, 4, 32}) {
        const Mesh cone = makeCone(sides);
        EXPECT_EQ(cone.vertexCount(), static_cast<std::size_t>(sides + 2));
        EXPECT_EQ(cone.triangleCount(), static_cast<std::size_t>(2 * sides));
        EXPECT_EQ(cone.positions.front(), glm::vec3(0, -1, 0));
        EXPECT_EQ(cone.positions.back(), glm::vec3(0, 1, 0));
        EXPECT_EQ(cone.positions[1], glm::vec3(1, -1, 0));
        EXPECT_NEAR(enclosedVolume(cone), polygonArea(sides) * 2.0 / 3.0, 1e-5);
        expectInCube(cone);
        expectUnitNormals(cone);
        expectWatertightSolid(cone, "cone " + std::to_string(sides));
    }
    EXPECT_EQ(makeCone().vertexCount(), 34U);
}

TEST(Solids, CylinderIsTwoRingsAndTwoCapCentres) {
    for (int sides : {3, 5, 32}) {
        const Mesh cylinder = makeCylinder(sides);
        EXPECT_EQ(cylinder.vertexCount(), static_cast<std::size_t>(2 * sides + 2));
        EXPECT_EQ(cylinder.triangleCount(), static_cast<std::size_t>(4 * sides));
        EXPECT_NEAR(enclosedVolume(cylinder), polygonArea(sides) * 2.0, 1e-5);
        expectInCube(cylinder);
        expectUnitNormals(cylinder);
        expectWatertightSolid(cylinder, "cylinder " + std::to_string(sides));
    }
    // Cap centres face straight along the axis: all their faces are the cap's.
    const Mesh cylinder = makeCylinder(8);
    EXPECT_NEAR(glm::distance(cylinder.normals.back(), glm::vec3(0, 1, 0)), 0.0F, 1e-6F);
}

TEST(Solids, SphereNormalsAreItsNormalisedPositions) {
    const Mesh tiny = makeSphere(3, 3);
    ASSERT_EQ(tiny.vertexCount(), 8U);  // 2 rings of 3 and 2 poles
    EXPECT_EQ(tiny.triangleCount(), 12U);
    EXPECT_EQ(tiny.positions.front(), glm::vec3(0, -1, 0));
    EXPECT_EQ(tiny.positions.back(), glm::vec3(0, 1, 0));
    EXPECT_NEAR(tiny.positions[1].x, std::sqrt(3.0F) / 2.0F, 1e-6F);
    EXPECT_NEAR(tiny.positions[1].y, -0.5F, 1e-6F);
    for (const Mesh& sphere : {tiny, makeSphere(), makeSphere(500, 3), makeSphere(7, 2)}) {
        expectWatertightSolid(sphere, "sphere");
        expectInCube(sphere);
        ASSERT_EQ(sphere.normals.size(), sphere.positions.size());
        for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
            EXPECT_NEAR(glm::length(sphere.positions[i]), 1.0F, 1e-6F);
            EXPECT_EQ(sphere.normals[i], glm::normalize(sphere.positions[i]));
        }
    }
    EXPECT_EQ(makeSphere().vertexCount(), 32U * 15U + 2U);
}

TEST(Solids, TooFewSidesOrRingsAreRaisedToTheMinimum) {
    EXPECT_EQ(makeCone(1).vertexCount(), 5U);
    EXPECT_EQ(makeSphere(0, 0).vertexCount(), 5U);  // 3 sides, 2 bands: the equator only
}

TEST(Solids, TexturedCylinderHasASeamExactNormalsAndPlanarCaps) {
    const int sides = 4;
    const Mesh mesh = makeTexturedCylinder(sides);
    ASSERT_EQ(mesh.vertexCount(), static_cast<std::size_t>(4 * sides + 6));
    EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(4 * sides));
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    expectInCube(mesh);
    EXPECT_NEAR(enclosedVolume(mesh), polygonArea(sides) * 2.0, 1e-5);
    // Bottom disc: centre 0, ring 1..5; sides 6..10 (y = -1) and 11..15 (y = +1); top disc.
    EXPECT_EQ(mesh.texcoords[0], glm::vec2(0.5F, 0.5F));
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, -1, 0));
    EXPECT_EQ(mesh.texcoords[1], glm::vec2(1.0F, 0.5F));
    EXPECT_EQ(mesh.normals.back(), glm::vec3(0, 1, 0));
    for (unsigned first : {6U, 11U}) {
        const float v = first == 6U ? 0.0F : 1.0F;  // v = 0 at the bottom (y = -1)
        for (unsigned j = 0; j <= sides; ++j) {
            const glm::vec3& p = mesh.positions[first + j];
            EXPECT_FLOAT_EQ(mesh.texcoords[first + j].x, static_cast<float>(j) / sides);
            EXPECT_EQ(mesh.texcoords[first + j].y, v);
            EXPECT_NEAR(glm::distance(mesh.normals[first + j], glm::vec3(p.x, 0, p.z)), 0.0F,
                        1e-6F);
        }
        EXPECT_EQ(mesh.positions[first], mesh.positions[first + sides]);
    }
    // Seen from above, the top disc's image is upright: +x right (u up), -z up (v up).
    const std::size_t topRing = 16;
    EXPECT_EQ(mesh.positions[topRing], glm::vec3(1, 1, 0));
    EXPECT_EQ(mesh.texcoords[topRing], glm::vec2(1.0F, 0.5F));
    EXPECT_NEAR(mesh.positions[topRing + 1].z, -1.0F, 1e-6F);
    EXPECT_NEAR(mesh.texcoords[topRing + 1].y, 1.0F, 1e-6F);
}

TEST(Solids, TexturedSphereHasPerWedgePolesAndExactNormals) {
    const int sides = 3;
    const int rings = 3;
    const Mesh mesh = makeTexturedSphere(sides, rings);
    // Poles of one vertex per wedge, rings of sides + 1.
    ASSERT_EQ(mesh.vertexCount(), static_cast<std::size_t>(2 * sides + (rings - 1) * (sides + 1)));
    EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(2 * sides * (rings - 1)));
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    EXPECT_GT(enclosedVolume(mesh), 0.0);
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        EXPECT_EQ(mesh.normals[i], glm::normalize(mesh.positions[i]));
        EXPECT_GE(mesh.texcoords[i].x, 0.0F);
        EXPECT_LE(mesh.texcoords[i].x, 1.0F);
        // v follows the latitude: 0 at the south pole, 1 at the north pole.
        EXPECT_NEAR(mesh.texcoords[i].y,
                    0.5F + std::asin(mesh.positions[i].y) / std::numbers::pi_v<float>, 1e-6F);
    }
    for (int j = 0; j < sides; ++j) {
        EXPECT_EQ(mesh.positions[static_cast<std::size_t>(j)], glm::vec3(0, -1, 0));
        EXPECT_FLOAT_EQ(mesh.texcoords[static_cast<std::size_t>(j)].x, (j + 0.5F) / sides);
    }
    const std::size_t ring = 2 * sides - sides;  // the first ring follows the south pole
    EXPECT_EQ(mesh.positions[ring], mesh.positions[ring + sides]);
    EXPECT_EQ(mesh.texcoords[ring].x, 0.0F);
    EXPECT_EQ(mesh.texcoords[ring + sides].x, 1.0F);
}

TEST(Solids, ChessBoardCoversTheSquareWithTheImageUpright) {
    const Mesh board = makeChessBoard();
    ASSERT_EQ(board.vertexCount(), 4U);
    ASSERT_EQ(board.triangleCount(), 2U);
    EXPECT_EQ(describeInvalidMesh(board), "");
    const std::vector<glm::vec3> corners = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    EXPECT_EQ(board.positions, corners);
    for (std::size_t i = 0; i < 4; ++i) {
        // u grows with x, v with y: v = 1 (the image's top row after the renderer's flip) at the
        // top edge y = +1, so the top-left corner (-1, +1) has (0, 1).
        EXPECT_EQ(board.texcoords[i].x, (corners[i].x + 1.0F) / 2.0F);
        EXPECT_EQ(board.texcoords[i].y, (corners[i].y + 1.0F) / 2.0F);
        EXPECT_EQ(board.normals[i], glm::vec3(0, 0, 1));
    }
    for (const glm::uvec3& t : board.triangles) {
        const glm::vec3 a = board.positions[t.x];
        const glm::vec3 n = glm::cross(board.positions[t.y] - a, board.positions[t.z] - a);
        EXPECT_EQ(glm::normalize(n), glm::vec3(0, 0, 1));
    }
}

}  // namespace solids_test
}  // namespace igstudio
