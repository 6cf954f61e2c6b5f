#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "core/formats/model_reader.hpp"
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

// The images of a model's textures (see loadImage), each with its sampler; one that cannot be
// read is none, with a warning naming it (and `model`, the model file, for images inside it).
[[nodiscard]] std::vector<std::optional<SampledImage>> decodeModelTextures(
    const std::vector<ModelTexture>& textures, const std::string& model, int maxTextureSide,
    std::vector<std::string>& warnings);

}  // namespace igstudio
