// The three views that show how it works (docs/seeing-how-it-works.md), from their pixels:
// normals (n), the pick buffer (b) and the model's frames (g).
#include <cstdlib>
#include <glm/ext/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <map>
#include <set>
#include <string>

#include "core/normals.hpp"
#include "render_fixture.hpp"
#include "scene/crane/crane.hpp"
#include "scene/dof_colours.hpp"
#include "scene/pick_colour.hpp"
#include "scene/status_text.hpp"
#include "scene/up_axis.hpp"
#include "screen_triangles.hpp"

namespace igstudio {
namespace views_test {

// Whether some pixel within `radius` of (x, y) is within `tolerance` of `colour` per channel.
bool colourNear(const RgbaImage& image, int x, int y, int radius, const glm::vec3& colour,
                int tolerance = 40) {
    const glm::ivec3 wanted(glm::round(colour * 255.0F));
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            const int px = x + dx;
            const int py = y + dy;
            if (px < 0 || py < 0 || px >= image.width || py >= image.height) {
                continue;
            }
            const std::uint8_t* pixel = image.at(px, py);
            if (std::abs(pixel[0] - wanted.x) <= tolerance &&
                std::abs(pixel[1] - wanted.y) <= tolerance &&
                std::abs(pixel[2] - wanted.z) <= tolerance) {
                return true;
            }
        }
    }
    return false;
}

// Whether some pixel within `radius` of (x, y) differs from `plain` and is orange enough to be
// a face normal's line over the blue-grey fill (anti-aliased one-pixel lines are blended).
bool faceNormalNear(const RgbaImage& plain, const RgbaImage& image, int x, int y, int radius) {
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            if (x + dx < 0 || y + dy < 0 || x + dx >= image.width || y + dy >= image.height) {
                continue;
            }
            const std::uint8_t* pixel = image.at(x + dx, y + dy);
            if (!samePixel(pixel, plain.at(x + dx, y + dy)) && pixel[0] > pixel[2] + 50) {
                return true;
            }
        }
    }
    return false;
}

using Views = RenderTest;

TEST_F(Views, NormalsThreeTimesGiveBackTheSameFrame) {
    for (const char* object : {"2", "5", "7", "2 9"}) {
        Viewer viewer;
        replay(viewer, object);
        const RgbaImage plain = draw(viewer);
        replay(viewer, "n");
        const RgbaImage faces = draw(viewer);
        replay(viewer, "n");
        const RgbaImage vertices = draw(viewer);
        replay(viewer, "n");
        EXPECT_GT(differingPixels(plain, faces), 50) << object;
        EXPECT_GT(differingPixels(faces, vertices), 50) << object;
        EXPECT_EQ(differingPixels(plain, draw(viewer)), 0) << object;
    }
}

TEST_F(Views, FaceNormalsStartAtTheVisibleCentroids) {
    Viewer viewer;
    replay(viewer, "2");
    const RgbaImage plain = draw(viewer);
    replay(viewer, "n");
    const RgbaImage faces = draw(viewer);
    const Frame frame = viewer.buildFrame();
    const std::vector<ScreenTriangle> visible = pickableTriangles(
        frame, frame.items.front(), viewer.viewportWidth(), viewer.viewportHeight());
    ASSERT_EQ(visible.size(), 6U);
    for (const ScreenTriangle& triangle : visible) {
        EXPECT_TRUE(faceNormalNear(plain, faces, triangle.x, triangle.y, 2))
            << "triangle " << triangle.triangle;
    }
}

TEST_F(Views, TheCranesNormalsAreDrawnOnEveryPartInWorldSpace) {
    Viewer viewer;
    replay(viewer, "7");
    const RgbaImage plain = draw(viewer);
    replay(viewer, "n");
    const Frame frame = viewer.buildFrame();
    const RgbaImage faces = draw(viewer);
    // The foundation slab, a cube scaled flat (0.68 x 0.06 x 0.68): the normals of its visible
    // faces start at their centroids, where the mast does not hide them.
    const DrawItem& foundation = frame.items.front();
    std::size_t checked = 0;
    for (const ScreenTriangle& triangle : pickableTriangles(
             frame, foundation, viewer.viewportWidth(), viewer.viewportHeight(), 3.0F)) {
        EXPECT_TRUE(faceNormalNear(plain, faces, triangle.x, triangle.y, 2))
            << "triangle " << triangle.triangle;
        ++checked;
    }
    EXPECT_GE(checked, 4U);
}

