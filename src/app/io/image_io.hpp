#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "core/formats/model_reader.hpp"
#include "render/image.hpp"

class QImage;

namespace igstudio {

// Writes a PNG (or any format Qt knows by the file's suffix) through the one writer
// (core/atomic_file.hpp): on failure the old file is untouched and no temporary file is left.
// Throws WriteError "FILE: cannot write: REASON".
void saveImage(const RgbaImage& image, const std::string& file);
void saveImage(const QImage& image, const std::string& file);

// The bytes of `image` in the format `file`'s suffix names, for a writer of its own (the
// frames of a PNG sequence). Throws WriteError as saveImage does.
[[nodiscard]] std::string encodeImage(const RgbaImage& image, const std::string& file);

// Any QImage as RGBA pixels, rows top-down.
[[nodiscard]] RgbaImage toRgbaImage(QImage image);

// The longest side a texture is decoded at for a view of viewWidth x viewHeight pixels: the
// power of two at or above twice the view's longer side (a map wrapped round a sphere that
// fills the view shows half its width across it), at least 256 and at most maxTextureSide
// (the GL limit). 2048 for the 800x600 of `render`; the window passes its screen's size.
[[nodiscard]] int textureBudget(int viewWidth, int viewHeight, int maxTextureSide);

// Reads an image file into RGBA pixels, chosen by its content whatever its suffix. Throws
// LoadError naming the file and why. Images up to maxTextureSide x maxTextureSide RGBA pixels
// are read (Qt's own limit is 256 MB); a larger one is refused naming that limit, before it is
// decoded. An image with a side over budgetSide is decoded scaled down to fit it, its aspect
// kept: a JPEG by libjpeg's DCT scaling (an 8192x4096 map never exists at full size), other
// formats decoded and then filtered down.
[[nodiscard]] RgbaImage loadImage(const std::string& file, int maxTextureSide, int budgetSide);

// The images of a model's textures (see loadImage), each with its sampler; one that cannot be
// read is none, with a warning naming it (and `model`, the model file, for images inside it).
[[nodiscard]] std::vector<std::optional<SampledImage>> decodeModelTextures(
    const std::vector<ModelTexture>& textures, const std::string& model, int maxTextureSide,
    int budgetSide, std::vector<std::string>& warnings);

}  // namespace igstudio
