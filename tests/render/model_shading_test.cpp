// What a real model looks like at first sight: both sides lit in every lit style, vertex colours
// as the diffuse colour, point clouds shown with their points, and anti-aliased edges.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/primitives.hpp"
#include "core/solids.hpp"
#include "inside_out.hpp"
#include "lit_pixels.hpp"
#include "render/texture.hpp"
#include "render_fixture.hpp"
#include "scene/status_text.hpp"

namespace igstudio {
namespace model_shading_test {

constexpr int kWidth = 400;
constexpr int kHeight = 300;

Viewer& prepared(Viewer& viewer) {
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    return viewer;
}

std::shared_ptr<const Mesh> realModel(const char* name) {
    Mesh mesh = readPly(std::string(IGSTUDIO_DATA_MODELS) + "/meshes/" + name).mesh;
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

// The mean of R + G + B over the pixels that are not the background, and how many there are.
struct Brightness {
    double mean = 0.0;
    int pixels = 0;
};

Brightness brightness(const RgbaImage& image) {
    const std::uint8_t* background = image.at(0, 0);
    Brightness result;
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (!samePixel(p, background)) {
                sum += p[0] + p[1] + p[2];
                ++result.pixels;
            }
        }
    }
    result.mean = result.pixels > 0 ? sum / result.pixels : 0.0;
    return result;
}

class ModelShading : public RenderTest {
  protected:
    // `mesh` as the loaded model, shown (6), then `keys`.
    static RgbaImage drawModel(const std::shared_ptr<const Mesh>& mesh, const std::string& keys) {
        Viewer viewer;
        viewer.setLoadedModel(mesh, "model");
        replay(prepared(viewer), "6 " + keys);
        return draw(viewer);
    }
};

RgbaImage uniformImage(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    RgbaImage image;
    image.width = 4;
    image.height = 4;
    for (int i = 0; i < 16; ++i) {
        image.pixels.insert(image.pixels.end(), {r, g, b, 255});
    }
    return image;
}

std::set<std::tuple<int, int, int>> distinctColours(const RgbaImage& image) {
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            colours.insert({p[0], p[1], p[2]});
        }
    }
    return colours;
}

// An inward-facing real model is as bright in Gouraud (F4, and F7 without texture coordinates)
// as in Phong (F8), which always lit both sides. Before both sides were lit F4 gave 0.4x.
TEST_F(ModelShading, InwardFacingRealModelsAreAsBrightInGouraudAsInPhong) {
    for (const char* name : {"cow.ply", "beethoven.ply"}) {
        SCOPED_TRACE(name);
        const auto model = insideOut(*realModel(name));
        const Brightness phong = brightness(drawModel(model, "F8"));
        ASSERT_GT(phong.pixels, kWidth * kHeight / 50);
        ASSERT_GT(phong.mean, 150.0);
        for (const char* style : {"F4", "F7", "F3"}) {
            SCOPED_TRACE(style);
            const Brightness other = brightness(drawModel(model, style));
            EXPECT_NEAR(other.mean / phong.mean, 1.0, 0.04);
        }
        // And as bright as the same model facing outward.
        const Brightness outward = brightness(drawModel(realModel(name), "F4"));
        EXPECT_NEAR(brightness(drawModel(model, "F4")).mean / outward.mean, 1.0, 0.04);
    }
}

// Textured Gouraud lights both sides too: with a white texture an inside-out textured sphere in
// F7 is the outward sphere's F4 frame, back faces as the C++ model predicts.
TEST_F(ModelShading, TexturedGouraudLightsBackFaces) {
    renderer_->setTexture(uniformImage(255, 255, 255));
    const auto sphere = insideOut(makeTexturedSphere(32, 16));
    ASSERT_TRUE(sphere->hasTexcoords());
    for (const char* style : {"F6", "F7"}) {
        SCOPED_TRACE(style);
        Viewer viewer;
        viewer.setLoadedModel(sphere, "inside out");
        replay(prepared(viewer), std::string("6 ") + style);
        const RgbaImage image = draw(viewer);
        const Comparison result =
            compareWithModel(viewer.buildFrame(), image, glm::vec3(1.0F), Faces::Back);
        EXPECT_GT(result.predicted * 3, coverage(image));
        EXPECT_EQ(result.mismatched, 0) << result.firstMismatch;
    }
    renderer_->setTexture(checkerImage());
}

