#pragma once

#include "scene/frame.hpp"

namespace igstudio {

// Whether a view turns to per-pixel lighting (F8) when the user's shader is given, on the
// command line (--shader, for the window and every command alike) or by File > Open shader: F8
// runs the shader as it is written, per pixel, so the shader is seen at once. A textured style
// keeps its texture (F6 and F7 draw the shader; F5, unlit, draws none until a lit style is
// chosen).
[[nodiscard]] constexpr bool turnsToPerPixelForUserShader(FillStyle current) {
    return !isTextured(current);
}

}  // namespace igstudio
