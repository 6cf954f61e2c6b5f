// A simulated day of animation at 60 frames a second, with every speed at its maximum: the state
// stays bounded, angles stay wrapped, and nothing the renderer would draw is ever NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "../common/finite_matrix.hpp"
#include "scene/crane/crane.hpp"
#include "scene/flatten.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

using test::finite;

void expectSane(const Viewer& viewer, double at) {
    for (const Dof& dof : viewer.crane().dofs()) {
        ASSERT_TRUE(std::isfinite(dof.value())) << dof.name() << " at " << at << " s";
        ASSERT_GE(dof.value(), dof.min()) << dof.name() << " at " << at << " s";
        if (dof.wraps()) {
            ASSERT_LT(dof.value(), dof.max()) << dof.name() << " at " << at << " s";
        } else {
            ASSERT_LE(dof.value(), dof.max()) << dof.name() << " at " << at << " s";
        }
        ASSERT_GE(dof.speed(), 0.0);
        ASSERT_LE(dof.speed(), dof.maxSpeed());
    }
    const Frame frame = viewer.buildFrame();
    ASSERT_TRUE(finite(frame.view) && finite(frame.projection)) << at << " s";
    ASSERT_FALSE(frame.items.empty());
    for (const DrawItem& item : frame.items) {
        ASSERT_TRUE(finite(item.model)) << at << " s";
    }
    // Light 1 orbits the object: it stays on its orbit, however long it has been going round.
    const glm::vec4 light = frame.lights[1].position;
    ASSERT_TRUE(std::isfinite(light.x) && std::isfinite(light.y) && std::isfinite(light.z));
    ASSERT_LT(glm::length(glm::vec3(light)), 100.0F) << at << " s";
    ASSERT_TRUE(std::isfinite(viewer.clock()));
}

Viewer& animatedCraneAtFullSpeed(Viewer& viewer) {
    viewer.pressKey("7");
    for (const char* faster : {"e", "t", "u"}) {
        for (int i = 0; i < 1000; ++i) {
            viewer.pressKey(faster);
        }
    }
    viewer.pressKey("a");
    return viewer;
}

TEST(LongRun, ADayAtSixtyFramesASecond) {
    Viewer viewer;
    animatedCraneAtFullSpeed(viewer);
    for (const Dof& dof : viewer.crane().dofs()) {
        ASSERT_EQ(dof.speed(), dof.maxSpeed()) << dof.name();
    }
    constexpr double kFrame = 1.0 / 60.0;
    constexpr int kFramesPerMinute = 60 * 60;
    for (int minute = 0; minute < 24 * 60; ++minute) {
        for (int i = 0; i < kFramesPerMinute; ++i) {
            viewer.advanceTime(kFrame);
        }
        expectSane(viewer, minute * 60.0);
    }
    EXPECT_NEAR(viewer.clock(), 86400.0, 1e-3);
}

TEST(LongRun, OneHugeStepAndHostileDurations) {
    Viewer viewer;
    animatedCraneAtFullSpeed(viewer);
    const double kNan = std::numeric_limits<double>::quiet_NaN();
    const double kInfinity = std::numeric_limits<double>::infinity();
    for (double seconds : {86400.0, 1e9, 1e300, -5.0, 0.0, kNan, kInfinity, -kInfinity, 1e-300}) {
        viewer.advanceTime(seconds);
        expectSane(viewer, seconds);
    }
}

TEST(LongRun, EveryObjectAndStyleAfterADay) {
    Viewer viewer;
    animatedCraneAtFullSpeed(viewer);
    viewer.advanceTime(86400.0);
    for (const char* key :
         {"1",  "2",  "3",    "4",  "5",  "6",  "7",  "8",  "9",  "+",  "+",  "F5",
          "F8", "v",  "PgUp", "Up", "Up", "Up", "Up", "Up", "Up", "Up", "Up", "Up",
          "Up", "Up", "Up",   "Up", "Up", "Up", "Up", "Up", "Up", "Up", "Up"}) {
        viewer.pressKey(key);
        viewer.advanceTime(1.0 / 60.0);
        expectSane(viewer, 86400.0);
    }
    EXPECT_LE(std::abs(viewer.camera().pitchDegrees()), Camera::kMaxPitchDegrees);
}

// Issue 23, item 7: wait:2e307 wrote 4998 nan vertices; speed x time overflowed to infinity.
TEST(LongRun, WaitsNearTheDoubleLimitKeepTheCraneFinite) {
    Viewer viewer;
    animatedCraneAtFullSpeed(viewer);
    for (double seconds : {2e307, 1e308, std::numeric_limits<double>::max(), 2e307}) {
        viewer.advanceTime(seconds);
        expectSane(viewer, seconds);
        const Mesh mesh = flattenItems(viewer.currentObjectItems());
        ASSERT_FALSE(mesh.positions.empty());
        for (const glm::vec3& p : mesh.positions) {
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
                << seconds << " s";
        }
    }
}

}  // namespace
}  // namespace igstudio