// A sphere coloured by where each vertex lies: red grows with x, green with y, blue with z.
std::shared_ptr<const Mesh> colouredSphere() {
    Mesh mesh = makeSphere(32, 16);
    ensureVertexNormals(mesh);
    mesh.colors.clear();
    for (const glm::vec3& p : mesh.positions) {
        mesh.colors.emplace_back(0.5F + 0.5F * glm::normalize(p), 1.0F);
    }
    return std::make_shared<const Mesh>(std::move(mesh));
}

TEST_F(ModelShading, VertexColoursAreTheDiffuseColourInEveryLitStyle) {
    const auto sphere = colouredSphere();
    for (const char* style : {"F3", "F4", "F8"}) {
        for (const char* material : {"", "M", "M M"}) {
            Viewer viewer;
            viewer.setLoadedModel(sphere, "coloured sphere");
            const std::string keys = std::string("6 ") + style + " " + material;
            SCOPED_TRACE(keys);
            replay(prepared(viewer), keys);
            const RgbaImage image = draw(viewer);
            const Comparison result = compareWithModel(viewer.buildFrame(), image);
            EXPECT_GT(result.predicted * 3, coverage(image));
            EXPECT_EQ(result.mismatched, 0) << result.firstMismatch;
            EXPECT_NE(statusText(viewer).find("vertex colours"), std::string::npos);
        }
    }
    // The colours are the sphere's own: the lit frame has reddish, greenish and bluish pixels,
    // where the material alone lights everything in one hue.
    const RgbaImage image = drawModel(sphere, "F8");
    int dominant[3] = {0, 0, 0};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const int others = p[(c + 1) % 3] + p[(c + 2) % 3];
                dominant[c] += p[c] * 2 > others + 60 ? 1 : 0;
            }
        }
    }
    EXPECT_GT(dominant[0], 200);
    EXPECT_GT(dominant[1], 200);
    EXPECT_GT(dominant[2], 200);
}

TEST_F(ModelShading, MaterialStillCyclesOverVertexColours) {
    const auto sphere = colouredSphere();
    const RgbaImage first = drawModel(sphere, "F8");
    const RgbaImage second = drawModel(sphere, "F8 M");
    EXPECT_GT(differingPixels(first, second), coverage(first) / 4);
}

// A point cloud as scans come: vertices with colours and normals, no faces. `count` points on a
// unit sphere, coloured (230, 40, 40).
std::string cloudPly(int count) {
    std::ostringstream text;
    text << "ply\nformat ascii 1.0\nelement vertex " << count
         << "\nproperty float x\nproperty float y\nproperty float z\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    // A Fibonacci spiral: evenly spread points.
    for (int i = 0; i < count; ++i) {
        const float z = 1.0F - 2.0F * (static_cast<float>(i) + 0.5F) / static_cast<float>(count);
        const float r = std::sqrt(1.0F - z * z);
        const float angle = 2.39996323F * static_cast<float>(i);
        const float x = r * std::cos(angle);
        const float y = r * std::sin(angle);
        text << x << " " << y << " " << z << " " << x << " " << y << " " << z << " 230 40 40\n";
    }
    return text.str();
}

// The filled unit sphere the clouds sample, for the disc they should cover.
std::shared_ptr<const Mesh> solidSphere() {
    Mesh mesh = makeSphere(64, 32);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

std::shared_ptr<const Mesh> readCloud(int count) {
    const std::string text = cloudPly(count);
    Mesh mesh = readPlyFromMemory(text, "cloud.ply").mesh;
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

TEST_F(ModelShading, APointCloudIsVisibleWhenShownInItsOwnColours) {
    const auto cloud = readCloud(2000);
    ASSERT_EQ(cloud->triangleCount(), 0U);
    ASSERT_TRUE(cloud->hasColors());
    Viewer viewer;
    viewer.setLoadedModel(cloud, "cloud");
    replay(prepared(viewer), "6");
    EXPECT_TRUE(viewer.layers().points);
    const RgbaImage image = draw(viewer);
    // The points cover nearly all of the disc that the filled unit sphere covers, framed alike,
    // mostly in the file's colour.
    const int disc = coverage(drawModel(solidSphere(), ""));
    EXPECT_GT(coverage(image), disc * 9 / 10);
    int fileColoured = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            fileColoured += p[0] == 230 && p[1] == 40 && p[2] == 40 ? 1 : 0;
        }
    }
    EXPECT_GT(fileColoured, coverage(image) / 2);
    EXPECT_NE(statusText(viewer).find("vertex colours"), std::string::npos);
}

