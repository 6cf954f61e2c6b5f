#include "core/revolution/profile_as_model.hpp"

#include "core/load_error.hpp"

namespace igstudio {

namespace {

// The fewest sides revolve() takes: a profile is told by whether it revolves, not how finely.
constexpr int kTrialSides = kMinRevolutionSides;

bool joinsPointsInOrder(const Mesh& mesh) {
    if (mesh.lines.empty()) {
        return true;
    }
    if (mesh.lines.size() + 1 != mesh.vertexCount()) {
        return false;
    }
    for (std::size_t i = 0; i < mesh.lines.size(); ++i) {
        if (mesh.lines[i] != glm::uvec2(i, i + 1)) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::optional<Axis> profileAxisOf(const Mesh& mesh) {
    if (mesh.vertexCount() < 2 || mesh.vertexCount() > kMostProfilePoints ||
        2 * mesh.triangleCount() >= mesh.vertexCount() || !joinsPointsInOrder(mesh)) {
        return std::nullopt;
    }
    for (const Axis axis : {Axis::Y, Axis::Z, Axis::X}) {
        try {
            static_cast<void>(revolve(mesh.positions, RevolutionOptions{axis, kTrialSides}));
            return axis;
        } catch (const LoadError&) {
            // Not a profile about this axis: the next one may take it.
        }
    }
    return std::nullopt;
}

void joinProfilePoints(Mesh& mesh) {
    mesh.triangles.clear();
    mesh.materialRanges.clear();
    mesh.lines.clear();
    for (std::size_t i = 0; i + 1 < mesh.vertexCount(); ++i) {
        mesh.lines.emplace_back(i, i + 1);
    }
}

}  // namespace igstudio