// A part turned and then scaled unevenly, as the crane's are: its normals go through the normal
// matrix (they stay perpendicular to the faces) and are normalLength long in world units.
TEST_F(Views, NormalsStayPerpendicularAndOfTheirWorldLengthUnderUnevenScales) {
    Viewer viewer;
    replay(viewer, "2 n PgDown PgDown PgDown PgDown");
    Frame frame = viewer.buildFrame();
    const glm::mat4 model = glm::scale(glm::mat4(1.0F), glm::vec3(2.0F, 1.0F, 1.0F)) *
                            glm::rotate(glm::mat4(1.0F), glm::radians(45.0F), glm::vec3(0, 0, 1));
    frame.items.front().model = model;
    frame.axes = false;
    frame.layers.fill = false;  // only the lines: nothing hides a tip
    frame.normalLength = 0.8F;
    const int width = viewer.viewportWidth();
    const int height = viewer.viewportHeight();
    Framebuffer target(Framebuffer::Kind::Colour, width, height);
    renderer_->render(frame, width, height, target.id());
    const RgbaImage image = target.readColour();
    frame.normals = NormalsView::Off;
    renderer_->render(frame, width, height, target.id());
    const RgbaImage plain = target.readColour();
    // The cube's +z face: its world normal stays +z under any scale of x and y, so take +x.
    const Mesh& cube = *frame.items.front().mesh;
    const std::vector<glm::vec3> normals = faceNormals(cube);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
    std::size_t checked = 0;
    for (std::size_t t = 0; t < cube.triangles.size(); ++t) {
        if (normals[t] != glm::vec3(1, 0, 0)) {
            continue;
        }
        const glm::uvec3& corners = cube.triangles[t];
        const glm::vec3 centroid =
            (cube.positions[corners.x] + cube.positions[corners.y] + cube.positions[corners.z]) /
            3.0F;
        const glm::vec3 origin(model * glm::vec4(centroid, 1.0F));
        const glm::vec3 right =
            origin + frame.normalLength * glm::normalize(normalMatrix * normals[t]);
        // Turned by the model matrix itself the line would lean the other way.
        const glm::vec3 wrong =
            origin + frame.normalLength * glm::normalize(glm::mat3(model) * normals[t]);
        const glm::vec2 tip = toScreen(frame, right, width, height);
        // A fifth longer, past the tip, there is no line.
        const glm::vec2 past = toScreen(frame, origin + 1.2F * (right - origin), width, height);
        ASSERT_GT(glm::length(past - tip), 6.0F);
        EXPECT_FALSE(
            faceNormalNear(plain, image, static_cast<int>(past.x), static_cast<int>(past.y), 1))
            << t;
        const glm::vec2 wrongTip = toScreen(frame, wrong, width, height);
        ASSERT_GT(glm::length(tip - wrongTip), 20.0F);
        ASSERT_TRUE(tip.x >= 0.0F && tip.y >= 0.0F && tip.x < static_cast<float>(width) &&
                    tip.y < static_cast<float>(height));
        // The line's last pixels are at the tip, and none lies at the wrong tip.
        EXPECT_TRUE(
            faceNormalNear(plain, image, static_cast<int>(tip.x), static_cast<int>(tip.y), 2))
            << t;
        EXPECT_FALSE(faceNormalNear(plain, image, static_cast<int>(wrongTip.x),
                                    static_cast<int>(wrongTip.y), 2))
            << t;
        ++checked;
    }
    EXPECT_EQ(checked, 2U);
}

