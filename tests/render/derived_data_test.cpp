// Data derived from a mesh arrives when it is first needed (issue: open to first picture): the
// first frame waits only for the upload and the closedness test that runs beside it. These
// tests check that each piece is absent until a frame or a pick asks for it, and right when it
// arrives.
#include <gtest/gtest.h>

#include <condition_variable>
#include <iostream>
#include <latch>
#include <memory>
#include <mutex>
#include <stop_token>

#include "core/solids.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace derived_data_test {

using DerivedData = RenderTest;

constexpr int kWidth = 240;
constexpr int kHeight = 180;

void show(Viewer& viewer, const std::string& keys) {
    viewer.setViewportSize(kWidth, kHeight);
    replayEvents(viewer, parseInputEvents(keys), nullptr, std::cout);
}

const Mesh& shownMesh(const Viewer& viewer) {
    return *viewer.buildFrame().items.at(0).mesh;
}

TEST_F(DerivedData, AGouraudFrameDerivesNothingBeyondTheUpload) {
    Viewer viewer;
    show(viewer, "5 F4");
    const auto mesh = viewer.buildFrame().items.at(0).mesh;
    ASSERT_FALSE(renderer_->uploadsOf(*mesh).has_value());
    draw(viewer);
    const std::optional<GpuMeshUploads> data = renderer_->uploadsOf(*mesh);
    ASSERT_TRUE(data.has_value());
    EXPECT_FALSE(data->edges);
    EXPECT_FALSE(data->chessColours);
    EXPECT_FALSE(data->faceNormals);
    EXPECT_FALSE(data->pickChunks);
    EXPECT_FALSE(data->bounds);
    EXPECT_EQ(data->culling, std::optional<bool>(true));
}

TEST_F(DerivedData, EachModeDerivesOnlyWhatItDraws) {
    Viewer viewer;
    show(viewer, "4 F2");
    draw(viewer);
    const Mesh& mesh = shownMesh(viewer);
    EXPECT_TRUE(renderer_->uploadsOf(mesh)->chessColours);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->faceNormals);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->edges);
    viewer.pressKey("F3");
    draw(viewer);
    EXPECT_TRUE(renderer_->uploadsOf(mesh)->faceNormals);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->edges);
    // Over the fill, the lines are drawn in it (from the index buffer): no edges derived.
    viewer.pressKey("l");
    draw(viewer);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->edges);
    viewer.pressKey("f");
    draw(viewer);
    EXPECT_TRUE(renderer_->uploadsOf(mesh)->edges);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->pickChunks);
}

TEST_F(DerivedData, PickChunksArriveWithTheFirstPickAndPickAsBefore) {
    Viewer viewer;
    show(viewer, "5");
    draw(viewer);
    const Mesh& mesh = shownMesh(viewer);
    EXPECT_FALSE(renderer_->uploadsOf(mesh)->pickChunks);
    // The pick replay reports the triangle under the centre; the same pixel on a second pick
    // (chunks now kept) reports the same one.
    const std::string first = replay(viewer, "pick:120,90");
    EXPECT_TRUE(renderer_->uploadsOf(mesh)->pickChunks);
    EXPECT_NE(first.find("triangle"), std::string::npos) << first;
    EXPECT_EQ(replay(viewer, "pick:120,90"), first);
}

TEST_F(DerivedData, AnOpenMeshIsNeverCulled) {
    Viewer viewer;
    show(viewer, "8");
    draw(viewer);
    EXPECT_EQ(renderer_->uploadsOf(shownMesh(viewer))->culling, std::optional<bool>(false));
}

TEST_F(DerivedData, ThePointsOfACloudDeriveItsBoxOnly) {
    Mesh cloud;
    cloud.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Viewer viewer;
    viewer.setLoadedModel(std::make_shared<const Mesh>(std::move(cloud)), "cloud");
    show(viewer, "6");
    draw(viewer);
    const std::optional<GpuMeshUploads> data = renderer_->uploadsOf(shownMesh(viewer));
    ASSERT_TRUE(data.has_value());
    EXPECT_TRUE(data->bounds);
    EXPECT_EQ(data->culling, std::optional<bool>(false));
    EXPECT_FALSE(data->edges);
}

// `render` uploads a loaded model before framing the view, so that its closedness test runs
// meanwhile: the frame is the same as one whose upload it made itself.
TEST_F(DerivedData, AMeshUploadedAheadIsDrawnAsOneUploadedByItsFrame) {
    const auto ahead = std::make_shared<const Mesh>(makeSphere(40, 20));
    const auto byFrame = std::make_shared<const Mesh>(makeSphere(40, 20));
    renderer_->upload(ahead);
    ASSERT_TRUE(renderer_->uploadsOf(*ahead).has_value());
    EXPECT_FALSE(renderer_->uploadsOf(*byFrame).has_value());
    Viewer first;
    first.setLoadedModel(ahead, "ahead");
    show(first, "6 F4");
    Viewer second;
    second.setLoadedModel(byFrame, "by its frame");
    show(second, "6 F4");
    EXPECT_EQ(differingPixels(draw(first), draw(second)), 0);
    EXPECT_EQ(renderer_->uploadsOf(*ahead)->culling, std::optional<bool>(true));
}

TEST_F(DerivedData, AMeshDroppedWhileItsClosednessTestRunsStopsIt) {
    const auto mesh = std::make_shared<const Mesh>(makeSphere(40, 20));
    std::latch started(1);
    auto gpu = std::make_unique<GpuMesh>(mesh, [&started](const std::stop_token& stop) {
        started.count_down();
        // Held here until the GpuMesh is dropped and asks its closedness test to stop.
        std::mutex mutex;
        std::condition_variable_any never;
        std::unique_lock lock(mutex);
        never.wait(lock, stop, [] { return false; });
    });
    started.wait();
    gpu.reset();
    // The stopped test kept no answer (one run to its end would have: the sphere is closed),
    // and gave its reference to the mesh back.
    EXPECT_FALSE(mesh->derived().knownClosedAndFacingOutward().has_value());
    EXPECT_EQ(mesh.use_count(), 1);
    // Asked again, it is computed anew, to the end.
    EXPECT_EQ(mesh->derived().closedAndFacingOutward(*mesh, std::stop_token()),
              std::optional<bool>(true));
}

}  // namespace derived_data_test
}  // namespace igstudio
