#include "render_fixture.hpp"

namespace igstudio {
namespace crane_colours_test {

using CraneColours = RenderTest;

int yellowPixels(const RgbaImage& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            count += (p[0] > 120 && p[1] > 90 && p[2] < p[1] / 2) ? 1 : 0;
        }
    }
    return count;
}

// The crane's parts keep their own colours (yellow steel) in the lit styles, where single
// objects take the material's diffuse colour.
TEST_F(CraneColours, SteelStaysYellowUnderLighting) {
    for (const char* style : {"F1", "F3", "F4", "F8"}) {
        Viewer viewer;
        viewer.setViewportSize(320, 240);
        viewer.setAxesVisible(false);
        replay(viewer, std::string("7 PgUp PgUp PgUp ") + style);
        EXPECT_GT(yellowPixels(draw(viewer)), 100) << style;
    }
}

}  // namespace crane_colours_test
}  // namespace igstudio
