#include "render/texture.hpp"

#include <array>
#include <cmath>
#include <glm/ext/matrix_transform.hpp>
#include <set>
#include <vector>

#include "core/normals.hpp"
#include "lit_pixels.hpp"
#include "quadrant_image.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace texture_test {

using Textures = RenderTest;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
// The camera starts 35 degrees right and 25 up: these keys turn it to look down -Z, +Y up.
constexpr const char* kFaceOn = "Left Left Left Left Left Left Left Down Down Down Down Down";

RgbaImage uniform(const Rgb& colour) {
    return quadrants(colour, colour, colour, colour);
}

Rgb pixel(const RgbaImage& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return {p[0], p[1], p[2]};
}

// The box of the pixels that differ from the background (the top-left corner's colour).
struct PixelBox {
    int left = 1 << 30;
    int top = 1 << 30;
    int right = -1;
    int bottom = -1;
};

PixelBox objectBox(const RgbaImage& image) {
    PixelBox box;
    const Rgb background = pixel(image, 0, 0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (pixel(image, x, y) != background) {
                box.left = std::min(box.left, x);
                box.right = std::max(box.right, x);
                box.top = std::min(box.top, y);
                box.bottom = std::max(box.bottom, y);
            }
        }
    }
    return box;
}

Viewer& prepared(Viewer& viewer) {
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    return viewer;
}

const Rgb kRed{230, 20, 20};
const Rgb kGreen{20, 200, 40};
const Rgb kBlue{30, 40, 220};
const Rgb kYellow{240, 220, 30};

TEST_F(Textures, TheChessBoardShowsTheImageUprightSeenFromPlusZ) {
    renderer_->setTexture(quadrants(kRed, kGreen, kBlue, kYellow));
    Viewer viewer;
    replay(prepared(viewer), std::string("8 F5 ") + kFaceOn);
    EXPECT_EQ(viewer.camera().yawDegrees(), 0.0F);
    EXPECT_EQ(viewer.camera().pitchDegrees(), 0.0F);
    const RgbaImage image = draw(viewer);
    const PixelBox box = objectBox(image);
    ASSERT_GT(box.right - box.left, kWidth / 4);
    // Face-on, the square looks square.
    EXPECT_NEAR(box.right - box.left, box.bottom - box.top, 2);
    const int inset = (box.right - box.left) / 8;
    EXPECT_EQ(pixel(image, box.left + inset, box.top + inset), kRed);
    EXPECT_EQ(pixel(image, box.right - inset, box.top + inset), kGreen);
    EXPECT_EQ(pixel(image, box.left + inset, box.bottom - inset), kBlue);
    EXPECT_EQ(pixel(image, box.right - inset, box.bottom - inset), kYellow);
    renderer_->setTexture(checkerImage());
}

TEST_F(Textures, TexturedCylinderAndSphereStandUpright) {
    // Top half red, bottom half blue: v = 1 (the image's top) must be at +Y.
    renderer_->setTexture(quadrants(kRed, kRed, kBlue, kBlue));
    for (const char* object : {"4", "5"}) {
        Viewer viewer;
        replay(prepared(viewer), std::string(object) + " F5 " + kFaceOn);
        const RgbaImage image = draw(viewer);
        const PixelBox box = objectBox(image);
        ASSERT_GT(box.bottom - box.top, kHeight / 4) << object;
        const int middle = (box.left + box.right) / 2;
        const int inset = (box.bottom - box.top) / 6;
        EXPECT_EQ(pixel(image, middle, box.top + inset), kRed) << object;
        EXPECT_EQ(pixel(image, middle, box.bottom - inset), kBlue) << object;
    }
    renderer_->setTexture(checkerImage());
}

