#include "core/stand_in.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

#include "bench_meshes.hpp"
#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/topology.hpp"

namespace igstudio {
namespace {

// Distance from a point to a triangle (Ericson, Real-Time Collision Detection 5.1.5).
float pointTriangleDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c) {
    const glm::vec3 ab = b - a;
    const glm::vec3 ac = c - a;
    const glm::vec3 ap = p - a;
    const float d1 = glm::dot(ab, ap);
    const float d2 = glm::dot(ac, ap);
    if (d1 <= 0.0F && d2 <= 0.0F) {
        return glm::length(ap);
    }
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp);
    const float d4 = glm::dot(ac, bp);
    if (d3 >= 0.0F && d4 <= d3) {
        return glm::length(bp);
    }
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0F && d1 >= 0.0F && d3 <= 0.0F) {
        return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp);
    const float d6 = glm::dot(ac, cp);
    if (d6 >= 0.0F && d5 <= d6) {
        return glm::length(cp);
    }
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0F && d2 >= 0.0F && d6 <= 0.0F) {
        return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0F && d4 - d3 >= 0.0F && d5 - d6 >= 0.0F) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return glm::length(p - (b + (c - b) * w));
    }
    const float denominator = 1.0F / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denominator) + ac * (vc * denominator)));
}

float distanceToSurface(const glm::vec3& p, const Mesh& mesh) {
    float best = std::numeric_limits<float>::max();
    for (const glm::uvec3& t : mesh.triangles) {
        best = std::min(best, pointTriangleDistance(p, mesh.positions[t.x], mesh.positions[t.y],
                                                    mesh.positions[t.z]));
    }
    return best;
}

// The Hausdorff distance between two surfaces, estimated both ways on `samples` points
// spread over each: vertices of one against the other's triangles, and the centroids and
// edge midpoints of one's triangles against the other's.
float hausdorff(const Mesh& a, const Mesh& b, std::size_t samples) {
    float worst = 0.0F;
    for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
        const std::size_t step = std::max<std::size_t>(1, from->triangleCount() / samples);
        for (std::size_t i = 0; i < from->triangleCount(); i += step) {
            const glm::uvec3 t = from->triangles[i];
            const glm::vec3 p0 = from->positions[t.x];
            const glm::vec3 p1 = from->positions[t.y];
            const glm::vec3 p2 = from->positions[t.z];
            for (const glm::vec3& p : {p0, (p0 + p1 + p2) / 3.0F, (p0 + p1) * 0.5F}) {
                worst = std::max(worst, distanceToSurface(p, *to));
            }
        }
    }
    return worst;
}

float diagonal(const Mesh& mesh) {
    const Bounds bounds = computeBounds(mesh);
    return glm::length(bounds.max - bounds.min);
}

TEST(StandIn, OnlyMeshesOverTheThresholdWantOne) {
    EXPECT_FALSE(wantsStandIn(makeWavyGrid(300)));  // 178,802 triangles
    EXPECT_TRUE(wantsStandIn(makeWavyGrid(400)));   // 318,402
}

