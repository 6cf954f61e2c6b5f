#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene/replay.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

// The world-space centre of copy `object` of the array, from the frame's own model matrices.
glm::vec3 copyCentre(const Frame& frame, std::uint32_t object) {
    for (const DrawItem& item : frame.items) {
        if (item.pickObject == object) {
            return glm::vec3(item.model * glm::vec4(computeBounds(*item.mesh).center(), 1.0F));
        }
    }
    ADD_FAILURE() << "no copy " << object;
    return glm::vec3(0.0F);
}

std::optional<PickHit> hitOnObject(const Frame& frame, std::uint32_t object) {
    for (std::uint32_t i = 0; i < frame.items.size(); ++i) {
        if (frame.items[i].pickObject == object) {
            return PickHit{i, 3};
        }
    }
    return std::nullopt;
}

TEST(ArraySelection, PickingACopyGlidesTheTargetToIt) {
    Viewer viewer;
    viewer.pressKey("2");
    viewer.pressKey("9");
    const glm::vec3 centre = viewer.camera().target();
    const float distance = viewer.camera().distance();
    const Frame frame = viewer.buildFrame();
    viewer.applyPick(hitOnObject(frame, 8), frame);
    ASSERT_TRUE(viewer.selection().has_value());
    EXPECT_EQ(viewer.selection()->object, 8U);
    EXPECT_EQ(viewer.selection()->triangle, 3U);
    EXPECT_TRUE(viewer.moving());
    EXPECT_EQ(viewer.camera().target(), centre);
    viewer.advanceTime(0.2);
    const glm::vec3 goal = copyCentre(frame, 8);
    const float partway = glm::length(goal - viewer.camera().target());
    EXPECT_GT(partway, 0.0F);
    EXPECT_LT(partway, glm::length(goal - centre));
    viewer.advanceTime(1.0);
    EXPECT_FALSE(viewer.moving());
    EXPECT_NEAR(glm::length(goal - viewer.camera().target()), 0.0F, 1e-5F);
    EXPECT_EQ(viewer.camera().distance(), distance);
    // Orbiting now turns around the picked copy.
    viewer.drag(150.0, 60.0);
    EXPECT_NEAR(glm::length(goal - viewer.camera().target()), 0.0F, 1e-5F);
    EXPECT_NEAR(glm::length(viewer.camera().eye() - goal), distance, 1e-4F * distance);
}

TEST(ArraySelection, WaitTokensAnimateTheGlideWithoutAnimationOn) {
    Viewer viewer;
    replayEvents(viewer, parseInputEvents("5 9 +"), nullptr, std::cout);
    const Frame frame = viewer.buildFrame();
    viewer.applyPick(hitOnObject(frame, 0), frame);
    EXPECT_FALSE(viewer.animating());
    replayEvents(viewer, parseInputEvents("wait:0.1 wait:0.1 wait:0.1 wait:0.1 wait:0.1"), nullptr,
                 std::cout);
    EXPECT_NEAR(glm::length(copyCentre(frame, 0) - viewer.camera().target()), 0.0F, 1e-5F);
}

TEST(ArraySelection, BackgroundKeepsTheTargetAndArrayKeysReframe) {
    Viewer viewer;
    viewer.pressKey("2");
    viewer.pressKey("9");
    const glm::vec3 centre = viewer.camera().target();
    Frame frame = viewer.buildFrame();
    viewer.applyPick(hitOnObject(frame, 2), frame);
    viewer.advanceTime(1.0);
    const glm::vec3 picked = viewer.camera().target();
    EXPECT_GT(glm::length(picked - centre), 0.1F);
    viewer.applyPick(std::nullopt, frame);
    EXPECT_FALSE(viewer.selection().has_value());
    viewer.advanceTime(1.0);
    EXPECT_EQ(viewer.camera().target(), picked);
    // A new array size frames the whole array again.
    viewer.pressKey("+");
    viewer.pressKey("-");
    EXPECT_EQ(viewer.camera().target(), centre);
}

TEST(ArraySelection, ASingleObjectKeepsItsTarget) {
    Viewer viewer;
    viewer.pressKey("5");
    const glm::vec3 centre = viewer.camera().target();
    const Frame frame = viewer.buildFrame();
    viewer.applyPick(PickHit{0, 10}, frame);
    EXPECT_TRUE(viewer.selection().has_value());
    EXPECT_FALSE(viewer.moving());
    EXPECT_EQ(viewer.camera().target(), centre);
}

TEST(ArraySelection, ArraySpacingDoesNotFollowTheCranesPose) {
    Viewer viewer;
    viewer.pressKey("7");
    viewer.pressKey("9");
    const Frame before = viewer.buildFrame();
    for (int i = 0; i < 6; ++i) {
        viewer.pressKey("Q");
        viewer.pressKey("S");
    }
    const Frame after = viewer.buildFrame();
    EXPECT_EQ(before.items.size(), after.items.size());
    // Each copy's root part sits where it sat: only the DOFs moved.
    const std::size_t perCopy = before.items.size() / 9;
    for (std::size_t copy = 0; copy < 9; ++copy) {
        EXPECT_EQ(before.items[copy * perCopy].model[3], after.items[copy * perCopy].model[3]);
    }
}

}  // namespace
}  // namespace igstudio