TEST_F(Views, NormalsOfBigMeshesAreAUniformSubsetAndTheStatusSaysSo) {
    Viewer viewer;
    viewer.setSolidSides(800);  // a sphere of 800 x 400: 640,000 triangles
    replay(viewer, "5");
    EXPECT_EQ(viewer.normalLineStride(), 1U);
    replay(viewer, "n");
    EXPECT_EQ(viewer.normalLineStride(), 4U);
    EXPECT_NE(statusText(viewer).find("face normals (one triangle in 4 shown)"), std::string::npos);
    const RgbaImage faces = draw(viewer);
    replay(viewer, "n");
    EXPECT_EQ(viewer.normalLineStride(), 2U);
    EXPECT_NE(statusText(viewer).find("vertex normals (one vertex in 2 shown)"), std::string::npos);
    EXPECT_GT(differingPixels(faces, draw(viewer)), 100);
    // The sphere of the default 32 sides shows every normal, and says nothing of a subset.
    viewer.setSolidSides(32);
    EXPECT_EQ(viewer.normalLineStride(), 1U);
    EXPECT_EQ(statusText(viewer).find("shown)"), std::string::npos);
}

// Decodes every pixel of a pick buffer view; white is none.
std::optional<std::uint32_t> decodedId(const RgbaImage& image, int x, int y) {
    const std::uint8_t* pixel = image.at(x, y);
    return pickIndexOf(PickColour{pixel[0], pixel[1], pixel[2]});
}

std::string pickToken(int x, int y) {
    return "pick:" + std::to_string(x) + "," + std::to_string(y);
}

// Every `step`-th pixel of the pick buffer view decodes to what a pick there reports; every
// pixel decodes to a triangle of the frame or is white. Returns the ids seen.
std::set<std::uint32_t> expectPixelsDecodeToPicks(
    Viewer& viewer, const RgbaImage& image, std::uint32_t trianglesPerObject, int step,
    const std::function<std::string(Viewer&, const std::string&)>& replayKeys) {
    std::set<std::uint32_t> ids;
    const std::uint32_t objects =
        viewer.arrayMode() ? static_cast<std::uint32_t>(viewer.arraySize() * viewer.arraySize())
                           : 1U;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::optional<std::uint32_t> id = decodedId(image, x, y);
            if (id) {
                EXPECT_LT(*id, trianglesPerObject * objects) << x << "," << y;
                ids.insert(*id);
            }
            if (x % step != 0 || y % step != 0) {
                continue;
            }
            const std::string expected =
                id ? "pick: object " + std::to_string(*id / trianglesPerObject) + " triangle " +
                         std::to_string(*id % trianglesPerObject) + "\n"
                   : std::string("pick: none\n");
            EXPECT_EQ(replayKeys(viewer, pickToken(x, y)), expected) << "at " << x << "," << y;
        }
    }
    return ids;
}

TEST_F(Views, PickBufferShowsEachVisibleCubeTriangleInTheColourItsPickReports) {
    Viewer viewer;
    replay(viewer, "2 b");
    const RgbaImage image = draw(viewer);
    // White background: the seed's "nothing".
    EXPECT_EQ(decodedId(image, 0, 0), std::nullopt);
    EXPECT_TRUE(samePixel(image.at(0, 0), std::array<std::uint8_t, 4>{255, 255, 255, 255}.data()));
    const Frame frame = viewer.buildFrame();
    const std::vector<ScreenTriangle> visible = pickableTriangles(
        frame, frame.items.front(), viewer.viewportWidth(), viewer.viewportHeight());
    std::set<std::uint32_t> visibleIds;
    for (const ScreenTriangle& triangle : visible) {
        visibleIds.insert(triangle.triangle);
        EXPECT_EQ(decodedId(image, triangle.x, triangle.y), triangle.triangle);
    }
    // Flat colours, no anti-aliasing: only the visible triangles' colours and white appear.
    const std::set<std::uint32_t> ids = expectPixelsDecodeToPicks(
        viewer, image, 12, 9, [](Viewer& v, const std::string& keys) { return replay(v, keys); });
    EXPECT_EQ(ids, visibleIds);
}

