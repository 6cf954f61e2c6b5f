#pragma once

#include "scene/frame.hpp"

namespace igstudio {

// The trial frame a user's shader is drawn in before it is used (Renderer::setUserShader): a
// sphere filling a small view, lit by the scene's two lights, in `style`. llvmpipe runs the
// shader on the CPU and stops a loop only after 65,535 turns, so a shader with a loop that
// does not end, or a very slow one, takes seconds a frame: the trial tells before the view
// freezes on it.
inline constexpr int kProbeWidth = 48;
inline constexpr int kProbeHeight = 36;
// The trial's three frames (flat, Gouraud, Phong) may take this much CPU time (the process's,
// llvmpipe's threads included, so not the machine's load); a shader as fast as the built-in
// one takes a few ms for them. Over it, a full 800 x 600 frame would take seconds.
inline constexpr double kProbeLimitMilliseconds = 150.0;

[[nodiscard]] Frame userShaderProbeFrame(FillStyle style);

}  // namespace igstudio