TEST_F(Textures, LitTexturedModesModulateTheLightingOfAWhiteMaterial) {
    // A one-colour texture: each pixel is the model's colour for Kd = white times that colour.
    const Rgb texel{128, 191, 255};
    renderer_->setTexture(uniform(texel));
    const glm::vec3 texelColour = glm::vec3(texel[0], texel[1], texel[2]) / 255.0F;
    for (const char* view : {"", kFaceOn}) {
        for (const char* style : {"F6", "F7"}) {
            for (const char* object : {"8", "5"}) {
                Viewer viewer;
                const std::string keys = std::string(object) + " " + style + " " + view;
                replay(prepared(viewer), keys);
                const Frame frame = viewer.buildFrame();
                const RgbaImage image = draw(viewer);
                const Comparison result = compareWithModel(frame, image, texelColour);
                EXPECT_GT(result.predicted * 3, coverage(image)) << keys;
                EXPECT_EQ(result.mismatched, 0) << keys << ": " << result.firstMismatch;
            }
        }
    }
    renderer_->setTexture(checkerImage());
}

TEST_F(Textures, AnObjectWithoutTextureCoordinatesIsDrawnLitInsteadOfBlank) {
    for (const char* style : {"F5", "F6", "F7"}) {
        Viewer lit;
        replay(prepared(lit), std::string("2 ") + style);
        const RgbaImage image = draw(lit);
        // Lit faces differ from each other: never one flat or blank colour.
        std::set<Rgb> colours;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                colours.insert(pixel(image, x, y));
            }
        }
        EXPECT_GE(colours.size(), 4U) << style;
        EXPECT_GT(coverage(image), kWidth * kHeight / 10) << style;
    }
}

// A frame whose items need two fill programs (a textured style on a mesh with texture
// coordinates and one without) draws each item exactly as a frame of that item alone.
TEST_F(Textures, AFrameMixingMeshesWithAndWithoutTextureCoordinatesDrawsEachAsAlone) {
    for (const char* style : {"F5", "F6", "F7"}) {
        Viewer sphereViewer;
        replay(prepared(sphereViewer), std::string("5 ") + style);
        Viewer cubeViewer;
        replay(prepared(cubeViewer), std::string("2 ") + style);
        const Frame sphereFrame = sphereViewer.buildFrame();
        DrawItem sphere = sphereFrame.items.front();
        DrawItem cube = cubeViewer.buildFrame().items.front();
        ASSERT_TRUE(sphere.mesh->hasTexcoords());
        ASSERT_FALSE(cube.mesh->hasTexcoords());
        // Side by side, apart: each at 0.6 of its size, 2.4 units apart along X.
        const glm::mat4 smaller = glm::scale(glm::mat4(1.0F), glm::vec3(0.6F));
        sphere.model =
            glm::translate(glm::mat4(1.0F), glm::vec3(-1.2F, 0.0F, 0.0F)) * smaller * sphere.model;
        cube.model =
            glm::translate(glm::mat4(1.0F), glm::vec3(1.2F, 0.0F, 0.0F)) * smaller * cube.model;
        const auto drawItems = [&](const std::vector<DrawItem>& items) {
            Frame frame = sphereFrame;
            frame.axes = false;
            frame.items = items;
            Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
            renderer_->render(frame, kWidth, kHeight, target.id());
            return target.readColour();
        };
        // The cube second, so the frame changes program between the items.
        const RgbaImage both = drawItems({sphere, cube});
        const RgbaImage sphereAlone = drawItems({sphere});
        const RgbaImage cubeAlone = drawItems({cube});
        const Rgb background = pixel(both, 0, 0);
        int spherePixels = 0;
        int cubePixels = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                const bool onSphere = pixel(sphereAlone, x, y) != background;
                const bool onCube = pixel(cubeAlone, x, y) != background;
                ASSERT_FALSE(onSphere && onCube)
                    << style << ": the two overlap at " << x << ", " << y;
                const Rgb expected = onSphere ? pixel(sphereAlone, x, y) : pixel(cubeAlone, x, y);
                ASSERT_EQ(pixel(both, x, y), expected) << style << " at " << x << ", " << y;
                spherePixels += onSphere ? 1 : 0;
                cubePixels += onCube ? 1 : 0;
            }
        }
        EXPECT_GT(spherePixels, kWidth * kHeight / 100) << style;
        EXPECT_GT(cubePixels, kWidth * kHeight / 100) << style;
    }
}

