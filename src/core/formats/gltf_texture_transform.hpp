#pragma once

#include <glm/vec2.hpp>
#include <map>
#include <optional>
#include <string>

namespace tinygltf {
class Value;
}

namespace igstudio {

// A texture reference's KHR_texture_transform: texture coordinates taken to
// T(offset) * R(rotation) * S(scale) * uv, in glTF's texture space (v running down the image),
// as the extension defines it. The map is affine, so applying it to the vertices' coordinates
// on load samples what applying it per pixel would.
struct TextureTransform {
    glm::vec2 offset{0.0F};
    float rotation = 0.0F;  // radians
    glm::vec2 scale{1.0F};
    std::optional<int> texCoord;  // the TEXCOORD_n set it reads instead of the reference's own

    [[nodiscard]] glm::vec2 apply(glm::vec2 uv) const;
};

// The KHR_texture_transform of a texture reference's `extensions`; none when it has none.
// `where` names the reference in the message of the LoadError a malformed one throws.
[[nodiscard]] std::optional<TextureTransform> readTextureTransform(
    const std::map<std::string, tinygltf::Value>& extensions, const std::string& where);

}  // namespace igstudio
