#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "core/mesh.hpp"

namespace igstudio {

enum class Projection { Perspective, Parallel };

// The camera's axes in world space: to the right of the view, up in the view, and from the
// target towards the eye.
struct ViewAxes {
    glm::dvec3 right;
    glm::dvec3 up;
    glm::dvec3 back;
};

// An orbit camera: it always looks at `target` from `distance` away, turned by yaw (about the
// vertical axis) and pitch (clamped short of the poles). The parallel projection's half-height
// is distance * tan(fovy / 2), so what lies at the target's depth keeps its size on screen when
// the projection is switched, and zooming (changing the distance) works in both. The view is
// always computed from the target (lookAt), so orbiting re-aims at it and never drifts.
// The distance the eye is at is a function of the distance last chosen (by framing or a dolly),
// the angles and the target alone: where the framed box would hold the eye it stands just
// outside, and it comes back to the chosen distance where the box no longer does, so a full
// turn gives back the view it started from at any zoom.
// State is kept in double: a model at 1e19 or of size 1e-8 is framed as well as a unit cube.
class Camera {
  public:
    static constexpr float kFovyDegrees = 45.0F;
    // tan(kFovyDegrees / 2): the half height of the view at distance 1.
    [[nodiscard]] static double halfFovTangent();
    static constexpr float kMaxPitchDegrees = 85.0F;

    // Turns by the given angles; yaw wraps, pitch stops at the limit (however large the turn).
    void orbit(double yawDegrees, double pitchDegrees);
    void setAngles(double yawDegrees, double pitchDegrees);
    // Sets the yaw (wrapped), keeping the pitch, the target and the chosen distance.
    void setYaw(double yawDegrees);
    // distance *= factor, within the limits: never into the framed box, never farther than
    // 200 scene radii. A factor too small (or zero) goes to the closest limit, too large to the
    // farthest.
    void dolly(double factor);
    // Moves the target in the view plane by a drag of (dx, dy) pixels in a view `viewHeight`
    // pixels high, so that what lies at the target's depth follows the cursor. The same in both
    // projections, because the parallel half-height is the perspective one at the target.
    void pan(double dxPixels, double dyPixels, int viewHeight);
    // Aims at `target` (the box's centre if none) from `distance`, and keeps the eye outside
    // this box from now on. A distance that is not positive falls back to one that frames the
    // box's bounding sphere.
    void frame(const Bounds& bounds, double distance = 0.0,
               const std::optional<glm::dvec3>& target = std::nullopt);
    // Jumps to `target` (ending any glide).
    void setTarget(const glm::vec3& target);
    // Moves the target to `goal` over `seconds`, eased in and out, as advance() is called: the
    // view turns towards the new centre instead of jumping. Distance and angles stay.
    void glideTargetTo(const glm::vec3& goal, double seconds);
    void advance(double seconds);
    [[nodiscard]] bool gliding() const { return glide_.has_value(); }
    void setProjection(Projection projection) { projection_ = projection; }

    [[nodiscard]] glm::vec3 target() const { return glm::vec3(target_); }
    [[nodiscard]] float yawDegrees() const { return static_cast<float>(yawDegrees_); }
    // The yaw as kept, unrounded (a turntable computes its angles from it).
    [[nodiscard]] double yaw() const { return yawDegrees_; }
    [[nodiscard]] float pitchDegrees() const { return static_cast<float>(pitchDegrees_); }
    [[nodiscard]] float distance() const { return static_cast<float>(distance_); }
    [[nodiscard]] float sceneRadius() const { return static_cast<float>(sceneRadius_); }
    // The closest the eye may come to the target now (outside the framed box).
    [[nodiscard]] double closestDistance() const;
    [[nodiscard]] Projection projection() const { return projection_; }
    [[nodiscard]] ViewAxes axes() const;
    [[nodiscard]] glm::vec3 eye() const;
    [[nodiscard]] glm::mat4 viewMatrix() const;
    [[nodiscard]] glm::mat4 projectionMatrix(float aspect) const;

  private:
    struct Glide {
        glm::dvec3 from;
        glm::dvec3 to;
        double duration;
        double elapsed;
    };

    // The distances along the view ray, from the target, that would put the eye inside the
    // framed box (with a margin): between `before` and `after`; none where the ray misses it.
    struct Blocked {
        double before;
        double after;
    };
    [[nodiscard]] std::optional<Blocked> blockedAlongView() const;
    // Whether an eye at `distance` is between the target and the box (the target outside it).
    [[nodiscard]] bool inFrontOfBox(double distance) const;
    // `chosen` within the limits at the present angles and target: never into the framed box;
    // in front of it where `inFront` and the box leaves room, else behind it.
    [[nodiscard]] double distanceWithinLimits(double chosen, bool inFront) const;
    // The eye's distance from the chosen one, after any change of the angles or the target.
    void placeEye();

    glm::dvec3 target_{0.0};
    std::optional<Glide> glide_;
    double yawDegrees_ = 35.0;
    double pitchDegrees_ = 25.0;
    double chosenDistance_ = 6.0;  // what framing or the last dolly chose
    bool chosenInFront_ = false;   // and whether it was chosen in front of the box
    double distance_ = 6.0;        // where the eye is: chosenDistance_ within the limits
    double sceneRadius_ = 1.7320508;
    glm::dvec3 sceneCentre_{0.0};
    std::optional<Bounds> box_;  // the framed box the eye stays out of
    Projection projection_ = Projection::Perspective;
};

}  // namespace igstudio
