#pragma once

#include <string_view>

namespace igstudio {

// The two kinds of context the renderer draws through: desktop OpenGL 3.3 core (the window,
// `igstudio render`) and OpenGL ES 3.0 (WebGL2 in the browser; `render --gles` on the desktop).
// The passes and shaders are the same; only each stage's first lines differ (glslPreamble).
enum class GlApi { DesktopCore33, Es30 };

// The kind of the context current on this thread, from its GL_VERSION.
[[nodiscard]] GlApi currentGlApi();

// The lines every stage starts with, igstudio's and the user's: the version, and for ES the
// precision of floats, integers and samplers (ES has no default for floats in a fragment stage).
[[nodiscard]] std::string_view glslPreamble(GlApi api);

[[nodiscard]] std::string_view glApiName(GlApi api);

}  // namespace igstudio
