// Stand-ins in the viewer: built on request for objects over the threshold (an array counts
// all its copies), handed out in the frame's items once ready, never for small objects.
#include "scene/stand_ins.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <fstream>
#include <memory>
#include <new>
#include <set>
#include <string>
#include <thread>
#include <tuple>

#include "core/mesh_cache.hpp"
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
    EXPECT_FALSE(frame.coarse);  // the caller decides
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

// A stand-in is kept by its mesh: a new mesh made where a dead one was (at the same address)
// has none, and the dead one's stand-in went with it.
TEST(StandIns, AStandInBelongsToItsMeshNotToItsAddress) {
    alignas(Mesh) std::array<std::byte, sizeof(Mesh)> storage{};
    // Destroys its mesh without freeing the storage, so the next mesh is made at that address.
    const auto madeInStorage = [&storage](const Mesh& mesh) {
        return std::shared_ptr<const Mesh>(new (storage.data()) Mesh(mesh),
                                           [](const Mesh* dead) { dead->~Mesh(); });
    };
    StandIns standIns;
    std::shared_ptr<const Mesh> first = madeInStorage(*sphere(100));
    standIns.want({{first, 1000}});
    standIns.waitAll();
    const StandIns::Built built = StandIns::ready(first, 1000);
    ASSERT_NE(built.mesh, nullptr);
    EXPECT_LE(built.mesh->triangleCount(), 1500U);
    EXPECT_TRUE(built.cullsBackFaces);
    EXPECT_EQ(StandIns::ready(first, 2000).mesh, nullptr);        // another target: not asked
    EXPECT_EQ(StandIns::ready(sphere(100), 1000).mesh, nullptr);  // an equal mesh is not it
    const std::weak_ptr<const Mesh> standIn = built.mesh;
    first.reset();
    // Only this test's copy holds it now, not a table of the queue.
    EXPECT_EQ(standIn.use_count(), 1);
    const std::shared_ptr<const Mesh> second = madeInStorage(*sphere(100));
    ASSERT_EQ(static_cast<const void*>(second.get()), static_cast<const void*>(storage.data()));
    EXPECT_EQ(StandIns::ready(second, 1000).mesh, nullptr);
    EXPECT_EQ(standIns.buildingSeconds(second, 1000), 0.0);
}

// The usual chain of levels of detail: a smaller stand-in is made from the kept bigger one, so
// its vertices are some of that one's (a build from the full mesh would pick others).
TEST(StandIns, ASmallerStandInIsMadeFromTheBiggerOneAndReplacesIt) {
    const std::shared_ptr<const Mesh> mesh = sphere(200);  // 39,600 triangles
    StandIns standIns;
    standIns.want({{mesh, 4000}});
    standIns.waitAll();
    const std::shared_ptr<const Mesh> bigger = StandIns::ready(mesh, 4000).mesh;
    ASSERT_NE(bigger, nullptr);
    standIns.want({{mesh, 1000}});
    standIns.waitAll();
    const std::shared_ptr<const Mesh> smaller = StandIns::ready(mesh, 1000).mesh;
    ASSERT_NE(smaller, nullptr);
    EXPECT_LE(smaller->triangleCount(), 1500U);
    const std::set<std::tuple<float, float, float>> biggerVertices = [&bigger] {
        std::set<std::tuple<float, float, float>> vertices;
        for (const glm::vec3& p : bigger->positions) {
            vertices.emplace(p.x, p.y, p.z);
        }
        return vertices;
    }();
    for (const glm::vec3& p : smaller->positions) {
        EXPECT_TRUE(biggerVertices.contains({p.x, p.y, p.z}));
    }
    // The size no longer shown is dropped from the mesh's cache.
    EXPECT_EQ(StandIns::ready(mesh, 4000).mesh, nullptr);
    EXPECT_EQ(mesh->derived().standIns().size(), 1U);
}

std::size_t threadCount() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("Threads:", 0) == 0) {
            return std::stoul(line.substr(8));
        }
    }
    return 0;
}

// The bytes of the arrays of a mesh's stand-ins.
std::size_t standInBytes(const Mesh& mesh) {
    std::size_t bytes = 0;
    for (const StandInLevel& level : mesh.derived().standIns()) {
        if (level.mesh) {
            bytes += level.mesh->positions.size() * sizeof(glm::vec3) * 2 +
                     level.mesh->triangles.size() * sizeof(glm::uvec3);
        }
    }
    return bytes;
}

// However fast the user changes the array size and the model, one queue builds the stand-ins:
// the threads stay at most the cores and two, and back at the first size the stand-ins held
// are what they were there.
TEST(StandIns, FiftyQuickChangesOfArraySizeAndModelKeepThreadsAndMemoryBounded) {
    // 39,600 and 32,040 triangles: a 3 x 3 array of either wants a stand-in.
    const std::shared_ptr<const Mesh> first = sphere(200);
    std::shared_ptr<const Mesh> second = sphere(180);
    Viewer viewer;
    viewer.setLoadedModel(first, "first");
    viewer.pressKey("6");
    viewer.pressKey("9");
    ASSERT_EQ(viewer.arraySize(), 3);
    viewer.requestStandIns();
    viewer.waitForStandIns();
    const std::size_t held = standInBytes(*first);
    ASSERT_GT(held, 0U);
    const std::size_t bound = std::max(1U, std::thread::hardware_concurrency()) + 2;
    for (int change = 0; change < 50; ++change) {
        viewer.setLoadedModel(change % 2 == 0 ? second : first, "changed");
        viewer.pressKey(change / 7 % 2 == 0 ? "+" : "-");
        viewer.requestStandIns();
        EXPECT_LE(threadCount(), bound) << "after change " << change;
    }
    viewer.setLoadedModel(first, "first");
    while (viewer.arraySize() != 3) {
        viewer.pressKey(viewer.arraySize() > 3 ? "-" : "+");
    }
    viewer.requestStandIns();
    viewer.waitForStandIns();
    EXPECT_LE(threadCount(), bound);
    EXPECT_NE(viewer.buildFrame().items.front().standIn, nullptr);
    EXPECT_LE(standInBytes(*first), held * 3 / 2);
    // Neither the queue nor a build holds the model no longer shown: it goes with its stand-ins.
    const std::weak_ptr<const Mesh> gone = second;
    second.reset();
    EXPECT_TRUE(gone.expired());
}

}  // namespace
}  // namespace igstudio
