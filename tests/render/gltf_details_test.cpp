// glTF files drawn as they say: a material without `doubleSided: true` culls its back faces in
// the fill and the pick, each primitive mode draws what it names (lines as lines, without dots at
// their ends), and KHR_texture_transform moves the texels a texture shows.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "common/gltf_builder.hpp"
#include "core/formats/gltf_reader.hpp"
#include "core/normals.hpp"
#include "quadrant_image.hpp"
#include "render_fixture.hpp"
#include "screen_triangles.hpp"

namespace igstudio {
namespace gltf_details_test {

using testing::GltfBuilder;
using GltfDetails = RenderTest;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
// The camera starts 35 degrees right and 25 up: these keys turn it to look down -Z, +Y up.
constexpr const char* kFaceOn = "Left Left Left Left Left Left Left Down Down Down Down Down";
// Looking down +Z, at the backs of triangles counter-clockwise seen from +Z: 36 steps of 5
// degrees more.
std::string fromBehind() {
    std::string keys = kFaceOn;
    for (int step = 0; step < 36; ++step) {
        keys += " Left";
    }
    return keys;
}
const std::string kFromBehind = fromBehind();
constexpr std::array<const char*, 8> kStyles = {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8"};

// A 1 x 1 white PNG, for a material's texture (the renderer is given its image by the test).
const std::string kPng =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4//8/AAX+Av4N70a4AAAAAElFTkSuQmCC";

std::shared_ptr<const Mesh> meshOf(const std::string& gltf) {
    ModelReadResult result = readGltf(std::span<const char>(gltf.data(), gltf.size()), "t.gltf");
    ensureVertexNormals(result.mesh);
    return std::make_shared<const Mesh>(std::move(result.mesh));
}

// Frames `mesh` in `viewer` as the loaded model, then presses `keys`.
Frame shown(Viewer& viewer, const std::shared_ptr<const Mesh>& mesh, const std::string& keys) {
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    viewer.setLoadedModel(mesh, "model.gltf");
    std::istringstream tokens("6 " + keys);
    for (std::string key; tokens >> key;) {
        viewer.pressKey(key);
    }
    return viewer.buildFrame();
}

// Where a point of the shown model lands, in pixels from the top-left.
glm::ivec2 pixelOf(const Frame& frame, const glm::vec3& point) {
    const glm::vec2 at =
        toScreen(frame, glm::vec3(frame.items.at(0).model * glm::vec4(point, 1)), kWidth, kHeight);
    return {static_cast<int>(std::floor(at.x)), static_cast<int>(std::floor(at.y))};
}

// Whether any pixel within `radius` of `at` differs from the background (the top-left corner).
bool drawnNear(const RgbaImage& image, glm::ivec2 at, int radius) {
    for (int y = at.y - radius; y <= at.y + radius; ++y) {
        for (int x = at.x - radius; x <= at.x + radius; ++x) {
            if (!samePixel(image.at(x, y), image.at(0, 0))) {
                return true;
            }
        }
    }
    return false;
}

// Two unit squares side by side in z = 0, counter-clockwise seen from +Z: the left one's
// material `left`, the right one's `right` (the JSON of a material, or empty for none).
std::string twoSquares(const std::string& left, const std::string& right) {
    GltfBuilder gltf;
    std::string primitives;
    std::vector<std::string> materials;
    for (int side = 0; side < 2; ++side) {
        const auto x = static_cast<float>(side) - 1.0F;
        const int positions =
            gltf.floats({x, -0.5F, 0, x + 1, -0.5F, 0, x + 1, 0.5F, 0, x, 0.5F, 0}, "VEC3");
        const int texcoords = gltf.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
        const int indices = gltf.indices16({0, 1, 2, 0, 2, 3});
        const std::string& material = side == 0 ? left : right;
        std::string primitive = R"({"attributes":{"POSITION":)" + std::to_string(positions) +
                                R"(,"TEXCOORD_0":)" + std::to_string(texcoords) +
                                R"(},"indices":)" + std::to_string(indices);
        if (!material.empty()) {
            primitive += R"(,"material":)" + std::to_string(materials.size());
            materials.push_back(material);
        }
        primitives += (side == 0 ? "" : ",") + primitive + "}";
    }
    std::string list;
    for (const std::string& material : materials) {
        list += (list.empty() ? "" : ",") + material;
    }
    return gltf.gltf(R"("meshes":[{"primitives":[)" + primitives + "]}],\"materials\":[" + list +
                     R"(],"textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,)" +
                     kPng + "\"}],");
}

struct Seen {
    bool leftDrawn = false;
    bool rightDrawn = false;
    std::optional<PickHit> leftPick;
    std::optional<PickHit> rightPick;
};

Seen seen(Renderer& renderer, const std::shared_ptr<const Mesh>& mesh, const std::string& keys) {
    Viewer viewer;
    const Frame frame = shown(viewer, mesh, keys);
    Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
    renderer.render(frame, kWidth, kHeight, target.id());
    const RgbaImage image = target.readColour();
    const glm::ivec2 left = pixelOf(frame, {-0.5F, 0, 0});
    const glm::ivec2 right = pixelOf(frame, {0.5F, 0, 0});
    Seen out;
    out.leftDrawn = drawnNear(image, left, 2);
    out.rightDrawn = drawnNear(image, right, 2);
    out.leftPick = renderer.pick(frame, kWidth, kHeight, left.x, left.y, target.id());
    out.rightPick = renderer.pick(frame, kWidth, kHeight, right.x, right.y, target.id());
    return out;
}

const std::string kSingleSided = R"({"doubleSided":false})";
const std::string kDoubleSided = R"({"doubleSided":true})";
const std::string kTexturedSingleSided =
    R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})";

