// Inspect a pixel on one triangle facing the camera, lit by light 0 only: every value of the
// seed's equation worked out by hand.
#include "scene/pixel_inspection.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <memory>
#include <sstream>

#include "scene/replay.hpp"

namespace igstudio {
namespace pixel_inspection_test {

// A 101 x 101 view: the centre of pixel (50, 50) is the centre of the view, so the ray through
// it is the camera's axis and meets the triangle at the origin.
constexpr int kSize = 101;
constexpr int kCentre = 50;

// In the plane z = 0, counter-clockwise seen from +z; the origin has barycentric coordinates
// (0.25, 0.25, 0.5).
std::shared_ptr<const Mesh> oneTriangle() {
    Mesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.triangles = {{0, 1, 2}};
    return std::make_shared<const Mesh>(std::move(mesh));
}

// Light 0 at infinity towards (0, 0.6, 0.8): cos(alpha) = 0.8 on the triangle; at the origin,
// seen from (0, 0, 5), cos(beta) = 0.8 too. Light 1 is off.
Frame frameFrom(const glm::vec3& eye, FillStyle style) {
    Frame frame;
    frame.eye = eye;
    frame.view = glm::lookAt(eye, glm::vec3(0.0F), glm::vec3(0, 1, 0));
    frame.projection = glm::perspective(glm::radians(45.0F), 1.0F, 0.1F, 100.0F);
    frame.style = style;
    // The axes start at the origin, the inspected point: the pixel would show them.
    frame.axes = false;
    frame.lights[0].enabled = true;
    frame.lights[0].position = glm::vec4(0.0F, 0.6F, 0.8F, 0.0F);
    frame.lights[0].ambient = glm::vec3(0.1F);
    frame.lights[0].diffuse = glm::vec3(0.5F);
    frame.lights[0].specular = glm::vec3(0.5F);
    frame.lights[1].enabled = false;
    frame.material = {"test", {1.0F, 0.5F, 0.2F}, {1.0F, 0.5F, 0.25F}, {1.0F, 1.0F, 1.0F}, 2.0F};
    DrawItem item;
    item.mesh = oneTriangle();
    frame.items.push_back(item);
    return frame;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5F);
    EXPECT_NEAR(actual.y, expected.y, 1e-5F);
    EXPECT_NEAR(actual.z, expected.z, 1e-5F);
}

std::optional<Inspection> inspectCentre(const Frame& frame) {
    return inspectPixel(frame, PickHit{0, 0}, kCentre, kCentre, kSize, kSize);
}

TEST(PixelInspection, PhongLightsTheInterpolatedNormalAtThePoint) {
    const std::optional<Inspection> inspection =
        inspectCentre(frameFrom({0, 0, 5}, FillStyle::PhongLit));
    ASSERT_TRUE(inspection);
    EXPECT_NEAR(inspection->point.x, 0.0, 1e-9);
    EXPECT_NEAR(inspection->point.y, 0.0, 1e-9);
    EXPECT_NEAR(inspection->point.z, 0.0, 1e-9);
    EXPECT_NEAR(inspection->barycentric[0], 0.25, 1e-9);
    EXPECT_NEAR(inspection->barycentric[1], 0.25, 1e-9);
    EXPECT_NEAR(inspection->barycentric[2], 0.5, 1e-9);
    EXPECT_FALSE(inspection->backFace);
    EXPECT_EQ(inspection->shading, InspectedShading::Phong);
    expectNear(inspection->normal, {0, 0, 1});
    // Ia * Ka; Id * Kd * 0.8; Is * Ks * 0.8^2.
    expectNear(inspection->lights[0].ambient, {0.1F, 0.05F, 0.02F});
    expectNear(inspection->lights[0].diffuse, {0.4F, 0.2F, 0.1F});
    expectNear(inspection->lights[0].specular, glm::vec3(0.32F));
    expectNear(inspection->lights[1].diffuse, glm::vec3(0.0F));
    expectNear(inspection->total, {0.82F, 0.57F, 0.44F});
    EXPECT_EQ(describeInspection(inspection),
              "inspect: object 0 triangle 0 point 0.0000 0.0000 0.0000 normal 0.0000 0.0000 "
              "1.0000 phong light0 ambient 0.100,0.050,0.020 diffuse 0.400,0.200,0.100 "
              "specular 0.320,0.320,0.320 light1 off total 0.820,0.570,0.440");
}

TEST(PixelInspection, FlatLightsTheFaceNormalAtTheProvokingVertex) {
    const std::optional<Inspection> inspection =
        inspectCentre(frameFrom({0, 0, 5}, FillStyle::FlatLit));
    ASSERT_TRUE(inspection);
    EXPECT_EQ(inspection->shading, InspectedShading::Flat);
    // At (0, 1, 0) the eye is along (0, -1, 5) / sqrt(26): cos(beta) = 4.6 / sqrt(26).
    const float cosBeta = 4.6F / std::sqrt(26.0F);
    expectNear(inspection->lights[0].diffuse, {0.4F, 0.2F, 0.1F});
    expectNear(inspection->lights[0].specular, glm::vec3(0.5F * cosBeta * cosBeta));
    EXPECT_NE(describeInspection(inspection).find(" flat light0 "), std::string::npos);
}

TEST(PixelInspection, GouraudInterpolatesTheVerticesTermsAndSaysSo) {
    const std::optional<Inspection> inspection =
        inspectCentre(frameFrom({0, 0, 5}, FillStyle::GouraudLit));
    ASSERT_TRUE(inspection);
    EXPECT_EQ(inspection->shading, InspectedShading::Gouraud);
    // cos(beta) at (-1, -1, 0) and (1, -1, 0): 3.4 / sqrt(27); at (0, 1, 0): 4.6 / sqrt(26).
    const float lower = 3.4F / std::sqrt(27.0F);
    const float upper = 4.6F / std::sqrt(26.0F);
    const float specular = 0.5F * (0.5F * lower * lower + 0.5F * upper * upper);
    expectNear(inspection->lights[0].specular, glm::vec3(specular));
    expectNear(inspection->total,
               glm::vec3(0.1F, 0.05F, 0.02F) + glm::vec3(0.4F, 0.2F, 0.1F) + glm::vec3(specular));
    EXPECT_NE(describeInspection(inspection).find(" gouraud-interpolated light0 "),
              std::string::npos);
}

TEST(PixelInspection, ABackFaceIsLitWithTheFlippedNormal) {
    // From behind the light is behind the surface for the flipped normal: ambient only.
    const std::optional<Inspection> inspection =
        inspectCentre(frameFrom({0, 0, -5}, FillStyle::PhongLit));
    ASSERT_TRUE(inspection);
    EXPECT_TRUE(inspection->backFace);
    expectNear(inspection->normal, {0, 0, -1});
    expectNear(inspection->lights[0].diffuse, glm::vec3(0.0F));
    expectNear(inspection->lights[0].specular, glm::vec3(0.0F));
    expectNear(inspection->total, {0.1F, 0.05F, 0.02F});
    EXPECT_NE(describeInspection(inspection).find(" back-face phong "), std::string::npos);
}

TEST(PixelInspection, UnlitStylesGiveTheColourShown) {
    Frame frame = frameFrom({0, 0, 5}, FillStyle::Solid);
    frame.items.front().colour = {0.2F, 0.4F, 0.6F};
    const std::optional<Inspection> inspection = inspectCentre(frame);
    ASSERT_TRUE(inspection);
    EXPECT_EQ(inspection->shading, InspectedShading::Unlit);
    expectNear(inspection->total, {0.2F, 0.4F, 0.6F});
    EXPECT_TRUE(describeInspection(inspection).ends_with(" unlit total 0.200,0.400,0.600"));
}

TEST(PixelInspection, VertexColoursAreKd) {
    Frame frame = frameFrom({0, 0, 5}, FillStyle::PhongLit);
    Mesh mesh = *frame.items.front().mesh;
    mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    frame.items.front().mesh = std::make_shared<const Mesh>(std::move(mesh));
    const std::optional<Inspection> inspection = inspectCentre(frame);
    ASSERT_TRUE(inspection);
    // Kd interpolated to (0.25, 0.25, 0.5), times Id * cos(alpha) = 0.4.
    expectNear(inspection->lights[0].diffuse, {0.1F, 0.1F, 0.2F});
}

TEST(PixelInspection, TexturedStylesLightWithWhiteAndNameTheTexel) {
    Frame frame = frameFrom({0, 0, 5}, FillStyle::TextureGouraudLit);
    Mesh mesh = *frame.items.front().mesh;
    mesh.texcoords = {{0, 0}, {1, 0}, {0.5F, 1}};
    frame.items.front().mesh = std::make_shared<const Mesh>(std::move(mesh));
    const std::optional<Inspection> inspection = inspectCentre(frame);
    ASSERT_TRUE(inspection);
    EXPECT_EQ(inspection->shading, InspectedShading::Gouraud);
    expectNear(inspection->lights[0].diffuse, glm::vec3(0.4F));
    ASSERT_TRUE(inspection->texcoord);
    EXPECT_NEAR(inspection->texcoord->x, 0.5F, 1e-6F);
    EXPECT_NEAR(inspection->texcoord->y, 0.5F, 1e-6F);
    EXPECT_NE(describeInspection(inspection).find(" times-texel-at 0.5000,0.5000"),
              std::string::npos);
    // Without texture coordinates the textured style lights with the material, untextured.
    frame = frameFrom({0, 0, 5}, FillStyle::TextureGouraudLit);
    const std::optional<Inspection> plain = inspectCentre(frame);
    ASSERT_TRUE(plain);
    EXPECT_FALSE(plain->texcoord);
    expectNear(plain->lights[0].diffuse, {0.4F, 0.2F, 0.1F});
}

TEST(PixelInspection, TheSelectedTriangleIsShownYellow) {
    Frame frame = frameFrom({0, 0, 5}, FillStyle::PhongLit);
    frame.selection = Selection{0, 0};
    const std::optional<Inspection> inspection = inspectCentre(frame);
    ASSERT_TRUE(inspection);
    ASSERT_TRUE(inspection->shown);
    expectNear(*inspection->shown, {1, 1, 0});
    expectNear(inspection->total, {0.82F, 0.57F, 0.44F});
    EXPECT_TRUE(describeInspection(inspection).ends_with(" shown 1.000,1.000,0.000 (selection)"));
}

TEST(PixelInspection, WithTheFillLayerOffTheLineSaysTheColourIsNotDrawn) {
    Frame frame = frameFrom({0, 0, 5}, FillStyle::PhongLit);
    frame.layers.fill = false;
    const std::optional<Inspection> inspection = inspectCentre(frame);
    ASSERT_TRUE(inspection);
    EXPECT_FALSE(inspection->filled);
    EXPECT_TRUE(describeInspection(inspection).ends_with(" (fill layer off: not drawn)"));
}

// With the user's shader (--shader) the line gives its colour, read back by the app, beside the
// reference's, and yours minus the reference's pixel in 1/255 steps.
TEST(PixelInspection, TheUsersColourIsGivenBesideTheTotalWithTheDifference) {
    std::optional<Inspection> inspection = inspectCentre(frameFrom({0, 0, 5}, FillStyle::PhongLit));
    ASSERT_TRUE(inspection);
    inspection->yours = inspection->total + glm::vec3(2.0F, 0.0F, -1.0F) / 255.0F;
    EXPECT_TRUE(describeInspection(inspection)
                    .ends_with(" light1 off total 0.820,0.570,0.440 yours 0.828,0.570,0.436 "
                               "difference +2.0,+0.0,-1.0 (/255)"))
        << describeInspection(inspection);
    // The selected triangle is drawn yellow by the user's shader too: that is the reference.
    Frame selected = frameFrom({0, 0, 5}, FillStyle::PhongLit);
    selected.selection = Selection{0, 0};
    inspection = inspectCentre(selected);
    ASSERT_TRUE(inspection);
    inspection->yours = glm::vec3(1.0F, 1.0F, 0.0F);
    EXPECT_TRUE(describeInspection(inspection)
                    .ends_with(" shown 1.000,1.000,0.000 (selection) yours 1.000,1.000,0.000 "
                               "difference +0.0,+0.0,+0.0 (/255)"))
        << describeInspection(inspection);
    // Textured, the pixel is the total times a texel not worked out here: no difference.
    Frame textured = frameFrom({0, 0, 5}, FillStyle::TextureGouraudLit);
    Mesh mesh = *textured.items.front().mesh;
    mesh.texcoords = {{0, 0}, {1, 0}, {0.5F, 1}};
    textured.items.front().mesh = std::make_shared<const Mesh>(std::move(mesh));
    inspection = inspectCentre(textured);
    ASSERT_TRUE(inspection);
    inspection->yours = glm::vec3(0.5F);
    EXPECT_TRUE(describeInspection(inspection)
                    .ends_with(" times-texel-at 0.5000,0.5000 yours 0.500,0.500,0.500"))
        << describeInspection(inspection);
}

// The replay asks for the user's colour where the pixel shows the lit surface, and only there.
TEST(PixelInspection, TheReplayAsksForTheUsersColourOnTheLitSurfaceOnly) {
    Viewer viewer;
    viewer.setViewportSize(kSize, kSize);
    viewer.setAxesVisible(false);  // they start at the origin, in the middle of the view
    const PickFunction hitTriangleZero = [](const Frame&, int, int) {
        return std::optional<PickHit>(PickHit{0, 0});
    };
    const PickFunction missEverything = [](const Frame&, int, int) {
        return std::optional<PickHit>();
    };
    int asked = 0;
    const UserPixelFunction userPixel = [&](const Frame&, int x, int y) {
        ++asked;
        EXPECT_EQ(x, kCentre);
        EXPECT_EQ(y, kCentre);
        return std::optional<glm::vec3>(glm::vec3(0.0F, 0.2F, 1.0F));
    };
    std::ostringstream log;
    replayEvents(viewer, parseInputEvents("F8 inspect:50,50"), hitTriangleZero, log, userPixel);
    EXPECT_EQ(asked, 1);
    EXPECT_NE(log.str().find(" yours 0.000,0.200,1.000 difference "), std::string::npos)
        << log.str();
    EXPECT_EQ(viewer.inspectedPixel()->line + "\n", log.str());
    // Not on an unlit style, a miss, or with the fill layer off.
    std::ostringstream others;
    replayEvents(viewer, parseInputEvents("F1 inspect:50,50"), hitTriangleZero, others, userPixel);
    replayEvents(viewer, parseInputEvents("F8 inspect:50,50"), missEverything, others, userPixel);
    replayEvents(viewer, parseInputEvents("F8 f inspect:50,50"), hitTriangleZero, others,
                 userPixel);
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(others.str().find("yours"), std::string::npos) << others.str();
    EXPECT_NE(others.str().find(" unlit total "), std::string::npos) << others.str();
    EXPECT_NE(others.str().find("(fill layer off: not drawn)"), std::string::npos) << others.str();
}

TEST(PixelInspection, AMissSaysNone) {
    const Frame frame = frameFrom({0, 0, 5}, FillStyle::PhongLit);
    EXPECT_FALSE(inspectPixel(frame, std::nullopt, 0, 0, kSize, kSize));
    EXPECT_EQ(describeInspection(std::nullopt), "inspect: none");
}

TEST(PixelInspection, TheReplayPrintsTheLineAndEscapeHidesTheBox) {
    Viewer viewer;
    viewer.setViewportSize(kSize, kSize);
    std::ostringstream log;
    int picks = 0;
    const PickFunction missEverything = [&](const Frame&, int, int) {
        ++picks;
        return std::optional<PickHit>();
    };
    replayEvents(viewer, parseInputEvents("inspect:10,20 inspect:-1,5"), missEverything, log);
    EXPECT_EQ(log.str(), "inspect: none\ninspect: none\n");
    EXPECT_EQ(picks, 1);  // outside the view nothing is picked
    ASSERT_TRUE(viewer.inspectedPixel());
    EXPECT_EQ(viewer.inspectedPixel()->line, "inspect: none");
    EXPECT_TRUE(viewer.buildFrame().inspectionBox);
    EXPECT_TRUE(viewer.pressKey("Escape"));
    EXPECT_FALSE(viewer.inspectedPixel());
    EXPECT_FALSE(viewer.buildFrame().inspectionBox);
}

TEST(PixelInspection, TheMouseMovingTheCameraHidesTheBox) {
    for (const char* move : {"drag:5,0", "pan:5,0", "wheel:1"}) {
        Viewer viewer;
        std::ostringstream log;
        replayEvents(viewer, parseInputEvents(std::string("inspect:10,20 ") + move), nullptr, log);
        EXPECT_FALSE(viewer.inspectedPixel()) << move;
    }
}

}  // namespace pixel_inspection_test
}  // namespace igstudio
