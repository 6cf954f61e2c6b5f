#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <memory>
#include <sstream>

#include "../common/finite_matrix.hpp"
#include "core/primitives.hpp"
#include "scene/input_event.hpp"
#include "scene/lighting.hpp"
#include "scene/replay.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace camera_limits_test {

// The camera at its extremes (issue 23, items 6, 8 and 9) and the view changes of issue 15
// (framing, Home, pan), checked on the viewer's state and matrices.

void replay(Viewer& viewer, const std::string& keys) {
    std::ostringstream log;
    replayEvents(viewer, parseInputEvents(keys), nullptr, log);
}

// Normalised device coordinates of a world point in the viewer's current frame.
glm::vec3 ndc(const Viewer& viewer, const glm::vec3& point) {
    const Frame frame = viewer.buildFrame();
    const glm::vec4 clip = frame.projection * frame.view * glm::vec4(point, 1.0F);
    return glm::vec3(clip) / clip.w;
}

// The share of the view's binding side that the mesh's vertices span (1 = edge to edge).
double fill(const Viewer& viewer, const Mesh& mesh) {
    glm::dvec2 low(1e300);
    glm::dvec2 high(-1e300);
    for (const glm::vec3& position : mesh.positions) {
        const glm::vec3 p = ndc(viewer, position);
        low = glm::min(low, glm::dvec2(p));
        high = glm::max(high, glm::dvec2(p));
    }
    EXPECT_GE(low.x, -1.0);
    EXPECT_GE(low.y, -1.0);
    EXPECT_LE(high.x, 1.0);
    EXPECT_LE(high.y, 1.0);
    return std::max(high.x - low.x, high.y - low.y) / 2.0;
}

Mesh scaledTetrahedron(float scale) {
    Mesh mesh = makeTetrahedron();
    for (glm::vec3& position : mesh.positions) {
        position *= scale;
    }
    return mesh;
}

TEST(CameraLimits, AModelAtOneE19AndOneOfSizeOneEMinus8FillTheView) {
    for (const float scale : {1e19F, 1e-8F, 1.0F}) {
        Viewer viewer;
        const Mesh mesh = scaledTetrahedron(scale);
        viewer.setLoadedModel(std::make_shared<const Mesh>(mesh), "scaled");
        for (const char* projection : {"c", "v"}) {
            replay(viewer, std::string("6 ") + projection);
            const Frame frame = viewer.buildFrame();
            EXPECT_TRUE(test::finite(frame.view)) << scale;
            EXPECT_TRUE(test::finite(frame.projection)) << scale;
            const double filled = fill(viewer, mesh);
            EXPECT_GE(filled, 0.74) << scale << " " << projection;
            EXPECT_LE(filled, 0.9) << scale << " " << projection;
        }
    }
}

TEST(CameraLimits, AHugeDragWrapsTheAngleAndLaterFramesStayFinite) {
    for (const char* keys : {"drag:2e39,0", "drag:0,2e39", "drag:-1e308,-1e308", "drag:1e300,5"}) {
        Viewer viewer;
        replay(viewer, keys);
        const Camera& camera = viewer.camera();
        EXPECT_TRUE(std::isfinite(camera.yawDegrees())) << keys;
        EXPECT_GE(camera.yawDegrees(), 0.0F) << keys;
        EXPECT_LT(camera.yawDegrees(), 360.0F) << keys;
        EXPECT_LE(std::abs(camera.pitchDegrees()), Camera::kMaxPitchDegrees) << keys;
        replay(viewer, "Left drag:10,10 pan:5,5 wheel:1");
        const Frame frame = viewer.buildFrame();
        EXPECT_TRUE(test::finite(frame.view)) << keys;
        EXPECT_TRUE(test::finite(frame.projection)) << keys;
    }
}

