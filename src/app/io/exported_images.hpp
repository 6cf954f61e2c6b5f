#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "core/formats/mesh_writers.hpp"
#include "core/formats/model_reader.hpp"
#include "core/mesh.hpp"

namespace igstudio {

// The images an OBJ export of `mesh` copies beside it, so that it reopens as the textured
// styles show it, by its materialRanges' texture indices: `chosen` (the --texture or
// File > Open texture image, which wins over the model's own) when there is one, else `own`
// (the shown model's textures: image files as they are, a glTF's images as its bytes), else
// the checker the textured styles show without a texture. None for a mesh without texture
// coordinates. An image file that cannot be read gives no image (its material keeps its colour).
[[nodiscard]] std::vector<ExportedImage> imagesToExport(
    const Mesh& mesh, const std::optional<std::filesystem::path>& chosen,
    const std::vector<ModelTexture>& own);

}  // namespace igstudio
