#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "core/mesh.hpp"

namespace igstudio {

enum class Projection { Perspective, Parallel };

// An orbit camera: it always looks at `target` from `distance` away, turned by yaw (about the
// vertical axis) and pitch (clamped short of the poles). The parallel projection's half-height
// is distance * tan(fovy / 2), so what lies at the target's depth keeps its size on screen when
// the projection is switched, and zooming (changing the distance) works in both. The view is
// always computed from the target (lookAt), so orbiting re-aims at it and never drifts.
class Camera {
  public:
    static constexpr float kFovyDegrees = 45.0F;
    static constexpr float kMaxPitchDegrees = 85.0F;

    void orbit(float yawDegrees, float pitchDegrees);
    // distance *= factor, never reaching the target.
    void dolly(float factor);
    // Aims at the box's centre from a distance at which the box's bounding sphere spans
    // `fraction` of the view height (at most 0.9, so the sphere's outline stays inside the view).
    void frame(const Bounds& bounds, float fraction = 0.5F);
    // Jumps to `target` (ending any glide).
    void setTarget(const glm::vec3& target);
    // Moves the target to `goal` over `seconds`, eased in and out, as advance() is called: the
    // view turns towards the new centre instead of jumping. Distance and angles stay.
    void glideTargetTo(const glm::vec3& goal, double seconds);
    void advance(double seconds);
    [[nodiscard]] bool gliding() const { return glide_.has_value(); }
    void setProjection(Projection projection) { projection_ = projection; }

    [[nodiscard]] glm::vec3 target() const { return target_; }
    [[nodiscard]] float yawDegrees() const { return yawDegrees_; }
    [[nodiscard]] float pitchDegrees() const { return pitchDegrees_; }
    [[nodiscard]] float distance() const { return distance_; }
    [[nodiscard]] float sceneRadius() const { return sceneRadius_; }
    [[nodiscard]] Projection projection() const { return projection_; }
    [[nodiscard]] glm::vec3 eye() const;
    [[nodiscard]] glm::mat4 viewMatrix() const;
    [[nodiscard]] glm::mat4 projectionMatrix(float aspect) const;

  private:
    struct Glide {
        glm::vec3 from;
        glm::vec3 to;
        double duration;
        double elapsed;
    };

    glm::vec3 target_{0.0F};
    std::optional<Glide> glide_;
    float yawDegrees_ = 35.0F;
    float pitchDegrees_ = 25.0F;
    float distance_ = 6.0F;
    float sceneRadius_ = 1.7320508F;
    Projection projection_ = Projection::Perspective;
};

}  // namespace igstudio
