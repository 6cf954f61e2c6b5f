#pragma once

#include <span>
#include <string>

#include "core/formats/model_reader.hpp"

namespace igstudio {

// Whether `bytes` are a binary glTF (.glb): they start with the magic "glTF".
[[nodiscard]] bool isGlb(std::span<const char> bytes);

// glTF 2.0, .gltf (JSON, buffers and images beside `source` or in data: URIs) or .glb, through
// tinygltf. Every triangle primitive of the default scene (the first scene when none is named)
// with its node's transform applied, and the vertices of points primitives: positions,
// normals, TEXCOORD_0, and COLOR_0 times the material's base colour factor (the factor alone
// where there is no COLOR_0 and it is not white). Materials with a base colour texture make
// the mesh's material ranges; their images are kept encoded, in result.textures (the model's
// other images are dropped). Sparse accessors are read. Throws LoadError "SOURCE: JSON ...: ..."
// (tinygltf's parse position), "SOURCE: GLB: ..." (a length that disagrees with the file),
// "SOURCE: extensionsRequired: ..." or naming the object at fault ("SOURCE: accessors[3]: ...").
[[nodiscard]] ModelReadResult readGltf(std::span<const char> bytes, const std::string& source);

}  // namespace igstudio
