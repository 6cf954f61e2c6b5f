#include "render/id_pass.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/culling.hpp"
#include "render/gl.hpp"
#include "scene/pick_colour.hpp"

namespace igstudio {

namespace {

// The pick buffer view's background: white, the seed's "nothing" (kNothingPickColour).
constexpr float kNothingWhite = 1.0F;

// Maps the pixel (x, yFromBottom) of a width x height view onto the whole clip volume, as
// gluPickMatrix does. Only to choose the runs of triangles a pick draws (those whose box reaches
// the pixel): the pick itself draws them with the frame's own matrices, so that they are
// rasterised exactly as the pick buffer view draws them.
glm::mat4 pixelWindow(int width, int height, int x, int yFromBottom) {
    const auto w = static_cast<float>(width);
    const auto h = static_cast<float>(height);
    const float centreX = 2.0F * (static_cast<float>(x) + 0.5F) / w - 1.0F;
    const float centreY = 2.0F * (static_cast<float>(yFromBottom) + 0.5F) / h - 1.0F;
    glm::mat4 window(1.0F);
    window[0][0] = w;
    window[1][1] = h;
    window[3][0] = -w * centreX;
    window[3][1] = -h * centreY;
    return window;
}

}  // namespace

IdPass::IdPass() = default;

void IdPass::drawIds(const Frame& frame, ShaderProgram& program, int width, int height,
                     const std::optional<glm::ivec2>& pixel, MeshStore& meshes) {
    const glm::mat4 viewProjection = frame.projection * frame.view;
    const glm::mat4 window =
        pixel ? pixelWindow(width, height, pixel->x, pixel->y) : glm::mat4(1.0F);
    program.use();
    program.set("uViewProjection", viewProjection);
    std::uint64_t firstId = 0;
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        const DrawItem& item = frame.items[i];
        GpuMesh& gpu = meshes.gpuMesh(item.mesh);
        const auto triangles = static_cast<std::uint32_t>(gpu.triangleCount());
        const std::vector<TriangleRange> ranges =
            pixel ? rangesInClipVolume(gpu.pickChunks(*item.mesh),
                                       window * viewProjection * item.model)
                  : std::vector<TriangleRange>{TriangleRange{0, triangles}};
        if (triangles != 0 && !ranges.empty()) {
            program.set("uModel", item.model);
            program.set("uItem", static_cast<unsigned>(i));
            program.set("uFirstId", static_cast<unsigned>(firstId % kPickColourIdCount));
            gpu.preparePerTriangle(*item.mesh, PerTriangleData{.ids = true});
            gpu.bindTriangles(TriangleLayout::PerTriangle);
            // Culled as the fill culls: a back face the fill does not show is not picked.
            for (const SidedRange& sided : sidedRanges(*item.mesh, gpu.cullsBackFaces())) {
                cullBackFacesIf(sided.culled, item.model);
                for (const TriangleRange& range : ranges) {
                    const std::uint32_t first = std::max(range.first, sided.triangles.first);
                    const std::uint32_t end = std::min(
                        range.first + range.count, sided.triangles.first + sided.triangles.count);
                    if (first < end) {
                        gpu.drawTriangleRange({first, end - first});
                    }
                }
            }
        }
        firstId += triangles;
    }
    stopCulling();
}

void IdPass::drawPickBuffer(const Frame& frame, int width, int height, unsigned framebuffer,
                            MeshStore& meshes, GlErrors& errors) {
    Framebuffer& target = sizedTarget(colourTarget_, Framebuffer::Kind::Colour, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, target.id());
    glClearColor(kNothingWhite, kNothingWhite, kNothingWhite, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawIds(frame, colourProgram_, width, height, std::nullopt, meshes);
    target.resolveInto(framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    errors.check(RenderPass::PickBuffer);
}

std::optional<PickHit> IdPass::pick(const Frame& frame, int width, int height, int x, int y,
                                    unsigned restoreFramebuffer, MeshStore& meshes,
                                    GlErrors& errors) {
    if (x < 0 || y < 0 || x >= width || y >= height) {
        return std::nullopt;
    }
    Framebuffer& target = sizedTarget(pickTarget_, Framebuffer::Kind::PickIds, width, height);
    const int yFromBottom = height - 1 - y;
    glBindFramebuffer(GL_FRAMEBUFFER, target.id());
    glViewport(0, 0, width, height);
    // Only the pixel is cleared and drawn: llvmpipe rasterises nothing outside the scissor.
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, yFromBottom, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    const GLuint nothing[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, nothing);
    glClearDepthf(1.0F);
    glClear(GL_DEPTH_BUFFER_BIT);
    drawIds(frame, pickProgram_, width, height, glm::ivec2(x, yFromBottom), meshes);
    glDisable(GL_SCISSOR_TEST);
    unsigned ids[2] = {0, 0};
    target.readIds(x, y, ids);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, restoreFramebuffer);
    errors.check(RenderPass::Pick);
    if (ids[0] == 0 || ids[0] > frame.items.size()) {
        return std::nullopt;
    }
    return PickHit{ids[0] - 1, ids[1]};
}

}  // namespace igstudio
