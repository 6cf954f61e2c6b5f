#pragma once

#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>

#include "scene/camera.hpp"

namespace igstudio {

// A run of points to frame: each at model * position + offset in world space (in double).
struct PointBatch {
    std::span<const glm::vec3> positions;
    glm::dmat4 model{1.0};
    glm::dvec3 offset{0.0};
};

// Calls its argument once for every batch of points of what is framed. Batches, not points: a
// call per point cost more than the arithmetic on a model of millions of vertices.
using PointVisitor = std::function<void(const std::function<void(const PointBatch&)>&)>;

struct Framed {
    glm::dvec3 target;
    double distance;
};

// How full the framed picture is: the larger of the two projections' fills (half the larger
// extent over the half side), and how close any point may come to the border (1 = on it).
struct FramingGoal {
    double fill = 0.86;
    double reach = 0.9;
};

// Where the camera, turned by `axes`, must look from and at so that the points span most of
// the view's binding side (the side they reach first) in both projections, never cut: the
// larger of the two projections' fills is goal.fill, and no point lies farther from the view's
// centre than goal.reach of the half side in either. Perspective enlarges what is nearer than the
// target and parallel does not, so one distance cannot give both the same fill, and the no-jump
// rule between them needs one distance. The target is moved in the view plane from `centre` so that
// both pictures are centred as well as one target can. Two passes over the points and a solve on at
// most 1024 depth bins, in double: a model of millions of vertices is framed without a copy, and
// one at 1e19 or of size 1e-8 like a unit cube. None when there are no points or they are all one
// point.
[[nodiscard]] std::optional<Framed> frameFor(const PointVisitor& points, const glm::dvec3& centre,
                                             const ViewAxes& axes, double aspect,
                                             const FramingGoal& goal = {});

// The larger of the two projections' fills of the points seen from `framed` (0 for none).
[[nodiscard]] double framedFill(const PointVisitor& points, const Framed& framed,
                                const ViewAxes& axes, double aspect);

}  // namespace igstudio
