#pragma once

#include <string>

#include "scene/viewer.hpp"

namespace igstudio {

// One line describing the viewer's state: object and counts, layers, style, lights, material,
// projection, animation.
[[nodiscard]] std::string statusText(const Viewer& viewer);

// The help overlay: every key of the key table, grouped by practical.
[[nodiscard]] std::string helpText();

[[nodiscard]] std::string fillStyleName(FillStyle style);

}  // namespace igstudio