// A square of texture coordinates 0-2 in u and v, seen face-on in F5: each quarter of it shows
// the image's quadrant that its sampler's wrap mode gives.
TEST_F(Textures, TheSamplersWrapModesDecideWhatLiesPastTheImage) {
    Mesh square;
    square.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    square.triangles = {{0, 1, 2}, {0, 2, 3}};
    square.texcoords = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    ensureVertexNormals(square);
    const auto mesh = std::make_shared<const Mesh>(std::move(square));
    // Which image coordinate a wrap mode gives a coordinate in 0-2.
    const auto wrapped = [](TextureWrap wrap, float t) {
        switch (wrap) {
            case TextureWrap::Repeat:
                return t - std::floor(t);
            case TextureWrap::MirroredRepeat:
                return t < 1.0F ? t : 2.0F - t;
            case TextureWrap::ClampToEdge:
                break;
        }
        return std::min(t, 1.0F);
    };
    const std::array<TextureWrap, 3> wraps{TextureWrap::Repeat, TextureWrap::MirroredRepeat,
                                           TextureWrap::ClampToEdge};
    for (const TextureWrap wrapS : wraps) {
        for (const TextureWrap wrapT : wraps) {
            TextureSampler sampler;
            sampler.wrapS = wrapS;
            sampler.wrapT = wrapT;
            renderer_->setTexture(quadrants(kRed, kGreen, kBlue, kYellow), sampler);
            Viewer viewer;
            viewer.setLoadedModel(mesh, "square");
            replay(prepared(viewer), std::string("6 F5 ") + kFaceOn);
            const RgbaImage image = draw(viewer);
            const PixelBox box = objectBox(image);
            ASSERT_GT(box.right - box.left, kWidth / 4);
            for (int i = 0; i < 4; ++i) {
                for (int j = 0; j < 4; ++j) {
                    // The centre of quarter (i, j), j counted from the bottom; v = 0 is the
                    // image's bottom row.
                    const float u = wrapped(wrapS, (static_cast<float>(i) + 0.5F) / 2.0F);
                    const float v = wrapped(wrapT, (static_cast<float>(j) + 0.5F) / 2.0F);
                    const Rgb expected =
                        v > 0.5F ? (u < 0.5F ? kRed : kGreen) : (u < 0.5F ? kBlue : kYellow);
                    const int x = box.left + (box.right - box.left) * (2 * i + 1) / 8;
                    const int y = box.bottom - (box.bottom - box.top) * (2 * j + 1) / 8;
                    EXPECT_EQ(pixel(image, x, y), expected)
                        << "wrap " << static_cast<int>(wrapS) << " " << static_cast<int>(wrapT)
                        << " quarter " << i << ", " << j;
                }
            }
        }
    }
    renderer_->setTexture(checkerImage());
}

// Magnified far, a 2 x 2 image's texels are flat squares with nearest filtering and blend into
// each other with linear filtering.
TEST_F(Textures, TheMagnificationFilterIsTheSamplers) {
    RgbaImage image;
    image.width = 2;
    image.height = 2;
    image.pixels = {230, 20, 20, 255, 20, 200, 40, 255, 30, 40, 220, 255, 240, 220, 30, 255};
    for (const TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear}) {
        TextureSampler sampler;
        sampler.magnify = filter;
        sampler.wrapS = sampler.wrapT = TextureWrap::ClampToEdge;
        renderer_->setTexture(image, sampler);
        Viewer viewer;
        replay(prepared(viewer), std::string("8 F5 ") + kFaceOn);
        const RgbaImage drawn = draw(viewer);
        const PixelBox box = objectBox(drawn);
        // A third of the way in along the top: inside the red texel, halfway to green's centre.
        const Rgb colour = pixel(drawn, box.left + (box.right - box.left) * 3 / 8,
                                 box.top + (box.bottom - box.top) / 4);
        if (filter == TextureFilter::Nearest) {
            EXPECT_EQ(colour, kRed);
        } else {
            EXPECT_NE(colour, kRed);
            EXPECT_GT(colour[1], 40);  // some of the green texel in it
        }
    }
    renderer_->setTexture(checkerImage());
}