TEST(StandIn, ItsTargetIsTheMeshShareOfTheSceneOverTheThreshold) {
    EXPECT_EQ(standInTarget(200'000, 200'000), 0U);  // at the threshold: drawn as it is
    EXPECT_EQ(standInTarget(4'000'000, 4'000'000), kStandInTriangles);
    // A 3 x 3 array of a 50k mesh: 450k triangles, each copy gets a ninth.
    EXPECT_EQ(standInTarget(50'000, 450'000), 11'111U);
    // A small part of a big scene gets at least kMinStandInTriangles; a part under twice that
    // is drawn as it is.
    EXPECT_EQ(standInTarget(20'000, 4'000'000), kMinStandInTriangles);
    EXPECT_EQ(standInTarget(1'000, 4'000'000), kMinStandInTriangles);
    EXPECT_EQ(standInTarget(999, 4'000'000), 0U);
    EXPECT_EQ(standInTarget(0, 4'000'000), 0U);
}

// 4000 takes the sloppy pass first (the grid is over twice the target), 45000 does not.
TEST(StandIn, AGridIsSimplifiedToAboutTheTargetAndStaysCloseToIt) {
    const Mesh grid = makeWavyGrid(200);  // 79,202 triangles
    for (const std::size_t target : {std::size_t{4000}, std::size_t{45000}}) {
        SCOPED_TRACE(target);
        const Mesh standIn = buildStandIn(grid, target);
        EXPECT_EQ(describeInvalidMesh(standIn), "");
        EXPECT_GT(standIn.triangleCount(), target / 2);
        EXPECT_LE(standIn.triangleCount(), target * 3 / 2);
        EXPECT_LT(standIn.vertexCount(), grid.vertexCount());
        EXPECT_EQ(standIn.normals.size(), standIn.vertexCount());
        EXPECT_LT(hausdorff(grid, standIn, 300), 0.01F * diagonal(grid));
    }
}

// Simplified on the real course model with texture coordinates: every kept vertex is an
// original vertex with its own attributes; the frog is clustered first (8x the target), so
// its normals are means over the patches its vertices stand for (unit vectors).
TEST(StandIn, KeepsEachVertexWithItsOwnAttributes) {
    const Mesh frog = readPly(IGSTUDIO_DATA_MODELS "/meshes/rana.ply").mesh;  // 64,698 triangles
    ASSERT_TRUE(frog.hasTexcoords());
    const Mesh standIn = buildStandIn(frog, 8000);
    EXPECT_EQ(describeInvalidMesh(standIn), "");
    EXPECT_LE(standIn.triangleCount(), 12000U);
    ASSERT_EQ(standIn.texcoords.size(), standIn.vertexCount());
    ASSERT_EQ(standIn.normals.size(), standIn.vertexCount());
    for (const glm::vec3& normal : standIn.normals) {
        EXPECT_NEAR(glm::length(normal), 1.0F, 1e-5F);
    }
    std::size_t matched = 0;
    for (std::size_t v = 0; v < standIn.vertexCount(); ++v) {
        const auto found =
            std::find(frog.positions.begin(), frog.positions.end(), standIn.positions[v]);
        ASSERT_NE(found, frog.positions.end());
        const auto original = static_cast<std::size_t>(found - frog.positions.begin());
        // The first original with this position; another with the same one may be the source.
        for (std::size_t o = original; o < frog.vertexCount(); ++o) {
            if (frog.positions[o] == standIn.positions[v] &&
                frog.texcoords[o] == standIn.texcoords[v]) {
                ++matched;
                break;
            }
        }
    }
    EXPECT_EQ(matched, standIn.vertexCount());
    EXPECT_LT(hausdorff(frog, standIn, 150), 0.01F * diagonal(frog));
}

// meshoptimizer 0.18 may leave a few edges unpaired where it collapses near the poles, so the
// stand-in is not promised to be closed: it keeps the volume and the surface.
TEST(StandIn, AClosedSurfaceKeepsItsVolume) {
    const Mesh sphere = makeClosedSphere(60000);
    const Mesh standIn = buildStandIn(sphere, 3000);
    EXPECT_EQ(describeInvalidMesh(standIn), "");
    EXPECT_LE(standIn.triangleCount(), 4500U);
    EXPECT_NEAR(signedVolume(standIn), signedVolume(sphere), 0.02 * signedVolume(sphere));
    EXPECT_LT(hausdorff(sphere, standIn, 200), 0.01F * diagonal(sphere));
}

// Collapses fold a few slivers over; two-sided lighting would shade those as the inside.
TEST(StandIn, NoTriangleFacesAgainstItsVertexNormals) {
    const Mesh sphere = makeClosedSphere(250000);
    const Mesh standIn = buildStandIn(sphere, 100000);
    const std::vector<glm::vec3> faces = faceNormals(standIn);
    std::size_t folded = 0;
    for (std::size_t i = 0; i < standIn.triangleCount(); ++i) {
        const glm::uvec3 t = standIn.triangles[i];
        const glm::vec3 vertices =
            standIn.normals[t.x] + standIn.normals[t.y] + standIn.normals[t.z];
        folded += glm::dot(faces[i], vertices) < 0.0F ? 1 : 0;
    }
    EXPECT_EQ(folded, 0U);
    EXPECT_LT(hausdorff(sphere, standIn, 100), 0.01F * diagonal(sphere));
}

// A sphere clustered first (2.5x the target) keeps a sphere's normals: each vertex's is the
// mean of the full mesh's around it, within 3 degrees of the radius there. The stand-in's own
// vertex normals, from the clustered triangles, were up to 90 degrees off, and shaded shards.
TEST(StandIn, AClusteredSphereKeepsTheSpheresNormals) {
    Mesh sphere = makeClosedSphere(250000);
    ensureVertexNormals(sphere);
    const Mesh standIn = buildStandIn(sphere, 100000);
    ASSERT_EQ(standIn.normals.size(), standIn.vertexCount());
    const std::vector<glm::vec3> own = vertexNormals(standIn);
    float worst = 1.0F;
    float worstOwn = 1.0F;
    for (std::size_t v = 0; v < standIn.vertexCount(); ++v) {
        const glm::vec3 radius = glm::normalize(standIn.positions[v]);
        worst = std::min(worst, glm::dot(standIn.normals[v], radius));
        worstOwn = std::min(worstOwn, glm::dot(own[v], radius));
    }
    EXPECT_GT(worst, std::cos(glm::radians(3.0F)));
    EXPECT_GT(worst, worstOwn) << "own " << glm::degrees(std::acos(worstOwn)) << " degrees";
}

// Under twice the target only the topology-keeping pass runs: each vertex keeps its normal.
TEST(StandIn, AGentleReductionKeepsTheOriginalNormals) {
    Mesh grid = makeWavyGrid(200);  // 79,202 triangles
    ensureVertexNormals(grid);
    for (glm::vec3& normal : grid.normals) {
        normal = glm::normalize(normal + glm::vec3(0.3F, 0.0F, 0.0F));  // not the geometry's
    }
    const Mesh standIn = buildStandIn(grid, 45000);
    ASSERT_EQ(standIn.normals.size(), standIn.vertexCount());
    for (std::size_t v = 0; v < standIn.vertexCount(); ++v) {
        const auto found =
            std::find(grid.positions.begin(), grid.positions.end(), standIn.positions[v]);
        ASSERT_NE(found, grid.positions.end());
        EXPECT_EQ(standIn.normals[v], grid.normals[found - grid.positions.begin()]) << v;
    }
}

TEST(StandIn, AMeshUnderTheTargetIsCopiedAsItIs) {
    const Mesh grid = makeWavyGrid(20);
    const Mesh standIn = buildStandIn(grid, 1000);
    EXPECT_EQ(standIn.positions, grid.positions);
    EXPECT_EQ(standIn.triangles, grid.triangles);
}

}  // namespace
}  // namespace igstudio
