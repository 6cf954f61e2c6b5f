// The lines layer over the fill is drawn in the fill pass (mesh.frag, EDGES): its pixels must be
// where GL_LINES draws the same edges alone (the lines layer without the fill), within a pixel,
// including for triangles that reach behind the eye.
#include <algorithm>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <memory>

#include "render_fixture.hpp"

namespace igstudio {
namespace edges_in_fill_test {

// A flat grid of quads, two triangles each, in the y = 0 plane over [-half, half]^2.
std::shared_ptr<const Mesh> flatGrid(int quads, float half) {
    Mesh mesh;
    const int side = quads + 1;
    for (int row = 0; row < side; ++row) {
        for (int column = 0; column < side; ++column) {
            mesh.positions.emplace_back(-half + 2.0F * half * static_cast<float>(column) / quads,
                                        0.0F,
                                        -half + 2.0F * half * static_cast<float>(row) / quads);
            mesh.normals.emplace_back(0.0F, 1.0F, 0.0F);
        }
    }
    for (int row = 0; row < quads; ++row) {
        for (int column = 0; column < quads; ++column) {
            const auto corner = static_cast<std::uint32_t>(row * side + column);
            const auto next = static_cast<std::uint32_t>(side);
            mesh.triangles.emplace_back(corner, corner + next, corner + 1);
            mesh.triangles.emplace_back(corner + 1, corner + next, corner + next + 1);
        }
    }
    return std::make_shared<const Mesh>(std::move(mesh));
}

constexpr int kWidth = 240;
constexpr int kHeight = 180;
const glm::vec3 kWhite(1.0F);
const glm::vec3 kFillGrey(0.8F);

class EdgesInFill : public RenderTest {
  protected:
    static RgbaImage drawLayers(const std::shared_ptr<const Mesh>& mesh, const glm::mat4& view,
                                bool fill, bool lines) {
        Frame frame;
        frame.view = view;
        frame.projection = glm::perspective(glm::radians(60.0F),
                                            static_cast<float>(kWidth) / kHeight, 0.05F, 200.0F);
        frame.axes = false;
        frame.background = kWhite;
        frame.layers.fill = fill;
        frame.layers.lines = lines;
        DrawItem item;
        item.mesh = mesh;
        item.colour = kFillGrey;
        frame.items = {item};
        // Single-sampled: the comparison is of where pixels are, not how they blend.
        renderer_->setAntialiasing(false);
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer_->render(frame, kWidth, kHeight, target.id());
        renderer_->setAntialiasing(true);
        return target.readColour();
    }

    static bool anyNear(int x, int y, int radius, const auto& test) {
        for (int dy = -radius; dy <= radius; ++dy) {
            for (int dx = -radius; dx <= radius; ++dx) {
                const int px = x + dx;
                const int py = y + dy;
                if (px >= 0 && py >= 0 && px < kWidth && py < kHeight && test(px, py)) {
                    return true;
                }
            }
        }
        return false;
    }

    // Compares the lines drawn in the fill with the lines drawn alone, where the fill covers
    // the whole neighbourhood (at the silhouette the fill draws only the inner half of a line).
    static void expectTheSameLines(const std::shared_ptr<const Mesh>& mesh, const glm::mat4& view) {
        const RgbaImage fillOnly = drawLayers(mesh, view, true, false);
        const RgbaImage linesOnly = drawLayers(mesh, view, false, true);
        const RgbaImage both = drawLayers(mesh, view, true, true);
        const std::uint8_t* background = fillOnly.at(0, 0);
        const auto filled = [&](int x, int y) { return !samePixel(fillOnly.at(x, y), background); };
        const auto inside = [&](int x, int y) {
            return !anyNear(x, y, 2, [&](int px, int py) { return !filled(px, py); });
        };
        const auto line = [&](int x, int y) { return !samePixel(linesOnly.at(x, y), background); };
        // A quarter of the way from the fill's grey to the line colour, or more.
        const auto darkened = [&](int x, int y) { return both.at(x, y)[0] < 0.8 * 255 - 45; };
        int lines = 0;
        int darkPixels = 0;
        int plain = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                if (!inside(x, y)) {
                    continue;
                }
                if (line(x, y)) {
                    ++lines;
                    EXPECT_TRUE(anyNear(x, y, 1, darkened)) << "no line near " << x << ", " << y;
                }
                if (darkened(x, y)) {
                    ++darkPixels;
                    EXPECT_TRUE(anyNear(x, y, 1, line)) << "a line at " << x << ", " << y;
                }
                if (!anyNear(x, y, 2, line)) {
                    ++plain;
                    EXPECT_TRUE(samePixel(both.at(x, y), fillOnly.at(x, y)))
                        << "the fill changed at " << x << ", " << y;
                }
            }
        }
        EXPECT_GT(lines, 200);
        EXPECT_GT(darkPixels, 200);
        EXPECT_GT(plain, 1000);
    }
};

TEST_F(EdgesInFill, LieWhereTheEdgesAreDrawnAlone) {
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0.6F, 1.8F, 1.4F), glm::vec3(0.0F), glm::vec3(0.0F, 1.0F, 0.0F));
    expectTheSameLines(flatGrid(6, 1.0F), view);
}

// A floor seen from just above it, looking along it: half its triangles reach behind the eye,
// where the projection of a vertex is no longer on the screen's side.
TEST_F(EdgesInFill, LieWhereTheEdgesAreForTrianglesReachingBehindTheEye) {
    const glm::mat4 view = glm::lookAt(glm::vec3(0.3F, 0.6F, 0.2F), glm::vec3(0.3F, 0.0F, -4.0F),
                                       glm::vec3(0.0F, 1.0F, 0.0F));
    expectTheSameLines(flatGrid(8, 8.0F), view);
}

// Across an edge, the darkening of the two triangles' sides adds up to one pixel of line.
TEST_F(EdgesInFill, AreOnePixelWide) {
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0.0F, 2.2F, 0.0F), glm::vec3(0.0F), glm::vec3(0.0F, 0.0F, -1.0F));
    const auto grid = flatGrid(2, 1.0F);  // the middle column edge runs down the image at x = 0
    const RgbaImage fillOnly = drawLayers(grid, view, true, false);
    const RgbaImage both = drawLayers(grid, view, true, true);
    const float fill = fillOnly.at(kWidth / 2, kHeight / 4)[0];
    const float line = 0.08F * 255.0F;
    for (const int y : {kHeight / 4, kHeight / 3, 2 * kHeight / 3}) {
        float width = 0.0F;
        for (int x = kWidth / 2 - 4; x <= kWidth / 2 + 4; ++x) {
            width += (fill - static_cast<float>(both.at(x, y)[0])) / (fill - line);
        }
        EXPECT_NEAR(width, 1.0F, 0.15F) << "at row " << y;
    }
}

TEST_F(EdgesInFill, DeriveNoEdgesWhileTheLinesAloneDo) {
    const auto grid = flatGrid(3, 1.0F);
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0.0F, 2.0F, 1.0F), glm::vec3(0.0F), glm::vec3(0.0F, 1.0F, 0.0F));
    drawLayers(grid, view, true, true);
    EXPECT_FALSE(renderer_->uploadsOf(*grid)->edges);
    drawLayers(grid, view, false, true);
    EXPECT_TRUE(renderer_->uploadsOf(*grid)->edges);
}

}  // namespace edges_in_fill_test
}  // namespace igstudio
