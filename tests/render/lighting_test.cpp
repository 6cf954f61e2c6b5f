#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>

#include "core/normals.hpp"
#include "core/primitives.hpp"
#include "core/solids.hpp"
#include "inside_out.hpp"
#include "lit_pixels.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace lighting_test {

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
    // and each material, equals the C++ evaluation of the model within 2/255. With a `model`,
    // it is the loaded model (object 6); `faces` says which side of its triangles is seen.
    static void expectFramesMatchTheModel(const char* objectKey, const char* styleKey,
                                          const std::shared_ptr<const Mesh>& model = nullptr,
                                          Faces faces = Faces::Front) {
        const char* lightKeys[] = {"K", "J", ""};  // light 0 alone, light 1 alone, both
        for (const char* lights : lightKeys) {
            for (int material = 0; material < kMaterialCount; ++material) {
                Viewer viewer;
                if (model) {
                    viewer.setLoadedModel(model, "inside out");
                }
                std::string keys = std::string(objectKey) + " " + styleKey + " " + lights;
                for (int m = 0; m < material; ++m) {
                    keys += " M";
                }
                replay(prepared(viewer), keys);
                const Frame frame = viewer.buildFrame();
                const RgbaImage image = draw(viewer);
                const Comparison result = compareWithModel(frame, image, glm::vec3(1.0F), faces);
                SCOPED_TRACE("keys \"" + keys + "\"");
                // A good part of the object is predicted: all but the pixels within half a pixel of
                // an edge, which anti-aliasing blends (about half of the small sphere's pixels).
                EXPECT_GT(result.predicted * 3, coverage(image));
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

// Seen from outside, an inside-out sphere shows its near half, whose triangles
// now turn their back to the viewer. Every lit style lights that side with the negated normal,
// so the frame is the outward sphere's, pixel for pixel as the C++ model predicts.
TEST_F(Lighting, BackFacesOfAnInsideOutSphereMatchTheReflectionModel) {
    const auto sphere = insideOut(makeSphere(32, 16));
    expectFramesMatchTheModel("6", "F3", sphere, Faces::Back);
    expectFramesMatchTheModel("6", "F4", sphere, Faces::Back);
    expectFramesMatchTheModel("6", "F8", sphere, Faces::Back);
}

TEST_F(Lighting, BackFacesOfAnInsideOutCubeMatchTheReflectionModel) {
    const auto cube = insideOut(makeCube());
    expectFramesMatchTheModel("6", "F4", cube, Faces::Back);
    expectFramesMatchTheModel("6", "F8", cube, Faces::Back);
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

}  // namespace lighting_test
}  // namespace igstudio