TEST_F(GltfDetails, ASingleSidedMaterialIsNeitherSeenNorPickedFromBehind) {
    // Every way of saying single-sided (false, absent, no material at all) beside double-sided.
    for (const std::string& single : {kSingleSided, std::string("{}"), std::string()}) {
        const auto mesh = meshOf(twoSquares(single, kDoubleSided));
        for (const char* style : kStyles) {
            SCOPED_TRACE(std::string(style) + " material " + single);
            const Seen front = seen(*renderer_, mesh, std::string(style) + " " + kFaceOn);
            EXPECT_TRUE(front.leftDrawn);
            EXPECT_TRUE(front.rightDrawn);
            ASSERT_TRUE(front.leftPick && front.rightPick);
            EXPECT_LT(front.leftPick->triangle, 2U);
            EXPECT_GE(front.rightPick->triangle, 2U);
            const Seen behind = seen(*renderer_, mesh, std::string(style) + " " + kFromBehind);
            EXPECT_FALSE(behind.leftDrawn);
            EXPECT_FALSE(behind.leftPick.has_value());
            EXPECT_TRUE(behind.rightDrawn);
            ASSERT_TRUE(behind.rightPick.has_value());
            EXPECT_GE(behind.rightPick->triangle, 2U);
        }
    }
}

TEST_F(GltfDetails, DoubleSidedMaterialsAreSeenAndPickedFromBothSides) {
    const auto mesh = meshOf(twoSquares(kDoubleSided, kDoubleSided));
    EXPECT_TRUE(mesh->materialRanges.empty());  // drawn as every other mesh is
    for (const char* style : kStyles) {
        for (const std::string& view : {std::string(kFaceOn), kFromBehind}) {
            SCOPED_TRACE(std::string(style) + " " + view);
            const Seen both = seen(*renderer_, mesh, std::string(style) + " " + view);
            EXPECT_TRUE(both.leftDrawn && both.rightDrawn);
            ASSERT_TRUE(both.leftPick && both.rightPick);
            EXPECT_LT(both.leftPick->triangle, 2U);
            EXPECT_GE(both.rightPick->triangle, 2U);
        }
    }
}

