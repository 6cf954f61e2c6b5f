#include "scene/default_model.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace igstudio {

namespace {

glm::vec3 knotPoint(float t) {
    return {std::sin(t) + 2.0F * std::sin(2.0F * t), std::cos(t) - 2.0F * std::cos(2.0F * t),
            -std::sin(3.0F * t)};
}

}  // namespace

Mesh makeTrefoilKnot(int segments, int sides) {
    constexpr float kTubeRadius = 0.45F;
    constexpr float kScale = 1.0F / 3.45F;  // the knot with its tube fits in [-1, 1]^3
    const float twoPi = 2.0F * std::numbers::pi_v<float>;
    Mesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>(segments * sides));
    mesh.normals.reserve(mesh.positions.capacity());
    for (int i = 0; i < segments; ++i) {
        const float t = twoPi * static_cast<float>(i) / static_cast<float>(segments);
        const float dt = 1e-3F;
        const glm::vec3 centre = knotPoint(t);
        const glm::vec3 tangent = glm::normalize(knotPoint(t + dt) - knotPoint(t - dt));
        const glm::vec3 bend = knotPoint(t + dt) + knotPoint(t - dt) - 2.0F * centre;
        const glm::vec3 binormal = glm::normalize(glm::cross(tangent, bend));
        const glm::vec3 normal = glm::cross(binormal, tangent);
        for (int j = 0; j < sides; ++j) {
            const float a = twoPi * static_cast<float>(j) / static_cast<float>(sides);
            const glm::vec3 direction = std::cos(a) * normal + std::sin(a) * binormal;
            mesh.positions.push_back(kScale * (centre + kTubeRadius * direction));
            mesh.normals.push_back(direction);
        }
    }
    const auto index = [segments, sides](int i, int j) {
        return static_cast<unsigned>(((i + segments) % segments) * sides + (j + sides) % sides);
    };
    for (int i = 0; i < segments; ++i) {
        for (int j = 0; j < sides; ++j) {
            // Counter-clockwise seen from outside: the ring direction turns from the normal
            // towards the binormal, and tangent x binormal points into the tube.
            mesh.triangles.emplace_back(index(i, j), index(i + 1, j + 1), index(i + 1, j));
            mesh.triangles.emplace_back(index(i, j), index(i, j + 1), index(i + 1, j + 1));
        }
    }
    return mesh;
}

}  // namespace igstudio
