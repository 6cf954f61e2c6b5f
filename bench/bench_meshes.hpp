#pragma once

#include "core/mesh.hpp"

namespace igstudio {

// A wavy open grid of side x side vertices, 2 (side - 1)^2 triangles, coordinates with
// full-length decimal expansions as scanned models have. Open: nothing may be culled.
[[nodiscard]] Mesh makeWavyGrid(unsigned side);

// A closed sphere of about `triangles` triangles, built by the viewer's own sphere code.
[[nodiscard]] Mesh makeClosedSphere(unsigned triangles);

}  // namespace igstudio