TEST_F(GltfDetails, ASingleSidedTexturedRangeIsCulledWhereItsOwnTextureIsDrawn) {
    const auto mesh = meshOf(twoSquares(kTexturedSingleSided, kDoubleSided));
    ASSERT_EQ(mesh->materialRanges.size(), 2U);
    RgbaImage red{1, 1, {230, 20, 20, 255}};
    renderer_->setMaterialTextures({SampledImage{red, {}}});
    for (const char* style : {"F5", "F6", "F7"}) {
        SCOPED_TRACE(style);
        const Seen front = seen(*renderer_, mesh, std::string(style) + " " + kFaceOn);
        EXPECT_TRUE(front.leftDrawn && front.rightDrawn);
        const Seen behind = seen(*renderer_, mesh, std::string(style) + " " + kFromBehind);
        EXPECT_FALSE(behind.leftDrawn);
        EXPECT_FALSE(behind.leftPick.has_value());
        EXPECT_TRUE(behind.rightDrawn);
        EXPECT_TRUE(behind.rightPick.has_value());
    }
    renderer_->setMaterialTextures({});
}

// The unit square's corners A(-1,-1), B(1,-1), C(1,1), D(-1,1) in z = 0, in the order given,
// as one primitive of `mode` without indices.
std::string squareOf(int mode, const std::vector<glm::vec2>& corners) {
    GltfBuilder gltf;
    std::vector<float> positions;
    for (const glm::vec2& corner : corners) {
        positions.insert(positions.end(), {corner.x, corner.y, 0.0F});
    }
    const int accessor = gltf.floats(positions, "VEC3");
    return gltf.gltf(R"("meshes":[{"primitives":[{"mode":)" + std::to_string(mode) +
                     R"(,"attributes":{"POSITION":)" + std::to_string(accessor) + "}}]}],");
}

const glm::vec2 kA(-1, -1);
const glm::vec2 kB(1, -1);
const glm::vec2 kC(1, 1);
const glm::vec2 kD(-1, 1);

// What a primitive mode must draw: which probes of the square are covered.
struct ModeCase {
    const char* name;
    int mode;
    std::vector<glm::vec2> corners;
    bool pastCorners;  // dots reaching out past the corners (a point cloud's)
    bool edges[4];     // AB, BC, CD, DA's midpoints
    bool lowerRight;   // (0.5, -0.5), inside triangle ABC
    bool upperLeft;    // (-0.5, 0.5), inside triangle ACD
};

TEST_F(GltfDetails, EachPrimitiveModeDrawsWhatItNames) {
    const std::vector<ModeCase> cases = {
        {"POINTS", 0, {kA, kB, kC, kD}, true, {false, false, false, false}, false, false},
        {"LINES", 1, {kA, kB, kC, kD}, false, {true, false, true, false}, false, false},
        {"LINE_LOOP", 2, {kA, kB, kC, kD}, false, {true, true, true, true}, false, false},
        {"LINE_STRIP", 3, {kA, kB, kC, kD}, false, {true, true, true, false}, false, false},
        {"TRIANGLES", 4, {kA, kB, kC}, false, {false, false, false, false}, true, false},
        {"TRIANGLE_STRIP", 5, {kA, kB, kD, kC}, false, {false, false, false, false}, true, true},
        {"TRIANGLE_FAN", 6, {kA, kB, kC, kD}, false, {false, false, false, false}, true, true}};
    const glm::vec2 midpoints[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
    for (const ModeCase& c : cases) {
        const auto mesh = meshOf(squareOf(c.mode, c.corners));
        for (const char* style : kStyles) {
            SCOPED_TRACE(std::string(c.name) + " " + style);
            Viewer viewer;
            const Frame frame = shown(viewer, mesh, std::string(style) + " " + kFaceOn);
            const RgbaImage image = draw(viewer);
            ASSERT_GT(pixelOf(frame, glm::vec3(kC, 0)).x - pixelOf(frame, glm::vec3(kA, 0)).x,
                      60);  // the square fills much of the view
            // Lines and triangles have nothing out past the corners; the points' dots do.
            for (const glm::vec2& corner : {kA, kB, kC, kD}) {
                const glm::ivec2 at = pixelOf(frame, glm::vec3(corner, 0));
                const glm::ivec2 out(at.x + (corner.x > 0 ? 4 : -4),
                                     at.y + (corner.y > 0 ? -4 : 4));
                EXPECT_EQ(drawnNear(image, out, 1), c.pastCorners) << corner.x << " " << corner.y;
            }
            const bool triangles = c.lowerRight || c.upperLeft;
            for (int e = 0; e < 4 && !triangles; ++e) {
                EXPECT_EQ(drawnNear(image, pixelOf(frame, glm::vec3(midpoints[e], 0)), 1),
                          c.edges[e])
                    << "edge " << e;
            }
            EXPECT_EQ(drawnNear(image, pixelOf(frame, {0.5F, -0.5F, 0}), 1), c.lowerRight);
            EXPECT_EQ(drawnNear(image, pixelOf(frame, {-0.5F, 0.5F, 0}), 1), c.upperLeft);
        }
    }
}

// A quad showing an image of four coloured quadrants, its texture coordinates put through the
// material's KHR_texture_transform `transform` (JSON, empty for none).
std::string transformedQuad(const std::string& transform) {
    GltfBuilder gltf;
    const int positions = gltf.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
    // glTF's v runs down the image: the image upright on the quad.
    const int texcoords = gltf.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    const int indices = gltf.indices16({0, 1, 2, 0, 2, 3});
    const std::string extension =
        transform.empty() ? "" : R"(,"extensions":{"KHR_texture_transform":)" + transform + "}";
    return gltf.gltf(R"("extensionsUsed":["KHR_texture_transform"],)"
                     R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" +
                     std::to_string(positions) + R"(,"TEXCOORD_0":)" + std::to_string(texcoords) +
                     R"(},"indices":)" + std::to_string(indices) +
                     R"(,"material":0}]}],"materials":[{"doubleSided":true,)"
                     R"("pbrMetallicRoughness":{"baseColorTexture":{"index":0)" +
                     extension +
                     R"(}}}],"textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,)" +
                     kPng + "\"}],");
}