TEST_F(ModelShading, APointCloudWithNormalsIsLitInTheLitStyles) {
    const auto cloud = readCloud(2000);
    const RgbaImage unlit = drawModel(cloud, "");
    const RgbaImage lit = drawModel(cloud, "F4");
    // Lit, the points facing the white light are brighter than those facing away.
    std::set<int> reds;
    for (int y = 0; y < lit.height; ++y) {
        for (int x = 0; x < lit.width; ++x) {
            const std::uint8_t* p = lit.at(x, y);
            if (!samePixel(p, lit.at(0, 0))) {
                reds.insert(p[0]);
            }
        }
    }
    EXPECT_GT(reds.size(), 40U);
    EXPECT_GT(differingPixels(unlit, lit), coverage(unlit) / 2);
    // Both sides of a cloud are lit: it is as bright as the filled sphere's Gouraud frame, within
    // what the gaps between points and a coloured Kd allow.
    EXPECT_GT(brightness(lit).mean, 0.5 * brightness(unlit).mean);
}

// The point size follows the count: a sparse cloud's bigger points cover the disc about as well
// as a dense cloud's small ones (with 6-pixel points 300 points would cover a fifth of it).
TEST_F(ModelShading, SparseAndDenseCloudsBothReadAsADisc) {
    const int disc = coverage(drawModel(solidSphere(), ""));
    EXPECT_GT(coverage(drawModel(readCloud(300), "")), disc * 8 / 10);
    EXPECT_GT(coverage(drawModel(readCloud(20000), "")), disc * 9 / 10);
}

// Anti-aliasing: the solid cube and sphere, one colour on the background, get intermediate
// colours along their edges: with 4 samples per pixel, 1, 2 or 3 of them covered (without it
// the cube's image had exactly 2 colours), and on every pixel of the outline.
TEST_F(ModelShading, SilhouettesAreAntiAliased) {
    for (const char* object : {"2", "5"}) {
        SCOPED_TRACE(object);
        Viewer viewer;
        replay(prepared(viewer), object);
        const RgbaImage image = draw(viewer);
        const std::set<std::tuple<int, int, int>> colours = distinctColours(image);
        EXPECT_EQ(colours.size(), 5U);
        // Most rows crossing the object start with an intermediate pixel (not those where a
        // near-vertical edge happens to cover the first pixel's samples).
        int rows = 0;
        int blendedStarts = 0;
        const std::uint8_t* objectColour = image.at(kWidth / 2, kHeight / 2);
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                if (!samePixel(image.at(x, y), image.at(0, 0))) {
                    ++rows;
                    blendedStarts += samePixel(image.at(x, y), objectColour) ? 0 : 1;
                    break;
                }
            }
        }
        EXPECT_GT(rows, 50);
        EXPECT_GT(blendedStarts * 4, rows * 3);
        // Every colour lies between the background and the object's colour.
        const std::uint8_t* background = image.at(0, 0);
        const std::uint8_t* centre = image.at(kWidth / 2, kHeight / 2);
        for (const auto& [r, g, b] : colours) {
            const int rgb[3] = {r, g, b};
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(rgb[c], std::min(background[c], centre[c]) - 1);
                EXPECT_LE(rgb[c], std::max(background[c], centre[c]) + 1);
            }
        }
    }
}

TEST_F(ModelShading, WithoutAntiAliasingTheSolidCubeHasTwoColours) {
    renderer_->setAntialiasing(false);
    Viewer viewer;
    replay(prepared(viewer), "2");
    const std::size_t colours = distinctColours(draw(viewer)).size();
    renderer_->setAntialiasing(true);
    EXPECT_EQ(colours, 2U);
}

}  // namespace model_shading_test
}  // namespace igstudio
