#include "render_fixture.hpp"

namespace igstudio {
namespace {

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

}  // namespace
}  // namespace igstudio
