#include "render_fixture.hpp"

namespace igstudio {
namespace overlay_test {

using Overlay = RenderTest;

constexpr int kWidth = 120;
constexpr int kHeight = 90;

// Transparent, with an opaque red 10 x 6 block at the top-left and a half-transparent black
// block at (40..49, 20..29).
RgbaImage testOverlay(int width, int height) {
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels.assign(static_cast<std::size_t>(width * height) * 4U, 0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y * width + x)) * 4U;
            if (x < 10 && y < 6) {
                p[0] = 255;
                p[3] = 255;
            } else if (x >= 40 && x < 50 && y >= 20 && y < 30) {
                p[3] = 128;
            }
        }
    }
    return image;
}

RgbaImage drawWith(Renderer& renderer, const Viewer& viewer) {
    Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
    renderer.render(viewer.buildFrame(), kWidth, kHeight, target.id());
    return target.readColour();
}

TEST_F(Overlay, HDrawsTheOverlayImageOverTheFrameAndASecondHRemovesIt) {
    Renderer renderer;
    renderer.setOverlay(testOverlay(kWidth, kHeight));
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    const RgbaImage plain = drawWith(renderer, viewer);
    viewer.pressKey("h");
    const RgbaImage shown = drawWith(renderer, viewer);
    // Exactly the two blocks changed: the overlay is placed pixel for pixel from the top-left.
    EXPECT_EQ(differingPixels(plain, shown), 10 * 6 + 10 * 10);
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{9, 5}}) {
        EXPECT_EQ(shown.at(x, y)[0], 255);
        EXPECT_EQ(shown.at(x, y)[1], 0);
        EXPECT_EQ(shown.at(x, y)[2], 0);
        EXPECT_EQ(shown.at(x, y)[3], 255);
    }
    // Half-transparent black halves the background, and the frame stays opaque.
    const std::uint8_t* under = plain.at(45, 25);
    const std::uint8_t* over = shown.at(45, 25);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(over[c], under[c] * 127 / 255, 1) << c;
    }
    EXPECT_EQ(over[3], 255);
    EXPECT_TRUE(samePixel(shown.at(10, 0), plain.at(10, 0)));
    EXPECT_TRUE(samePixel(shown.at(0, 6), plain.at(0, 6)));
    viewer.pressKey("h");
    EXPECT_EQ(differingPixels(plain, drawWith(renderer, viewer)), 0);
}

TEST_F(Overlay, OverATransparentBackgroundBothPanelsKeepTheirOwnOpacity) {
    // Issue 32, item 1: the help overlay and the inspect-a-pixel box were as transparent as the
    // background under them (alpha 0), so only the text crossing the model showed. Every pixel's
    // alpha is the panel's over the frame's: a + (1 - a) * under.
    const RgbaImage help = testOverlay(kWidth, kHeight);
    const RgbaImage box = testOverlay(60, 40);
    const int boxLeft = 30;
    const int boxTop = 15;
    Renderer renderer;
    renderer.setOverlay(help);
    renderer.setInspectionBox(box, boxLeft, boxTop);
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    viewer.setTransparentBackground(true);
    const auto drawFrame = [&](bool helpShown, bool boxShown) {
        Frame frame = viewer.buildFrame();
        frame.helpOverlay = helpShown;
        frame.inspectionBox = boxShown;
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer.render(frame, kWidth, kHeight, target.id());
        return target.readColour();
    };
    const RgbaImage plain = drawFrame(false, false);
    int overBackground = 0;
    for (const bool helpShown : {true, false}) {
        const RgbaImage shown = drawFrame(helpShown, !helpShown);
        const RgbaImage& panel = helpShown ? help : box;
        const int left = helpShown ? 0 : boxLeft;
        const int top = helpShown ? 0 : boxTop;
        for (int y = 0; y < panel.height; ++y) {
            for (int x = 0; x < panel.width; ++x) {
                const int a = panel.at(x, y)[3];
                const int under = plain.at(left + x, top + y)[3];
                overBackground += a > 0 && under == 0 ? 1 : 0;
                EXPECT_NEAR(shown.at(left + x, top + y)[3], a + (255 - a) * under / 255, 1)
                    << helpShown << " " << x << "," << y;
            }
        }
        // The opaque red block keeps its colour.
        EXPECT_EQ(shown.at(left + 2, top + 2)[0], 255) << helpShown;
    }
    EXPECT_GT(overBackground, 0);
}

TEST_F(Overlay, ASmallerImageHangsFromTheTopEdge) {
    Renderer renderer;
    renderer.setOverlay(testOverlay(kWidth / 2, kHeight / 3));
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.pressKey("h");
    const RgbaImage shown = drawWith(renderer, viewer);
    EXPECT_EQ(shown.at(0, 0)[0], 255);
    EXPECT_EQ(shown.at(9, 5)[1], 0);
    EXPECT_FALSE(shown.at(0, 6)[0] == 255 && shown.at(0, 6)[1] == 0);
}

TEST_F(Overlay, WithoutAnImageHDrawsNothingExtra) {
    Renderer renderer;
    EXPECT_FALSE(renderer.hasOverlay());
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    const RgbaImage plain = drawWith(renderer, viewer);
    viewer.pressKey("h");
    EXPECT_EQ(differingPixels(plain, drawWith(renderer, viewer)), 0);
}

}  // namespace overlay_test
}  // namespace igstudio
