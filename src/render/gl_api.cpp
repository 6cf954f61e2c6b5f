#include "render/gl_api.hpp"

#include <cstring>

#include "render/gl.hpp"

namespace igstudio {

GlApi currentGlApi() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    constexpr std::string_view kEsPrefix = "OpenGL ES";
    return version != nullptr && std::strncmp(version, kEsPrefix.data(), kEsPrefix.size()) == 0
               ? GlApi::Es30
               : GlApi::DesktopCore33;
}

std::string_view glslPreamble(GlApi api) {
    if (api == GlApi::Es30) {
        return "#version 300 es\n"
               "precision highp float;\n"
               "precision highp int;\n"
               "precision highp sampler2D;\n";
    }
    return "#version 330 core\n";
}

std::string_view glApiName(GlApi api) {
    return api == GlApi::Es30 ? "OpenGL ES 3.0" : "OpenGL 3.3 core";
}

}  // namespace igstudio
