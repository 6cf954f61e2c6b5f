// Stand-ins in the viewer: built on request for objects over the threshold (an array counts
// all its copies), handed out in the frame's items once ready, never for small objects.
#include "scene/stand_ins.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "core/normals.hpp"
#include "core/solids.hpp"
#include "core/stand_in.hpp"
#include "scene/status_text.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

std::shared_ptr<const Mesh> sphere(int sides) {
    Mesh mesh = makeSphere(sides, sides / 2);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

TEST(StandIns, ABigObjectGetsItsStandInOnceBuiltAndOnlyWhenAskedFor) {
    Viewer viewer;
    viewer.setSolidSides(500);  // the sphere: 249,000 triangles
    viewer.pressKey("5");
    ASSERT_GT(viewer.currentTriangleCount(), kStandInThreshold);
    EXPECT_EQ(viewer.buildFrame().items.front().standIn, nullptr);  // nothing asked yet
    viewer.requestStandIns();
    viewer.waitForStandIns();
    EXPECT_EQ(viewer.standInBuildSeconds(), 0.0);
    EXPECT_EQ(statusText(viewer).find("building"), std::string::npos);
    const Frame frame = viewer.buildFrame();
    ASSERT_EQ(frame.items.size(), 1U);
    const DrawItem& item = frame.items.front();
    ASSERT_NE(item.standIn, nullptr);
    EXPECT_NE(item.standIn, item.mesh);
    EXPECT_LE(item.standIn->triangleCount(), kStandInTriangles * 3 / 2);
    EXPECT_GT(item.standIn->triangleCount(), kStandInTriangles / 2);
    EXPECT_FALSE(frame.moving);  // the caller decides
    // The sphere is closed and faces outward: its stand-in is culled as it is.
    EXPECT_TRUE(item.standInCullsBackFaces);
    // Asking again builds nothing new: the same stand-in is handed out.
    viewer.requestStandIns();
    EXPECT_EQ(viewer.buildFrame().items.front().standIn, item.standIn);
}

TEST(StandIns, ASmallObjectGetsNone) {
    Viewer viewer;
    viewer.pressKey("5");  // 32 sides
    viewer.requestStandIns();
    viewer.waitForStandIns();
    EXPECT_EQ(viewer.buildFrame().items.front().standIn, nullptr);
}

TEST(StandIns, AnArrayCountsItsCopiesAndEachCopyDrawsTheSameSmallerStandIn) {
    Viewer viewer;
    const std::shared_ptr<const Mesh> mesh = sphere(160);  // 25,280 triangles
    viewer.setLoadedModel(mesh, "sphere");
    viewer.pressKey("6");
    viewer.requestStandIns();
    viewer.waitForStandIns();
    EXPECT_EQ(viewer.buildFrame().items.front().standIn, nullptr);  // one copy is small
    viewer.pressKey("9");
    for (int grow = 0; grow < 3; ++grow) {
        viewer.pressKey("+");  // 6 x 6: 910,080 triangles
    }
    ASSERT_EQ(viewer.arraySize(), 6);
    viewer.requestStandIns();
    viewer.waitForStandIns();
    const Frame frame = viewer.buildFrame();
    ASSERT_EQ(frame.items.size(), 36U);
    const std::shared_ptr<const Mesh> standIn = frame.items.front().standIn;
    ASSERT_NE(standIn, nullptr);
    for (const DrawItem& item : frame.items) {
        EXPECT_EQ(item.standIn, standIn);
    }
    // A 36th of the stand-in budget.
    EXPECT_LE(standIn->triangleCount(), kStandInTriangles / 36 * 3 / 2);
}

// A build under way when its mesh is replaced and the viewer goes: the viewer waits for it
// and drops the result (the sanitizer build checks nothing leaks).
TEST(StandIns, AModelReplacedOrAViewerClosedDuringABuildIsSafe) {
    auto viewer = std::make_unique<Viewer>();
    viewer->setLoadedModel(sphere(700), "big");
    viewer->pressKey("6");
    viewer->requestStandIns();
    viewer->setLoadedModel(sphere(20), "small");
    viewer->requestStandIns();
    EXPECT_EQ(viewer->buildFrame().items.front().standIn, nullptr);
    EXPECT_EQ(viewer->standInBuildSeconds(), 0.0);  // the small model has no build
    viewer.reset();
}

TEST(StandIns, TheCacheKeysOnTheMeshItselfNotItsAddress) {
    StandIns standIns;
    std::shared_ptr<const Mesh> mesh = sphere(100);
    standIns.request(mesh, 1000);
    standIns.waitAll();
    const std::shared_ptr<const Mesh> built = standIns.ready(mesh, 1000).mesh;
    ASSERT_NE(built, nullptr);
    EXPECT_LE(built->triangleCount(), 1500U);
    EXPECT_EQ(standIns.ready(mesh, 2000).mesh, nullptr);         // another target: not asked
    EXPECT_EQ(standIns.ready(sphere(100), 1000).mesh, nullptr);  // an equal mesh is not it
    EXPECT_TRUE(standIns.ready(mesh, 1000).cullsBackFaces);
    mesh.reset();
    standIns.dropDead();
    EXPECT_LE(built->triangleCount(), 1500U);  // a stand-in handed out stays valid
}

}  // namespace
}  // namespace igstudio