TEST(CameraLimits, HugeWheelTurnsGoAsFarAsTheLimitAllows) {
    Viewer reference;
    replay(reference, "5 wheel:900");
    const float closest = reference.camera().distance();
    EXPECT_FLOAT_EQ(closest, static_cast<float>(reference.camera().closestDistance()));
    for (const char* keys : {"5 wheel:1000", "5 wheel:1e308", "5 wheel:1e308 wheel:1e308"}) {
        Viewer viewer;
        replay(viewer, keys);
        EXPECT_EQ(viewer.camera().distance(), closest) << keys;
    }
    Viewer far;
    replay(far, "5 wheel:-900");
    const float farthest = far.camera().distance();
    EXPECT_FLOAT_EQ(farthest, 200.0F * far.camera().sceneRadius());
    for (const char* keys : {"5 wheel:-1000", "5 wheel:-1e308"}) {
        Viewer viewer;
        replay(viewer, keys);
        EXPECT_EQ(viewer.camera().distance(), farthest) << keys;
    }
}

bool insideBox(const glm::vec3& point, const glm::vec3& low, const glm::vec3& high) {
    return glm::all(glm::greaterThanEqual(point, low)) && glm::all(glm::lessThanEqual(point, high));
}

TEST(CameraLimits, TheClosestZoomKeepsTheEyeOutsideTheObjectsBounds) {
    // The sphere's box is [-1, 1]^3; the eye stays out of it whatever the angle or the pan.
    Viewer viewer;
    replay(viewer, "5 F4 wheel:900");
    for (int step = 0; step < 40; ++step) {
        EXPECT_FALSE(insideBox(viewer.camera().eye(), glm::vec3(-1.0F), glm::vec3(1.0F))) << step;
        replay(viewer, step % 3 == 0 ? "Left Up wheel:50" : "drag:37,-11 pan:3,4 wheel:900");
    }
    // C/V's size rule holds at the limit too: the parallel half-height is d * tan(fovy / 2).
    replay(viewer, "v");
    const Frame frame = viewer.buildFrame();
    const float aspect =
        static_cast<float>(viewer.viewportWidth()) / static_cast<float>(viewer.viewportHeight());
    EXPECT_NEAR(1.0F / frame.projection[1][1],
                viewer.camera().distance() * std::tan(glm::radians(Camera::kFovyDegrees) / 2.0F),
                1e-5F);
    EXPECT_NEAR(frame.projection[1][1] / frame.projection[0][0], aspect, 1e-5F);
}

TEST(CameraLimits, APanKeepsThePointUnderTheCursorAtTheTargetsDepth) {
    for (const char* projection : {"c", "v"}) {
        Viewer viewer;
        replay(viewer, std::string("2 Left Up ") + projection);
        const ViewAxes axes = viewer.camera().axes();
        // A point off the centre in the plane through the target that faces the camera.
        const glm::vec3 point =
            viewer.camera().target() + glm::vec3(0.3 * axes.right - 0.2 * axes.up);
        const glm::vec3 before = ndc(viewer, point);
        replay(viewer, "pan:40,-25");
        const glm::vec3 after = ndc(viewer, point);
        // NDC spans 2 over the view's width and height; screen y points down.
        EXPECT_NEAR((after.x - before.x) * viewer.viewportWidth() / 2.0F, 40.0F, 1e-3F);
        EXPECT_NEAR((before.y - after.y) * viewer.viewportHeight() / 2.0F, -25.0F, 1e-3F);
    }
}

TEST(CameraLimits, APanKeepsTheNoJumpRuleBetweenProjections) {
    Viewer viewer;
    replay(viewer, "8 pan:120,-70 wheel:2 pan:-20,33");
    const ViewAxes axes = viewer.camera().axes();
    const glm::vec3 point = viewer.camera().target() + glm::vec3(0.5 * axes.up + 0.25 * axes.right);
    const glm::vec3 perspective = ndc(viewer, point);
    replay(viewer, "v");
    const glm::vec3 parallel = ndc(viewer, point);
    EXPECT_NEAR(parallel.x, perspective.x, 1e-5F);
    EXPECT_NEAR(parallel.y, perspective.y, 1e-5F);
}

TEST(CameraLimits, AHugePanStopsAtItsLimitAndStaysFinite) {
    Viewer viewer;
    replay(viewer, "2 pan:1e300,-1e300");
    const Frame frame = viewer.buildFrame();
    EXPECT_TRUE(test::finite(frame.view));
    EXPECT_TRUE(test::finite(frame.projection));
    EXPECT_LE(glm::length(viewer.camera().target()),
              200.0F * viewer.camera().sceneRadius() * 1.0001F);
}

