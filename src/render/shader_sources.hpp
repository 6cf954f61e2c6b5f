#pragma once

#include <string_view>

namespace igstudio {

// The text of an embedded shader by file name without ".glsl" (e.g. "mesh.frag"); empty if none.
[[nodiscard]] std::string_view shaderSource(std::string_view name);

}  // namespace igstudio
