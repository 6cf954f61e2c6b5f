#include "core/triangle_chunks.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace igstudio {
namespace {

Bounds box(const glm::vec3& min, const glm::vec3& max) {
    Bounds bounds;
    bounds.extend(min);
    bounds.extend(max);
    return bounds;
}

// A row of `count` unit squares along x, two triangles each, square i over [i, i + 1] x [0, 1],
// at height z = i so that every chunk's box differs in all three axes.
Mesh squareRow(unsigned count) {
    Mesh mesh;
    for (unsigned i = 0; i < count; ++i) {
        const auto x = static_cast<float>(i);
        const auto base = static_cast<unsigned>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(),
                              {{x, 0, x}, {x + 1, 0, x}, {x + 1, 1, x}, {x, 1, x}});
        mesh.triangles.push_back({base, base + 1, base + 2});
        mesh.triangles.push_back({base, base + 2, base + 3});
    }
    return mesh;
}

TEST(TriangleChunks, CutTheIndexOrderIntoRunsWithExactBoxes) {
    const Mesh mesh = squareRow(5);  // ten triangles
    const std::vector<TriangleChunk> chunks = triangleChunks(mesh, 4);
    ASSERT_EQ(chunks.size(), 3U);
    EXPECT_EQ(chunks[0].first, 0U);
    EXPECT_EQ(chunks[0].count, 4U);
    EXPECT_EQ(chunks[1].first, 4U);
    EXPECT_EQ(chunks[1].count, 4U);
    EXPECT_EQ(chunks[2].first, 8U);
    EXPECT_EQ(chunks[2].count, 2U);
    // Chunk 0: squares 0 and 1; chunk 1: squares 2 and 3; chunk 2: square 4.
    EXPECT_EQ(chunks[0].box.min, glm::vec3(0, 0, 0));
    EXPECT_EQ(chunks[0].box.max, glm::vec3(2, 1, 1));
    EXPECT_EQ(chunks[1].box.min, glm::vec3(2, 0, 2));
    EXPECT_EQ(chunks[1].box.max, glm::vec3(4, 1, 3));
    EXPECT_EQ(chunks[2].box.min, glm::vec3(4, 0, 4));
    EXPECT_EQ(chunks[2].box.max, glm::vec3(5, 1, 4));
}

TEST(TriangleChunks, BoxesCoverEveryTriangleOfTheirRunUpToTheLast) {
    // Runs of three triangles: each ends half way through a square, so the run's last triangle
    // alone reaches its far side.
    const std::vector<TriangleChunk> chunks = triangleChunks(squareRow(3), 3);
    ASSERT_EQ(chunks.size(), 2U);
    EXPECT_EQ(chunks[0].box.min, glm::vec3(0, 0, 0));
    EXPECT_EQ(chunks[0].box.max, glm::vec3(2, 1, 1));
    EXPECT_EQ(chunks[1].box.min, glm::vec3(1, 0, 1));
    EXPECT_EQ(chunks[1].box.max, glm::vec3(3, 1, 2));
}

TEST(TriangleChunks, AnEmptyMeshHasNoChunks) {
    EXPECT_TRUE(triangleChunks(Mesh{}, 4).empty());
}

TEST(BoxOutsideClipVolume, IdentityKeepsBoxesTouchingOrCrossingTheCube) {
    const glm::mat4 identity(1.0F);
    EXPECT_FALSE(boxOutsideClipVolume(identity, box({-0.5F, -0.5F, -0.5F}, {0.5F, 0.5F, 0.5F})));
    // Larger than the cube on every side: no corner inside, but no plane has all corners beyond.
    EXPECT_FALSE(boxOutsideClipVolume(identity, box({-5, -5, -5}, {5, 5, 5})));
    // Touching the +x face exactly.
    EXPECT_FALSE(boxOutsideClipVolume(identity, box({1, 0, 0}, {2, 0.5F, 0.5F})));
    // Crossing two planes at a corner of the cube.
    EXPECT_FALSE(boxOutsideClipVolume(identity, box({0.9F, 0.9F, -3}, {3, 3, -0.9F})));
}

