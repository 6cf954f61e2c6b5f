#pragma once

#include "core/mesh.hpp"

namespace igstudio {

// The model shown as object 6 until the user loads one: a trefoil knot tube, made here so that
// igstudio ships no third-party data. Fits in [-1, 1]^3.
[[nodiscard]] Mesh makeTrefoilKnot(int segments = 240, int sides = 24);

}  // namespace igstudio
