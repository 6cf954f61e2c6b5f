#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scene/frame.hpp"
#include "scene/pixel_inspection.hpp"

namespace igstudio {

// One pixel of a state drawn by the user's shader and by the reference: the reference's terms
// there and both colours, 0..1.
struct DifferingPixel {
    Inspection inspection;
    glm::vec3 reference{0.0F};  // the reference's picture there, for the texel it multiplied in
    glm::vec3 yours{0.0F};      // the user's shader at the pixel's centre, where the terms are
};

// The one-term mistake that explains the user's colours at `differing` pixels of `frame` and
// leaves those at `agreeing` pixels as they are: each candidate (a term dropped, Kd used for Ka,
// a light's `on` not tested, reflect(L) for reflect(-L), ...) changes the reference's terms as
// the mistake would, and the candidate whose colours are within `tolerance` (1/255 steps) of
// the user's at the most pixels, and at 3 in 4 of each kind, is named: "your colour is the
// reference's without light 1's specular term". None when no candidate explains enough of
// them. Exact in the per-pixel and flat styles; in Gouraud shading the change is worked out at
// the pixel, not at the vertices, so it is near.
[[nodiscard]] std::optional<std::string> explainDifference(
    const Frame& frame, const std::vector<DifferingPixel>& differing,
    const std::vector<DifferingPixel>& agreeing, int tolerance);

}  // namespace igstudio
