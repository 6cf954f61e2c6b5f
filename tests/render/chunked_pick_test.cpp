// The pick pass draws only the runs of triangles whose boxes can reach its pixel. These tests
// pick pixels all over views of big meshes (many runs each), the crane and arrays, and compare
// each answer with the CPU's rasterisation of every triangle at that pixel: a run left undrawn
// that should have been drawn, or a triangle numbered from the wrong start, shows as a mismatch.
#include <cmath>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>

#include "core/normals.hpp"
#include "core/solids.hpp"
#include "reference_pick.hpp"
#include "render/gpu_mesh.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace {

std::string describe(const std::optional<PickHit>& hit) {
    if (!hit) {
        return "none";
    }
    std::string text = "item ";
    text.append(std::to_string(hit->item))
        .append(" triangle ")
        .append(std::to_string(hit->triangle));
    return text;
}

// 2 * 199 * 199 triangles of a wavy sheet, open: both sides are drawn and picked.
std::shared_ptr<const Mesh> wavySheet() {
    constexpr unsigned kSide = 200;
    Mesh mesh;
    for (unsigned j = 0; j < kSide; ++j) {
        for (unsigned i = 0; i < kSide; ++i) {
            const float x = static_cast<float>(i) / 10.0F;
            const float y = static_cast<float>(j) / 10.0F;
            mesh.positions.emplace_back(x, y, std::sin(x) * std::cos(y) * 2.0F);
        }
    }
    for (unsigned j = 0; j + 1 < kSide; ++j) {
        for (unsigned i = 0; i + 1 < kSide; ++i) {
            const unsigned a = j * kSide + i;
            mesh.triangles.emplace_back(a, a + 1, a + kSide + 1);
            mesh.triangles.emplace_back(a, a + kSide + 1, a + kSide);
        }
    }
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

// 2 * 200 * 100 triangles, closed and facing outward: back faces are culled in the pick too.
std::shared_ptr<const Mesh> bigSphere() {
    Mesh mesh = makeSphere(200, 101);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

class ChunkedPick : public RenderTest {
  protected:
    struct Tally {
        std::size_t checked = 0;
        std::set<std::uint32_t> chunksHit;
    };

    // Picks (x, y) and expects the reference's answer when the reference is sure of it.
    static void expectSameAsReference(const Frame& frame, const ReferencePick& reference, int width,
                                      int height, int x, int y, Tally& tally) {
        const ReferencePick::Answer expected = reference.at(x, y);
        if (!expected.sure) {
            return;
        }
        Framebuffer target(Framebuffer::Kind::Colour, 1, 1);
        const std::optional<PickHit> hit = renderer_->pick(frame, width, height, x, y, target.id());
        EXPECT_EQ(describe(hit), describe(expected.hit)) << "at " << x << "," << y;
        ++tally.checked;
        if (expected.hit) {
            tally.chunksHit.insert(expected.hit->triangle / GpuMesh::kTrianglesPerChunk);
        }
    }

    // A grid of pixels over the whole view, plus the centroids of the first and last triangles
    // of every run (where a wrong run start would show first).
    static Tally checkView(Viewer& viewer, const std::string& keys) {
        replay(viewer, keys);
        const Frame frame = viewer.buildFrame();
        const int width = viewer.viewportWidth();
        const int height = viewer.viewportHeight();
        const ReferencePick reference(frame, width, height);
        EXPECT_TRUE(reference.valid()) << keys;
        Tally tally;
        for (int y = 3; y < height; y += 17) {
            for (int x = 5; x < width; x += 17) {
                expectSameAsReference(frame, reference, width, height, x, y, tally);
            }
        }
        for (const DrawItem& item : frame.items) {
            const glm::mat4 clipFromObject = frame.projection * frame.view * item.model;
            const Mesh& mesh = *item.mesh;
            for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
                const std::size_t inChunk = t % GpuMesh::kTrianglesPerChunk;
                if (inChunk != 0 && inChunk + 1 != GpuMesh::kTrianglesPerChunk &&
                    t + 1 != mesh.triangles.size()) {
                    continue;
                }
                glm::vec3 centroid(0.0F);
                for (int corner = 0; corner < 3; ++corner) {
                    centroid += mesh.positions[mesh.triangles[t][corner]] / 3.0F;
                }
                const glm::vec4 clip = clipFromObject * glm::vec4(centroid, 1.0F);
                const int x = static_cast<int>(std::floor((clip.x / clip.w + 1.0F) * 0.5F * width));
                const int y =
                    static_cast<int>(std::floor((1.0F - clip.y / clip.w) * 0.5F * height));
                if (clip.w > 0.0F && x >= 0 && y >= 0 && x < width && y < height) {
                    expectSameAsReference(frame, reference, width, height, x, y, tally);
                }
            }
        }
        return tally;
    }

    // `mesh` as object 6, seen after each of `views`: every pick agrees with the reference,
    // over more than 300 pixels and at least `chunks` different runs of triangles.
    static void expectPicksOfLoadedModel(const std::shared_ptr<const Mesh>& mesh,
                                         std::initializer_list<const char*> views,
                                         std::size_t chunks) {
        ASSERT_GT(mesh->triangles.size(), 9U * GpuMesh::kTrianglesPerChunk);
        for (const char* keys : views) {
            Viewer viewer;
            viewer.setLoadedModel(mesh, "model");
            const Tally tally = checkView(viewer, keys);
            EXPECT_GT(tally.checked, 300U) << keys;
            EXPECT_GE(tally.chunksHit.size(), chunks) << keys;
        }
    }
};

TEST_F(ChunkedPick, BigClosedSphereFromSeveralSidesAndProjections) {
    expectPicksOfLoadedModel(
        bigSphere(),
        {"6", "6 drag:-60,40", "6 drag:30,-200", "6 V drag:100,80", "6 wheel:3 drag:-20,10"}, 5);
}

TEST_F(ChunkedPick, BigOpenSheetSeenAtAnAngleFromBothSides) {
    expectPicksOfLoadedModel(
        wavySheet(),
        {"6", "6 drag:-90,-120", "6 drag:0,250", "6 V drag:200,-60", "6 wheel:4 drag:40,-90"}, 3);
}

TEST_F(ChunkedPick, CraneAndArraysOfObjects) {
    for (const char* keys : {"7", "7 drag:-80,30", "7 V", "7 9", "2 9", "5 9 + +",
                             "2 9 + + + + + + + V", "8 drag:0,-100"}) {
        Viewer viewer;
        const Tally tally = checkView(viewer, keys);
        EXPECT_GT(tally.checked, 300U) << keys;
        EXPECT_FALSE(tally.chunksHit.empty()) << keys;
    }
}

}  // namespace
}  // namespace igstudio
