#include <set>
#include <string>

#include "render_fixture.hpp"
#include "screen_triangles.hpp"

namespace igstudio {
namespace picking_test {

std::string pickToken(int x, int y) {
    return "pick:" + std::to_string(x) + "," + std::to_string(y);
}

std::string expectedLine(const ScreenTriangle& triangle) {
    return "pick: object " + std::to_string(triangle.object) + " triangle " +
           std::to_string(triangle.triangle) + "\n";
}

class Picking : public RenderTest {
  protected:
    // Picks every visible triangle of the current object at its projected centroid and expects
    // exactly that triangle back. Returns how many were checked.
    static std::size_t expectEveryVisibleTrianglePicked(Viewer& viewer) {
        const Frame frame = viewer.buildFrame();
        std::size_t checked = 0;
        for (const DrawItem& item : frame.items) {
            for (const ScreenTriangle& triangle :
                 pickableTriangles(frame, item, viewer.viewportWidth(), viewer.viewportHeight())) {
                EXPECT_EQ(replay(viewer, pickToken(triangle.x, triangle.y)), expectedLine(triangle))
                    << "at " << triangle.x << "," << triangle.y;
                ++checked;
            }
        }
        return checked;
    }
};

TEST_F(Picking, CubeCentroidsGiveBackTheirTriangles) {
    Viewer viewer;
    replay(viewer, "2");
    // Three faces of the cube face the default camera: six triangles.
    EXPECT_EQ(expectEveryVisibleTrianglePicked(viewer), 6U);
}

TEST_F(Picking, SphereCentroidsGiveBackTheirTriangles) {
    Viewer viewer;
    replay(viewer, "5");
    EXPECT_GT(expectEveryVisibleTrianglePicked(viewer), 200U);
}

TEST_F(Picking, PicksFollowTheCameraAfterDragAndZoom) {
    Viewer viewer;
    replay(viewer, "2 drag:-60,40 wheel:2 PgUp");
    EXPECT_EQ(viewer.camera().yawDegrees(), 53.0F);
    EXPECT_EQ(expectEveryVisibleTrianglePicked(viewer), 6U);
    // Round to the back and below the cube: other triangles now.
    replay(viewer, "drag:-600,-200 wheel:-3");
    EXPECT_EQ(expectEveryVisibleTrianglePicked(viewer), 6U);
}

TEST_F(Picking, PicksInParallelProjection) {
    Viewer viewer;
    replay(viewer, "5 V wheel:1");
    EXPECT_GT(expectEveryVisibleTrianglePicked(viewer), 200U);
}

TEST_F(Picking, BackgroundIsNothingAndClearsTheSelection) {
    Viewer viewer;
    EXPECT_EQ(replay(viewer, "2 pick:400,300"), "pick: object 0 triangle 2\n");
    EXPECT_TRUE(viewer.selection().has_value());
    EXPECT_EQ(replay(viewer, "pick:3,3"), "pick: none\n");
    EXPECT_FALSE(viewer.selection().has_value());
    // Outside the view is nothing as well.
    EXPECT_EQ(replay(viewer, "pick:800,300 pick:400,600"), "pick: none\npick: none\n");
}

// Where the centre of copy `object` of the array lands on screen.
glm::vec2 copyCentreOnScreen(const Viewer& viewer, const Frame& frame, std::uint32_t object) {
    for (const DrawItem& item : frame.items) {
        if (item.pickObject == object) {
            const glm::vec3 centre(item.model *
                                   glm::vec4(computeBounds(*item.mesh).center(), 1.0F));
            return toScreen(frame, centre, viewer.viewportWidth(), viewer.viewportHeight());
        }
    }
    return glm::vec2(-1.0F);
}

TEST_F(Picking, ArrayPicksReturnTheObjectUnderTheCursor) {
    for (const char* keys : {"2 9", "5 9 + +", "2 9 + + + + + + +", "5 9 + + + + + + + V"}) {
        Viewer viewer;
        replay(viewer, keys);
        const Frame frame = viewer.buildFrame();
        const auto count = static_cast<std::uint32_t>(viewer.arraySize() * viewer.arraySize());
        for (std::uint32_t object = 0; object < count; object += 3) {
            // A fresh viewer for each pick: a pick moves the camera towards the picked copy.
            Viewer probe;
            replay(probe, keys);
            const glm::vec2 centre = copyCentreOnScreen(viewer, frame, object);
            const std::string line =
                replay(probe, pickToken(static_cast<int>(centre.x), static_cast<int>(centre.y)));
            EXPECT_TRUE(line.starts_with("pick: object " + std::to_string(object) + " triangle "))
                << keys << ": " << line;
        }
    }
}

TEST_F(Picking, ArrayPicksReturnExactTrianglesOfEachCopy) {
    Viewer viewer;
    replay(viewer, "2 9");
    const Frame frame = viewer.buildFrame();
    std::size_t checked = 0;
    for (const DrawItem& item : frame.items) {
        for (const ScreenTriangle& triangle :
             pickableTriangles(frame, item, viewer.viewportWidth(), viewer.viewportHeight())) {
            Viewer probe;
            replay(probe, "2 9");
            EXPECT_EQ(replay(probe, pickToken(triangle.x, triangle.y)), expectedLine(triangle));
            ++checked;
        }
    }
    // Each of the nine cubes shows at least two faces.
    EXPECT_GE(checked, 9U * 4U);
}

TEST_F(Picking, SelectedTriangleIsPureYellowInEveryFillStyle) {
    for (const char* style : {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8"}) {
        for (const char* keys : {"2", "2 9"}) {
            Viewer viewer;
            replay(viewer, std::string(keys) + " " + style);
            const Frame frame = viewer.buildFrame();
            const auto triangles =
                pickableTriangles(frame, frame.items[frame.items.size() / 2],
                                  viewer.viewportWidth(), viewer.viewportHeight());
            ASSERT_FALSE(triangles.empty());
            const ScreenTriangle& target = triangles.front();
            replay(viewer, pickToken(target.x, target.y));
            const RgbaImage image = draw(viewer);
            const std::uint8_t* pixel = image.at(target.x, target.y);
            EXPECT_EQ(pixel[0], 255) << keys << " " << style;
            EXPECT_EQ(pixel[1], 255) << keys << " " << style;
            EXPECT_EQ(pixel[2], 0) << keys << " " << style;
        }
    }
}

int yellowPixels(const RgbaImage& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            count += p[0] == 255 && p[1] == 255 && p[2] == 0 ? 1 : 0;
        }
    }
    return count;
}

TEST_F(Picking, BackgroundClickRemovesTheYellowTriangle) {
    Viewer viewer;
    replay(viewer, "2 F3 pick:400,300");
    EXPECT_GT(yellowPixels(draw(viewer)), 1000);
    replay(viewer, "pick:2,2");
    EXPECT_EQ(yellowPixels(draw(viewer)), 0);
}

TEST_F(Picking, SelectedArrayObjectIsHighlighted) {
    Viewer viewer;
    replay(viewer, "2 9");
    const RgbaImage before = draw(viewer);
    replay(viewer, "pick:400,300");
    ASSERT_TRUE(viewer.selection().has_value());
    EXPECT_EQ(viewer.selection()->object, 4U);
    // Nothing moved yet (the glide needs time), so only the middle copy changed colour.
    const RgbaImage after = draw(viewer);
    int changedLeft = 0;
    int changedElsewhere = 0;
    for (int y = 0; y < after.height; ++y) {
        for (int x = 0; x < after.width; ++x) {
            const bool changed = !samePixel(before.at(x, y), after.at(x, y));
            (x < after.width / 3 ? changedLeft : changedElsewhere) += changed ? 1 : 0;
        }
    }
    EXPECT_EQ(changedLeft, 0);
    EXPECT_GT(changedElsewhere, 1000);
}

}  // namespace picking_test
}  // namespace igstudio
