#pragma once

#include <glm/vec3.hpp>

#include "scene/camera.hpp"

namespace igstudio {

// Finds the camera distance at which a set of points, seen from given view axes and aimed at
// `target`, fills most of the view's binding side (the side the points reach first) in both
// projections. Points are added one at a time, so a model of millions of vertices is framed in
// one pass without a copy. Everything is in double: a model at 1e19 or of size 1e-8 is framed
// like a unit cube.
class FramingFit {
  public:
    FramingFit(const glm::dvec3& target, const ViewAxes& axes, double aspect);

    void add(const glm::dvec3& point);
    [[nodiscard]] bool empty() const { return empty_; }
    // The distance; 0 when no point (or only the target) was added.
    [[nodiscard]] double distance() const;

  private:
    glm::dvec3 target_;
    ViewAxes axes_;
    double aspect_;
    bool empty_ = true;
    // The largest half-extent in view-height units (x divided by the aspect), as the parallel
    // projection sees it, and the distances at which perspective puts the outermost point at
    // the aimed and at the largest fill.
    double halfExtent_ = 0.0;
    double aimedPerspective_ = 0.0;
    double widestPerspective_ = 0.0;
};

}  // namespace igstudio
