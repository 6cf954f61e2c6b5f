#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/primitives.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace framing_test {

// What a user sees first (issue 15, items 1-3 and 9; issue 23, items 6 and 9), read from
// pixels: every object fills 75-90% of the view's binding side in both projections at two
// window shapes, Home gives back the first frame, a pan moves the picture by the dragged pixels.

// The box of the pixels that differ from the background (the top-left corner).
struct PixelBox {
    int left = 0;
    int top = 0;
    int right = -1;
    int bottom = -1;
    [[nodiscard]] bool empty() const { return right < left; }
};

PixelBox objectBox(const RgbaImage& image) {
    const std::uint8_t* background = image.at(0, 0);
    PixelBox box{image.width, image.height, -1, -1};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (!samePixel(image.at(x, y), background)) {
                box.left = std::min(box.left, x);
                box.right = std::max(box.right, x);
                box.top = std::min(box.top, y);
                box.bottom = std::max(box.bottom, y);
            }
        }
    }
    return box;
}

// The share of the binding side the object spans: the larger of its width and height shares.
double fill(const PixelBox& box, const RgbaImage& image) {
    const double width = static_cast<double>(box.right - box.left + 1) / image.width;
    const double height = static_cast<double>(box.bottom - box.top + 1) / image.height;
    return std::max(width, height);
}

bool touchesTheBorder(const PixelBox& box, const RgbaImage& image) {
    return box.left <= 0 || box.top <= 0 || box.right >= image.width - 1 ||
           box.bottom >= image.height - 1;
}

