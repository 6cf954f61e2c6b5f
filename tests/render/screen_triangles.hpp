#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "scene/frame.hpp"

namespace igstudio {

// Where a world-space point lands in a width x height view of `frame`, in pixels with the origin
// at the top-left corner (pixel (x, y) covers [x, x + 1) x [y, y + 1)).
inline glm::vec2 toScreen(const Frame& frame, const glm::vec3& world, int width, int height) {
    const glm::vec4 clip = frame.projection * frame.view * glm::vec4(world, 1.0F);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0F) * 0.5F * static_cast<float>(width),
            (1.0F - ndc.y) * 0.5F * static_cast<float>(height)};
}

// A triangle the pick pass must find: the pixel to pick and the number it is known by.
struct ScreenTriangle {
    int x = 0;
    int y = 0;
    std::uint32_t triangle = 0;  // in the object's flattened numbering
    std::uint32_t object = 0;
};

// Signed distance of p from the line a -> b, positive on the left in screen space.
inline float edgeDistance(const glm::vec2& a, const glm::vec2& b, const glm::vec2& p) {
    const glm::vec2 edge = b - a;
    const float length = glm::length(edge);
    return length > 0.0F ? (edge.x * (p.y - a.y) - edge.y * (p.x - a.x)) / length : 0.0F;
}

// The triangles of a convex object's item that face the camera (so nothing hides them) and
// whose centroid's pixel centre lies at least `margin` pixels inside their projection.
inline std::vector<ScreenTriangle> pickableTriangles(const Frame& frame, const DrawItem& item,
                                                     int width, int height, float margin = 1.5F) {
    std::vector<ScreenTriangle> found;
    const Mesh& mesh = *item.mesh;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        glm::vec3 world[3];
        glm::vec2 screen[3];
        for (int corner = 0; corner < 3; ++corner) {
            world[corner] =
                glm::vec3(item.model * glm::vec4(mesh.positions[mesh.triangles[t][corner]], 1.0F));
            screen[corner] = toScreen(frame, world[corner], width, height);
        }
        const glm::vec3 centroid = (world[0] + world[1] + world[2]) / 3.0F;
        const glm::vec3 normal = glm::cross(world[1] - world[0], world[2] - world[0]);
        if (glm::dot(normal, frame.eye - centroid) <= 0.0F) {
            continue;
        }
        const glm::vec2 centre = toScreen(frame, centroid, width, height);
        const int x = static_cast<int>(std::floor(centre.x));
        const int y = static_cast<int>(std::floor(centre.y));
        const glm::vec2 pixelCentre(static_cast<float>(x) + 0.5F, static_cast<float>(y) + 0.5F);
        // Counter-clockwise in the world is clockwise on a y-down screen: flip the sign.
        float inside = 1e9F;
        for (int edge = 0; edge < 3; ++edge) {
            inside =
                std::min(inside, -edgeDistance(screen[edge], screen[(edge + 1) % 3], pixelCentre));
        }
        if (inside >= margin && x >= 0 && y >= 0 && x < width && y < height) {
            found.push_back(
                {x, y, item.firstTriangle + static_cast<std::uint32_t>(t), item.pickObject});
        }
    }
    return found;
}

}  // namespace igstudio