TEST(BoxOutsideClipVolume, IdentityRejectsBoxesBeyondEachPlane) {
    const glm::mat4 identity(1.0F);
    for (int axis = 0; axis < 3; ++axis) {
        for (const float side : {-1.0F, 1.0F}) {
            glm::vec3 near(0.0F);
            glm::vec3 far(0.0F);
            near[axis] = side * 1.01F;
            far[axis] = side * 3.0F;
            // Spanning the whole cube along the other two axes.
            for (int other = 0; other < 3; ++other) {
                if (other != axis) {
                    near[other] = -2.0F;
                    far[other] = 2.0F;
                }
            }
            EXPECT_TRUE(
                boxOutsideClipVolume(identity, box(glm::min(near, far), glm::max(near, far))))
                << "axis " << axis << " side " << side;
        }
    }
    EXPECT_TRUE(boxOutsideClipVolume(identity, Bounds{}));
}

TEST(BoxOutsideClipVolume, PerspectiveHandlesBoxesBehindTheEye) {
    // Eye at the origin looking down -z, near 1, far 10, 90 degrees.
    const glm::mat4 projection = glm::perspective(glm::radians(90.0F), 1.0F, 1.0F, 10.0F);
    EXPECT_FALSE(boxOutsideClipVolume(projection, box({-1, -1, -5}, {1, 1, -4})));
    // Entirely behind the eye, even though its projection would wrap into the view.
    EXPECT_TRUE(boxOutsideClipVolume(projection, box({-1, -1, 2}, {1, 1, 4})));
    // Between the eye and the near plane.
    EXPECT_TRUE(boxOutsideClipVolume(projection, box({-0.1F, -0.1F, -0.9F}, {0.1F, 0.1F, -0.5F})));
    // Beyond the far plane.
    EXPECT_TRUE(boxOutsideClipVolume(projection, box({-1, -1, -20}, {1, 1, -11})));
    // From behind the eye to inside the view: kept.
    EXPECT_FALSE(boxOutsideClipVolume(projection, box({-0.5F, -0.5F, -5}, {0.5F, 0.5F, 3})));
    // Beside the view at the depth of the box that is kept: past x = -z.
    EXPECT_TRUE(boxOutsideClipVolume(projection, box({5.5F, -1, -5}, {7, 1, -4})));
    EXPECT_FALSE(boxOutsideClipVolume(projection, box({4.5F, -1, -5}, {7, 1, -4})));
}

TEST(RangesInClipVolume, KeepsTheChunksThatReachTheViewMergingNeighbours) {
    const Mesh mesh = squareRow(8);
    const std::vector<TriangleChunk> chunks = triangleChunks(mesh, 2);  // one chunk per square
    // An orthographic view of x in [1.5, 4.5] (z in [-10, 10]): squares 1 to 4.
    const glm::mat4 view = glm::ortho(1.5F, 4.5F, -1.0F, 2.0F, -10.0F, 10.0F);
    EXPECT_EQ(rangesInClipVolume(chunks, view), (std::vector<TriangleRange>{{2, 8}}));
    // x in [6.2, 8]: squares 6 and 7; square 5 ends at x = 6.
    const glm::mat4 right = glm::ortho(6.2F, 8.0F, -1.0F, 2.0F, -10.0F, 10.0F);
    EXPECT_EQ(rangesInClipVolume(chunks, right), (std::vector<TriangleRange>{{12, 4}}));
    const glm::mat4 none = glm::ortho(20.0F, 30.0F, -1.0F, 2.0F, -10.0F, 10.0F);
    EXPECT_TRUE(rangesInClipVolume(chunks, none).empty());
}

TEST(RangesInClipVolume, MergesRangesAroundADroppedChunk) {
    const Mesh mesh = squareRow(3);
    std::vector<TriangleChunk> chunks = triangleChunks(mesh, 2);
    // Move the middle chunk's box out of view: the two others stay apart.
    chunks[1].box = box({100, 100, 0}, {101, 101, 0});
    const glm::mat4 view = glm::ortho(-1.0F, 4.0F, -1.0F, 2.0F, -10.0F, 10.0F);
    EXPECT_EQ(rangesInClipVolume(chunks, view), (std::vector<TriangleRange>{{0, 2}, {4, 2}}));
}

}  // namespace
}  // namespace igstudio
