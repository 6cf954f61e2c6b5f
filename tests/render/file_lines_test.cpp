// A model's own line segments (Mesh::lines, a glTF lines primitive or an OBJ's `l` lines) are
// drawn in every fill style, with the lines layer too, in the vertex colours.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render_fixture.hpp"

namespace igstudio {
namespace file_lines_test {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// The outline of a unit square in z = 0, in magenta, with no triangles.
std::shared_ptr<const Mesh> magentaOutline(bool withLines) {
    Mesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh.normals.assign(4, glm::vec3(0.0F));
    mesh.colors.assign(4, glm::vec4(1.0F, 0.0F, 1.0F, 1.0F));
    if (withLines) {
        mesh.lines = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    }
    return std::make_shared<const Mesh>(std::move(mesh));
}

int magentaPixels(const RgbaImage& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            count += p[0] > 150 && p[1] < 90 && p[2] > 150 ? 1 : 0;
        }
    }
    return count;
}

class FileLines : public RenderTest {
  protected:
    static RgbaImage drawn(const std::shared_ptr<const Mesh>& mesh, const std::string& keys) {
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        viewer.setAxesVisible(false);
        viewer.setLoadedModel(mesh, "outline");
        replay(viewer, "6 " + keys);
        return draw(viewer);
    }
};

TEST_F(FileLines, AreDrawnInEveryStyleAndWithTheLinesLayer) {
    // The four corners alone are a point cloud, drawn as four big dots; the outline, framed to
    // fill the view, is hundreds of pixels of lines, without those dots at its corners (a model
    // of lines is no cloud: gltf_details_test looks past each corner).
    const int corners = magentaPixels(drawn(magentaOutline(false), "F1"));
    EXPECT_GT(corners, 100);
    for (const char* keys : {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F1 l"}) {
        SCOPED_TRACE(keys);
        const int outline = magentaPixels(drawn(magentaOutline(true), keys));
        EXPECT_GT(outline, 400);
    }
}

}  // namespace file_lines_test
}  // namespace igstudio
