#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "core/formats/model_reader.hpp"

namespace igstudio {

// Whether `bytes` start (after blank lines and comments) with an OBJ statement.
[[nodiscard]] bool looksLikeObj(std::span<const char> bytes);

// Wavefront OBJ through tinyobjloader: positions, texture coordinates, normals, vertex colours,
// polygons (split into fans), every object and group merged. Materials come from the .mtl
// files beside `source`: the first map_Kd image becomes the texture file; faces whose
// material has no image get its Kd as vertex colour. Faces referencing a vertex out of range
// are dropped with one warning. Throws LoadError "SOURCE: line N: ..." when tinyobjloader
// names the line.
[[nodiscard]] ModelReadResult readObj(std::span<const char> bytes, const std::string& source);

}  // namespace igstudio