// Two squares side by side, the left one's material textured, the right one's not: a mesh
// with material ranges as a glTF or OBJ of two materials gives.
std::shared_ptr<const Mesh> twoMaterialSquares() {
    Mesh mesh;
    mesh.positions = {{-2, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-2, 1, 0},
                      {0, -1, 0},  {2, -1, 0}, {2, 1, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
    mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const glm::vec4 blue(0.2F, 0.4F, 0.8F, 1.0F);
    mesh.colors = {glm::vec4(1), glm::vec4(1), glm::vec4(1), glm::vec4(1), blue, blue, blue, blue};
    mesh.materialRanges = {{0, 2, 0}, {2, 2, -1}};
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

TEST_F(Textures, EachMaterialRangeIsDrawnWithItsOwnTextureAndColours) {
    const auto mesh = twoMaterialSquares();
    renderer_->setMaterialTextures({SampledImage{uniform(kRed), {}}});
    Viewer viewer;
    viewer.setLoadedModel(mesh, "two materials");
    replay(prepared(viewer), std::string("6 F5 ") + kFaceOn);
    const RgbaImage image = draw(viewer);
    const PixelBox box = objectBox(image);
    const int middle = (box.top + box.bottom) / 2;
    const int quarter = (box.right - box.left) / 4;
    // The textured one red, the other its vertex colour (times white): never the texture.
    EXPECT_EQ(pixel(image, box.left + quarter, middle), kRed);
    EXPECT_EQ(pixel(image, box.right - quarter, middle), (Rgb{51, 102, 204}));
    // Without material textures the mesh takes the texture, as every other mesh does.
    renderer_->setMaterialTextures({});
    renderer_->setTexture(uniform(kGreen));
    const RgbaImage plain = draw(viewer);
    EXPECT_EQ(pixel(plain, box.left + quarter, middle), kGreen);
    renderer_->setTexture(checkerImage());
}

// Drawn range by range, a mesh's triangles keep their numbers: the flat style's face normals,
// the selected triangle and the lines layer drawn in the fill are those of the whole mesh.
TEST_F(Textures, RangesDrawnOneByOneKeepTheTrianglesNumbers) {
    const auto mesh = twoMaterialSquares();
    const RgbaImage white = uniform({255, 255, 255});
    for (const char* keys : {"6 F6 l", "6 F7", "6 F5"}) {
        Viewer viewer;
        viewer.setLoadedModel(mesh, "two materials");
        replay(prepared(viewer), keys);
        Frame frame = viewer.buildFrame();
        frame.selection = Selection{0, 3};  // in the second range
        const auto drawFrame = [&] {
            Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
            renderer_->render(frame, kWidth, kHeight, target.id());
            return target.readColour();
        };
        renderer_->setTexture(white);
        renderer_->setMaterialTextures({});
        const RgbaImage whole = drawFrame();
        renderer_->setMaterialTextures({SampledImage{white, {}}});
        const RgbaImage ranges = drawFrame();
        EXPECT_EQ(differingPixels(whole, ranges), 0) << keys;
        EXPECT_GT(coverage(whole), kWidth * kHeight / 20) << keys;
    }
    renderer_->setMaterialTextures({});
    renderer_->setTexture(checkerImage());
}

}  // namespace texture_test
}  // namespace igstudio
