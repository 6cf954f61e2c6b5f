#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

#include "scene/frame.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// The pick worked out on the CPU, by rasterising every triangle of every item at one pixel
// centre: the reference that the GPU pick pass, whatever it leaves undrawn, must agree with.
// Pixels where the answer depends on rounding (a pixel centre close to an edge, two surfaces at
// nearly the same depth) are reported as unsure rather than guessed.
class ReferencePick {
  public:
    struct Answer {
        bool sure = false;
        std::optional<PickHit> hit;
    };

    ReferencePick(const Frame& frame, int width, int height) : width_(width), height_(height) {
        const glm::mat4 viewProjection = frame.projection * frame.view;
        for (const DrawItem& item : frame.items) {
            Projected projected;
            const glm::mat4 clipFromObject = viewProjection * item.model;
            for (const glm::vec3& position : item.mesh->positions) {
                const glm::vec4 clip = clipFromObject * glm::vec4(position, 1.0F);
                allInFrontOfTheEye_ = allInFrontOfTheEye_ && clip.w > 0.0F;
                // In pixels, y up, and NDC depth: what the rasteriser interpolates linearly.
                projected.points.emplace_back((clip.x / clip.w + 1.0F) * 0.5F * width_,
                                              (clip.y / clip.w + 1.0F) * 0.5F * height_,
                                              clip.z / clip.w);
            }
            projected.mesh = item.mesh.get();
            items_.push_back(std::move(projected));
        }
    }

    // Whether every vertex is in front of the eye: only then is the 2D rasterisation exact.
    [[nodiscard]] bool valid() const { return allInFrontOfTheEye_; }

    // Pixel (x, y), origin top-left as in Renderer::pick.
    [[nodiscard]] Answer at(int x, int y) const {
        const glm::vec2 centre(static_cast<float>(x) + 0.5F,
                               static_cast<float>(height_ - 1 - y) + 0.5F);
        float nearest = 2.0F;
        float secondNearest = 2.0F;
        float nearestOnAnEdge = 2.0F;
        std::optional<PickHit> hit;
        for (std::size_t i = 0; i < items_.size(); ++i) {
            const Projected& item = items_[i];
            for (std::size_t t = 0; t < item.mesh->triangles.size(); ++t) {
                const glm::uvec3& corners = item.mesh->triangles[t];
                const glm::vec3& a = item.points[corners[0]];
                const glm::vec3& b = item.points[corners[1]];
                const glm::vec3& c = item.points[corners[2]];
                if (centre.x < std::min({a.x, b.x, c.x}) - kEdgeMargin ||
                    centre.x > std::max({a.x, b.x, c.x}) + kEdgeMargin ||
                    centre.y < std::min({a.y, b.y, c.y}) - kEdgeMargin ||
                    centre.y > std::max({a.y, b.y, c.y}) + kEdgeMargin) {
                    continue;
                }
                const float area = cross(a, b, glm::vec2(c));
                if (std::abs(area) < 1e-6F) {
                    continue;
                }
                // Signed distances to the edges, positive inside whichever way the triangle turns.
                const float sign = area > 0.0F ? 1.0F : -1.0F;
                const float da = sign * cross(b, c, centre) / length(b, c);
                const float db = sign * cross(c, a, centre) / length(c, a);
                const float dc = sign * cross(a, b, centre) / length(a, b);
                const float inside = std::min({da, db, dc});
                if (inside < -kEdgeMargin) {
                    continue;
                }
                const float wa = cross(b, c, centre) / area;
                const float wb = cross(c, a, centre) / area;
                const float depth = wa * a.z + wb * b.z + (1.0F - wa - wb) * c.z;
                if (inside < kEdgeMargin) {
                    nearestOnAnEdge = std::min(nearestOnAnEdge, depth);
                    continue;
                }
                if (depth < -1.0F || depth > 1.0F) {
                    continue;
                }
                if (depth < nearest) {
                    secondNearest = nearest;
                    nearest = depth;
                    hit = PickHit{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(t)};
                } else {
                    secondNearest = std::min(secondNearest, depth);
                }
            }
        }
        // Unsure when a triangle the centre nearly touches, or a second surface, is about as
        // near as the one found (or when nothing was found but an edge is close).
        const bool sure = hit ? secondNearest - nearest >= kDepthMargin &&
                                    nearestOnAnEdge - nearest >= kDepthMargin
                              : nearestOnAnEdge > 1.0F;
        return {sure, hit};
    }

  private:
    struct Projected {
        const Mesh* mesh = nullptr;
        std::vector<glm::vec3> points;
    };

    static constexpr float kEdgeMargin = 0.25F;  // pixels
    static constexpr float kDepthMargin = 1e-4F;

    static float cross(const glm::vec3& a, const glm::vec3& b, const glm::vec2& p) {
        return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    }
    static float length(const glm::vec3& a, const glm::vec3& b) {
        return std::hypot(b.x - a.x, b.y - a.y);
    }

    int width_;
    int height_;
    bool allInFrontOfTheEye_ = true;
    std::vector<Projected> items_;
};

}  // namespace igstudio
