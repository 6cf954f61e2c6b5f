#include "core/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <utility>

#include "core/primitives.hpp"
#include "core/solids.hpp"

namespace igstudio {
namespace {

Mesh flippedTriangle(Mesh mesh, std::size_t index) {
    std::swap(mesh.triangles[index].y, mesh.triangles[index].z);
    return mesh;
}

TEST(Closedness, SolidsOfTheViewerAreClosedAndConsistentlyOriented) {
    EXPECT_TRUE(isClosedAndConsistentlyOriented(makeTetrahedron()));
    EXPECT_TRUE(isClosedAndConsistentlyOriented(makeCube()));
    EXPECT_TRUE(isClosedAndConsistentlyOriented(makeCone()));
    EXPECT_TRUE(isClosedAndConsistentlyOriented(makeCylinder()));
    EXPECT_TRUE(isClosedAndConsistentlyOriented(makeSphere()));
}

TEST(Closedness, OpenSurfacesAreNot) {
    EXPECT_FALSE(isClosedAndConsistentlyOriented(makeChessBoard()));
    // The seam column is duplicated for texturing: the surface is cut open along it.
    EXPECT_FALSE(isClosedAndConsistentlyOriented(makeTexturedSphere()));
    Mesh holed = makeCube();
    holed.triangles.pop_back();
    EXPECT_FALSE(isClosedAndConsistentlyOriented(holed));
    EXPECT_FALSE(isClosedAndConsistentlyOriented(Mesh{}));
}

TEST(Closedness, OneTriangleFacingTheOtherWayBreaksTheOrientation) {
    for (std::size_t t = 0; t < 12; ++t) {
        EXPECT_FALSE(isClosedAndConsistentlyOriented(flippedTriangle(makeCube(), t))) << t;
    }
}

TEST(Closedness, AnEdgeSharedByFourTrianglesIsNotClosed) {
    // Two tetrahedra glued along one edge: every directed edge has its reverse, but the shared
    // edge is used twice in each direction.
    Mesh twin = makeTetrahedron();
    const Mesh second = makeTetrahedron();
    const auto shift = static_cast<unsigned>(twin.positions.size());
    twin.positions.push_back(second.positions[2] + glm::vec3(4.0F));
    twin.positions.push_back(second.positions[3] + glm::vec3(4.0F));
    for (glm::uvec3 t : second.triangles) {
        for (int c = 0; c < 3; ++c) {
            t[c] = t[c] < 2 ? t[c] : t[c] - 2 + shift;
        }
        twin.triangles.push_back(t);
    }
    EXPECT_FALSE(isClosedAndConsistentlyOriented(twin));
}

// The one-pass test that answers open meshes first (a sum over the directed edges) must never
// turn a closed mesh away, whatever its vertices' numbering, and must let the full test decide
// when a single triangle is missing or turned.
TEST(Closedness, AnyNumberingOfAClosedMeshIsClosedAndOneTriangleOffIsNot) {
    std::mt19937 random(7);
    const Mesh sphere = makeSphere(24, 12);
    for (int round = 0; round < 20; ++round) {
        std::vector<std::uint32_t> label(sphere.positions.size());
        std::iota(label.begin(), label.end(), 0U);
        std::shuffle(label.begin(), label.end(), random);
        Mesh renumbered = sphere;
        for (std::size_t v = 0; v < label.size(); ++v) {
            renumbered.positions[label[v]] = sphere.positions[v];
        }
        for (glm::uvec3& t : renumbered.triangles) {
            t = glm::uvec3(label[t.x], label[t.y], label[t.z]);
        }
        std::shuffle(renumbered.triangles.begin(), renumbered.triangles.end(), random);
        EXPECT_TRUE(isClosedAndConsistentlyOriented(renumbered)) << round;
        const std::size_t chosen = random() % renumbered.triangles.size();
        EXPECT_FALSE(isClosedAndConsistentlyOriented(flippedTriangle(renumbered, chosen))) << round;
        Mesh holed = renumbered;
        holed.triangles.erase(holed.triangles.begin() + static_cast<std::ptrdiff_t>(chosen));
        EXPECT_FALSE(isClosedAndConsistentlyOriented(holed)) << round;
    }
}

TEST(Closedness, DegenerateTrianglesAreIgnored) {
    Mesh cube = makeCube();
    cube.triangles.emplace_back(0, 0, 1);
    EXPECT_TRUE(isClosedAndConsistentlyOriented(cube));
}

TEST(Closedness, AskedToStopItGivesNoAnswer) {
    std::stop_source source;
    source.request_stop();
    EXPECT_FALSE(isClosedAndConsistentlyOriented(makeCube(), source.get_token()).has_value());
    EXPECT_FALSE(isClosedAndFacingOutward(makeCube(), source.get_token()).has_value());
}

TEST(Closedness, FacingOutwardIsClosedWithAPositiveVolume) {
    const std::stop_token never;
    EXPECT_EQ(isClosedAndFacingOutward(makeCube(), never), std::optional<bool>(true));
    EXPECT_EQ(isClosedAndFacingOutward(makeChessBoard(), never), std::optional<bool>(false));
    Mesh insideOut = makeCube();
    for (glm::uvec3& t : insideOut.triangles) {
        std::swap(t.y, t.z);
    }
    EXPECT_EQ(isClosedAndConsistentlyOriented(insideOut, never), std::optional<bool>(true));
    EXPECT_EQ(isClosedAndFacingOutward(insideOut, never), std::optional<bool>(false));
    EXPECT_EQ(isClosedAndFacingOutward(Mesh{}, never), std::optional<bool>(false));
}

TEST(SignedVolume, CubeAndTetrahedronExactlyAndInsideOutNegative) {
    EXPECT_DOUBLE_EQ(signedVolume(makeCube()), 8.0);
    // Four corners of [-1, 1]^3: the cube minus four corner tetrahedra of 8/6 each.
    EXPECT_NEAR(signedVolume(makeTetrahedron()), 8.0 / 3.0, 1e-12);
    Mesh insideOut = makeCube();
    for (glm::uvec3& t : insideOut.triangles) {
        std::swap(t.y, t.z);
    }
    EXPECT_DOUBLE_EQ(signedVolume(insideOut), -8.0);
}

// The grouped-half-edge algorithm against the obvious set-based one on random meshes with
// shared and repeated edges.
TEST(Topology, UniqueEdgesEqualTheSetOfAllEdgesOnRandomMeshes) {
    std::mt19937 random(7);
    for (int round = 0; round < 20; ++round) {
        Mesh mesh;
        const unsigned vertices = 3 + random() % 60;
        mesh.positions.resize(vertices);
        std::uniform_int_distribution<unsigned> index(0, vertices - 1);
        for (unsigned t = 0; t < 200; ++t) {
            mesh.triangles.emplace_back(index(random), index(random), index(random));
        }
        std::set<std::pair<unsigned, unsigned>> expected;
        for (const glm::uvec3& t : mesh.triangles) {
            for (int c = 0; c < 3; ++c) {
                const unsigned a = t[c];
                const unsigned b = t[(c + 1) % 3];
                if (a != b) {
                    expected.emplace(std::min(a, b), std::max(a, b));
                }
            }
        }
        const std::vector<glm::uvec2> edges = uniqueEdges(mesh);
        ASSERT_EQ(edges.size(), expected.size());
        std::size_t i = 0;
        for (const auto& [a, b] : expected) {
            EXPECT_EQ(edges[i].x, a);
            EXPECT_EQ(edges[i].y, b);
            ++i;
        }
    }
}

}  // namespace
}  // namespace igstudio
