// Inspect a pixel: the total of the equation it prints is the colour the renderer drew there,
// in F3, F4 and F8, on the sphere and on real models, with both lights on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "core/formats/model_reader.hpp"
#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "render_fixture.hpp"
#include "scene/pixel_inspection.hpp"

namespace igstudio {
namespace inspect_pixel_test {

constexpr int kWidth = 800;
constexpr int kHeight = 600;
constexpr int kGridStep = 17;       // between the candidate pixels
constexpr int kPixelsPerCase = 12;  // checked per style and object
// A prime: steps through the grid in a scattered order.
constexpr long long kScatter = 7919;  // a prime: visits the grid in a scattered order
constexpr int kToleranceOf255 = 2;

std::shared_ptr<const Mesh> realModel(const std::string& name) {
    Mesh mesh = readPly(std::string(IGSTUDIO_DATA_MODELS) + "/meshes/" + name).mesh;
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

bool sameHit(const std::optional<PickHit>& a, const std::optional<PickHit>& b) {
    return a && b && a->item == b->item && a->triangle == b->triangle;
}

class InspectPixelTest : public RenderTest {
  protected:
    struct Outcome {
        int checked = 0;
        int backFaces = 0;
        std::string mismatches;
    };

    // Compares the inspected total with the drawn pixel at pixels of a grid whose 3 x 3
    // neighbourhood picks one triangle (anti-aliasing mixes the colours of edge pixels).
    static Outcome compare(Viewer& viewer, InspectedShading expectedShading) {
        const Frame frame = viewer.buildFrame();
        const RgbaImage image = draw(viewer);
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        const auto pickAt = [&](int x, int y) {
            return renderer_->pick(frame, kWidth, kHeight, x, y, target.id());
        };
        Outcome outcome;
        // The grid's points in a scattered order, so the pixels checked spread over the model.
        const int columns = (kWidth - 2) / kGridStep;
        const int rows = (kHeight - 2) / kGridStep;
        const int points = columns * rows;
        for (int k = 0; k < points && outcome.checked < kPixelsPerCase; ++k) {
            const int index = static_cast<int>((k * kScatter) % points);
            const int x = 1 + (index % columns) * kGridStep + kGridStep / 2;
            const int y = 1 + (index / columns) * kGridStep + kGridStep / 2;
            const std::optional<PickHit> hit = pickAt(x, y);
            bool inside = hit.has_value();
            for (int dy = -1; dy <= 1 && inside; ++dy) {
                for (int dx = -1; dx <= 1 && inside; ++dx) {
                    inside = sameHit(hit, pickAt(x + dx, y + dy));
                }
            }
            if (!inside) {
                continue;
            }
            const std::optional<Inspection> inspection =
                inspectPixel(frame, hit, x, y, kWidth, kHeight);
            if (!inspection) {
                outcome.mismatches +=
                    "no inspection at " + std::to_string(x) + "," + std::to_string(y) + "\n";
                continue;
            }
            ++outcome.checked;
            outcome.backFaces += inspection->backFace ? 1 : 0;
            EXPECT_EQ(inspection->shading, expectedShading);
            const std::uint8_t* pixel = image.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const float want = inspection->total[c] * 255.0F;
                if (std::abs(static_cast<float>(pixel[c]) - want) > kToleranceOf255) {
                    std::ostringstream text;
                    text << "pixel " << x << "," << y << " is " << int(pixel[0]) << " "
                         << int(pixel[1]) << " " << int(pixel[2]) << "; "
                         << describeInspection(inspection) << "\n";
                    outcome.mismatches += text.str();
                    break;
                }
            }
        }
        return outcome;
    }

    // Checks F3, F4 and F8; returns how many of the pixels checked showed a back face.
    static int expectTotalsMatch(Viewer& viewer, const std::string& what) {
        int backFaces = 0;
        const std::pair<const char*, InspectedShading> styles[] = {
            {"F3", InspectedShading::Flat},
            {"F4", InspectedShading::Gouraud},
            {"F8", InspectedShading::Phong},
        };
        for (const auto& [key, shading] : styles) {
            EXPECT_TRUE(viewer.pressKey(key));
            const Outcome outcome = compare(viewer, shading);
            EXPECT_EQ(outcome.checked, kPixelsPerCase) << what << " " << key;
            EXPECT_EQ(outcome.mismatches, "") << what << " " << key;
            backFaces += outcome.backFaces;
        }
        return backFaces;
    }

    static Viewer& prepared(Viewer& viewer) {
        viewer.setViewportSize(kWidth, kHeight);
        viewer.setAxesVisible(false);
        return viewer;
    }
};

TEST_F(InspectPixelTest, TheTotalIsThePixelOnTheSphere) {
    Viewer viewer;
    prepared(viewer).pressKey("5");
    expectTotalsMatch(viewer, "sphere");
}

TEST_F(InspectPixelTest, TheTotalIsThePixelOnTheSphereWithLight0Only) {
    Viewer viewer;
    prepared(viewer).pressKey("5");
    viewer.pressKey("k");
    viewer.pressKey("m");  // brass: a strong highlight
    expectTotalsMatch(viewer, "sphere, brass, light 0");
}

TEST_F(InspectPixelTest, TheTotalIsThePixelOnTheCow) {
    Viewer viewer;
    viewer.setLoadedModel(realModel("cow.ply"), "cow");
    prepared(viewer).pressKey("6");
    // Closer, so that more triangles are several pixels wide.
    viewer.wheel(4.0);
    expectTotalsMatch(viewer, "cow");
}

TEST_F(InspectPixelTest, TheTotalIsThePixelOnBeethoven) {
    Viewer viewer;
    viewer.setLoadedModel(realModel("beethoven.ply"), "beethoven");
    prepared(viewer).pressKey("6");
    viewer.wheel(3.0);
    expectTotalsMatch(viewer, "beethoven");
}

// Vertex colours (the OFF file's) are Kd.
TEST_F(InspectPixelTest, TheTotalIsThePixelWithVertexColours) {
    Mesh mesh =
        loadModel(std::string(IGSTUDIO_DATA_MODELS) + "/formats/icosahedron_colors.off").mesh;
    ASSERT_TRUE(mesh.hasColors());
    ensureVertexNormals(mesh);
    Viewer viewer;
    viewer.setLoadedModel(std::make_shared<const Mesh>(std::move(mesh)), "icosahedron");
    prepared(viewer).pressKey("6");
    expectTotalsMatch(viewer, "coloured icosahedron");
}

// A parallel projection: every view ray has the same direction.
TEST_F(InspectPixelTest, TheTotalIsThePixelInAParallelProjection) {
    Viewer viewer;
    prepared(viewer).pressKey("5");
    viewer.pressKey("v");
    expectTotalsMatch(viewer, "sphere, parallel");
}

// Parts lit in their own colour, each through its own model matrix (scaled, turned).
TEST_F(InspectPixelTest, TheTotalIsThePixelOnTheCrane) {
    Viewer viewer;
    prepared(viewer).pressKey("7");
    expectTotalsMatch(viewer, "crane");
}

// The board is open: seen from behind, the shaders light its back faces with the flipped normal.
TEST_F(InspectPixelTest, TheTotalIsThePixelOnTheBackOfTheChessBoard) {
    Viewer viewer;
    prepared(viewer).pressKey("8");
    viewer.turnCamera(180.0);
    EXPECT_EQ(expectTotalsMatch(viewer, "chess board from behind"), 3 * kPixelsPerCase);
}

}  // namespace inspect_pixel_test
}  // namespace igstudio