TEST_F(Views, PickBufferOfAnArrayEncodesTheObjectToo) {
    Viewer viewer;
    replay(viewer, "2 9 b");
    const RgbaImage image = draw(viewer);
    const std::set<std::uint32_t> ids = expectPixelsDecodeToPicks(
        viewer, image, 12, 23, [](Viewer& v, const std::string& keys) { return replay(v, keys); });
    std::set<std::uint32_t> objects;
    for (const std::uint32_t id : ids) {
        objects.insert(id / 12);
    }
    EXPECT_EQ(objects.size(), 9U);
}

TEST_F(Views, PickBufferOfTheCraneNumbersItsPartsAsThePickDoes) {
    Viewer viewer;
    replay(viewer, "7 b");
    const RgbaImage image = draw(viewer);
    const auto triangles = static_cast<std::uint32_t>(viewer.currentTriangleCount());
    const std::set<std::uint32_t> ids = expectPixelsDecodeToPicks(
        viewer, image, triangles, 17,
        [](Viewer& v, const std::string& keys) { return replay(v, keys); });
    EXPECT_GT(ids.size(), 1000U);
}

TEST_F(Views, PickBufferHidesLinesPointsAndAxesAndKeepsThePlainFrame) {
    Viewer viewer;
    replay(viewer, "2 b");
    const RgbaImage bare = draw(viewer);
    replay(viewer, "l p n g F3");
    EXPECT_EQ(differingPixels(bare, draw(viewer)), 0);
    const RgbaImage withViews = draw(viewer);
    replay(viewer, "b");
    EXPECT_GT(differingPixels(withViews, draw(viewer)), 1000);
}

glm::vec2 nodeOrigin(const Viewer& viewer, const Frame& frame, std::string_view node) {
    const glm::mat4 world =
        upAxisRotation(viewer.upAxis()) * viewer.crane().worldMatrix(node).value();
    return toScreen(frame, glm::vec3(world[3]), viewer.viewportWidth(), viewer.viewportHeight());
}

TEST_F(Views, FramesShowAxesInTheDegreesColoursAtTheDrivenNodes) {
    Viewer viewer;
    replay(viewer, "7");
    const RgbaImage plain = draw(viewer);
    replay(viewer, "g");
    const RgbaImage frames = draw(viewer);
    const Frame frame = viewer.buildFrame();
    const std::pair<std::string_view, std::size_t> driven[] = {
        {"slewing unit", 0}, {"trolley", 1}, {"hook block", 2}};
    for (const auto& [node, dof] : driven) {
        const glm::vec2 origin = nodeOrigin(viewer, frame, node);
        const int x = static_cast<int>(origin.x);
        const int y = static_cast<int>(origin.y);
        EXPECT_TRUE(colourNear(frames, x, y, 4, dofColour(dof), 30)) << node;
        EXPECT_FALSE(colourNear(plain, x, y, 4, dofColour(dof), 30)) << node;
    }
    // Undriven transform nodes get axes too, and leaves none: far fewer frames than parts.
    EXPECT_GT(frame.nodeAxes.size(), 10U);
    EXPECT_LT(frame.nodeAxes.size(), frame.items.size());
}

TEST_F(Views, FramesFollowTheDegreesOfFreedom) {
    Viewer viewer;
    replay(viewer, "7 g");
    const glm::vec2 before = nodeOrigin(viewer, viewer.buildFrame(), "trolley");
    replay(viewer, "s s s s s");
    const Frame frame = viewer.buildFrame();
    const glm::vec2 after = nodeOrigin(viewer, frame, "trolley");
    EXPECT_GT(glm::length(after - before), 5.0F);
    EXPECT_TRUE(colourNear(draw(viewer), static_cast<int>(after.x), static_cast<int>(after.y), 4,
                           dofColour(1), 30));
}

TEST_F(Views, ASingleMeshHasOneFrameAtItsOrigin) {
    Viewer viewer;
    replay(viewer, "5 g");
    const Frame frame = viewer.buildFrame();
    ASSERT_EQ(frame.nodeAxes.size(), 1U);
    EXPECT_EQ(frame.nodeAxes.front().world, frame.items.front().model);
    replay(viewer, "9");
    EXPECT_EQ(viewer.buildFrame().nodeAxes.size(), 9U);
}

}  // namespace views_test
}  // namespace igstudio
