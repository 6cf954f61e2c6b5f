#include <algorithm>
#include <string>
#include <vector>

#include "render_fixture.hpp"

namespace igstudio {
namespace {

using ArrayLayout = RenderTest;

// Every copy of the array drawn alone: how many copies cover each pixel, and whether any copy
// reaches the border of the view (then it would be cut off).
struct Occupancy {
    std::vector<int> copies;
    int copiesDrawn = 0;
    int copiesTouchingBorder = 0;
    int emptyCopies = 0;
    int top = 1 << 30;
    int bottom = -1;
};

Occupancy occupancy(const Viewer& viewer, const std::function<RgbaImage(const Frame&)>& render) {
    const Frame full = viewer.buildFrame();
    const int width = viewer.viewportWidth();
    const int height = viewer.viewportHeight();
    Occupancy result;
    result.copies.assign(static_cast<std::size_t>(width * height), 0);
    const auto objects = static_cast<std::uint32_t>(viewer.arraySize() * viewer.arraySize());
    for (std::uint32_t object = 0; object < objects; ++object) {
        Frame alone = full;
        std::erase_if(alone.items, [&](const DrawItem& item) { return item.pickObject != object; });
        const RgbaImage image = render(alone);
        int covered = 0;
        bool border = false;
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                if (samePixel(image.at(x, y), image.at(0, 0))) {
                    continue;
                }
                ++covered;
                ++result.copies[static_cast<std::size_t>(y * width + x)];
                border = border || x == 0 || y == 0 || x == width - 1 || y == height - 1;
                result.top = std::min(result.top, y);
                result.bottom = std::max(result.bottom, y);
            }
        }
        ++result.copiesDrawn;
        result.copiesTouchingBorder += border ? 1 : 0;
        result.emptyCopies += covered == 0 ? 1 : 0;
    }
    return result;
}

TEST_F(ArrayLayout, CopiesNeverOverlapAndAllFitInTheView) {
    for (const char* object : {"2", "5", "6", "7"}) {
        for (const char* size : {"- -", "", "+ + + + + + +"}) {
            Viewer viewer;
            viewer.setAxesVisible(false);
            replay(viewer, std::string(object) + " 9 " + size);
            const std::string what =
                std::string("object ") + object + " n " + std::to_string(viewer.arraySize());
            const Occupancy result = occupancy(viewer, [&](const Frame& frame) {
                Framebuffer target(Framebuffer::Kind::Colour, 800, 600);
                renderer_->render(frame, 800, 600, target.id());
                return target.readColour();
            });
            EXPECT_EQ(result.copiesDrawn, viewer.arraySize() * viewer.arraySize()) << what;
            EXPECT_EQ(result.emptyCopies, 0) << what;
            EXPECT_EQ(result.copiesTouchingBorder, 0) << what;
            EXPECT_EQ(std::ranges::count_if(result.copies, [](int n) { return n > 1; }), 0) << what;
            // Framed, not lost in the middle: an array spans more than half the height.
            EXPECT_GT(result.bottom - result.top, viewer.arraySize() > 1 ? 600 / 2 : 600 / 4)
                << what;
        }
    }
}

TEST_F(ArrayLayout, SizesAreOneThreeAndTen) {
    Viewer viewer;
    replay(viewer, "9 -");
    EXPECT_EQ(viewer.arraySize(), 2);
    replay(viewer, "- - -");
    EXPECT_EQ(viewer.arraySize(), 1);
    replay(viewer, "+ + + + + + + + + + + +");
    EXPECT_EQ(viewer.arraySize(), Viewer::kMaxArraySize);
}

TEST_F(ArrayLayout, PlusAndMinusOnlyMatterInArrayMode) {
    Viewer viewer;
    viewer.setAxesVisible(false);
    replay(viewer, "2");
    const RgbaImage single = draw(viewer);
    replay(viewer, "+ + -");
    EXPECT_EQ(viewer.arraySize(), 3);
    EXPECT_EQ(draw(viewer).pixels, single.pixels);
    replay(viewer, "9 +");
    EXPECT_EQ(viewer.arraySize(), 4);
    EXPECT_EQ(viewer.buildFrame().items.size(), 16U);
}

}  // namespace
}  // namespace igstudio
