#include "render/points_pass.hpp"

#include <algorithm>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/mesh_programs.hpp"
#include "scene/cloud_point_size.hpp"

namespace igstudio {

namespace {

// The points layer's largest point size; dense meshes get smaller points.
constexpr float kPointSize = 6.0F;
// Points this small are drawn as the square sprites GL_POINTS makes: a round one would look
// the same and cost llvmpipe a discard test per fragment.
constexpr float kLargestSquarePoint = 3.0F;
const glm::vec3 kPointColour(0.85F, 0.15F, 0.10F);

// A point cloud: vertices alone, drawn as a surface of points. A mesh of the file's lines alone
// is no cloud: its vertices are the ends of its segments, drawn as the points layer draws a
// mesh's (big cloud points at every end would hide the lines).
bool isCloud(const GpuMesh& gpu) {
    return gpu.triangleCount() == 0 && gpu.fileLineCount() == 0;
}

}  // namespace

PointsPass::PointsPass() = default;

void PointsPass::draw(const Frame& frame, int width, int height, MeshStore& meshes,
                      ShaderProgram& lineProgram, GlErrors& errors) {
    const glm::mat4 viewProjection = frame.projection * frame.view;
    lineProgram.use();
    lineProgram.set("uViewProjection", viewProjection);
    lineProgram.set("uUseVertexColour", false);
    lineProgram.set("uColour", kPointColour);
    for (const DrawItem& item : frame.items) {
        const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
        GpuMesh& gpu = meshes.gpuMesh(mesh);
        if (isCloud(gpu)) {
            continue;  // drawClouds
        }
        lineProgram.set("uModel", item.model);
        const float size =
            std::min(kPointSize, cloudPointSize(gpu.bounds(*mesh), viewProjection * item.model,
                                                width, height, gpu.vertexCount()));
        lineProgram.set("uPointSize", size);
        lineProgram.set("uRoundPoints", size > kLargestSquarePoint);
        gpu.drawPoints();
    }
    drawClouds(frame, width, height, meshes);
    errors.check(RenderPass::Points);
}

void PointsPass::drawClouds(const Frame& frame, int width, int height, MeshStore& meshes) {
    const glm::mat4 viewProjection = frame.projection * frame.view;
    bool prepared = false;
    const bool lit = isLit(frame.style);
    for (const DrawItem& item : frame.items) {
        const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
        GpuMesh& gpu = meshes.gpuMesh(mesh);
        if (!isCloud(gpu)) {
            continue;
        }
        if (!prepared) {
            setFrameUniforms(cloudProgram_, frame);
            cloudProgram_.set("uLit", lit);
            cloudProgram_.set("uRoundPoints", true);
            prepared = true;
        }
        cloudProgram_.set("uModel", item.model);
        cloudProgram_.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
        cloudProgram_.set("uUseVertexColour", gpu.hasColours());
        cloudProgram_.set("uDiffuse",
                          !lit || item.litInOwnColour ? item.colour : frame.material.diffuse);
        cloudProgram_.set("uPointSize",
                          cloudPointSize(gpu.bounds(*mesh), viewProjection * item.model, width,
                                         height, gpu.vertexCount()));
        gpu.drawPoints();
    }
}

}  // namespace igstudio
