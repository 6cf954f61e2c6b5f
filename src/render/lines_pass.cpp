#include "render/lines_pass.hpp"

namespace igstudio {

void LinesPass::draw(const Frame& frame, MeshStore& meshes, ShaderProgram& lineProgram,
                     const std::vector<bool>& drawnInFill, GlErrors& errors) {
    lineProgram.use();
    lineProgram.set("uViewProjection", frame.projection * frame.view);
    lineProgram.set("uUseVertexColour", false);
    lineProgram.set("uColour", kLineColour);
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        if (i < drawnInFill.size() && drawnInFill[i]) {
            continue;
        }
        const DrawItem& item = frame.items[i];
        const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
        lineProgram.set("uModel", item.model);
        meshes.gpuMesh(mesh).drawEdges(*mesh);
    }
    errors.check(RenderPass::Lines);
}

void FileLinesPass::draw(const Frame& frame, MeshStore& meshes, ShaderProgram& lineProgram,
                         GlErrors& errors) {
    bool prepared = false;
    for (const DrawItem& item : frame.items) {
        GpuMesh& gpu = meshes.gpuMesh(item.mesh);
        if (gpu.fileLineCount() == 0) {
            continue;
        }
        if (!prepared) {
            lineProgram.use();
            lineProgram.set("uViewProjection", frame.projection * frame.view);
            prepared = true;
        }
        lineProgram.set("uModel", item.model);
        lineProgram.set("uUseVertexColour", gpu.hasColours());
        lineProgram.set("uColour", item.colour);
        lineProgram.set("uRoundPoints", false);
        gpu.drawFileLines();
    }
    errors.check(RenderPass::Lines);
}

}  // namespace igstudio
