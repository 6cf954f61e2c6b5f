#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../common/finite_matrix.hpp"
#include "scene/input_event.hpp"
#include "scene/replay.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace camera_paths_test {

// Issue 32, items 3 and 8, as properties over many states: the view is a function of the
// angles and the chosen distance (a full turn gives back the frame it started from, at every
// zoom), and a pan of any finite size stops at the pan limit in the drag's direction.

void replay(Viewer& viewer, const std::string& keys) {
    std::ostringstream log;
    replayEvents(viewer, parseInputEvents(keys), nullptr, log);
}

std::string repeated(const std::string& key, int times) {
    std::string keys;
    for (int i = 0; i < times; ++i) {
        keys += key + " ";
    }
    return keys;
}

void expectSameFrame(const Viewer& a, const Viewer& b, const std::string& what) {
    const Frame first = a.buildFrame();
    const Frame second = b.buildFrame();
    EXPECT_EQ(first.view, second.view) << what;
    EXPECT_EQ(first.projection, second.projection) << what;
    EXPECT_EQ(first.eye, second.eye) << what;
}

// The states the turns start from: every object, both projections, alone and in an array,
// panned and not, at zooms from none to the closest the box allows.
std::vector<std::string> startingStates() {
    std::vector<std::string> states;
    for (const char* object : {"1", "2", "3", "5", "6", "7", "8", "2 9", "7 9 +"}) {
        for (const char* projection : {"c", "v"}) {
            for (const int zoom : {0, 3, 10, 25, 60}) {
                states.push_back(std::string(object) + " " + projection + " " +
                                 repeated("PgUp", zoom));
            }
        }
    }
    states.emplace_back("1 Up Up Up PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp");
    states.emplace_back("6 wheel:40 Down Down");
    states.emplace_back("2 pan:30,-20 wheel:30");
    states.emplace_back("8 Left Left wheel:900");
    return states;
}

TEST(CameraPaths, AFullTurnGivesBackTheFrameAtEveryZoom) {
    // Paths whose turns add up to nothing: round the vertical axis once either way, up and back
    // down inside the pitch limits, and there and back.
    const std::vector<std::string> turns = {
        repeated("Right", 72),
        repeated("Left", 72),
        repeated("Up", 6) + repeated("Down", 12) + repeated("Up", 6),
        repeated("Left", 20) + repeated("Up", 4) + repeated("Right", 20) + repeated("Down", 4),
        repeated("Right", 36) + repeated("Down", 5) + repeated("Right", 36) + repeated("Up", 5),
    };
    for (const std::string& state : startingStates()) {
        for (const std::string& turn : turns) {
            Viewer before;
            replay(before, state);
            Viewer after;
            replay(after, state + " " + turn);
            expectSameFrame(before, after, state + "| " + turn.substr(0, 40));
        }
    }
}

TEST(CameraPaths, TheEyeStaysOutsideTheBoxAndComesBackToTheChosenDistance) {
    // Zoomed in on the long chess board, turning pushes the eye out where the board is in the
    // way; the distance comes back when the board no longer is, and never depends on the path.
    Viewer viewer;
    replay(viewer, "8 wheel:900");
    const Bounds board = computeBounds(*viewer.currentObjectItems().front().mesh);
    const float chosen = viewer.camera().distance();
    std::vector<float> distances;
    for (int step = 0; step < 72; ++step) {
        replay(viewer, "Right");
        distances.push_back(viewer.camera().distance());
        const glm::vec3 eye = viewer.camera().eye();
        EXPECT_FALSE(glm::all(glm::greaterThan(eye, board.min)) &&
                     glm::all(glm::lessThan(eye, board.max)))
            << step;
    }
    EXPECT_EQ(distances.back(), chosen);
    for (int step = 0; step < 72; ++step) {
        replay(viewer, "Right");
        EXPECT_EQ(viewer.camera().distance(), distances[static_cast<std::size_t>(step)]) << step;
    }
}

TEST(CameraPaths, ATurntableFrameDependsOnlyOnItsAngle) {
    for (const char* state :
         {"6 PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp", "8 wheel:900", "7 v wheel:12"}) {
        Viewer coarse;
        replay(coarse, state);
        Viewer fine;
        replay(fine, state);
        const double first = coarse.camera().yaw();
        for (int k = 0; k <= 12; ++k) {
            coarse.setCameraYaw(first + 360.0 * k / 12);
            fine.setCameraYaw(first + 360.0 * (2 * k - 1) / 24);
            fine.setCameraYaw(first + 360.0 * (2 * k) / 24);
            expectSameFrame(coarse, fine, std::string(state) + " frame " + std::to_string(k));
        }
        Viewer start;
        replay(start, state);
        expectSameFrame(start, coarse, std::string(state) + " after the whole turn");
    }
}

// How far the target is from where it was, in units of the pan limit (200 scene radii).
double panReach(const Viewer& viewer, const glm::vec3& from) {
    return glm::length(glm::dvec3(viewer.camera().target()) - glm::dvec3(from)) /
           (200.0 * viewer.camera().sceneRadius());
}

TEST(CameraPaths, APanOfAnyFiniteSizeStopsAtTheLimitInTheDragsDirection) {
    const double largest = std::numeric_limits<double>::max();
    const std::vector<double> sizes = {1e6,   1e38,  1e154, 1e155,  1e200,
                                       1e300, 1e307, 1e308, largest};
    const std::vector<std::pair<double, double>> directions = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                                               {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
    for (const char* object : {"1", "2", "7", "8 v", "2 9"}) {
        for (const double size : sizes) {
            for (const auto& [sx, sy] : directions) {
                Viewer viewer;
                replay(viewer, object);
                const glm::vec3 start = viewer.camera().target();
                const ViewAxes axes = viewer.camera().axes();
                const double dx = sx * size;
                const double dy = sy * size;
                viewer.pan(dx, dy);
                const std::string what =
                    std::string(object) + " pan " + std::to_string(dx) + "," + std::to_string(dy);
                const Frame frame = viewer.buildFrame();
                ASSERT_TRUE(test::finite(frame.view)) << what;
                ASSERT_TRUE(test::finite(frame.projection)) << what;
                // At the limit (measured from the box's centre, which the framed target is
                // within a radius of: 1/200 of the limit)...
                EXPECT_NEAR(panReach(viewer, start), 1.0, 0.006) << what;
                // ...in the direction the target moves for that drag.
                const glm::dvec3 expected = glm::normalize(axes.up * sy - axes.right * sx);
                const glm::dvec3 moved =
                    glm::normalize(glm::dvec3(viewer.camera().target()) - glm::dvec3(start));
                EXPECT_GT(glm::dot(expected, moved), 0.999) << what;
                // A second pan the same way stays there.
                viewer.pan(dx, dy);
                EXPECT_NEAR(panReach(viewer, start), 1.0, 0.006) << what;
            }
        }
    }
}

TEST(CameraPaths, SmallPansAddUpAndStayWithinTheLimit) {
    Viewer viewer;
    replay(viewer, "2");
    const glm::vec3 start = viewer.camera().target();
    for (int step = 0; step < 200; ++step) {
        viewer.pan(step % 2 == 0 ? 3e3 : -1e3, 17.0 * (step % 5));
        EXPECT_LE(panReach(viewer, start), 1.006) << step;
    }
    Viewer once;
    replay(once, "2 pan:40,-25");
    Viewer twice;
    replay(twice, "2 pan:20,-12.5 pan:20,-12.5");
    EXPECT_NEAR(glm::length(once.camera().target() - twice.camera().target()), 0.0F, 1e-5F);
}

}  // namespace camera_paths_test
}  // namespace igstudio
