#include <string>

#include "render_fixture.hpp"
#include "scene/pixel_inspection.hpp"

namespace igstudio {
namespace inspect_axis_test {

// Issue 32: `inspect:` on a pixel of an axis line reported the triangle behind the line, whose
// equation is not the pixel's colour. On every pixel of several views: the inspection says
// `axis` only where drawing the axes changes the pixel, and on nearly all of those. (The
// rasteriser's anti-aliased lines reach a little farther than half a pixel: some pixels at
// their edge get one sample of four, and are not named.)

constexpr int kWidth = 96;
constexpr int kHeight = 72;

class InspectAxis : public RenderTest {
  protected:
    static RgbaImage drawFrame(const Frame& frame) {
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer_->render(frame, kWidth, kHeight, target.id());
        return target.readColour();
    }

    // The pixels the inspection calls an axis, and those where the axes change the frame.
    static void expectAxisWhereTheAxesAreDrawn(const std::string& keys) {
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        replay(viewer, keys);
        const Frame frame = viewer.buildFrame();
        Frame withoutAxes = frame;
        withoutAxes.axes = false;
        const RgbaImage shown = drawFrame(frame);
        const RgbaImage plain = drawFrame(withoutAxes);
        int axisPixels = 0;
        int named = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                const std::optional<PickHit> hit = renderer_->pick(frame, kWidth, kHeight, x, y, 0);
                const std::string line =
                    describeInspection(inspectPixel(frame, hit, x + 0.5, y + 0.5, kWidth, kHeight));
                const bool saysAxis = line.starts_with("inspect: axis ");
                const bool drawn = !samePixel(shown.at(x, y), plain.at(x, y));
                axisPixels += drawn ? 1 : 0;
                named += drawn && saysAxis ? 1 : 0;
                EXPECT_TRUE(drawn || !saysAxis)
                    << keys << " (" << x << ", " << y << ") shows no axis: " << line;
            }
        }
        EXPECT_GT(axisPixels, 20) << keys;
        EXPECT_GE(named, axisPixels * 3 / 4) << keys;
    }
};

TEST_F(InspectAxis, SaysAxisWhereTheAxesAreDrawn) {
    for (const char* keys : {"1", "1 v", "2 Left Left Up", "5 wheel:3", "8", "6 F8 Down Down"}) {
        expectAxisWhereTheAxesAreDrawn(keys);
    }
}

TEST_F(InspectAxis, NamesTheAxisItsColourShows) {
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    replay(viewer, "1");
    const Frame frame = viewer.buildFrame();
    const RgbaImage shown = drawFrame(frame);
    int named = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const std::optional<Inspection> inspection = inspectPixel(
                frame, renderer_->pick(frame, kWidth, kHeight, x, y, 0), x, y, kWidth, kHeight);
            if (!inspection || !inspection->axis) {
                continue;
            }
            // X is red, Y green, Z blue: the axis's channel is the pixel's largest.
            const std::uint8_t* p = shown.at(x, y);
            const int channel = p[0] >= p[1] && p[0] >= p[2] ? 0 : (p[1] >= p[2] ? 1 : 2);
            named += channel == *inspection->axis ? 1 : 0;
        }
    }
    EXPECT_GT(named, 20);
}

}  // namespace inspect_axis_test
}  // namespace igstudio
