#include "render/culling.hpp"

#include <algorithm>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/gl.hpp"

namespace igstudio {

void cullBackFacesIf(bool culled, const glm::mat4& model) {
    if (!culled) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(glm::determinant(glm::mat3(model)) < 0.0F ? GL_CW : GL_CCW);
}

void stopCulling() {
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

std::vector<SidedRange> sidedRanges(const Mesh& mesh, bool closed) {
    const auto all = static_cast<std::uint32_t>(mesh.triangleCount());
    if (closed || mesh.materialRanges.empty()) {
        return {SidedRange{{0, all}, closed}};
    }
    std::vector<SidedRange> runs;
    for (const MaterialRange& range : mesh.materialRanges) {
        const bool culled = !range.doubleSided;
        if (!runs.empty() && runs.back().culled == culled) {
            runs.back().triangles.count += range.triangleCount;
        } else {
            runs.push_back({{range.firstTriangle, range.triangleCount}, culled});
        }
    }
    return runs;
}

bool culledThroughout(const Mesh& mesh, bool closed) {
    return closed || (!mesh.materialRanges.empty() &&
                      std::none_of(mesh.materialRanges.begin(), mesh.materialRanges.end(),
                                   [](const MaterialRange& range) { return range.doubleSided; }));
}

bool culledTriangle(const Mesh& mesh, bool closed, std::uint32_t triangle) {
    for (const SidedRange& run : sidedRanges(mesh, closed)) {
        if (triangle - run.triangles.first < run.triangles.count) {
            return run.culled;
        }
    }
    return closed;
}

}  // namespace igstudio
