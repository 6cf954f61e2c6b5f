// The stand-in drawn while the view moves shades a smooth model as the full mesh does: on an
// icosphere, a UV sphere and a wavy grid, both drawn single-sampled in Gouraud, at most 0.5%
// of the object's pixels differ by more than 30/255 (the stand-in's own vertex normals, on
// the clustered triangles, put shards on 1.2-1.9% of them, and a grid clustered with the whole
// 1% error moved its contours over 0.7%).
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "bench_meshes.hpp"
#include "core/normals.hpp"
#include "core/stand_in.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace {

// A unit icosahedron with each triangle split in four `levels` times, 20 * 4^levels triangles.
Mesh makeIcosphere(int levels) {
    const float t = (1.0F + std::sqrt(5.0F)) / 2.0F;
    Mesh mesh;
    for (const glm::vec3& p :
         {glm::vec3(-1, t, 0), glm::vec3(1, t, 0), glm::vec3(-1, -t, 0), glm::vec3(1, -t, 0),
          glm::vec3(0, -1, t), glm::vec3(0, 1, t), glm::vec3(0, -1, -t), glm::vec3(0, 1, -t),
          glm::vec3(t, 0, -1), glm::vec3(t, 0, 1), glm::vec3(-t, 0, -1), glm::vec3(-t, 0, 1)}) {
        mesh.positions.push_back(glm::normalize(p));
    }
    mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<unsigned, unsigned>, unsigned> middles;
        const auto middle = [&](unsigned a, unsigned b) {
            const auto [entry, inserted] = middles.try_emplace(
                {std::min(a, b), std::max(a, b)}, static_cast<unsigned>(mesh.positions.size()));
            if (inserted) {
                mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            }
            return entry->second;
        };
        std::vector<glm::uvec3> split;
        split.reserve(mesh.triangles.size() * 4);
        for (const glm::uvec3& f : mesh.triangles) {
            const unsigned ab = middle(f.x, f.y);
            const unsigned bc = middle(f.y, f.z);
            const unsigned ca = middle(f.z, f.x);
            split.insert(split.end(), {{f.x, ab, ca}, {f.y, bc, ab}, {f.z, ca, bc}, {ab, bc, ca}});
        }
        mesh.triangles = std::move(split);
    }
    return mesh;
}

class StandInShading : public RenderTest {
  protected:
    static constexpr int kWidth = 400;
    static constexpr int kHeight = 300;

    // Object 6 in Gouraud, drawn single-sampled from the full mesh and from its stand-in.
    static std::pair<RgbaImage, RgbaImage> stillAndMoving(Mesh mesh) {
        ensureVertexNormals(mesh);
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        viewer.setAxesVisible(false);
        viewer.setLoadedModel(std::make_shared<const Mesh>(std::move(mesh)), "smooth");
        replay(viewer, "6 F4");
        Frame frame = viewer.buildFrame();
        renderer_->setAntialiasing(false);
        const RgbaImage still = drawFrame(frame);
        for (DrawItem& item : frame.items) {
            item.standIn = std::make_shared<const Mesh>(buildStandIn(*item.mesh));
            EXPECT_LT(item.standIn->triangleCount(), item.mesh->triangleCount() / 2);
        }
        frame.coarse = true;
        const RgbaImage moving = drawFrame(frame);
        renderer_->setAntialiasing(true);
        return {still, moving};
    }

    static RgbaImage drawFrame(const Frame& frame) {
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer_->render(frame, kWidth, kHeight, target.id());
        return target.readColour();
    }
};

TEST_F(StandInShading, SmoothModelsShowNoShardsWhileMoving) {
    const std::vector<std::pair<std::string, Mesh>> models = {
        {"icosphere, 327,680 triangles", makeIcosphere(7)},
        {"UV sphere, 240k triangles", makeClosedSphere(240000)},
        {"wavy grid, 318k triangles", makeWavyGrid(400)}};
    for (const auto& [name, mesh] : models) {
        SCOPED_TRACE(name);
        const auto [still, moving] = stillAndMoving(mesh);
        const std::uint8_t* background = still.at(0, 0);
        int object = 0;
        int off = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                if (samePixel(still.at(x, y), background)) {
                    continue;
                }
                ++object;
                int worst = 0;
                for (int c = 0; c < 3; ++c) {
                    worst = std::max(worst, std::abs(still.at(x, y)[c] - moving.at(x, y)[c]));
                }
                off += worst > 30 ? 1 : 0;
            }
        }
        ASSERT_GT(object, kWidth * kHeight / 8);
        EXPECT_LE(off, object / 200) << off << " of " << object << " pixels";
    }
}

}  // namespace
}  // namespace igstudio
