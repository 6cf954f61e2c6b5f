#include "app/image_io.hpp"

#include <QImage>
#include <QImageReader>
#include <cstring>

#include "core/load_error.hpp"

namespace igstudio {

void saveImage(const RgbaImage& image, const std::string& file) {
    const QImage view(image.pixels.data(), image.width, image.height, image.width * 4,
                      QImage::Format_RGBA8888);
    if (!view.save(QString::fromStdString(file))) {
        throw LoadError(file + ": cannot write the image (check the folder and the suffix)");
    }
}

RgbaImage loadImage(const std::string& file) {
    QImageReader reader(QString::fromStdString(file));
    QImage image = reader.read();
    if (image.isNull()) {
        throw LoadError(file + ": cannot read the image: " + reader.errorString().toStdString());
    }
    image = image.convertToFormat(QImage::Format_RGBA8888);
    RgbaImage result;
    result.width = image.width();
    result.height = image.height();
    const std::size_t row = static_cast<std::size_t>(result.width) * 4U;
    result.pixels.resize(row * static_cast<std::size_t>(result.height));
    for (int y = 0; y < result.height; ++y) {
        std::memcpy(result.pixels.data() + static_cast<std::size_t>(y) * row,
                    image.constScanLine(y), row);
    }
    return result;
}

std::optional<RgbaImage> readModelTexture(LoadedModel& model) {
    if (model.texture) {
        return std::move(model.texture);
    }
    if (model.textureFile) {
        try {
            return loadImage(*model.textureFile);
        } catch (const LoadError& error) {
            model.warnings.push_back(std::string(error.what()) + " (the model's texture)");
        }
    }
    return std::nullopt;
}

}  // namespace igstudio
