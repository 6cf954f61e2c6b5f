#include <cmath>

#include "render_fixture.hpp"

namespace igstudio {
namespace {

using Projections = RenderTest;

// The chess board seen face-on: from the default yaw 35 and pitch 25, seven steps left and five
// down (5 degrees each) look straight along -Z; the board in the plane z = 0 is shown (framed)
// from there, so its plane passes through the target (framing centres the picture by moving
// the target in the view plane).
constexpr const char* kBoardFaceOn =
    "Left Left Left Left Left Left Left Down Down Down Down Down 8";

// Width in pixels of what is not background in the middle row.
int widthOnMiddleRow(const RgbaImage& image) {
    const std::uint8_t* background = image.at(0, 0);
    const int y = image.height / 2;
    int left = image.width;
    int right = -1;
    for (int x = 0; x < image.width; ++x) {
        if (!samePixel(image.at(x, y), background)) {
            left = std::min(left, x);
            right = std::max(right, x);
        }
    }
    return right - left + 1;
}

Viewer& faceOnBoard(Viewer& viewer) {
    viewer.setAxesVisible(false);
    return viewer;
}

TEST_F(Projections, BoardFaceOnAtStart) {
    Viewer viewer;
    replay(faceOnBoard(viewer), kBoardFaceOn);
    EXPECT_EQ(viewer.camera().yawDegrees(), 0.0F);
    EXPECT_EQ(viewer.camera().pitchDegrees(), 0.0F);
    const int width = widthOnMiddleRow(draw(viewer));
    EXPECT_GT(width, 100);
    EXPECT_LT(width, 700);
}

TEST_F(Projections, BoardKeepsItsWidthAcrossPerspectiveToParallel) {
    for (const char* zoom : {"", "wheel:3", "PgUp PgUp", "wheel:-2", "PgDown wheel:4"}) {
        Viewer viewer;
        replay(faceOnBoard(viewer), std::string(kBoardFaceOn) + " " + zoom);
        const int perspective = widthOnMiddleRow(draw(viewer));
        replay(viewer, "V");
        ASSERT_EQ(viewer.camera().projection(), Projection::Parallel);
        const int parallel = widthOnMiddleRow(draw(viewer));
        EXPECT_LE(std::abs(parallel - perspective), perspective / 100) << zoom;
    }
}

TEST_F(Projections, PerspectiveParallelPerspectiveGivesBackTheFirstFrame) {
    for (const char* keys : {"2", "5 F4 drag:40,30 wheel:2", "7 9", kBoardFaceOn}) {
        Viewer viewer;
        replay(viewer, keys);
        const RgbaImage first = draw(viewer);
        replay(viewer, "V");
        const RgbaImage parallel = draw(viewer);
        replay(viewer, "C");
        EXPECT_EQ(draw(viewer).pixels, first.pixels) << keys;
        if (std::string_view(keys) != kBoardFaceOn) {
            // A solid seen obliquely does change shape: the switch did something.
            EXPECT_NE(parallel.pixels, first.pixels) << keys;
        }
    }
}

TEST_F(Projections, WheelScalesTheParallelView) {
    Viewer viewer;
    replay(faceOnBoard(viewer), std::string(kBoardFaceOn) + " V");
    const int before = widthOnMiddleRow(draw(viewer));
    const float distance = viewer.camera().distance();
    replay(viewer, "wheel:2");
    // Two notches: the distance, and with it the parallel view's half-height, times 0.81.
    EXPECT_FLOAT_EQ(viewer.camera().distance(), distance * 0.81F);
    const int closer = widthOnMiddleRow(draw(viewer));
    EXPECT_NEAR(static_cast<double>(closer) / before, 1.0 / 0.81, 0.01);
    replay(viewer, "wheel:-2 PgDown");
    const int farther = widthOnMiddleRow(draw(viewer));
    EXPECT_NEAR(static_cast<double>(farther) / before, 0.9, 0.01);
}

}  // namespace
}  // namespace igstudio
