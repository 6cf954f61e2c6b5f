#pragma once

#include <optional>
#include <string>

#include "app/io/model_loading.hpp"
#include "render/image.hpp"

class QImage;

namespace igstudio {

// Writes a PNG (or any format Qt knows by the file's suffix) atomically: on failure the old
// file is untouched and no temporary file is left. Throws LoadError "FILE: cannot write:
// REASON".
void saveImage(const RgbaImage& image, const std::string& file);
void saveImage(const QImage& image, const std::string& file);

// Any QImage as RGBA pixels, rows top-down.
[[nodiscard]] RgbaImage toRgbaImage(const QImage& image);

// Reads an image file into RGBA pixels. Throws LoadError naming the file and why. Images up to
// maxTextureSide x maxTextureSide RGBA pixels are read (Qt's own limit is 256 MB); a larger one is
// refused naming that limit, before it is decoded.
[[nodiscard]] RgbaImage loadImage(const std::string& file, int maxTextureSide);

// The texture `model` brings: the decoded one, or its texture file read; a file that cannot be
// read adds a warning to the model and gives none.
[[nodiscard]] std::optional<RgbaImage> readModelTexture(LoadedModel& model, int maxTextureSide);

}  // namespace igstudio
