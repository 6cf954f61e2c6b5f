#pragma once

#include <optional>
#include <string>

#include "render/user_shader.hpp"

namespace igstudio {

// The user's shader files read for the renderer (--shader, --vertex-shader). Throws LoadError
// naming the file that cannot be read, is not a text file, or is too big for a shader.
[[nodiscard]] UserShaderSource readUserShader(const std::string& fragmentFile,
                                              const std::optional<std::string>& vertexFile);

}  // namespace igstudio
