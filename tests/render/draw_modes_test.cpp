#include <set>
#include <sstream>
#include <tuple>

#include "render_fixture.hpp"

namespace igstudio {
namespace {

using DrawModes = RenderTest;

Viewer& small(Viewer& viewer) {
    viewer.setViewportSize(200, 150);
    return viewer;
}

TEST_F(DrawModes, DefaultFrameHasLightBackgroundAndTheObjectInTheMiddle) {
    Viewer viewer;
    const RgbaImage image = draw(small(viewer));
    ASSERT_EQ(image.width, 200);
    ASSERT_EQ(image.height, 150);
    const std::uint8_t* corner = image.at(0, 0);
    EXPECT_GT(corner[0], 200);
    EXPECT_GT(corner[1], 200);
    EXPECT_GT(corner[2], 200);
    EXPECT_FALSE(samePixel(image.at(100, 75), corner));
    // About half the view: the object spans between a quarter and three quarters of the height.
    int top = image.height;
    int bottom = -1;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (!samePixel(image.at(x, y), corner)) {
                top = std::min(top, y);
                bottom = std::max(bottom, y);
            }
        }
    }
    const int span = bottom - top + 1;
    EXPECT_GT(span, image.height / 4);
    EXPECT_LT(span, image.height * 3 / 4 + 10);
}

TEST_F(DrawModes, PointsAreSparserThanLinesAndLinesSparserThanFill) {
    Viewer fill;
    small(fill).setAxesVisible(false);
    fill.apply(Action::ShowCube);
    Viewer lines;
    small(lines).setAxesVisible(false);
    replay(lines, "2 f l");
    Viewer points;
    small(points).setAxesVisible(false);
    replay(points, "2 f p");
    const int fillCoverage = coverage(draw(fill));
    const int lineCoverage = coverage(draw(lines));
    const int pointCoverage = coverage(draw(points));
    EXPECT_GT(pointCoverage, 0);
    EXPECT_LT(pointCoverage, lineCoverage);
    EXPECT_LT(lineCoverage, fillCoverage);
}

TEST_F(DrawModes, NothingButBackgroundWhenEveryLayerIsOff) {
    Viewer viewer;
    small(viewer).setAxesVisible(false);
    replay(viewer, "f");
    EXPECT_EQ(coverage(draw(viewer)), 0);
}

TEST_F(DrawModes, LayersDrawTogether) {
    Viewer viewer;
    small(viewer).setAxesVisible(false);
    replay(viewer, "2 l p");
    const RgbaImage image = draw(viewer);
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            colours.insert({image.at(x, y)[0], image.at(x, y)[1], image.at(x, y)[2]});
        }
    }
    // Background, fill, the dark lines and the red points at least.
    EXPECT_GE(colours.size(), 4U);
}

TEST_F(DrawModes, ChessShowsTwoColoursWhereSolidShowsOne) {
    Viewer solid;
    small(solid).setAxesVisible(false);
    replay(solid, "2");
    Viewer chess;
    small(chess).setAxesVisible(false);
    replay(chess, "2 F2");
    const auto colours = [](const RgbaImage& image) {
        std::set<std::tuple<int, int, int>> found;
        const std::uint8_t* background = image.at(0, 0);
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                if (!samePixel(image.at(x, y), background)) {
                    found.insert({image.at(x, y)[0], image.at(x, y)[1], image.at(x, y)[2]});
                }
            }
        }
        return found;
    };
    // Counted on single-sampled frames: anti-aliasing blends the squares along their edges.
    renderer_->setAntialiasing(false);
    EXPECT_EQ(colours(draw(solid)).size(), 1U);
    EXPECT_EQ(colours(draw(chess)).size(), 2U);
    renderer_->setAntialiasing(true);
}

TEST_F(DrawModes, AxesAreRedGreenBlue) {
    Viewer viewer;
    small(viewer);
    replay(viewer, "f");
    const RgbaImage image = draw(viewer);
    bool red = false;
    bool green = false;
    bool blue = false;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            // Anti-aliased, a 1-pixel line between two pixel rows is half its colour in each:
            // the axis's channel stands out, the others do not reach the background's.
            red = red || (p[0] > p[1] + 60 && p[0] > p[2] + 60);
            green = green || (p[1] > p[0] + 50 && p[1] > p[2] + 50);
            blue = blue || (p[2] > p[0] + 60 && p[2] > p[1] + 50);
        }
    }
    EXPECT_TRUE(red);
    EXPECT_TRUE(green);
    EXPECT_TRUE(blue);
}

TEST_F(DrawModes, CameraKeysChangeTheFrameAndPgUpEnlargesTheObject) {
    Viewer base;
    small(base).setAxesVisible(false);
    replay(base, "2");
    Viewer turned;
    small(turned).setAxesVisible(false);
    replay(turned, "2 Left Left Up");
    Viewer closer;
    small(closer).setAxesVisible(false);
    replay(closer, "2 PgUp PgUp PgUp");
    Viewer farther;
    small(farther).setAxesVisible(false);
    replay(farther, "2 PgDown PgDown PgDown");
    const RgbaImage baseImage = draw(base);
    EXPECT_NE(draw(turned).pixels, baseImage.pixels);
    EXPECT_GT(coverage(draw(closer)), coverage(baseImage));
    EXPECT_LT(coverage(draw(farther)), coverage(baseImage));
}

TEST_F(DrawModes, SameKeysGiveTheSameImage) {
    Viewer first;
    small(first);
    replay(first, "2 l F2 Left Up PgUp");
    Viewer second;
    small(second);
    replay(second, "2 l F2 Left Up PgUp");
    EXPECT_EQ(draw(first).pixels, draw(second).pixels);
}

}  // namespace
}  // namespace igstudio