const Rgb kRed{230, 20, 20};
const Rgb kGreen{20, 200, 40};
const Rgb kBlue{30, 40, 220};
const Rgb kYellow{240, 220, 30};

// The colours at the quad's top-left, top-right, bottom-left and bottom-right quarters.
std::array<Rgb, 4> quarterColours(Renderer& renderer, const std::shared_ptr<const Mesh>& mesh) {
    renderer.setMaterialTextures({SampledImage{quadrants(kRed, kGreen, kBlue, kYellow), {}}});
    Viewer viewer;
    const Frame frame = shown(viewer, mesh, std::string("F5 ") + kFaceOn);
    Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
    renderer.render(frame, kWidth, kHeight, target.id());
    const RgbaImage image = target.readColour();
    renderer.setMaterialTextures({});
    std::array<Rgb, 4> colours{};
    const glm::vec2 quarters[4] = {{-0.5F, 0.5F}, {0.5F, 0.5F}, {-0.5F, -0.5F}, {0.5F, -0.5F}};
    for (int q = 0; q < 4; ++q) {
        const glm::ivec2 at = pixelOf(frame, glm::vec3(quarters[q], 0));
        const std::uint8_t* p = image.at(at.x, at.y);
        colours[static_cast<std::size_t>(q)] = {p[0], p[1], p[2]};
    }
    return colours;
}

TEST_F(GltfDetails, KhrTextureTransformSamplesTheTexelItSays) {
    // Untransformed, the image upright.
    EXPECT_EQ(quarterColours(*renderer_, meshOf(transformedQuad(""))),
              (std::array<Rgb, 4>{kRed, kGreen, kBlue, kYellow}));
    // Scaled by a half and moved half right: the top-right quadrant over the whole quad.
    EXPECT_EQ(quarterColours(*renderer_,
                             meshOf(transformedQuad(R"({"offset":[0.5,0],"scale":[0.5,0.5]})"))),
              (std::array<Rgb, 4>{kGreen, kGreen, kGreen, kGreen}));
    // A quarter turn and one down: (u, v) samples (v, 1 - u), the image turned a quarter.
    const std::string turned =
        R"({"offset":[0,1],"rotation":)" + std::to_string(std::numbers::pi / 2) + "}";
    EXPECT_EQ(quarterColours(*renderer_, meshOf(transformedQuad(turned))),
              (std::array<Rgb, 4>{kBlue, kRed, kYellow, kGreen}));
}

}  // namespace gltf_details_test
}  // namespace igstudio
