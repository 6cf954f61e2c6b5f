#include "scene/viewer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/primitives.hpp"
#include "scene/crane/crane.hpp"
#include "scene/input_event.hpp"
#include "scene/key_table.hpp"
#include "scene/replay.hpp"

namespace igstudio {
namespace {

TEST(KeyTable, LettersAreCaseInsensitiveAndUnknownKeysHaveNoBinding) {
    ASSERT_NE(findKeyBinding("P"), nullptr);
    EXPECT_EQ(findKeyBinding("P"), findKeyBinding("p"));
    EXPECT_EQ(findKeyBinding("pgup"), findKeyBinding("PgUp"));
    EXPECT_EQ(findKeyBinding("Insert"), nullptr);
    EXPECT_EQ(findKeyBinding("F13"), nullptr);
}

TEST(KeyTable, EveryKeyIsBoundOnceAndHasHelp) {
    const auto table = keyTable();
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_FALSE(table[i].help.empty()) << table[i].key;
        for (std::size_t j = i + 1; j < table.size(); ++j) {
            EXPECT_NE(table[i].key, table[j].key);
        }
    }
}

TEST(InputEvents, ParsesEveryTokenKind) {
    const auto events =
        parseInputEvents("  P F2 drag:10,-4 wheel:2 pick:400,300 wait:1.5  PgUp + pan:-3,7.5 home");
    ASSERT_EQ(events.size(), 10U);
    EXPECT_EQ(events[0].kind, InputEvent::Kind::Key);
    EXPECT_EQ(events[0].key, "p");
    EXPECT_EQ(events[1].key, "F2");
    EXPECT_EQ(events[2].kind, InputEvent::Kind::Drag);
    EXPECT_EQ(events[2].x, 10.0);
    EXPECT_EQ(events[2].y, -4.0);
    EXPECT_EQ(events[3].kind, InputEvent::Kind::Wheel);
    EXPECT_EQ(events[3].amount, 2.0);
    EXPECT_EQ(events[4].kind, InputEvent::Kind::Pick);
    EXPECT_EQ(events[4].x, 400.0);
    EXPECT_EQ(events[5].kind, InputEvent::Kind::Wait);
    EXPECT_EQ(events[5].amount, 1.5);
    EXPECT_EQ(events[6].key, "PgUp");
    EXPECT_EQ(events[7].key, "+");
    EXPECT_EQ(events[8].kind, InputEvent::Kind::Pan);
    EXPECT_EQ(events[8].x, -3.0);
    EXPECT_EQ(events[8].y, 7.5);
    EXPECT_EQ(events[9].kind, InputEvent::Kind::Key);
    EXPECT_EQ(events[9].key, "Home");
}

TEST(InputEvents, UnknownTokensAreErrorsThatNameThem) {
    for (const char* bad : {"jump", "drag:1", "pan:1", "pan:x,2", "pick:1;2", "wheel:x", "wait:-1",
                            "F99", "wait:nan"}) {
        try {
            (void)parseInputEvents(std::string("p ") + bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const std::invalid_argument& error) {
            EXPECT_NE(std::string(error.what()).find(bad), std::string::npos) << error.what();
        }
    }
}

TEST(Viewer, DefaultStateIsObjectOneSolidFillPerspective) {
    const Viewer viewer;
    EXPECT_EQ(viewer.object(), 1);
    EXPECT_TRUE(viewer.layers().fill);
    EXPECT_FALSE(viewer.layers().lines);
    EXPECT_FALSE(viewer.layers().points);
    EXPECT_EQ(viewer.fillStyle(), FillStyle::Solid);
    EXPECT_EQ(viewer.camera().projection(), Projection::Perspective);
    EXPECT_FALSE(viewer.animating());
    EXPECT_TRUE(viewer.axesVisible());
}

// Issue 23: --sides was ignored for objects 3 to 5 (the sphere kept 482 vertices).
TEST(Viewer, SolidSidesSetTheConeCylinderAndSphere) {
    Viewer viewer;
    auto vertices = [&viewer](int object) {
        viewer.pressKey(std::to_string(object));
        return viewer.currentObjectItems().at(0).mesh->vertexCount();
    };
    EXPECT_EQ(vertices(3), 32U + 2U);
    EXPECT_EQ(vertices(4), 2U * 32U + 2U);
    EXPECT_EQ(vertices(5), 15U * 32U + 2U);
    viewer.setSolidSides(3);
    EXPECT_EQ(vertices(3), 3U + 2U);       // base centre, a triangle, apex
    EXPECT_EQ(vertices(4), 2U * 3U + 2U);  // two triangles and their centres
    EXPECT_EQ(vertices(5), 3U + 2U);       // two rings: poles and the equator
    viewer.setSolidSides(100000);
    EXPECT_EQ(vertices(4), 2U * 100000U + 2U);
    EXPECT_EQ(vertices(5), 19U * 100000U + 2U);  // rings limited to 2 million vertices
}

TEST(Viewer, ObjectKeysSelectObjectsAndLayersToggle) {
    Viewer viewer;
    for (int object = 1; object <= 8; ++object) {
        EXPECT_TRUE(viewer.pressKey(std::to_string(object)));
        EXPECT_EQ(viewer.object(), object);
        EXPECT_GT(viewer.currentTriangleCount(), 0U);
    }
    viewer.pressKey("l");
    viewer.pressKey("p");
    viewer.pressKey("f");
    EXPECT_TRUE(viewer.layers().lines);
    EXPECT_TRUE(viewer.layers().points);
    EXPECT_FALSE(viewer.layers().fill);
    EXPECT_FALSE(viewer.pressKey("Insert"));
}

// A point cloud has nothing to fill: showing it turns its points on, whether it is loaded
// before or while object 6 is shown. A model with faces leaves the layers alone.
TEST(Viewer, ShowingAPointCloudTurnsItsPointsOn) {
    Mesh cloud;
    cloud.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    Mesh triangle = cloud;
    triangle.triangles = {{0, 1, 2}};

    Viewer viewer;
    viewer.setLoadedModel(std::make_shared<const Mesh>(triangle), "triangle");
    viewer.pressKey("6");
    EXPECT_FALSE(viewer.layers().points);
    viewer.setLoadedModel(std::make_shared<const Mesh>(cloud), "cloud");
    EXPECT_TRUE(viewer.layers().points);
    EXPECT_TRUE(viewer.layers().fill);  // untouched: p and f still toggle as before
    viewer.pressKey("p");
    EXPECT_FALSE(viewer.layers().points);
    viewer.pressKey("1");
    viewer.pressKey("6");
    EXPECT_TRUE(viewer.layers().points);

    Viewer other;
    other.setLoadedModel(std::make_shared<const Mesh>(cloud), "cloud");
    EXPECT_FALSE(other.layers().points);  // not shown yet
    other.pressKey("6");
    EXPECT_TRUE(other.layers().points);
}

TEST(Viewer, CameraKeysOrbitClampAtThePolesAndNeverReachTheTarget) {
    Viewer viewer;
    for (int i = 0; i < 100; ++i) {
        viewer.pressKey("Up");
    }
    EXPECT_FLOAT_EQ(viewer.camera().pitchDegrees(), Camera::kMaxPitchDegrees);
    for (int i = 0; i < 200; ++i) {
        viewer.pressKey("Down");
    }
    EXPECT_FLOAT_EQ(viewer.camera().pitchDegrees(), -Camera::kMaxPitchDegrees);
    for (int i = 0; i < 1000; ++i) {
        viewer.pressKey("PgUp");
    }
    const Camera& camera = viewer.camera();
    EXPECT_GT(camera.distance(), 0.0F);
    EXPECT_GT(glm::length(camera.eye() - camera.target()), 0.0F);
    const Frame frame = viewer.buildFrame();
    for (int i = 0; i < 16; ++i) {
        EXPECT_TRUE(std::isfinite(frame.view[i / 4][i % 4]));
        EXPECT_TRUE(std::isfinite(frame.projection[i / 4][i % 4]));
    }
    const float yaw = camera.yawDegrees();
    viewer.pressKey("Left");
    EXPECT_NE(camera.yawDegrees(), yaw);
}

TEST(Viewer, ObjectsAreFramedAlikeWhateverTheirSize) {
    Viewer viewer;
    viewer.pressKey("2");
    const float cubeDistance = viewer.camera().distance();
    const glm::vec3 cubeTarget = viewer.camera().target();
    // The same cube 500 times larger, far from the origin: the same picture, 500 times farther.
    Mesh big = makeCube();
    for (glm::vec3& position : big.positions) {
        position = position * 500.0F + glm::vec3(1000.0F, 2000.0F, -3000.0F);
    }
    viewer.setLoadedModel(std::make_shared<const Mesh>(big), "big");
    viewer.pressKey("6");
    EXPECT_NEAR(viewer.camera().distance(), 500.0F * cubeDistance, 1e-4F * 500.0F * cubeDistance);
    // The target is where the cube's was (framing centres the picture), scaled and moved.
    const glm::vec3 expected = cubeTarget * 500.0F + glm::vec3(1000.0F, 2000.0F, -3000.0F);
    EXPECT_LT(glm::distance(viewer.camera().target(), expected), 1e-2F);
}

TEST(Viewer, DofKeysMoveTheirDofAndSpeedKeysTheirSpeed) {
    Viewer viewer;
    viewer.pressKey("7");
    const auto values = [&] {
        return std::array<double, 3>{viewer.crane().dof(0).value(), viewer.crane().dof(1).value(),
                                     viewer.crane().dof(2).value()};
    };
    const char* keys[3][2] = {{"q", "w"}, {"s", "d"}, {"z", "x"}};
    for (int dof = 0; dof < 3; ++dof) {
        // Start away from both limits so either direction is free to move.
        viewer.pressKey(keys[dof][1]);
        const auto before = values();
        viewer.pressKey(keys[dof][0]);
        const auto after = values();
        for (int other = 0; other < 3; ++other) {
            if (other == dof) {
                EXPECT_NE(after[static_cast<std::size_t>(other)],
                          before[static_cast<std::size_t>(other)]);
            } else {
                EXPECT_EQ(after[static_cast<std::size_t>(other)],
                          before[static_cast<std::size_t>(other)]);
            }
        }
    }
    const char* speedKeys[3][2] = {{"e", "r"}, {"t", "y"}, {"u", "i"}};
    for (int dof = 0; dof < 3; ++dof) {
        const double speed = viewer.crane().dof(dof).speed();
        viewer.pressKey(speedKeys[dof][0]);
        EXPECT_GT(viewer.crane().dof(dof).speed(), speed);
        for (int i = 0; i < 100; ++i) {
            viewer.pressKey(speedKeys[dof][1]);
        }
        EXPECT_EQ(viewer.crane().dof(dof).speed(), 0.0);
    }
}

TEST(Viewer, AnimationIsTimeBasedAndOnlyRunsWhenOn) {
    Viewer still;
    still.pressKey("7");
    const double before = still.crane().dof(0).value();
    still.advanceTime(2.0);
    EXPECT_EQ(still.crane().dof(0).value(), before);

    Viewer once;
    Viewer inSteps;
    for (Viewer* viewer : {&once, &inSteps}) {
        viewer->pressKey("7");
        viewer->pressKey("a");
    }
    once.advanceTime(1.0);
    for (int i = 0; i < 4; ++i) {
        inSteps.advanceTime(0.25);
    }
    for (int dof = 0; dof < 3; ++dof) {
        EXPECT_NEAR(once.crane().dof(dof).value(), inSteps.crane().dof(dof).value(), 1e-9);
    }
    EXPECT_NE(once.crane().dof(0).value(), before);
}

TEST(Replay, PicksWithoutAGpuReportNone) {
    Viewer viewer;
    std::ostringstream log;
    replayEvents(viewer, parseInputEvents("2 pick:10,10"), {}, log);
    EXPECT_EQ(log.str(), "pick: none\n");
}

TEST(Replay, PicksAtAnyPositionOutsideTheImagePickNothing) {
    Viewer viewer;
    viewer.setViewportSize(64, 48);
    std::ostringstream log;
    std::vector<std::pair<int, int>> asked;
    const PickFunction pick = [&asked](const Frame&, int x, int y) -> std::optional<PickHit> {
        asked.emplace_back(x, y);
        return PickHit{0, 1};
    };
    replayEvents(viewer, parseInputEvents("pick:-1,-1 pick:0,47 pick:64,0 pick:-1e9,3 pick:63,0"),
                 pick, log);
    EXPECT_EQ(log.str(),
              "pick: none\npick: object 0 triangle 1\npick: none\npick: none\npick: object 0 "
              "triangle 1\n");
    EXPECT_EQ(asked, (std::vector<std::pair<int, int>>{{0, 47}, {63, 0}}));
}

TEST(Replay, PicksReportTheObjectAndTheFlattenedTriangle) {
    Viewer viewer;
    std::ostringstream log;
    const PickFunction pick = [](const Frame& frame, int, int) -> std::optional<PickHit> {
        return PickHit{static_cast<std::uint32_t>(frame.items.size() - 1), 3};
    };
    replayEvents(viewer, parseInputEvents("2 9 pick:1,1"), pick, log);
    EXPECT_EQ(log.str(), "pick: object 8 triangle 3\n");
    ASSERT_TRUE(viewer.selection().has_value());
    EXPECT_EQ(viewer.selection()->object, 8U);
}

}  // namespace
}  // namespace igstudio
