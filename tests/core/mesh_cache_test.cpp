// The cache of a mesh's derived data: each piece computed once and shared, whoever asks and on
// whatever thread; a copy of a mesh starts afresh.
#include "core/mesh_cache.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/primitives.hpp"
#include "core/solids.hpp"
#include "core/topology.hpp"

namespace igstudio {
namespace {

Mesh triangle() {
    Mesh mesh;
    mesh.positions = {{-1.0F, 2.0F, 0.5F}, {3.0F, -1.0F, 0.0F}, {0.0F, 0.0F, -2.0F}};
    mesh.triangles = {{0, 1, 2}};
    return mesh;
}

TEST(MeshCache, BoundsAreTakenOnceAndAreTheVerticesBox) {
    const Mesh mesh = triangle();
    EXPECT_EQ(mesh.derived().passes(), 0U);
    for (int ask = 0; ask < 3; ++ask) {
        const Bounds bounds = mesh.derived().bounds(mesh);
        EXPECT_EQ(bounds.min, glm::vec3(-1.0F, -1.0F, -2.0F));
        EXPECT_EQ(bounds.max, glm::vec3(3.0F, 2.0F, 0.5F));
    }
    EXPECT_EQ(mesh.derived().passes(), 1U);
}

TEST(MeshCache, ACopiedOrMovedMeshStartsWithNothingDerived) {
    Mesh mesh = triangle();
    (void)mesh.derived().bounds(mesh);
    Mesh copy = mesh;
    EXPECT_EQ(copy.derived().passes(), 0U);
    copy.positions[0] = glm::vec3(-5.0F);
    EXPECT_EQ(copy.derived().bounds(copy).min, glm::vec3(-5.0F));
    EXPECT_EQ(mesh.derived().bounds(mesh).min, glm::vec3(-1.0F, -1.0F, -2.0F));
    Mesh moved = std::move(copy);
    EXPECT_EQ(moved.derived().passes(), 0U);
    copy = mesh;
    EXPECT_EQ(copy.derived().passes(), 0U);
}

TEST(MeshCache, ClosednessAndChessColouringAreThoseOfTopology) {
    const Mesh cube = makeCube();
    const Mesh board = makeChessBoard();
    EXPECT_EQ(cube.derived().knownClosedAndFacingOutward(), std::nullopt);
    EXPECT_EQ(cube.derived().closedAndFacingOutward(cube, {}), std::optional<bool>(true));
    EXPECT_EQ(cube.derived().knownClosedAndFacingOutward(), std::optional<bool>(true));
    EXPECT_EQ(board.derived().closedAndFacingOutward(board, {}), std::optional<bool>(false));
    EXPECT_EQ(*board.derived().chessColouring(board), chessColouring(board));
    // The same array is handed out again, not a new one.
    EXPECT_EQ(board.derived().chessColouring(board), board.derived().chessColouring(board));
    EXPECT_EQ(board.derived().pickChunks(board)->size(),
              triangleChunks(board, kTrianglesPerPickChunk).size());
    EXPECT_EQ(board.derived().passes(), 3U);
}

TEST(MeshCache, AStoppedClosednessTestKeepsNothingAndTheNextAskComputesIt) {
    const Mesh sphere = makeSphere(40, 20);
    std::stop_source stop;
    stop.request_stop();
    EXPECT_EQ(sphere.derived().closedAndFacingOutward(sphere, stop.get_token()), std::nullopt);
    EXPECT_EQ(sphere.derived().knownClosedAndFacingOutward(), std::nullopt);
    EXPECT_EQ(sphere.derived().passes(), 0U);
    EXPECT_EQ(sphere.derived().closedAndFacingOutward(sphere, {}), std::optional<bool>(true));
    EXPECT_EQ(sphere.derived().passes(), 1U);
}

TEST(MeshCache, ThreadsAskingAtOnceComputeOnce) {
    const Mesh sphere = makeSphere(300, 150);
    std::vector<std::optional<bool>> answers(4);
    std::vector<std::size_t> chunkCounts(4);
    {
        std::vector<std::jthread> threads;
        for (std::size_t i = 0; i < answers.size(); ++i) {
            threads.emplace_back([&, i] {
                answers[i] = sphere.derived().closedAndFacingOutward(sphere, {});
                chunkCounts[i] = sphere.derived().pickChunks(sphere)->size();
            });
        }
    }
    // A 1M-vertex sphere has many runs of triangles: the same non-zero count in every thread.
    EXPECT_GT(chunkCounts[0], 0U);
    for (std::size_t i = 0; i < answers.size(); ++i) {
        EXPECT_EQ(answers[i], std::optional<bool>(true));
        EXPECT_EQ(chunkCounts[i], chunkCounts[0]);
    }
    EXPECT_EQ(sphere.derived().passes(), 2U);
}

TEST(MeshCache, ThePerTriangleLayoutAndComputedNormalsAreComputedOnceAndShared) {
    Mesh sphere = makeSphere(60, 30);
    sphere.normals.clear();
    std::vector<std::shared_ptr<const PerTriangleLayout>> layouts(4);
    std::vector<std::shared_ptr<const std::vector<glm::vec3>>> normals(4);
    {
        std::vector<std::jthread> threads;
        for (std::size_t i = 0; i < layouts.size(); ++i) {
            threads.emplace_back([&, i] {
                layouts[i] = sphere.derived().perTriangleLayout(sphere);
                normals[i] = vertexNormalsOf(sphere);
            });
        }
    }
    for (std::size_t i = 0; i < layouts.size(); ++i) {
        EXPECT_EQ(layouts[i], layouts[0]);
        EXPECT_EQ(normals[i], normals[0]);
    }
    EXPECT_EQ(layouts[0]->triangles.size(), sphere.triangles.size());
    EXPECT_EQ(normals[0]->size(), sphere.positions.size());
    EXPECT_EQ(sphere.derived().passes(), 2U);
    // A mesh's own normals are handed out as they are, computing nothing.
    const Mesh own = makeSphere(60, 30);
    EXPECT_EQ(vertexNormalsOf(own).get(), &own.normals);
    EXPECT_EQ(own.derived().passes(), 0U);
}

TEST(MeshCache, StandInsOfOtherTargetsAreDropped) {
    const Mesh mesh = triangle();
    const auto small = std::make_shared<const Mesh>(triangle());
    mesh.derived().keepStandIn(StandInLevel{2000, small, true});
    mesh.derived().keepStandIn(StandInLevel{500, small, false});
    ASSERT_EQ(mesh.derived().standIns().size(), 2U);
    EXPECT_EQ(mesh.derived().standIns().front().target, 500U);  // smallest first
    EXPECT_EQ(mesh.derived().standIn(2000)->mesh, small);
    EXPECT_TRUE(mesh.derived().standIn(2000)->cullsBackFaces);
    mesh.derived().dropStandInsExcept(500);
    EXPECT_EQ(mesh.derived().standIn(2000), std::nullopt);
    ASSERT_TRUE(mesh.derived().standIn(500).has_value());
    EXPECT_EQ(small.use_count(), 2);  // here and in the one level kept
}

}  // namespace
}  // namespace igstudio
