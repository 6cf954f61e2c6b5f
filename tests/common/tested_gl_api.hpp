#pragma once

#include <cstdlib>
#include <string_view>

#include "render/gl_api.hpp"

namespace igstudio {

// The kind of context the render and window tests draw through: OpenGL ES 3.0 where
// IGSTUDIO_TEST_GL_API is "es" (CTest runs every render and window test in both kinds: the
// names ending in _gles), else OpenGL 3.3 core.
inline GlApi testedGlApi() {
    const char* api = std::getenv("IGSTUDIO_TEST_GL_API");
    return api != nullptr && std::string_view(api) == "es" ? GlApi::Es30 : GlApi::DesktopCore33;
}

}  // namespace igstudio