std::shared_ptr<const Mesh> loadWithNormals(const std::string& file) {
    Mesh mesh = readPly(file).mesh;
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

class Framing : public RenderTest {};

TEST_F(Framing, EveryObjectFillsTheViewInBothProjectionsAtTwoShapes) {
    struct Case {
        const char* keys;
        double least;  // the crane frames the box of all its poses, so it may fill less
    };
    const Case cases[] = {{"1", 0.75},   {"2", 0.75},     {"3", 0.75},  {"4", 0.75},
                          {"5", 0.75},   {"6", 0.75},     {"7", 0.6},   {"8", 0.75},
                          {"2 9", 0.75}, {"5 9 +", 0.75}, {"7 9", 0.6}, {"6 F4", 0.75}};
    const auto cow = loadWithNormals(std::string(IGSTUDIO_DATA_MODELS) + "/meshes/cow.ply");
    const int sizes[][2] = {{800, 600}, {480, 800}};
    for (const auto& size : sizes) {
        for (const char* projection : {"c", "v"}) {
            for (const Case& item : cases) {
                Viewer viewer;
                viewer.setAxesVisible(false);
                viewer.setLoadedModel(cow, "cow");
                viewer.setViewportSize(size[0], size[1]);
                replay(viewer, std::string(projection) + " " + item.keys);
                const RgbaImage image = draw(viewer);
                const PixelBox box = objectBox(image);
                const std::string what = std::string(item.keys) + " " + projection + " at " +
                                         std::to_string(size[0]) + "x" + std::to_string(size[1]);
                ASSERT_FALSE(box.empty()) << what;
                EXPECT_FALSE(touchesTheBorder(box, image)) << what;
                EXPECT_GE(fill(box, image), item.least) << what;
                EXPECT_LE(fill(box, image), 0.9) << what;
            }
        }
    }
}

TEST_F(Framing, ModelsAtOneE19AndOfSizeOneEMinus8FillTheView) {
    for (const float scale : {1e19F, -1e19F, 1e-8F}) {
        Mesh mesh = makeCube();
        for (glm::vec3& position : mesh.positions) {
            position *= scale;
        }
        Viewer viewer;
        viewer.setAxesVisible(false);
        viewer.setLoadedModel(std::make_shared<const Mesh>(std::move(mesh)), "extreme");
        for (const char* keys : {"6", "v"}) {
            replay(viewer, keys);
            const RgbaImage image = draw(viewer);
            const PixelBox box = objectBox(image);
            ASSERT_FALSE(box.empty()) << scale << " " << keys;
            EXPECT_GE(fill(box, image), 0.75) << scale << " " << keys;
            EXPECT_LE(fill(box, image), 0.9) << scale << " " << keys;
        }
    }
}

TEST_F(Framing, HomeGivesBackTheFirstFramePixelForPixel) {
    for (const char* keys : {"2", "5 F4", "7 F3", "2 9", "v 3"}) {
        Viewer viewer;
        replay(viewer, keys);
        const RgbaImage first = draw(viewer);
        replay(viewer, "Left Up Up drag:40,-17 wheel:3 pan:35,-20 PgDown pan:-3,9 Home");
        const RgbaImage again = draw(viewer);
        ASSERT_EQ(again.pixels.size(), first.pixels.size());
        EXPECT_TRUE(again.pixels == first.pixels) << keys;
        // And the moves did change the picture.
        replay(viewer, "pan:35,-20");
        EXPECT_FALSE(draw(viewer).pixels == first.pixels) << keys;
    }
}

TEST_F(Framing, APanMovesThePictureByTheDraggedPixelsInBothProjections) {
    // The chess board framed face-on lies in the plane through the target, where a pan is exact.
    const std::string faceOn = "Left Left Left Left Left Left Left Down Down Down Down Down 8";
    for (const char* projection : {"c", "v"}) {
        Viewer viewer;
        viewer.setAxesVisible(false);
        replay(viewer, faceOn + " " + projection);
        const PixelBox before = objectBox(draw(viewer));
        replay(viewer, "pan:40,-25");
        const PixelBox after = objectBox(draw(viewer));
        EXPECT_NEAR(after.left - before.left, 40, 1) << projection;
        EXPECT_NEAR(after.right - before.right, 40, 1) << projection;
        EXPECT_NEAR(after.top - before.top, -25, 1) << projection;
        EXPECT_NEAR(after.bottom - before.bottom, -25, 1) << projection;
    }
}

TEST_F(Framing, APanKeepsPickingRight) {
    // The cube's centre pixel picks the same triangle once the view and the cursor have both
    // moved by the same pan.
    Viewer viewer;
    replay(viewer, "Left Left Left Left Left Left Left Down Down Down Down Down 8");
    const std::string before = replay(viewer, "pick:350,330");
    replay(viewer, "pan:60,-40");
    EXPECT_EQ(replay(viewer, "pick:410,290"), before);
    EXPECT_NE(before, "pick: none\n");
}

TEST_F(Framing, AtTheClosestZoomTheEyeIsOutsideTheSphereInBothProjections) {
    Viewer viewer;
    replay(viewer, "5 F4 wheel:900");
    const int pixels = viewer.viewportWidth() * viewer.viewportHeight();
    EXPECT_GT(coverage(draw(viewer)), pixels * 95 / 100);
    replay(viewer, "v");
    EXPECT_GT(coverage(draw(viewer)), pixels * 95 / 100);
}

TEST_F(Framing, LightOneAloneLightsTheSideTheCameraSees) {
    Viewer viewer;
    viewer.setAxesVisible(false);
    replay(viewer, "5 F4 j");
    const RgbaImage image = draw(viewer);
    const std::uint8_t* background = image.at(0, 0);
    int sphere = 0;
    int magenta = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* pixel = image.at(x, y);
            if (samePixel(pixel, background)) {
                continue;
            }
            ++sphere;
            magenta += pixel[0] > pixel[1] + 40 && pixel[2] > pixel[1] + 40 ? 1 : 0;
        }
    }
    ASSERT_GT(sphere, 0);
    EXPECT_GT(magenta, sphere / 2) << magenta << " of " << sphere;
}

}  // namespace framing_test
}  // namespace igstudio
