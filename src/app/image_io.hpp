#pragma once

#include <optional>
#include <string>

#include "app/model_loading.hpp"
#include "render/image.hpp"

namespace igstudio {

// Writes a PNG (or any format Qt knows by the file's suffix). Throws LoadError on failure.
void saveImage(const RgbaImage& image, const std::string& file);

// Reads an image file into RGBA pixels. Throws LoadError naming the file and why.
[[nodiscard]] RgbaImage loadImage(const std::string& file);

// The texture `model` brings: the decoded one, or its texture file read; a file that cannot be
// read adds a warning to the model and gives none.
[[nodiscard]] std::optional<RgbaImage> readModelTexture(LoadedModel& model);

}  // namespace igstudio
