#pragma once

#include <string>

#include "scene/dof.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// One line describing the viewer's state: object and counts, layers, style, lights, material,
// projection, animation, and each degree of freedom of the hierarchical model; "building
// stand-in... 1.2 s" once the current object's stand-in has been building for longer than
// kStandInNoticeSeconds.
[[nodiscard]] std::string statusText(const Viewer& viewer);
inline constexpr double kStandInNoticeSeconds = 0.5;

// The keys that take the current look to the seed's (kSeedLook), e.g. "F1 k" for the look a
// model opened from a file starts in; "" when it is the seed's.
[[nodiscard]] std::string seedLookKeys(const Viewer& viewer);

// The help overlay: every key of the key table, grouped by practical.
[[nodiscard]] std::string helpText();

[[nodiscard]] std::string fillStyleName(FillStyle style);

// A degree of freedom's name, value and speed, e.g. "slewing 30° (15°/s)" or
// "trolley travel 0.80 (0.15/s)" (UTF-8).
[[nodiscard]] std::string dofText(const Dof& dof);

}  // namespace igstudio
