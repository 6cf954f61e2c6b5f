#include "core/formats/gltf_texture_transform.hpp"

#include <tiny_gltf.h>

#include <cmath>

#include "core/load_error.hpp"

namespace igstudio {
namespace {

constexpr const char* kExtension = "KHR_texture_transform";

float finiteNumber(const tinygltf::Value& value, const std::string& where, const char* what) {
    const double number = value.IsNumber() ? value.GetNumberAsDouble() : NAN;
    if (!std::isfinite(number) || std::abs(number) > 3.0e38) {
        throw LoadError(where + ": " + kExtension + "." + what +
                        " must be a number in the float range");
    }
    return static_cast<float>(number);
}

glm::vec2 pairOf(const tinygltf::Value& value, const std::string& where, const char* what) {
    if (!value.IsArray() || value.ArrayLen() != 2) {
        throw LoadError(where + ": " + kExtension + "." + what + " must be an array of 2 numbers");
    }
    return {finiteNumber(value.Get(0), where, what), finiteNumber(value.Get(1), where, what)};
}

}  // namespace

glm::vec2 TextureTransform::apply(glm::vec2 uv) const {
    const glm::vec2 scaled = uv * scale;
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    return glm::vec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y) + offset;
}

std::optional<TextureTransform> readTextureTransform(
    const std::map<std::string, tinygltf::Value>& extensions, const std::string& where) {
    const auto found = extensions.find(kExtension);
    if (found == extensions.end()) {
        return std::nullopt;
    }
    const tinygltf::Value& object = found->second;
    if (!object.IsObject()) {
        throw LoadError(where + ": " + kExtension + " must be an object");
    }
    TextureTransform transform;
    if (object.Has("offset")) {
        transform.offset = pairOf(object.Get("offset"), where, "offset");
    }
    if (object.Has("rotation")) {
        transform.rotation = finiteNumber(object.Get("rotation"), where, "rotation");
    }
    if (object.Has("scale")) {
        transform.scale = pairOf(object.Get("scale"), where, "scale");
    }
    if (object.Has("texCoord")) {
        const tinygltf::Value& set = object.Get("texCoord");
        if (!set.IsInt() || set.GetNumberAsInt() < 0) {
            throw LoadError(where + ": " + kExtension +
                            ".texCoord must be a texture coordinate set, 0 or more");
        }
        transform.texCoord = set.GetNumberAsInt();
    }
    return transform;
}

}  // namespace igstudio
