// The renderer draws an item's stand-in only in a moving frame, in every layer, and picks on
// the full mesh whatever the frame. The stand-in here is a stand-in in name only, a quad on
// the other half of the view, so that which of the two was drawn shows in the pixels.
#include <string>

#include "core/normals.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace {

constexpr int kSize = 64;

// A quad over x in [left, right], y in [-0.5, 0.5], facing the camera (+Z).
std::shared_ptr<const Mesh> quad(float left, float right) {
    Mesh mesh;
    mesh.positions = {
        {left, -0.5F, 0.0F}, {right, -0.5F, 0.0F}, {right, 0.5F, 0.0F}, {left, 0.5F, 0.0F}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

class StandInDrawing : public RenderTest {
  protected:
    // The full mesh on the left half of the view, its stand-in on the right half.
    static Frame frame(bool moving) {
        Frame frame;
        frame.axes = false;
        frame.coarse = moving;
        DrawItem item;
        item.mesh = quad(-0.9F, -0.1F);
        item.standIn = quad(0.1F, 0.9F);
        frame.items.push_back(item);
        return frame;
    }

    static RgbaImage draw(const Frame& frame) {
        Framebuffer target(Framebuffer::Kind::Colour, kSize, kSize);
        renderer_->render(frame, kSize, kSize, target.id());
        return target.readColour();
    }

    static int coveredLeftHalf(const RgbaImage& image) {
        int covered = 0;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize / 2; ++x) {
                covered += samePixel(image.at(x, y), image.at(0, 0)) ? 0 : 1;
            }
        }
        return covered;
    }

    static bool drawnAt(const RgbaImage& image, int x) {
        const std::uint8_t* background = image.at(0, 0);
        return !samePixel(image.at(x, kSize / 2), background);
    }
};

constexpr int kLeft = kSize / 4;
constexpr int kRight = 3 * kSize / 4;

TEST_F(StandInDrawing, AStillFrameDrawsTheFullMeshAsIfThereWereNoStandIn) {
    const RgbaImage still = draw(frame(false));
    EXPECT_TRUE(drawnAt(still, kLeft));
    EXPECT_FALSE(drawnAt(still, kRight));
    Frame without = frame(false);
    without.items.front().standIn.reset();
    EXPECT_EQ(differingPixels(still, draw(without)), 0);
}

TEST_F(StandInDrawing, AMovingFrameDrawsTheStandInInEveryLayer) {
    for (const Layers layers :
         {Layers{false, false, true}, Layers{false, true, false}, Layers{true, false, false}}) {
        SCOPED_TRACE(std::string(layers.points ? "points" : layers.lines ? "lines" : "fill"));
        Frame moving = frame(true);
        moving.layers = layers;
        const RgbaImage image = draw(moving);
        // Lines and points only reach the quad's edges and corners: all of it is on the right.
        EXPECT_GT(coverage(image), 0);
        EXPECT_EQ(coveredLeftHalf(image), 0);
    }
}

TEST_F(StandInDrawing, PicksFindTheFullMeshEvenInAMovingFrame) {
    const Frame moving = frame(true);
    // Pixel rows count from the top; the quads span the middle rows.
    const std::optional<PickHit> left =
        renderer_->pick(moving, kSize, kSize, kLeft, kSize / 2 - 4, 0);
    ASSERT_TRUE(left.has_value());
    EXPECT_EQ(left->item, 0U);
    EXPECT_LT(left->triangle, 2U);
    EXPECT_FALSE(renderer_->pick(moving, kSize, kSize, kRight, kSize / 2, 0).has_value());
}

}  // namespace
}  // namespace igstudio
