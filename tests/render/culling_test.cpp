#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

#include "core/primitives.hpp"
#include "core/solids.hpp"
#include "render/gpu_mesh.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace culling_test {

using Culling = RenderTest;

constexpr int kWidth = 200;
constexpr int kHeight = 150;

RgbaImage drawFrame(Renderer& renderer, const Frame& frame) {
    Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
    renderer.render(frame, kWidth, kHeight, target.id());
    return target.readColour();
}

Frame frameOf(const std::string& keys) {
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setAxesVisible(false);
    std::istringstream tokens(keys);
    for (std::string key; tokens >> key;) {
        viewer.pressKey(key);
    }
    return viewer.buildFrame();
}

// Whether a GpuMesh of `mesh` culls: the answer of the closedness test that ran on a worker
// thread while the mesh was uploaded.
bool culls(Mesh mesh) {
    GpuMesh gpu(std::make_shared<const Mesh>(std::move(mesh)));
    const bool culled = gpu.cullsBackFaces();
    EXPECT_EQ(gpu.uploads().culling, std::optional<bool>(culled));
    return culled;
}

TEST_F(Culling, OnlyClosedMeshesFacingOutwardAreCulled) {
    EXPECT_TRUE(culls(makeCube()));
    EXPECT_TRUE(culls(makeTetrahedron()));
    EXPECT_TRUE(culls(makeSphere()));
    EXPECT_TRUE(culls(makeCone()));
    EXPECT_FALSE(culls(makeChessBoard()));
    EXPECT_FALSE(culls(makeTexturedSphere()));
    Mesh holed = makeCube();
    holed.triangles.pop_back();
    EXPECT_FALSE(culls(holed));
    Mesh insideOut = makeCube();
    for (glm::uvec3& t : insideOut.triangles) {
        std::swap(t.y, t.z);
    }
    EXPECT_FALSE(culls(insideOut));
}

TEST_F(Culling, TheChessBoardSeenFromBehindIsStillDrawn) {
    Frame front = frameOf("8");
    ASSERT_EQ(front.items.size(), 1U);
    Frame behind = front;
    behind.items[0].model =
        glm::rotate(glm::mat4(1.0F), std::numbers::pi_v<float>, glm::vec3(0.0F, 1.0F, 0.0F)) *
        front.items[0].model;
    const int frontCoverage = coverage(drawFrame(*renderer_, front));
    const int behindCoverage = coverage(drawFrame(*renderer_, behind));
    EXPECT_GT(frontCoverage, kWidth * kHeight / 20);
    // The same square, so about the same area, seen from its back.
    EXPECT_GT(behindCoverage, frontCoverage * 9 / 10);
    EXPECT_LT(behindCoverage, frontCoverage * 11 / 10);
}

// The triangle the pick pass finds at the centre faces the eye: back faces were culled, not
// front ones, also under a mirroring model matrix (which turns counter-clockwise to clockwise).
void expectCentreTriangleFacesTheEye(Renderer& renderer, const Frame& frame, const Mesh& mesh) {
    Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
    const std::optional<PickHit> hit =
        renderer.pick(frame, kWidth, kHeight, kWidth / 2, kHeight / 2, target.id());
    ASSERT_TRUE(hit.has_value());
    ASSERT_LT(hit->triangle, mesh.triangleCount());
    const glm::mat4& model = frame.items[hit->item].model;
    const glm::uvec3 t = mesh.triangles[hit->triangle];
    const glm::vec3 p0 = mesh.positions[t.x];
    const glm::vec3 outward = glm::cross(mesh.positions[t.y] - p0, mesh.positions[t.z] - p0);
    const glm::vec3 worldOutward = glm::transpose(glm::inverse(glm::mat3(model))) * outward;
    const glm::vec3 centre =
        glm::vec3(model * glm::vec4((p0 + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0F, 1));
    EXPECT_GT(glm::dot(worldOutward, frame.eye - centre), 0.0F) << "triangle " << hit->triangle;
}

TEST_F(Culling, FrontFacesAreKeptUnderAMirroringModelMatrix) {
    const Frame cube = frameOf("2");
    ASSERT_EQ(cube.items.size(), 1U);
    const Mesh& mesh = *cube.items[0].mesh;
    drawFrame(*renderer_, cube);
    ASSERT_EQ(renderer_->uploadsOf(mesh)->culling, std::optional<bool>(true));
    expectCentreTriangleFacesTheEye(*renderer_, cube, mesh);
    for (const glm::vec3& mirror :
         {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(1, 1, -1)}) {
        Frame mirrored = cube;
        mirrored.items[0].model = glm::scale(glm::mat4(1.0F), mirror) * cube.items[0].model;
        expectCentreTriangleFacesTheEye(*renderer_, mirrored, mesh);
        // And the image is the same cube, mirrored: as many pixels.
        EXPECT_NEAR(coverage(drawFrame(*renderer_, mirrored)),
                    coverage(drawFrame(*renderer_, cube)), kWidth * kHeight / 100);
    }
}

}  // namespace culling_test
}  // namespace igstudio
