#pragma once

#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "core/revolution/revolution_profile.hpp"

namespace igstudio {

// Throws LoadError when the closed curve a profile makes with its end caps crosses or touches
// itself, or folds straight back along itself: the solid would then pass through itself or have
// walls of no thickness. `points` are the profile's distinct consecutive points in the
// (radius, height) half-plane. Touching the axis is allowed (parts meeting there share an axis
// vertex), as are caps and segments that only share an end on the axis. Segments are compared
// only with those overlapping them in height, so a profile running mostly one way along the
// axis is checked in about n log n steps.
void rejectSelfCrossing(std::span<const glm::vec3> profile, const std::vector<ProfilePoint>& points,
                        double tolerance);

}  // namespace igstudio