void expectSameView(const Viewer& a, const Viewer& b, const std::string& what) {
    const Frame first = a.buildFrame();
    const Frame second = b.buildFrame();
    EXPECT_EQ(first.view, second.view) << what;
    EXPECT_EQ(first.projection, second.projection) << what;
    EXPECT_EQ(first.eye, second.eye) << what;
}

TEST(CameraLimits, HomeGivesBackTheViewTheObjectWasShownWith) {
    for (const char* object : {"1", "5", "7", "8", "2 9"}) {
        Viewer shown;
        replay(shown, std::string(object) + " F3 l");
        Viewer moved;
        replay(moved, std::string(object) + " F3 l Left Up drag:33,-12 wheel:3 pan:25,-40 PgDown");
        replay(moved, "Home");
        expectSameView(shown, moved, object);
        EXPECT_EQ(moved.fillStyle(), FillStyle::FlatLit);
        EXPECT_TRUE(moved.layers().lines);
    }
    // The angles the object was shown from come back, and the projection is left as it is.
    Viewer shown;
    replay(shown, "Left Left 2 v");
    Viewer moved;
    replay(moved, "Left Left 2 v Right drag:50,50 Home");
    expectSameView(shown, moved, "after a turn before showing");
    EXPECT_EQ(moved.camera().projection(), Projection::Parallel);
    // In the array, a pick's glide towards a copy is undone too.
    Viewer array;
    replay(array, "2 9");
    Viewer picked;
    replay(picked, "2 9");
    Frame frame = picked.buildFrame();
    picked.applyPick(PickHit{static_cast<std::uint32_t>(frame.items.size() - 1), 0}, frame);
    picked.advanceTime(1.0);
    EXPECT_NE(picked.camera().target(), array.camera().target());
    replay(picked, "Home");
    expectSameView(array, picked, "after a pick in the array");
}

TEST(CameraLimits, AViewNotYetMovedIsFramedAnewForANewShape) {
    Viewer wide;
    replay(wide, "4");
    wide.setViewportSize(400, 800);
    Viewer tall;
    tall.setViewportSize(400, 800);
    replay(tall, "4");
    expectSameView(wide, tall, "resized before any move");
    // Once moved, a new shape keeps the camera; Home frames for the new shape.
    replay(wide, "Left");
    const float distance = wide.camera().distance();
    wide.setViewportSize(800, 300);
    EXPECT_EQ(wide.camera().distance(), distance);
    replay(wide, "Home");
    Viewer flat;
    flat.setViewportSize(800, 300);
    replay(flat, "4");
    expectSameView(flat, wide, "Home after a resize");
}

TEST(CameraLimits, LightOneStartsInFrontAboveAndToOneSide) {
    const Viewer viewer;
    const Frame frame = viewer.buildFrame();
    const glm::vec3 light = glm::vec3(frame.lights[1].position);
    const glm::vec3 towardsLight = glm::normalize(light - viewer.camera().target());
    const ViewAxes axes = viewer.camera().axes();
    EXPECT_GT(glm::dot(towardsLight, glm::vec3(axes.back)), 0.5F);  // in front
    EXPECT_GT(towardsLight.y, 0.4F);                                // above
    EXPECT_GT(glm::dot(towardsLight, glm::vec3(axes.up)), 0.0F);    // above the view centre
    EXPECT_GT(std::abs(glm::dot(towardsLight, glm::vec3(axes.right))), 0.3F);  // to one side
    // It still orbits: half a turn later it is behind the object.
    const Light turned =
        magentaOrbitingLight(viewer.camera().target(), 1.0F, std::numbers::pi_v<float>);
    const glm::vec3 behind = glm::normalize(glm::vec3(turned.position) - viewer.camera().target());
    EXPECT_LT(glm::dot(behind, glm::vec3(axes.back)), 0.0F);
}

}  // namespace camera_limits_test
}  // namespace igstudio
