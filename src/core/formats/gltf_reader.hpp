#pragma once

#include <span>
#include <string>

#include "core/formats/model_reader.hpp"

namespace igstudio {

// Whether `bytes` are a binary glTF (.glb): they start with the magic "glTF".
[[nodiscard]] bool isGlb(std::span<const char> bytes);

// glTF 2.0, .gltf (JSON, buffers and images beside `source` or in data: URIs) or .glb, through
// tinygltf. Every triangle primitive of the default scene (the first scene when none is named)
// with its node's transform applied: positions, normals, TEXCOORD_0, COLOR_0, and the base
// colour texture of the first primitive that has one (decoded); a primitive without texture or
// vertex colours gets its base colour factor as vertex colour when that is not white. Throws
// LoadError "SOURCE: JSON ...: ..." (tinygltf's parse position) or naming the object at fault
// ("SOURCE: accessors[3]: ...").
[[nodiscard]] ModelReadResult readGltf(std::span<const char> bytes, const std::string& source);

}  // namespace igstudio
