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
    // Course textures circulate as WEBP or PNG files named .jpeg: the bytes decide.
    reader.setDecideFormatFromContent(true);
    QImage image = reader.read();
    if (image.isNull()) {
        throw LoadError(file + ": cannot read the image: " + reader.errorString().toStdString());
    }
    return toRgbaImage(image);
}

RgbaImage toRgbaImage(const QImage& image) {
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
    RgbaImage result;
    result.width = rgba.width();
    result.height = rgba.height();
    const std::size_t row = static_cast<std::size_t>(result.width) * 4U;
    result.pixels.resize(row * static_cast<std::size_t>(result.height));
    for (int y = 0; y < result.height; ++y) {
        std::memcpy(result.pixels.data() + static_cast<std::size_t>(y) * row, rgba.constScanLine(y),
                    row);
    }
    return result;
}

}  // namespace igstudio
