#include <glm/geometric.hpp>
#include <map>
#include <set>
#include <tuple>

#include "lit_pixels.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace {

constexpr int kWidth = 400;
constexpr int kHeight = 300;

Viewer& prepared(Viewer& viewer) {
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    return viewer;
}

class Lighting : public RenderTest {
  protected:
    // Every predictable pixel of object `objectKey` in `styleKey`, for each light alone and both,
    // and each material, equals the C++ evaluation of the model within 2/255.
    static void expectFramesMatchTheModel(const char* objectKey, const char* styleKey) {
        const char* lightKeys[] = {"K", "J", ""};  // light 0 alone, light 1 alone, both
        for (const char* lights : lightKeys) {
            for (int material = 0; material < kMaterialCount; ++material) {
                Viewer viewer;
                std::string keys = std::string(objectKey) + " " + styleKey + " " + lights;
                for (int m = 0; m < material; ++m) {
                    keys += " M";
                }
                replay(prepared(viewer), keys);
                const Frame frame = viewer.buildFrame();
                const RgbaImage image = draw(viewer);
                const Comparison result = compareWithModel(frame, image);
                SCOPED_TRACE("keys \"" + keys + "\"");
                // Most of the object is predicted: all but the pixels on or right next to edges.
                EXPECT_GT(result.predicted * 5, coverage(image) * 3);
                EXPECT_GT(coverage(image), kWidth * kHeight / 30);
                EXPECT_EQ(result.mismatched, 0) << result.firstMismatch;
            }
        }
    }
};

TEST_F(Lighting, FlatCubeMatchesTheReflectionModel) {
    expectFramesMatchTheModel("2", "F3");
}

TEST_F(Lighting, GouraudCubeMatchesTheReflectionModel) {
    expectFramesMatchTheModel("2", "F4");
}

TEST_F(Lighting, PhongCubeMatchesTheReflectionModel) {
    expectFramesMatchTheModel("2", "F8");
}

TEST_F(Lighting, FlatSphereMatchesTheReflectionModel) {
    expectFramesMatchTheModel("5", "F3");
}

TEST_F(Lighting, GouraudSphereMatchesTheReflectionModel) {
    expectFramesMatchTheModel("5", "F4");
}

TEST_F(Lighting, PhongSphereMatchesTheReflectionModel) {
    expectFramesMatchTheModel("5", "F8");
}

TEST_F(Lighting, GouraudAndPhongCylinderMatchTheReflectionModel) {
    expectFramesMatchTheModel("4", "F4");
    expectFramesMatchTheModel("4", "F8");
}

TEST_F(Lighting, FlatShadingGivesEachTriangleOneColour) {
    Viewer viewer;
    replay(prepared(viewer), "5 F3");
    const Frame frame = viewer.buildFrame();
    const RgbaImage image = draw(viewer);
    const LitPixelPredictor predictor(frame, image.width, image.height);
    // The prediction is one value per triangle: every pixel given it has exactly one colour.
    std::map<std::tuple<float, float, float>, std::set<std::tuple<int, int, int>>> byTriangle;
    for (int row = 0; row < image.height; ++row) {
        for (int x = 0; x < image.width; ++x) {
            if (const auto& expected = predictor.at(x, row)) {
                const std::uint8_t* p = image.at(x, row);
                byTriangle[{expected->x, expected->y, expected->z}].insert({p[0], p[1], p[2]});
            }
        }
    }
    EXPECT_GT(byTriangle.size(), 100U);  // the visible half of the sphere's 1024 triangles
    for (const auto& [predicted, colours] : byTriangle) {
        EXPECT_EQ(colours.size(), 1U);
    }
    EXPECT_EQ(compareWithModel(frame, image).mismatched, 0);
}

TEST_F(Lighting, TheMagentaLightOrbitsWhileAnimatingAndTheFrameStillMatches) {
    Viewer still;
    replay(prepared(still), "5 F8 J");  // the magenta light alone
    Viewer moving;
    replay(prepared(moving), "5 F8 J A wait:1.5");
    const Frame stillFrame = still.buildFrame();
    const Frame movingFrame = moving.buildFrame();
    EXPECT_GT(glm::distance(glm::vec3(stillFrame.lights[1].position),
                            glm::vec3(movingFrame.lights[1].position)),
              0.5F);
    const RgbaImage before = draw(still);
    const RgbaImage after = draw(moving);
    EXPECT_NE(before.pixels, after.pixels);
    EXPECT_EQ(compareWithModel(movingFrame, after).mismatched, 0);
}

}  // namespace
}  // namespace igstudio
